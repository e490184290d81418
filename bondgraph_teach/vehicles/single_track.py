"""The single-track (bicycle) handling model as a bond graph.

The car is seen from above as one rigid body on two "axle tyres": the two wheels of an
axle are lumped into one at the centre line. Its plane motion is written in the body
frame, with three 1-junctions for the body-fixed velocities:

* ``u`` forward speed, held constant by a flow source ``Sf: u`` (its effort is the
  longitudinal force that keeps the speed); the longitudinal inertia ``I: m`` on that
  junction is therefore in *derivative* causality and is not a state;
* ``v`` lateral velocity of the centre of gravity (CG), with ``I: m`` (state ``p_v = m v``);
* ``r`` yaw rate, with ``I: Iz`` (state ``p_r = Iz r``).

A body-frame (Euler) gyrator ``MGY`` joins the ``u`` and ``v`` junctions. Its modulus
``m r = m p_r/Iz`` is modulated by the yaw momentum, which makes the graph nonlinear;
it puts ``-m u r`` into the lateral balance (``m (v' + u r) = Fy``) and ``+m v r`` into
the longitudinal one, and it stores, creates and destroys no energy.

The axles are 0-junctions (one lateral force each). Transformers with the lever arms
``a`` (CG to front axle) and ``b`` (CG to rear axle) turn the yaw rate into the axle's
share of lateral velocity and the axle force into a yaw moment. The steering is a flow
source ``Sf: u*delta`` at the front axle: steering the wheel by ``delta`` is, for the
tyre, the same as moving the contact point sideways at ``u delta``. The flows of the
front 0-junction then give the front tyre ``u delta - (v + a r)``, the rear one
``b r - v``: ``u`` times the slip angles

    alpha_f = delta - (v + a r)/u,        alpha_r = (b r - v)/u.

A tyre is an R element whose flow is ``u alpha`` and whose effort is its lateral force
on the car: linear ``Fy = (C/u) (u alpha) = C alpha`` (``R: Cf/u``), or a Magic Formula
law ``Fy = MF(f/u)`` written in the R element's flow ``f_tyre_f``. The tyre dissipates
``Fy u alpha >= 0``.

Signs (ISO 8855 axes): x forward, y to the left, z up; yaw rate ``r`` positive
counter-clockwise seen from above; ``delta`` positive to the left (a left turn). A
positive slip angle gives a positive (leftward) force: the convention of Rajamani and
of :mod:`bondgraph_teach.inputs.tyres` (ISO 8855 counts the slip angle with the opposite sign).

Default parameters (``DEFAULTS``): the passenger sedan of Rajamani, *Vehicle Dynamics and
Control*, 2nd ed. (2012), Ch. 3 (lateral control; values as used in its lane-keeping
examples and widely reproduced from p. 52: m = 1573 kg, Iz = 2873 kg m^2, lf = 1.1 m,
lr = 1.58 m, C_alpha = 80 000 N/rad per tyre; the page was not checked against a printed
copy). An axle has two tyres, so ``Cf = Cr = 160 000 N/rad``. Forward speed 20 m/s.
The Magic Formula tyres (``tyres="magic"``) keep the same cornering stiffness (so the two
models agree for small inputs) and add the road friction ``mu`` (peak force = ``mu`` times
the static axle load), the shape factor and the curvature factor of the package's
teaching tyre (:data:`bondgraph_teach.inputs.tyres.TEACHING_LATERAL`).

>>> car = single_track()
>>> car.linear().states
('p_v', 'p_r')
>>> round(car.understeer_gradient_deg_per_g(), 2)      # deg of steer per g
0.99
>>> round(car.characteristic_speed(), 2)                # m/s
39.01
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np
import sympy as sp

from ..core.elements import symbol
from ..core.errors import ParameterError
from ..core.graph import BondGraph
from ..inputs.tyres import TEACHING_LATERAL, MagicFormula, magic_formula_law
from .model import VehicleModel

__all__ = ["DEFAULTS", "GRAVITY", "MAGIC_DEFAULTS", "SingleTrackModel", "single_track"]

#: Gravitational acceleration used for axle loads and for the understeer gradient in deg/g.
GRAVITY = 9.81

#: Rajamani (2012), Ch. 3 sedan; axle cornering stiffness = 2 x 80 000 N/rad; u = 20 m/s.
DEFAULTS: dict[str, float] = {
    "m": 1573.0, "Iz": 2873.0, "a": 1.1, "b": 1.58, "Cf": 160_000.0, "Cr": 160_000.0,
    "u": 20.0,
}

#: Extra parameters of the Magic Formula axles: friction, gravity, shape C and curvature E.
MAGIC_DEFAULTS: dict[str, float] = {
    "mu": TEACHING_LATERAL["mu"], "g": GRAVITY,
    "shape_f": TEACHING_LATERAL["C"], "shape_r": TEACHING_LATERAL["C"],
    "curv_f": TEACHING_LATERAL["E"], "curv_r": TEACHING_LATERAL["E"],
}

UNITS = {
    "m": "kg", "Iz": "kg m^2", "a": "m", "b": "m", "Cf": "N/rad", "Cr": "N/rad", "u": "m/s",
    "mu": "-", "g": "m/s^2", "shape_f": "-", "shape_r": "-", "curv_f": "-", "curv_r": "-",
}

DESCRIPTION = {
    "m": "vehicle mass", "Iz": "yaw moment of inertia about the CG",
    "a": "CG to front axle", "b": "CG to rear axle",
    "Cf": "front axle cornering stiffness (both tyres)",
    "Cr": "rear axle cornering stiffness (both tyres)",
    "u": "forward speed (held constant)", "mu": "road friction coefficient (peak force/load)",
    "g": "gravitational acceleration", "shape_f": "Magic Formula shape factor C, front",
    "shape_r": "Magic Formula shape factor C, rear", "curv_f": "Magic Formula curvature E, front",
    "curv_r": "Magic Formula curvature E, rear",
}

CITATION = ("Rajamani, Vehicle Dynamics and Control, 2nd ed., Springer 2012, Ch. 3 "
            "(passenger sedan of the lateral-control examples)")


#: Element ids of the graph, for drawing and for outputs.
FRONT_TYRE, REAR_TYRE = "tyre_f", "tyre_r"


# --------------------------------------------------------------------------------------------
# The graph
# --------------------------------------------------------------------------------------------


def _magic_law(axle: str, speed: sp.Expr) -> sp.Expr:
    """Axle force as a Magic Formula of alpha = f/speed, with B such that B C D = C_alpha.

    D = mu times the static axle load (m g b/L at the front, m g a/L at the rear).
    """
    s = {n: symbol(n) for n in ("m", "g", "a", "b", "mu")}
    flow = symbol(f"f_tyre_{axle}")
    length = s["a"] + s["b"]
    arm = s["b"] if axle == "f" else s["a"]
    peak = s["mu"] * s["m"] * s["g"] * arm / length
    shape, curvature = symbol(f"shape_{axle}"), symbol(f"curv_{axle}")
    stiffness = symbol("Cf" if axle == "f" else "Cr")
    return magic_formula_law(flow / speed, stiffness / (shape * peak), shape, peak, curvature)


def _tyre(axle: str, tyres: str, speed: sp.Expr, held: bool) -> tuple[str, sp.Expr | None]:
    """(param, law) of an axle's R element: ``Cf/u`` when the speed is a parameter and the
    tyre linear; a law of the flow otherwise."""
    stiffness = "Cf" if axle == "f" else "Cr"
    if tyres == "magic":
        return stiffness, _magic_law(axle, speed)
    if held:
        return f"{stiffness}/u", None
    return stiffness, symbol(stiffness) * symbol(f"f_tyre_{axle}") / speed


def single_track_graph(tyres: str = "linear", drive: str = "speed") -> BondGraph:
    """The bond graph of the single-track model (see the module docstring).

    ``drive="speed"`` holds the forward speed with ``Sf : u`` (two states, the model of
    :func:`single_track`). ``drive="force"`` drives the car with a force ``Se : F_x``
    instead: the longitudinal inertia is then a state too (``p_u``) and the forward speed is
    ``p_u/m`` in the slip angles. The steering can then no longer be a source ``u delta``
    (a source's value may not depend on a state); it is a modulated transformer
    ``MTF : delta`` from the ``u`` junction to the front axle, which gives the flow
    ``u delta`` and puts the steered tyre's drag ``-delta Fy_f`` into the longitudinal
    balance. The package takes only the symbols of sources as time-varying inputs, so in
    this graph ``delta`` is a parameter (a constant steer) and ``F_x`` the input.

    >>> g = single_track_graph()
    >>> len(g.elements), len(g.bonds)
    (15, 15)
    >>> [s.name for s in single_track_graph(drive="force").state_equations().states]
    ['p_u', 'p_v', 'p_r']
    """
    if tyres not in ("linear", "magic"):
        raise ParameterError(f"tyres must be 'linear' or 'magic', not {tyres!r}")
    if drive not in ("speed", "force"):
        raise ParameterError(f"drive must be 'speed' or 'force', not {drive!r}")
    held = drive == "speed"
    speed = symbol("u") if held else symbol("p_u") / symbol("m")
    g = BondGraph("single-track model" + (" (Magic Formula tyres)" if tyres == "magic" else "")
                  + ("" if held else ", driven by a force"), id="single_track")
    add = g.add
    if held:
        add("Sf", "u", "speed", label="Sf : u", pos=(-1.3, 3.0))
    else:
        add("Se", "F_x", "speed", label="Se : Fx", pos=(-1.3, 3.0))
    add("1", id="J_u", label="1 : u", pos=(0.0, 3.0))
    add("I", "m", "mass_x", state="p_u", label="I : m", pos=(1.3, 3.0))
    add("MGY", "m*p_r/Iz", "euler", label="MGY : m r", pos=(0.0, 1.5))
    add("1", id="J_v", label="1 : v", pos=(0.0, 0.0))
    add("I", "m", "mass_y", state="p_v", label="I : m", pos=(-1.3, 0.0))
    if held:
        add("Sf", "u*delta", "steer", label="Sf : u δ", pos=(1.6, 2.2))
    else:
        add("MTF", "delta", "steer", label="MTF : δ", pos=(1.6, 2.2))
    add("0", id="J_front", label="0 : front", pos=(1.6, 1.0))
    param, law = _tyre("f", tyres, speed, held)
    add("R", param, FRONT_TYRE, law=law, label="R : front tyre", pos=(2.9, 2.0))
    add("TF", "a", "arm_a", label="TF : a", pos=(3.2, 1.0))
    add("1", id="J_r", label="1 : r", pos=(4.6, 0.0))
    add("I", "Iz", "yaw", state="p_r", label="I : Iz", pos=(5.9, 0.0))
    add("TF", "b", "arm_b", label="TF : b", pos=(3.2, -1.0))
    add("0", id="J_rear", label="0 : rear", pos=(1.6, -1.0))
    param, law = _tyre("r", tyres, speed, held)
    add("R", param, REAR_TYRE, law=law, label="R : rear tyre", pos=(1.6, -2.3))
    _bonds(g, held)
    g.declare_inputs("delta" if held else "F_x")
    return g


def _bonds(g: BondGraph, held: bool = True) -> None:
    """Power directions: see the module docstring for the signs they produce."""
    g.connect("speed", "J_u")
    g.connect("J_u", "mass_x")
    g.connect("J_u", "euler", port=1)
    g.connect("J_v", "euler", port=2)  # both into the gyrator: -m u r on the v junction
    g.connect("J_v", "mass_y")
    if not held:
        g.connect("J_u", "steer", port=1)
    g.connect("steer", "J_front")
    g.connect("J_front", "J_v")
    g.connect("J_front", "arm_a", port=2)  # the lever arm a: flow a r, moment a Fy_f
    g.connect("arm_a", "J_r", port=1)
    g.connect("J_front", FRONT_TYRE)
    g.connect("J_r", "arm_b", port=1)
    g.connect("arm_b", "J_rear", port=2)
    g.connect("J_rear", "J_v")
    g.connect("J_rear", REAR_TYRE)
    g.connect("J_r", "yaw")


def _outputs(g: BondGraph) -> dict[str, Any]:
    """Named outputs: yaw rate, lateral acceleration, sideslip, slip angles, tyre forces."""
    front = g.bond_number(g[FRONT_TYRE].bonds[0])
    rear = g.bond_number(g[REAR_TYRE].bonds[0])
    return {
        "r": "p_r/Iz",
        "v": "p_v/m",
        "a_y": "dp_v/m + u*p_r/Iz",
        "beta": "p_v/(m*u)",
        "alpha_f": f"f_{front}/u",
        "alpha_r": f"f_{rear}/u",
        "Fy_f": ("effort", FRONT_TYRE),
        "Fy_r": ("effort", REAR_TYRE),
        "Fx": ("effort", "speed"),
    }


# --------------------------------------------------------------------------------------------
# The model
# --------------------------------------------------------------------------------------------


@dataclass
class SingleTrackModel(VehicleModel):
    """A :class:`VehicleModel` with the handling quantities of the single-track model.

    ``linear()`` is the model linearised at straight running (v = r = delta = 0) at the
    forward speed ``u``; its states are the momenta ``p_v = m v`` and ``p_r = Iz r``
    (those of the bond graph) and its outputs ``r, v, a_y, beta, alpha_f, alpha_r,
    Fy_f, Fy_r, Fx``. With linear tyres the linearisation is exact.
    """

    tyres: str = "linear"

    def _shared_results(self) -> Iterator[tuple[Any, Callable[[], Any]]]:
        yield from super()._shared_results()
        yield self._linearised_key(), self._linearise
        yield ("linear matrices, entrywise", *self._equations_key()), self._entrywise
        yield self._compiled_key(), self._compile

    # ---- parameters ---------------------------------------------------------------------
    def parameters(self, **overrides: float) -> dict[str, float]:
        """Checked parameter values; the Magic Formula's E must be <= 1 (Pacejka)."""
        values = super().parameters(**overrides)
        for name in ("curv_f", "curv_r"):
            if name in values and values[name] > 1.0:
                raise ParameterError(f"{self.name}: parameter {name} (curvature E) must be "
                                     f"<= 1, got {values[name]:g}")
        return values

    def magic_formula(self, axle: str, **overrides: float) -> MagicFormula:
        """The axle's :class:`~bondgraph_teach.inputs.tyres.MagicFormula` (magic tyres only).

        >>> mf = single_track("magic").magic_formula("f")
        >>> round(mf.cornering_stiffness)
        160000
        """
        if self.tyres != "magic":
            raise ParameterError(f"{self.name}: magic_formula() needs tyres='magic'")
        if axle not in ("f", "r"):
            raise ParameterError(f"axle must be 'f' or 'r', not {axle!r}")
        p = self.parameters(**overrides)
        arm = p["b"] if axle == "f" else p["a"]
        peak = p["mu"] * p["m"] * p["g"] * arm / (p["a"] + p["b"])
        shape, stiffness = p[f"shape_{axle}"], p["Cf" if axle == "f" else "Cr"]
        return MagicFormula(B=stiffness / (shape * peak), C=shape, D=peak, E=p[f"curv_{axle}"])

    # ---- the linearised model ----------------------------------------------------------
    def linearize(self) -> tuple[sp.Matrix, sp.Matrix, sp.Matrix, sp.Matrix]:
        """Symbolic (A, B, C, D) at straight running, from ``equations().linearize()`` (the
        package's one spelling, as :meth:`StateEquations.linearize`)."""
        return self._symbolic()[0]

    def _symbolic(self):
        """``((A, B, C, D), parameters, numeric function)``, cached on the graph."""
        return self.graph.derived(self._linearised_key(), self._linearise)

    def _linearised_key(self) -> tuple:
        return ("single-track linearisation", *self._equations_key())

    def _linearise(self):
        eq = self.equations()
        A, B = eq.linearize()
        point = {s: 0 for s in [*eq.states, *eq.inputs]}
        outs = sp.Matrix(list(eq.outputs.values()))
        C = outs.jacobian(eq.states).xreplace(point)
        D = outs.jacobian(eq.inputs).xreplace(point)
        params = list(eq.parameters)
        fn = sp.lambdify(params, [A, B, C, D], modules="numpy")
        return (A, B, C, D), params, fn

    def linear(self, **overrides: float):
        """The numeric :class:`~bondgraph_teach.analysis.linear.LinearModel` at speed ``u``.

        >>> model = single_track().linear(u=30.0)
        >>> model.outputs[:4]
        ('r', 'v', 'a_y', 'beta')
        """
        from ..analysis.linear import LinearModel

        values = self.parameters(**overrides)
        _, params, fn = self._symbolic()
        A, B, C, D = (np.asarray(M, dtype=float) for M in fn(*(values[p.name] for p in params)))
        eq = self.equations()
        return LinearModel(A, B, C, D, states=[s.name for s in eq.states],
                           inputs=[u.name for u in eq.inputs], outputs=list(eq.outputs),
                           name=f"{self.name} at u = {values['u']:g} m/s")

    # ---- steady-state handling numbers ---------------------------------------------------
    def steady_state_gains(self, **overrides: float) -> dict[str, float]:
        """Steady-state output per radian of steer (the linear model's DC gains).

        ``inf`` entries at the critical speed, where the steady state does not exist.

        >>> g = single_track().steady_state_gains()
        >>> round(g["a_y"] / g["r"], 6)        # a_y = u r in a steady turn
        20.0
        """
        model = self.linear(**overrides)
        with np.errstate(all="ignore"):
            try:
                x = -np.linalg.solve(model.A, model.B[:, 0])
            except np.linalg.LinAlgError:
                return {name: math.inf for name in model.outputs}
        y = model.C @ x + model.D[:, 0]
        return dict(zip(model.outputs, (float(value) for value in y), strict=True))

    def _entrywise(self):
        """The entries of A, B, C, D as one lambdified list (each broadcasts over arrays)."""
        (A, B, C, D), params, _ = self._symbolic()
        return [M.shape for M in (A, B, C, D)], sp.lambdify(
            params, [e for M in (A, B, C, D) for e in M], modules="numpy")

    def steady_state_gains_at(self, speeds, **overrides: float) -> dict[str, np.ndarray]:
        """:meth:`steady_state_gains` at each of ``speeds`` (m/s) at once: the matrices of
        every speed from one call, one stacked solve (per speed where one is singular).

        >>> car = single_track()
        >>> at_once = car.steady_state_gains_at([10.0, 20.0])
        >>> float(at_once["r"][1]) == car.steady_state_gains(u=20.0)["r"]
        True
        """
        speeds = np.asarray(speeds, dtype=float).ravel()
        if speeds.size == 0:
            raise ParameterError(f"{self.name}: steady_state_gains_at needs at least one speed")
        values = self.parameters(**{**overrides, "u": float(speeds[0])})
        _, params, _ = self._symbolic()
        shapes, entries = self.graph.derived(
            ("linear matrices, entrywise", *self._equations_key()), self._entrywise)
        flat = entries(*(speeds if p.name == "u" else values[p.name] for p in params))
        stacked, start = [], 0
        for rows, cols in shapes:
            block = [np.broadcast_to(np.asarray(e, float), speeds.shape)
                     for e in flat[start:start + rows * cols]]
            stacked.append(np.stack(block, axis=-1).reshape(speeds.size, rows, cols))
            start += rows * cols
        A, B, C, D = stacked
        outputs = list(self.equations().outputs)
        with np.errstate(all="ignore"):
            try:
                x = -np.linalg.solve(A, B[:, :, :1])[:, :, 0]
            except np.linalg.LinAlgError:
                rows = [self.steady_state_gains(**{**overrides, "u": float(u)}) for u in speeds]
                return {name: np.array([row[name] for row in rows]) for name in outputs}
            y = np.einsum("kij,kj->ki", C, x) + D[:, :, 0]
        return {name: y[:, j] for j, name in enumerate(outputs)}

    def understeer_gradient(self, **overrides: float) -> float:
        """K in rad per (m/s^2): steer beyond Ackermann, delta = L/R + K a_y, per lateral
        acceleration. Found from the model's steady state, not from the closed form.

        K > 0 understeer, K = 0 neutral steer, K < 0 oversteer.
        """
        values = self.parameters(**overrides)
        length = values["a"] + values["b"]
        # the size of either term of K: a K below round-off of it is neutral steer (K = 0)
        scale = values["m"] / length * (values["b"] / values["Cf"] + values["a"] / values["Cr"])
        for factor in (1.0, 0.5, 0.25):  # the steady state does not exist at the critical speed
            speed = values["u"] * factor
            gains = self.steady_state_gains(**{**overrides, "u": speed})
            if math.isfinite(gains["a_y"]) and gains["a_y"] != 0.0:
                K = (1.0 - length * gains["r"] / speed) / gains["a_y"]
                return 0.0 if abs(K) <= 1e-9 * scale else K
        raise ParameterError(f"{self.name}: no steady state to measure the understeer gradient")

    def understeer_gradient_deg_per_g(self, **overrides: float) -> float:
        """The understeer gradient in degrees of steer per g of lateral acceleration."""
        return math.degrees(self.understeer_gradient(**overrides) * GRAVITY)

    def characteristic_speed(self, **overrides: float) -> float | None:
        """sqrt(L/K) (m/s) for an understeering car: the speed of the largest yaw-rate
        gain, where the car needs twice the Ackermann steer. ``inf`` for neutral steer,
        ``None`` for an oversteering car (it has a critical speed instead)."""
        K, length = self.understeer_gradient(**overrides), self._wheelbase(overrides)
        if K < 0:
            return None
        return math.inf if K == 0 else math.sqrt(length / K)

    def critical_speed(self, **overrides: float) -> float:
        """sqrt(-L/K) (m/s) for an oversteering car: above it the straight-line motion is
        unstable. ``inf`` for understeer and neutral steer (stable at every speed)."""
        K, length = self.understeer_gradient(**overrides), self._wheelbase(overrides)
        return math.sqrt(-length / K) if K < 0 else math.inf

    def _wheelbase(self, overrides: dict) -> float:
        values = self.parameters(**overrides)
        return values["a"] + values["b"]

    # ---- nonlinear simulation ------------------------------------------------------------
    def compiled(self):
        """The equations as NumPy functions (:func:`~bondgraph_teach.analysis.compile_equations`),
        compiled once per graph (again after an edit)."""
        return self.graph.derived(self._compiled_key(), self._compile)

    def _compiled_key(self) -> tuple:
        return ("compiled equations", *self._equations_key())

    def _compile(self):
        from ..analysis.simulation import compile_equations

        return compile_equations(self.equations())

    def simulate(self, t_span, delta, x0=None, t_eval=None, **options: Any):
        """Integrate the (nonlinear) state equations for a steering input ``delta(t)``
        (rad, a function or a constant); ``options`` may hold parameter overrides (by
        name) and :func:`~bondgraph_teach.analysis.simulation.simulate` keywords.

        >>> res = single_track().simulate((0, 2), 0.01, t_eval=[2.0])
        >>> float(res["r"][0]) > 0                   # steering left turns the car left
        True
        """
        from ..analysis.simulation import simulate

        names = set(self.defaults)
        overrides = {k: options.pop(k) for k in list(options) if k in names}
        values = self.parameters(**overrides)
        compiled = self.compiled()
        used = set(compiled.parameter_names)
        return simulate(compiled, {k: v for k, v in values.items() if k in used}, t_span,
                        inputs={"delta": delta}, x0=x0, t_eval=t_eval, **options)


def single_track(tyres: str = "linear", **params: float) -> SingleTrackModel:
    """The single-track handling model (see the module docstring).

    Each model has its own graph; the derivation, linearisation and compilation are done
    once per tyre model and shared until a model's graph is edited.

    ``tyres="linear"``: axle forces ``Cf alpha_f``, ``Cr alpha_r``; ``tyres="magic"``:
    Magic Formula axles with the same cornering stiffness. ``params`` override the
    defaults (``DEFAULTS``, plus ``MAGIC_DEFAULTS`` for magic tyres).

    >>> single_track(a=1.3).defaults["a"]
    1.3
    """
    model = _template(tyres).copy()
    model.defaults = model.parameters(**params)
    return model


@cache
def _template(tyres: str) -> SingleTrackModel:
    """The model of ``tyres`` with default parameters; never handed out, only copied."""
    graph = single_track_graph(tyres)
    defaults = dict(DEFAULTS)
    if tyres == "magic":
        defaults.update(MAGIC_DEFAULTS)
    model = SingleTrackModel(
        name="single-track model", graph=graph, defaults=defaults, outputs=_outputs(graph),
        positive=tuple(n for n in defaults if not n.startswith("curv")),
        units={k: UNITS[k] for k in defaults}, description={k: DESCRIPTION[k] for k in defaults},
        citation=CITATION, inputs=("delta",), info={"states": "p_v = m v, p_r = Iz r"},
        tyres=tyres,
    )
    model.defaults = model.parameters()
    return model
