"""Skyhook, groundhook and hybrid damping: ideal (an active force) as feedback laws, and
semi-active (a modulated damper that can only dissipate) as a simulation of the bond graph.

Ideal skyhook is a damper ``c_sky`` between the body and an inertial reference: the force on
the body is ``-c_sky v_body`` (the actuator's ``F_a``, + pushing the body up).
Groundhook is a damper between the wheel and the ground: ``F_a = +c_gnd v_wheel`` (the
actuator pushes the wheel down when it rises). A semi-active damper gives the force
``c v_susp`` with ``v_susp`` the suspension's compression rate and ``c`` in
``[c_min, c_max]``: when the skyhook force has the other sign it can only give the least
force, ``c_min v_susp``.

>>> from bondgraph_teach.vehicles.quarter_car import quarter_car_2dof
>>> from bondgraph_teach.vehicles.control import closed_loop
>>> car = closed_loop(quarter_car_2dof(active=True, cs=300.0), skyhook(2500.0))
>>> [round(float(z), 3) for z in car.linear().damping_ratios()]   # body, wheel hop
[0.612, 0.049]
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.integrate import solve_ivp

from ...analysis import LinearModel, compile_equations
from ...core.errors import ParameterError
from ..model import VehicleModel
from .closed_loop import Law, actuators, output_gain


def _corner_law(corner_gains) -> Law:
    def law(lm: LinearModel, values: dict) -> np.ndarray:
        acts = [a for a in lm.inputs if a.startswith("F_a")]
        gains = {a: corner_gains(a[len("F_a"):]) for a in acts}
        return output_gain(lm, acts, gains)
    return law


def hybrid(c_sky: float, c_gnd: float, alpha: float = 0.5) -> Law:
    """``alpha`` skyhook ``c_sky`` plus ``1 - alpha`` groundhook ``c_gnd`` at every corner:
    ``F_a = -alpha c_sky v_body + (1 - alpha) c_gnd v_wheel``."""
    if not 0.0 <= alpha <= 1.0:
        raise ParameterError(f"hybrid: alpha must be in [0, 1], got {alpha}")

    def gains(s: str) -> dict[str, float]:
        return {f"v_body{s}": alpha * c_sky, f"v_wheel{s}": -(1.0 - alpha) * c_gnd}
    return _corner_law(gains)


def skyhook(c_sky: float) -> Law:
    """Ideal skyhook ``F_a = -c_sky v_body`` (body point above each corner)."""
    return hybrid(c_sky, 0.0, 1.0)


def groundhook(c_gnd: float) -> Law:
    """Ideal groundhook ``F_a = c_gnd v_wheel`` at each corner."""
    return hybrid(0.0, c_gnd, 0.0)


@dataclass
class SemiActiveRide:
    """A semi-active simulation: samples ``t``, states ``x`` (by name in ``states``), the
    damper's total coefficient ``c`` (passive ``cs`` plus modulated), its compression rate
    ``v_susp``, force ``force = c v_susp`` and the outputs ``y`` of the model."""

    t: np.ndarray
    x: np.ndarray
    states: tuple[str, ...]
    c: np.ndarray
    v_susp: np.ndarray
    y: dict[str, np.ndarray]

    @property
    def force(self) -> np.ndarray:
        return self.c * self.v_susp

    @property
    def damper_power(self) -> np.ndarray:
        """e f of the damper (W): never negative for a semi-active damper."""
        return self.force * self.v_susp


def semi_active_coefficient(policy: str, c_sky: float, v_body: float, v_susp: float,
                            c_min: float, c_max: float) -> float:
    """The damper coefficient a semi-active skyhook asks for.

    ``"on-off"``: ``c_max`` when the skyhook force ``-c_sky v_body`` and the damper force
    ``c v_susp`` can agree in sign (``v_body v_susp < 0``), else ``c_min``. ``"clipped"``:
    the coefficient that gives the skyhook force, clipped to ``[c_min, c_max]``, and
    ``c_min`` when the signs disagree (a damper cannot push).

    >>> semi_active_coefficient("clipped", 2000.0, 0.1, -0.5, 300.0, 3000.0)
    400.0
    >>> semi_active_coefficient("clipped", 2000.0, 0.1, 0.5, 300.0, 3000.0)
    300.0
    """
    wanted = -c_sky * v_body
    if wanted * v_susp <= 0.0:
        return c_min
    if policy == "on-off":
        return c_max
    if policy == "clipped":
        return float(np.clip(wanted / v_susp, c_min, c_max))
    raise ParameterError(f"semi-active policy must be 'on-off' or 'clipped', got {policy!r}")


def simulate_semi_active(model: VehicleModel, road, t, *, c_sky: float, c_max: float,
                         policy: str = "clipped", **overrides: float) -> SemiActiveRide:
    """A quarter car built with ``semi_active=True`` driven over ``road`` (a RoadInput,
    its velocity the Sf flow) with semi-active skyhook: the rates are the bond graph's
    equations, compiled once, with the modulated ``R``'s coefficient set from the state
    at every evaluation. The passive damper ``cs`` is the least damping (``c_min``).
    """
    (name,) = actuators(model)
    eq = model.equations()
    compiled = compile_equations(eq)
    values = model.parameters(**overrides)
    p = np.array([values[k] for k in compiled.parameter_names])
    k_sa = compiled.parameter_names.index(name)
    c_min = values["cs"]
    corner = next(iter(model.info["corners"].values()))
    out_names = list(compiled.output_names)
    iv, ib = out_names.index(corner["v_susp"]), out_names.index("v_body")

    def coefficient(tt: float, x: np.ndarray) -> float:
        p[k_sa] = 0.0
        y = compiled.outputs(tt, x, [float(road(tt))], p)
        return semi_active_coefficient(policy, c_sky, y[ib], y[iv], c_min, c_max)

    def rates(tt: float, x: np.ndarray) -> np.ndarray:
        p[k_sa] = coefficient(tt, x) - c_min
        return np.asarray(compiled.rhs(tt, x, [float(road(tt))], p), dtype=float)

    t = np.asarray(t, dtype=float)
    sol = solve_ivp(rates, (t[0], t[-1]), np.zeros(len(compiled.states)), t_eval=t,
                    method="RK45", rtol=1e-8, atol=1e-11, max_step=float(t[1] - t[0]))
    X = sol.y.T
    c, ys = np.zeros(len(t)), np.zeros((len(t), len(out_names)))
    for i, (tt, x) in enumerate(zip(t, X, strict=True)):
        c[i] = coefficient(tt, x)
        p[k_sa] = c[i] - c_min
        ys[i] = compiled.outputs(tt, x, [float(road(tt))], p)
    return SemiActiveRide(t, X, compiled.states, c, ys[:, iv],
                          {n: ys[:, j] for j, n in enumerate(out_names)})
