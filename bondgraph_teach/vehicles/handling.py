"""Handling analyses of the single-track model: steady state, stability, transients, path.

Everything here asks the model (:func:`~bondgraph_teach.vehicles.single_track.single_track`)
for its equations; nothing is re-derived by hand.

* :func:`steady_state_curves`: yaw-rate, lateral-acceleration, curvature and sideslip gains
  against speed (the linear model's steady states);
* :func:`eigenvalues_vs_speed`: the two poles of the linear model against speed;
* :func:`step_steer`, :func:`sine_steer`: steering inputs, functions of time (vectorised);
* :func:`linear_response`: small inputs, the exact response of the linear model;
  :func:`nonlinear_response`: large inputs, the Magic Formula model integrated by
  :func:`~bondgraph_teach.analysis.simulation.simulate`;
* :func:`steady_turn`: the nonlinear steady turn for a lateral acceleration, with the tyres'
  local slopes and the eigenvalues there (where an oversteering car loses stability);
* :func:`vehicle_path`: X, Y and heading in the ground plane from u, v and r;
* :func:`tyre_curve`, :func:`shape_factor_study`: the Magic Formula's factors B, C, D, E
  on the tyre curve and on the car's response.

>>> from bondgraph_teach.vehicles.single_track import single_track
>>> curves = steady_state_curves(single_track(), [10.0, 20.0, 30.0])
>>> [round(float(g), 3) for g in curves.yaw_rate_gain]   # u/(L + K u^2), 1/s per rad
[3.501, 5.91, 7.034]
"""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from scipy import optimize
from scipy.integrate import cumulative_trapezoid

from ..core.errors import ParameterError
from ..inputs.tyres import MagicFormula
from .single_track import SingleTrackModel

__all__ = [
    "Path",
    "SteadyStateCurves",
    "SteadyTurn",
    "eigenvalues_vs_speed",
    "lateral_limit",
    "linear_response",
    "nonlinear_response",
    "rearward_cg",
    "shape_factor_study",
    "sine_steer",
    "steady_state_curves",
    "steady_turn",
    "step_steer",
    "tyre_curve",
    "vehicle_path",
]


# --------------------------------------------------------------------------------------------
# Steady state and stability of the linear model
# --------------------------------------------------------------------------------------------


@dataclass
class SteadyStateCurves:
    """Steady-state gains per radian of steer, one value per speed (inf at the critical speed).

    ``yaw_rate_gain`` (1/s), ``lateral_acceleration_gain`` (m/s^2), ``curvature_gain`` (1/m,
    1/R per rad) and ``sideslip_gain`` (rad/rad) at ``speeds`` (m/s).
    """

    speeds: np.ndarray
    yaw_rate_gain: np.ndarray
    lateral_acceleration_gain: np.ndarray
    curvature_gain: np.ndarray
    sideslip_gain: np.ndarray


def steady_state_curves(model: SingleTrackModel, speeds: Sequence[float],
                        **overrides: float) -> SteadyStateCurves:
    """Steady-state gains of the linear model at each speed (see :class:`SteadyStateCurves`).

    >>> from bondgraph_teach.vehicles.single_track import single_track
    >>> c = steady_state_curves(single_track(), [20.0])
    >>> round(float(c.lateral_acceleration_gain[0] / c.yaw_rate_gain[0]), 6)   # = u
    20.0
    """
    speeds = _positive_speeds(speeds)
    gains = model.steady_state_gains_at(speeds, **overrides)  # all speeds at once
    r = gains["r"]
    return SteadyStateCurves(speeds=speeds, yaw_rate_gain=r,
                             lateral_acceleration_gain=gains["a_y"], curvature_gain=r / speeds,
                             sideslip_gain=gains["beta"])


