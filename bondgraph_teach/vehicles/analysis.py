"""Ride analyses shared by the ride models (quarter car 1/2 DOF, pitch plane, half car,
full car): labelled modes, transmissibility, bump and step responses, stationary RMS on an
ISO 8608 road, and the sprung/unsprung comparison of the seed paper.

Every function takes a :class:`~bondgraph_teach.vehicles.model.VehicleModel` and parameter
overrides (``ksf=12000.0``); the numbers come from the model's derived equations.

Road inputs. The models take road *velocities*. The rear wheels see the front road
``tau = (a + b)/V`` later: exactly in time responses (the rear input is the front one
shifted) and in frequency responses (a factor exp(-j omega tau)); in the random response by
a Pade approximation of selectable order (:func:`bondgraph_teach.inputs.roads.pade_delay`) put in
front of the rear inputs. Left and right tracks are identical or independent.

Displacements are not states (the states are momenta and deflections); they follow exactly
from the deflections, with deflections positive in compression:
wheel = road - tyre deflection, body point above a wheel = wheel - suspension travel, and
the body's centre of mass, pitch and roll from the body points (rigid body).

Random road: :mod:`.ride_random` (white road velocity, Pade-delayed rear inputs, Lyapunov;
displacements with a low-frequency cut-off ``n_min``), re-exported here. Geometry and
displacements: :mod:`.ride_geometry`.

>>> from bondgraph_teach.vehicles import quarter_car_2dof
>>> rms = ride_rms(quarter_car_2dof(), "C", 20.0).rms
>>> round(rms["a_body"], 3), round(1000 * rms["susp"], 2)    # m/s^2, mm
(1.259, 13.49)
"""

from __future__ import annotations

from typing import Any

import numpy as np

from ..analysis.linear import LinearModel, Mode, TimeResponse
from ..core.errors import ParameterError
from ..inputs import roads
from .model import VehicleModel
from .ride_geometry import (
    _info,
    _is_rear,
    _is_right,
    _wheelbase_delay,
    displacement_outputs,
)
from .ride_random import (
    ComparisonTable,
    compare_sprung_unsprung,
    random_road_model,
    ride_model,
    ride_models,
    ride_rms,
)

__all__ = [
    "ComparisonTable",
    "bump_response",
    "compare_sprung_unsprung",
    "displacement_outputs",
    "labelled_modes",
    "mode_table",
    "random_road_model",
    "ride_model",
    "ride_models",
    "ride_rms",
    "road_frequency_response",
    "road_response",
    "step_response",
    "transmissibility",
]


# ------------------------------------------------------------------------------- geometry


# ---------------------------------------------------------------------------------- modes


def _kinetic_shares(model: VehicleModel, mode: Mode, values: dict) -> dict[str, complex]:
    """Velocity phasor of each mass (by role) in a mode: p / m from the mode shape."""
    info, states = _info(model), list(model.equations().states)
    names = [s.name for s in states]
    roles = {info["body"]: "bounce", "pitch": "pitch", "roll": "roll"}
    roles.update({wheel: f"wheel:{c}" for c, wheel in info["wheels"].items()})
    velocities = {}
    for element, role in roles.items():
        if element not in model.graph.elements:
            continue
        el = model.graph.elements[element]
        mass = float(el.param.subs({sym: values[sym.name] for sym in el.param.free_symbols}))
        velocities[role] = (mode.shape[names.index(el.state)] / mass, mass)
    return velocities


def _label(model: VehicleModel, mode: Mode, values: dict) -> tuple[str, dict[str, float]]:
    """Label a mode by the motion holding most of its kinetic energy."""
    phasors = _kinetic_shares(model, mode, values)
    energy = {role: mass * abs(v) ** 2 for role, (v, mass) in phasors.items()}
    total = sum(energy.values())
    if total <= 0.0:
        return "static mode (no motion)", {}
    shares = {role: e / total for role, e in energy.items()}
    body = {r: shares[r] for r in ("bounce", "pitch", "roll") if r in shares}
    if sum(body.values()) >= 0.5:
        return max(body, key=body.get), shares
    return _wheel_label(model, {r[6:]: phasors[r][0] * np.sqrt(phasors[r][1])
                                for r in phasors if r.startswith("wheel:")}), shares


