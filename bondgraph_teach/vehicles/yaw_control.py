"""Yaw-rate control by active front steering, designed on the linear single-track model and
used on the nonlinear one: the controller adds ``k (r_ref - r)`` to the driver's steer,
with ``r_ref`` the yaw rate a reference car (the default, understeering one) would have in a
steady turn at the driver's steer, capped at what the road's friction allows (mu g / u).

>>> from bondgraph_teach.vehicles.single_track import single_track
>>> from bondgraph_teach.vehicles.handling import rearward_cg
>>> car = single_track()
>>> over = {**rearward_cg(car, 0.48), "u": 45.0}        # above its critical speed
>>> bool(linear_closed_loop(car, 0.0, **over).eigenvalues().real.max() > 0)
True
>>> bool(linear_closed_loop(car, 0.2, **over).eigenvalues().real.max() < 0)
True
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..analysis import LinearModel
from .single_track import GRAVITY, SingleTrackModel


def reference_gain(model: SingleTrackModel, **reference: float) -> float:
    """Steady-state yaw-rate gain r/delta (1/s) of the reference car (``reference``:
    parameter overrides, speed included)."""
    return float(model.steady_state_gains(**reference)["r"])


def linear_closed_loop(model: SingleTrackModel, gain: float, reference: float = 0.0,
                       **overrides: float) -> LinearModel:
    """The linear model with ``delta = delta_d + gain (reference * delta_d - r)``: input the
    driver's steer ``delta_d``; the same outputs.

    >>> from bondgraph_teach.vehicles.single_track import single_track
    >>> linear_closed_loop(single_track(), 0.1).inputs
    ('delta_d',)
    """
    lm = model.linear(**overrides)
    r = lm.C[lm.outputs.index("r")]
    b, d = lm.B[:, 0], lm.D[:, 0]
    A = lm.A - gain * np.outer(b, r)
    B = (b * (1.0 + gain * reference))[:, None]
    C = lm.C - gain * np.outer(d, r)
    D = (d * (1.0 + gain * reference))[:, None]
    return LinearModel(A, B, C, D, lm.states, ["delta_d"], lm.outputs,
                       name=f"{lm.name}, yaw-rate control")


def yaw_rate_controller(model: SingleTrackModel, gain: float, *, mu: float | None = None,
                        **reference: float) -> Callable[[float, dict], float]:
    """``controller(delta_driver, signals) -> delta`` for :func:`~.driver.drive`: the
    reference yaw rate is the reference car's steady gain times the driver's steer, capped
    at ``mu g / u`` (``mu`` default: the model's friction, 1 for linear tyres)."""
    values = model.parameters(**reference)
    g_ref = reference_gain(model, **reference)
    mu = mu if mu is not None else values.get("mu", 1.0)
    r_max = mu * GRAVITY / values["u"]

    def control(delta_driver: float, signals: dict) -> float:
        r_ref = min(max(g_ref * delta_driver, -r_max), r_max)
        return delta_driver + gain * (r_ref - signals["r"])
    return control