def eigenvalues_vs_speed(model: SingleTrackModel, speeds: Sequence[float],
                         **overrides: float) -> np.ndarray:
    """The linear model's eigenvalues (complex, len(speeds) x 2, sorted by real part).

    >>> from bondgraph_teach.vehicles.single_track import single_track
    >>> lam = eigenvalues_vs_speed(single_track(), [20.0])
    >>> bool(np.all(lam.real < 0))
    True
    """
    speeds = _positive_speeds(speeds)
    out = np.empty((speeds.size, 2), dtype=complex)
    for i, s in enumerate(speeds):
        lam = model.linear(**{**overrides, "u": float(s)}).eigenvalues()
        out[i] = lam[np.lexsort((lam.imag, lam.real))]
    return out


def _positive_speeds(speeds: Sequence[float]) -> np.ndarray:
    values = np.atleast_1d(np.asarray(speeds, dtype=float))
    if values.size == 0 or not np.all(np.isfinite(values)) or np.any(values <= 0):
        raise ParameterError(f"speeds must be positive and finite (m/s), got {speeds!r}")
    return values


def rearward_cg(model: SingleTrackModel, shift: float, **overrides: float) -> dict[str, float]:
    """Overrides that move the CG ``shift`` metres rearward, keeping the wheelbase.

    >>> from bondgraph_teach.vehicles.single_track import single_track
    >>> rearward_cg(single_track(), 0.48)
    {'a': 1.58, 'b': 1.1}
    """
    p = model.parameters(**overrides)
    a, b = p["a"] + shift, p["b"] - shift
    if a <= 0 or b <= 0:
        raise ParameterError(f"shift = {shift:g} m puts the CG outside the wheelbase "
                             f"(a = {a:g} m, b = {b:g} m)")
    return {"a": round(a, 12), "b": round(b, 12)}


# --------------------------------------------------------------------------------------------
# Steering inputs
# --------------------------------------------------------------------------------------------


def step_steer(amplitude: float, t_start: float = 0.0, ramp: float = 0.1) -> Callable:
    """A step steer (rad): zero, then a straight ramp over ``ramp`` seconds to ``amplitude``.

    >>> d = step_steer(0.02, t_start=0.5, ramp=0.1)
    >>> [round(float(d(t)), 4) for t in (0.0, 0.55, 1.0)]
    [0.0, 0.01, 0.02]
    """
    if ramp < 0:
        raise ParameterError(f"ramp must not be negative, got {ramp:g} s")

    def delta(t):
        if isinstance(t, float | int):  # one sample (a simulation step): plain floats
            if ramp == 0:
                return amplitude * float(t >= t_start)
            return amplitude * min(max((t - t_start) / ramp, 0.0), 1.0)
        t = np.asarray(t, dtype=float)
        if ramp == 0:
            return amplitude * (t >= t_start)
        return amplitude * np.clip((t - t_start) / ramp, 0.0, 1.0)

    return delta


def sine_steer(amplitude: float, frequency: float, t_start: float = 0.0,
               cycles: float | None = None) -> Callable:
    """A sine steer (rad) of ``frequency`` Hz from ``t_start``; after ``cycles`` periods
    (if given) the wheel is back at zero.

    >>> d = sine_steer(0.01, 0.5, cycles=1)
    >>> [round(float(d(t)), 4) for t in (0.5, 1.5, 3.0)]
    [0.01, -0.01, 0.0]
    """
    if frequency <= 0:
        raise ParameterError(f"frequency must be positive, got {frequency:g} Hz")
    end = math.inf if cycles is None else t_start + cycles / frequency

    def delta(t):
        t = np.asarray(t, dtype=float)
        on = (t >= t_start) & (t <= end)
        return amplitude * np.sin(2 * np.pi * frequency * (t - t_start)) * on

    return delta


# --------------------------------------------------------------------------------------------
# Transients
# --------------------------------------------------------------------------------------------


def linear_response(model: SingleTrackModel, delta: Callable | float, t: Sequence[float],
                    **overrides: float):
    """The linear model's exact response (a :class:`~bondgraph_teach.analysis.linear.TimeResponse`)
    to the steering ``delta(t)`` (rad) from straight running."""
    grid = np.asarray(t, dtype=float)
    samples = delta(grid) if callable(delta) else np.full(grid.shape, float(delta))
    return model.linear(**overrides).time_response(grid, np.asarray(samples).reshape(-1, 1))