def _wheel_label(model: VehicleModel, wheels: dict[str, complex]) -> str:
    """Wheel hop (in phase) or tramp (left against right) of one axle, or a four-wheel
    pattern (warp: diagonal wheels together) when both axles move."""
    info = _info(model)
    energy = {c: abs(v) ** 2 for c, v in wheels.items()}
    total = sum(energy.values())
    for axle, corners in (("front", info["front"]), ("rear", info["rear"])):
        if corners and sum(energy[c] for c in corners) >= 0.8 * total:
            prefix = f"{axle} " if info["rear"] else ""
            if len(corners) == 1:
                return f"{prefix}wheel hop"
            left, right = (wheels[c] for c in corners)
            together = abs(left + right) >= abs(left - right)
            return f"{prefix}wheel {'hop' if together else 'tramp'}"
    if len(wheels) == 4:
        v = np.array([wheels[c] for c in ("fl", "fr", "rl", "rr")])
        patterns = {"wheel hop (all wheels)": [1, 1, 1, 1], "wheel pitch": [1, 1, -1, -1],
                    "wheel roll": [1, -1, 1, -1], "warp": [1, -1, -1, 1]}
        return max(patterns, key=lambda k: abs(np.dot(patterns[k], v)))
    front, rear = (wheels[info["front"][0]], wheels[info["rear"][0]])
    return "wheel hop (axles in phase)" if abs(front + rear) >= abs(front - rear) else \
        "wheel hop (axles in opposition)"


def labelled_modes(model: VehicleModel, **overrides: float) -> list[Mode]:
    """The model's modes, each labelled by its dominant motion: ``bounce``, ``pitch``,
    ``roll``, ``front wheel hop``, ``rear wheel tramp``, ``warp``... (kinetic-energy
    shares of the masses decide).

    Zero eigenvalues are *static modes* (momenta zero, forces balanced, deflections not):
    one per anti-roll bar (its twist is a function of the suspension deflections; the road
    never excites it) and, in the full car, the **road warp**: four wheels on a body with
    three degrees of freedom, so a twisted road (front left and rear right up, the others
    down) leaves the springs loaded at rest. The road excites it; on a white-velocity road
    (a random walk in height) the warp deflection grows without bound.

    >>> from bondgraph_teach.vehicles import pitch_plane_4dof
    >>> [m.label for m in labelled_modes(pitch_plane_4dof())]
    ['bounce', 'pitch', 'rear wheel hop', 'front wheel hop']
    """
    values = model.parameters(**overrides)
    lm = model.linear(**overrides)
    moving, static = [], []
    for mode in lm.modes():
        if mode.frequency_hz == 0.0:
            static.append(mode)
            continue
        label, _ = _label(model, mode, values)
        mode.label = label if mode.oscillatory else f"{label} (real pole)"
        moving.append(mode)
    return _static_modes(model, lm, values, len(static)) + moving


def _arb_constraints(model: VehicleModel, lm: LinearModel, values: dict) -> np.ndarray:
    """Rows r with r x = q_arb - (q_s,left - q_s,right)/track, one per anti-roll bar."""
    rows = []
    for el in model.graph.elements.values():
        if el.type != "C" or not el.state.startswith("q_arb"):
            continue
        axle = el.state[len("q_arb"):]
        left, right = (f"{axle}l", f"{axle}r")
        track = values["t"] if "t" in values else values[f"t{axle}"]
        r = np.zeros(lm.n_states)
        r[lm.states.index(el.state)] = 1.0
        r[lm.states.index(f"q_s{left}")] = -1.0 / track
        r[lm.states.index(f"q_s{right}")] = 1.0 / track
        rows.append(r)
    return np.array(rows).reshape(len(rows), lm.n_states)


