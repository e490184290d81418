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

from ...analysis import LinearModel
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
    damper's total coefficient ``c`` (passive ``cs`` plus modulated) held from each sample
    to the next, its compression rate ``v_susp``, force ``force = c v_susp``, the energy
    it has ``dissipated`` since t[0] (J) and the outputs ``y`` of the model."""

    t: np.ndarray
    x: np.ndarray
    states: tuple[str, ...]
    c: np.ndarray
    v_susp: np.ndarray
    dissipated: np.ndarray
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
    its velocity the Sf flow) with semi-active skyhook sampled at the times ``t`` (a
    digital controller: the coefficient is chosen from the state at each sample and held
    until the next; the passive damper ``cs`` is the least damping, ``c_min``).

    The rates are the bond graph's: the derived model is linear in the states and affine in
    the modulated coefficient, ``A(c) = A(0) + c (A(1) - A(0))`` (checked), and each
    sample interval is one classical Runge-Kutta step (the interval should resolve the
    wheel hop: 1 ms or less).
    """
    (name,) = actuators(model)
    c_min = model.parameters(**overrides)["cs"]
    lm0 = model.linear(**{**overrides, name: 0.0})
    lm1 = model.linear(**{**overrides, name: 1.0})
    A0, dA, Cy0, dC = lm0.A, lm1.A - lm0.A, lm0.C, lm1.C - lm0.C
    if not np.allclose(model.linear(**{**overrides, name: c_max}).A, A0 + c_max * dA,
                       rtol=1e-9, atol=1e-9 * np.abs(A0).max()):
        raise ParameterError(f"{model.name}: the rates are not affine in {name}")
    b = lm0.B[:, 0]
    corner = next(iter(model.info["corners"].values()))
    iv, ib = lm0.outputs.index(corner["v_susp"]), lm0.outputs.index("v_body")
    t = np.asarray(t, dtype=float)
    dt = np.diff(t)
    v_road = np.asarray(road(t), dtype=float)
    v_mid = np.asarray(road(t[:-1] + dt / 2), dtype=float)
    X, c = np.zeros((len(t), lm0.n_states)), np.full(len(t), c_min)
    for k in range(len(t) - 1):
        x = X[k]
        c[k] = semi_active_coefficient(policy, c_sky, Cy0[ib] @ x, Cy0[iv] @ x, c_min, c_max)
        A, h = A0 + (c[k] - c_min) * dA, dt[k]
        k1 = A @ x + b * v_road[k]
        k2 = A @ (x + h / 2 * k1) + b * v_mid[k]
        k3 = A @ (x + h / 2 * k2) + b * v_mid[k]
        k4 = A @ (x + h * k3) + b * v_road[k + 1]
        X[k + 1] = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    c[-1] = c[-2] if len(t) > 1 else c_min
    modulated = (c - c_min)[:, None]
    Y = X @ Cy0.T + (X @ dC.T) * modulated + np.outer(v_road, lm0.D[:, 0])
    v_susp = Y[:, iv]
    held = np.concatenate([c[:-1], c[-1:]])   # interval k uses c[k] at both ends
    power_start, power_end = held[:-1] * v_susp[:-1] ** 2, held[:-1] * v_susp[1:] ** 2
    dissipated = np.concatenate([[0.0], np.cumsum(0.5 * (power_start + power_end) * dt)])
    return SemiActiveRide(t, X, lm0.states, c, v_susp, dissipated,
                          {n: Y[:, j] for j, n in enumerate(lm0.outputs)})