def nonlinear_response(model: SingleTrackModel, delta: Callable | float, t: Sequence[float],
                       max_step: float = 0.02, **overrides: float):
    """The model's own (nonlinear) equations integrated for ``delta(t)`` from straight running;
    a :class:`~bondgraph_teach.analysis.TimeResponse` sampled at ``t``."""
    grid = np.asarray(t, dtype=float)
    steer = (lambda s: float(delta(s))) if callable(delta) else float(delta)
    return model.simulate((float(grid[0]), float(grid[-1])), steer, t_eval=grid,
                          max_step=max_step, **overrides)


# --------------------------------------------------------------------------------------------
# The path in the ground plane
# --------------------------------------------------------------------------------------------


@dataclass
class Path:
    """Ground-plane path: ``X``, ``Y`` (m) of the CG and heading ``psi`` (rad) at ``t``."""

    t: np.ndarray
    X: np.ndarray
    Y: np.ndarray
    psi: np.ndarray


def vehicle_path(t: Sequence[float], u: float | Sequence[float], v: Sequence[float],
                 r: Sequence[float], X0: float = 0.0, Y0: float = 0.0,
                 psi0: float = 0.0) -> Path:
    """Integrate psi' = r, X' = u cos psi - v sin psi, Y' = u sin psi + v cos psi
    (trapezoidal rule on the samples; error of order dt^2).

    >>> t = np.linspace(0.0, 2 * np.pi, 2001)        # u = 1 m/s, r = 1 rad/s: unit circle
    >>> p = vehicle_path(t, 1.0, np.zeros_like(t), np.ones_like(t))
    >>> round(float(p.Y.max()), 4), round(float(abs(p.X[-1])), 4)
    (2.0, 0.0)
    """
    t = np.asarray(t, dtype=float)
    u = np.broadcast_to(np.asarray(u, dtype=float), t.shape)
    v, r = (np.asarray(x, dtype=float) for x in (v, r))
    psi = psi0 + cumulative_trapezoid(r, t, initial=0.0)
    dX = u * np.cos(psi) - v * np.sin(psi)
    dY = u * np.sin(psi) + v * np.cos(psi)
    return Path(t, X0 + cumulative_trapezoid(dX, t, initial=0.0),
                Y0 + cumulative_trapezoid(dY, t, initial=0.0), psi)


# --------------------------------------------------------------------------------------------
# The nonlinear steady turn
# --------------------------------------------------------------------------------------------


@dataclass
class SteadyTurn:
    """A steady turn of the Magic Formula model at lateral acceleration ``a_y``.

    ``delta`` the steer it needs (rad), ``r``, ``v``, ``beta``, the slip angles, the axle
    forces, the tyres' local slopes ``slope_f``, ``slope_r`` (N/rad) and the eigenvalues of
    the equations linearised there (``stable`` when both have negative real parts).
    """

    a_y: float
    delta: float
    r: float
    v: float
    beta: float
    alpha_f: float
    alpha_r: float
    Fy_f: float
    Fy_r: float
    slope_f: float
    slope_r: float
    eigenvalues: np.ndarray

    @property
    def stable(self) -> bool:
        return bool(np.all(self.eigenvalues.real < 0))


def _inverse(mf: MagicFormula, force: float) -> float:
    """The slip angle below the peak where the tyre gives ``force``."""
    peak = mf.peak_slip_angle()
    top = peak if math.isfinite(peak) else 10.0
    if not 0 <= force < float(mf.force(top)):
        raise ParameterError(f"a lateral force of {force:g} N is beyond the tyre's peak "
                             f"{float(mf.force(top)):g} N")
    return optimize.brentq(lambda a: float(mf.force(a)) - force, 0.0, top, xtol=1e-15)