def _static_modes(model, lm, values, count: int) -> list[Mode]:
    """Static modes split into road warp (meets every bar's constraint) and bar twist."""
    if count == 0:
        return []
    null = np.linalg.svd(lm.A)[2][-count:].T  # basis of the null space of A
    constraints = _arb_constraints(model, lm, values)
    if constraints.shape[0]:
        _, sv, vt = np.linalg.svd(constraints @ null)
        rank = int(np.sum(sv > 1e-9 * max(sv.max(), 1e-300)))
        twist, warp = null @ vt[:rank].T, null @ vt[rank:].T
    else:
        twist, warp = np.zeros((lm.n_states, 0)), null
    modes = []
    for vectors, label in ((warp, "static: road warp held by the springs"),
                           (twist, "static: anti-roll bar twist (not excited by the road)")):
        for v in vectors.T:
            big = int(np.argmax(np.abs(v)))
            modes.append(Mode(0j, 0.0, 0.0, 0.0, False, v / v[big], label, lm.states[big]))
    return modes


def mode_table(model: VehicleModel, **overrides: float) -> list[dict[str, Any]]:
    """One row per mode: label, natural frequency (Hz), damping ratio and the kinetic-energy
    share of each mass (bounce, pitch, roll, wheel:<corner>).

    >>> from bondgraph_teach.vehicles import quarter_car_2dof
    >>> [row["label"] for row in mode_table(quarter_car_2dof())]
    ['bounce', 'wheel hop']
    """
    values = model.parameters(**overrides)
    rows = []
    for mode in labelled_modes(model, **overrides):
        shares = _label(model, mode, values)[1] if mode.frequency_hz > 0 else {}
        if not mode.oscillatory and mode.frequency_hz == 0.0:
            shares = {}
        rows.append({"label": mode.label, "frequency_hz": mode.frequency_hz,
                     "damping_ratio": mode.damping_ratio, "oscillatory": mode.oscillatory,
                     "shares": shares})
    return rows


# ------------------------------------------------------------------------ frequency domain


def _excitation_weights(model: VehicleModel, excitation: Any) -> dict[str, complex]:
    """Road input -> weight: ``"heave"`` all wheels alike, ``"roll"`` left +1 / right -1,
    an input name (that wheel only) or a dict input -> weight."""
    info = _info(model)
    corners = info["corners"]
    if isinstance(excitation, dict):
        unknown = set(excitation) - {c["input"] for c in corners.values()}
        if unknown:
            raise ParameterError(f"{model.name}: unknown road input(s) {sorted(unknown)}")
        return dict(excitation)
    if excitation == "heave":
        return {c["input"]: 1.0 for c in corners.values()}
    if excitation == "roll":
        if not any(c["side"] for c in corners.values()):
            raise ParameterError(f"{model.name}: has no left and right wheels to roll")
        return {c["input"]: (-1.0 if c["side"] == "right" else 1.0) for c in corners.values()}
    inputs = [c["input"] for c in corners.values()]
    if excitation in inputs:
        return {excitation: 1.0}
    raise ParameterError(f"{model.name}: excitation must be 'heave', 'roll', one of {inputs} "
                         f"or a dict of weights, got {excitation!r}")


def road_frequency_response(model: VehicleModel, freqs_hz, output: str = "v_body",
                            excitation: Any = "heave", speed: float | None = None,
                            **overrides: float) -> np.ndarray:
    """Complex response of ``output`` to road velocity, H(j 2 pi f).

    All wheels get the same road (``excitation="heave"``; ``"roll"``: left +1, right -1;
    an input name: that wheel only; or a dict input -> weight); with ``speed`` the rear
    wheels get it exp(-j 2 pi f tau) later, tau = (a + b)/speed (exact delay); without, all
    wheels move in phase (a shaker rig).

    >>> from bondgraph_teach.vehicles import quarter_car_1dof
    >>> round(float(abs(road_frequency_response(quarter_car_1dof(), [0.0])[0])), 12)
    1.0
    """
    values = model.parameters(**overrides)
    lm = model.linear(**overrides)
    if output not in lm.outputs:
        raise ParameterError(f"{model.name}: no output {output!r}; outputs: {lm.outputs}")
    f = np.asarray(freqs_hz, dtype=float)
    tau = _wheelbase_delay(model, values, speed) if speed is not None else 0.0
    weights = _excitation_weights(model, excitation)
    by_input = {c["input"]: name for name, c in _info(model)["corners"].items()}
    front, rear = np.zeros(lm.n_inputs), np.zeros(lm.n_inputs)
    for name, weight in weights.items():
        target = rear if _is_rear(model, by_input[name]) else front
        target[lm.inputs.index(name)] = weight
    s = 2j * np.pi * f.ravel()
    row = lm.outputs.index(output)
    H = _modal_response(lm, s, np.column_stack([front, rear]), row)
    H = H[:, 0] + np.exp(-s * tau) * H[:, 1]
    return H.reshape(f.shape)