def steady_turn(model: SingleTrackModel, a_y: float, **overrides: float) -> SteadyTurn:
    """The steady turn at lateral acceleration ``a_y`` (m/s^2, below the axles' limits).

    The axle forces follow from the turn (m a_y b/L and m a_y a/L), the slip angles from the
    tyre curves, r = a_y/u, v = b r - u alpha_r and delta = alpha_f + (v + a r)/u. The
    eigenvalues come from the Jacobian of the model's own equations at that state.
    """
    if model.tyres != "magic":
        raise ParameterError("steady_turn() needs a model with tyres='magic'")
    p = model.parameters(**overrides)
    m, a, b, u = p["m"], p["a"], p["b"], p["u"]
    length = a + b
    front, rear = model.magic_formula("f", **overrides), model.magic_formula("r", **overrides)
    Fyf, Fyr = m * a_y * b / length, m * a_y * a / length
    sign = 1.0 if a_y >= 0 else -1.0
    alpha_f = sign * _inverse(front, abs(Fyf))
    alpha_r = sign * _inverse(rear, abs(Fyr))
    r = a_y / u
    v = b * r - u * alpha_r
    delta = alpha_f + (v + a * r) / u
    jacobian = _jacobian(model, p, {"p_v": m * v, "p_r": p["Iz"] * r}, delta)
    return SteadyTurn(
        a_y=float(a_y), delta=delta, r=r, v=v, beta=v / u, alpha_f=alpha_f, alpha_r=alpha_r,
        Fy_f=Fyf, Fy_r=Fyr, slope_f=_slope(front, alpha_f), slope_r=_slope(rear, alpha_r),
        eigenvalues=np.linalg.eigvals(jacobian),
    )


def _slope(mf: MagicFormula, alpha: float, h: float = 1e-7) -> float:
    return float(mf.force(alpha + h) - mf.force(alpha - h)) / (2 * h)


def _jacobian(model: SingleTrackModel, values: dict, state: dict, delta: float) -> np.ndarray:
    compiled = model.compiled()
    x = [state[name] for name in compiled.states]
    params = [values[name] for name in compiled.parameter_names]
    return np.asarray(compiled.jacobian(0.0, x, [delta], params), dtype=float)


# --------------------------------------------------------------------------------------------
# Tyre shape factors
# --------------------------------------------------------------------------------------------


def tyre_curve(alpha: Sequence[float], B: float = 10.0, C: float = 1.3, D: float = 1.0,
               E: float = 0.0) -> np.ndarray:
    """Magic Formula force at the slip angles ``alpha`` (rad), for exploring B, C, D, E.

    >>> round(float(tyre_curve([0.01], B=10, C=1.3, D=1000)[0]), 1)   # B C D alpha = 130
    129.2
    """
    return np.asarray(MagicFormula(B=B, C=C, D=D, E=E).force(np.asarray(alpha, dtype=float)))


def shape_factor_study(model: SingleTrackModel, shapes: Sequence[float], delta: Callable,
                       t: Sequence[float], **overrides: float) -> dict[float, Any]:
    """Nonlinear responses for shape factors C (same on both axles); the cornering
    stiffness is kept (B = C_alpha/(C D)), so only the large-slip behaviour changes."""
    if model.tyres != "magic":
        raise ParameterError("shape_factor_study() needs a model with tyres='magic'")
    return {float(c): nonlinear_response(model, delta, t, **{**overrides, "shape_f": c,
                                                              "shape_r": c})
            for c in shapes}


def lateral_limit(model: SingleTrackModel, **overrides: float) -> float:
    """The largest steady lateral acceleration (m/s^2): the smaller of the two axles' limits
    (peak force over the axle's share m b/L or m a/L of the mass). With peaks proportional
    to the static loads both limits are mu g.

    >>> from bondgraph_teach.vehicles.single_track import single_track
    >>> round(lateral_limit(single_track("magic")), 4)    # mu g = 0.9 x 9.81
    8.829
    """
    if model.tyres != "magic":
        return math.inf
    p = model.parameters(**overrides)
    length = p["a"] + p["b"]
    front = model.magic_formula("f", **overrides).peak_force * length / (p["m"] * p["b"])
    rear = model.magic_formula("r", **overrides).peak_force * length / (p["m"] * p["a"])
    return min(front, rear)