def _modal_response(lm: LinearModel, s: np.ndarray, weights: np.ndarray,
                    row: int) -> np.ndarray:
    """H(s) of output ``row`` for input combinations (columns of ``weights``), by the
    eigen-decomposition: one modal sum for every frequency and combination. Frequencies at
    a pole, or all of them if the eigenvectors are ill-conditioned, go to the model's own
    (slower, backward-stable) ``frequency_response``."""
    lam, V = np.linalg.eig(lm.A)
    b, c = lm.B @ weights, lm.C[row]
    d = lm.D[row] @ weights
    H = np.empty((s.size, weights.shape[1]), complex)
    safe = np.ones(s.size, bool)
    if lm.n_states and np.linalg.cond(V) < 1e8:
        residues = (c @ V)[:, None] * np.linalg.solve(V, b)
        # a mode the output does not see (or the road does not excite) adds nothing, even
        # at its own pole: the static modes of the bars and the warp are left out here
        size = np.abs(residues).max(axis=1)
        seen = size > 1e-12 * max(size.sum(), 1e-300)
        lam, residues = lam[seen], residues[seen]
        scale = max(np.abs(lam).max(initial=0.0), 1e-300)
        safe = np.abs(s[:, None] - lam[None, :]).min(axis=1, initial=np.inf) > 1e-6 * scale
        H[safe] = (1.0 / (s[safe, None] - lam[None, :])) @ residues + d
    else:
        safe[:] = False
    for k in np.flatnonzero(~safe):
        freq = s[k].imag / (2 * np.pi)
        for j in range(weights.shape[1]):
            H[k, j] = d[j] + sum(
                w * (lm.frequency_response([freq], i, row)[0] - lm.D[row, i])
                for i, w in enumerate(weights[:, j]) if w != 0)
    return H


def transmissibility(model: VehicleModel, freqs_hz, output: str = "v_body",
                     excitation: Any = "heave", speed: float | None = None,
                     **overrides: float) -> np.ndarray:
    """|v_out / v_road| against frequency: the displacement ratio |z_out / z_road|, since
    both sides are differentiated alike. ``output`` must be a velocity (``v_...``).

    >>> from bondgraph_teach.vehicles import quarter_car_2dof
    >>> T = transmissibility(quarter_car_2dof(), [0.0, 1.1, 30.0])
    >>> [round(float(x), 3) for x in T]
    [1.0, 2.766, 0.002]
    """
    if not output.startswith("v_"):
        raise ParameterError(f"transmissibility: output must be a velocity (v_...), got "
                             f"{output!r}; use road_frequency_response for others")
    return np.abs(road_frequency_response(model, freqs_hz, output, excitation, speed,
                                          **overrides))


# ----------------------------------------------------------------------------- time domain


def road_response(model: VehicleModel, road: roads.RoadInput, t, *,
                  right: roads.RoadInput | None = None, speed: float | None = None,
                  **overrides: float) -> TimeResponse:
    """Response to a road input under the left (or only) track and, optionally, a different
    one under the right; the rear wheels get it exactly (a + b)/speed later.

    The response has the model's outputs and the displacements of
    :func:`displacement_outputs` (``z_road_f``, ``z_wheel_f``, ``z_body_f``, ``z_body``,
    ``theta``...). The delay is exact (the rear input is the front one shifted); the
    response at the samples ``t`` is exact for a road velocity linear between samples
    (:meth:`~bondgraph_teach.analysis.linear.LinearModel.time_response`), so for a smooth road the
    sampling error is of order (f dt)^2, f the road's frequencies.

    >>> from bondgraph_teach.vehicles import quarter_car_2dof
    >>> r = road_response(quarter_car_2dof(), roads.step(0.02), np.linspace(0, 5, 501))
    >>> round(float(r["z_body"][-1]), 4)
    0.02
    """
    values = model.parameters(**overrides)
    lm = model.linear(**overrides)
    tau = _wheelbase_delay(model, values, speed)
    t = np.asarray(t, dtype=float)
    corners = _info(model)["corners"]
    by_input = {c["input"]: name for name, c in corners.items()}
    wheel_roads = {}
    for name in lm.inputs:
        corner = by_input[name]
        track = right if (right is not None and _is_right(model, corner)) else road
        wheel_roads[corner] = track.delayed(tau) if _is_rear(model, corner) else track
    U = np.column_stack([wheel_roads[by_input[name]].velocity(t) for name in lm.inputs])
    response = lm.time_response(t, U)
    return _with_displacements(model, response, wheel_roads, t, **overrides)


def _with_displacements(model, response, wheel_roads, t, **overrides) -> TimeResponse:
    """``response`` with the road displacements and the displacements of
    :func:`displacement_outputs` appended to its outputs (one matrix product)."""
    roads_z = {(f"z_road_{c}" if c else "z_road"): np.asarray(r.displacement(t))
               for c, r in wheel_roads.items()}
    known = list(response.outputs) + list(roads_z)
    index = {name: i for i, name in enumerate(known)}
    rows = displacement_outputs(model, **overrides)
    M = np.zeros((len(known), len(rows)))
    for j, combination in enumerate(rows.values()):
        for name, w in combination.items():
            M[index[name], j] = w
    values = np.column_stack([response.y, *roads_z.values()])
    y = np.hstack([response.y, values @ M])
    return TimeResponse(response.t, response.x, y, response.u, response.states,
                        tuple(response.outputs) + tuple(rows), response.inputs)


def _time_grid(duration: float, fs: float) -> np.ndarray:
    if duration <= 0 or fs <= 0:
        raise ParameterError(f"duration and fs must be positive, got {duration}, {fs}")
    return np.arange(round(duration * fs) + 1) / fs


def _sided(model, road: roads.RoadInput, sides: str) -> tuple[roads.RoadInput, Any]:
    """(left road, right road) for ``sides`` = 'both', 'left' or 'right'."""
    flat = roads.step(0.0)
    if sides == "both":
        return road, None
    if sides == "left":
        return road, flat
    if sides == "right":
        return flat, road
    raise ParameterError(f"sides must be 'both', 'left' or 'right', got {sides!r}")


def bump_response(model: VehicleModel, height: float = 0.05, length: float = 0.5,
                  speed: float = 10.0, duration: float = 5.0, fs: float = 1000.0,
                  t0: float = 0.1, sides: str = "both", **overrides: float) -> TimeResponse:
    """Response to a (1 - cos) bump of ``height`` and ``length`` crossed at ``speed`` (front
    wheels from ``t0``, rear wheels (a + b)/speed later), sampled at ``fs`` for ``duration``.

    >>> from bondgraph_teach.vehicles import quarter_car_1dof
    >>> r = bump_response(quarter_car_1dof())
    >>> bool(abs(r["z_body"][-1]) < 1e-3 * r["z_body"].max())    # nearly back at rest
    True
    """
    left, right = _sided(model, roads.bump(height, length, speed, t0), sides)
    return road_response(model, left, _time_grid(duration, fs), right=right, speed=speed,
                         **overrides)


def step_response(model: VehicleModel, height: float = 0.02, speed: float = 10.0,
                  rise_time: float = 0.01, duration: float = 5.0, fs: float = 1000.0,
                  t0: float = 0.1, sides: str = "both", **overrides: float) -> TimeResponse:
    """Response to a road step of ``height`` (half-cosine ramp of ``rise_time``) reached by
    the front wheels at ``t0`` and by the rear wheels (a + b)/speed later.

    >>> from bondgraph_teach.vehicles import quarter_car_2dof
    >>> r = step_response(quarter_car_2dof())
    >>> round(float(r["z_body"].max() / 0.02), 2)     # overshoot of the body
    1.58
    """
    left, right = _sided(model, roads.step(height, t0, rise_time), sides)
    return road_response(model, left, _time_grid(duration, fs), right=right, speed=speed,
                         **overrides)
