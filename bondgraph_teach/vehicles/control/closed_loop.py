"""A ride model with its actuators under state feedback: the closed loop as a
:class:`~bondgraph_teach.vehicles.model.VehicleModel` whose :meth:`linear` is the closed-loop
:class:`~bondgraph_teach.analysis.LinearModel` (road inputs only), so every ride analysis
(``ride_rms``, transmissibility, bump responses) takes it as it takes a passive car.

A *law* maps the plant's LinearModel and parameter values to the gain ``K`` (actuators x
states) of ``u_a = -K x``; :mod:`.skyhook` and :mod:`.lqr` make laws.

>>> from bondgraph_teach.vehicles.quarter_car import quarter_car_2dof
>>> car = closed_loop(quarter_car_2dof(active=True), passive())
>>> car.linear().inputs, actuators(car.plant)
(('v_r',), ['F_a'])
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, fields

import numpy as np

from ...analysis import LinearModel
from ...core.errors import ParameterError
from ..model import VehicleModel

Law = Callable[[LinearModel, dict], np.ndarray]
"""``law(plant_linear_model, parameter_values) -> K`` (actuators x states)."""


def actuators(model: VehicleModel) -> list[str]:
    """The actuator inputs (active) or modulated coefficients (semi-active) of a ride model.

    >>> from bondgraph_teach.vehicles.quarter_car import quarter_car_2dof
    >>> actuators(quarter_car_2dof(semi_active=True))
    ['c_sa']
    """
    found = [c["actuator"] for c in model.info.get("corners", {}).values() if "actuator" in c]
    if not found:
        raise ParameterError(f"{model.name} has no actuators: build it with active=True "
                             "(or semi_active=True)")
    return found


def road_inputs(model: VehicleModel) -> list[str]:
    """The road inputs of a ride model (its corners' ``v_r`` flows), in the model's order."""
    roads = {c["input"] for c in model.info["corners"].values()}
    return [u for u in model.inputs if u in roads]


def close_loop(lm: LinearModel, actuator_inputs: list[str], K: np.ndarray) -> LinearModel:
    """``u_a = -K x`` substituted into ``lm``: inputs are the others, outputs unchanged
    (an actuator force output becomes ``-K x``).

    >>> lm = LinearModel([[0.0]], [[1.0, 1.0]], states=["x"], inputs=["w", "F"])
    >>> close_loop(lm, ["F"], np.array([[2.0]])).A
    array([[-2.]])
    """
    act = [lm.inputs.index(a) for a in actuator_inputs]
    rest = [i for i in range(lm.n_inputs) if i not in act]
    K = np.atleast_2d(np.asarray(K, dtype=float))
    if K.shape != (len(act), lm.n_states):
        raise ParameterError(f"gain K must be {len(act)} x {lm.n_states} (actuators x states), "
                             f"got {K.shape}")
    A = lm.A - lm.B[:, act] @ K
    C = lm.C - lm.D[:, act] @ K
    return LinearModel(A, lm.B[:, rest], C, lm.D[:, rest], lm.states,
                       [lm.inputs[i] for i in rest], lm.outputs, name=f"{lm.name}, closed loop")


def output_gain(lm: LinearModel, actuator_inputs: list[str],
                gains: Mapping[str, Mapping[str, float]]) -> np.ndarray:
    """State gain K of the output feedback ``u_a = -sum_y G[a][y] * y``.

    The outputs may depend on the actuators (``a_body`` does: ``u = -G (C x + D_a u)``, so
    ``K = (I + G D_a)^-1 G C``) but not on the road inputs (that would not be state
    feedback; a tyre force with tyre damping, for example).
    """
    G = np.zeros((len(actuator_inputs), lm.n_outputs))
    for i, a in enumerate(actuator_inputs):
        for y, g in gains.get(a, {}).items():
            if y not in lm.outputs:
                raise ParameterError(f"feedback of {a}: no output {y!r}; outputs: {lm.outputs}")
            G[i, lm.outputs.index(y)] = g
    act = [lm.inputs.index(a) for a in actuator_inputs]
    road = [i for i in range(lm.n_inputs) if i not in act]
    used = np.flatnonzero(np.abs(G).sum(axis=0))
    if np.any(lm.D[np.ix_(used, road)] != 0.0):
        raise ParameterError("feedback from an output the road input feeds directly "
                             f"({[lm.outputs[i] for i in used]}) is not state feedback")
    return np.linalg.solve(np.eye(len(act)) + G @ lm.D[:, act], G @ lm.C)


def passive() -> Law:
    """No control: the actuators give no force (``K = 0``)."""
    def law(lm: LinearModel, values: dict) -> np.ndarray:
        return np.zeros((sum(u.startswith("F_a") for u in lm.inputs), lm.n_states))
    return law


@dataclass
class ClosedLoopVehicle(VehicleModel):
    """A ride model under a feedback law. ``plant`` is the active model; :meth:`linear`
    gives the closed loop with the road inputs only, and :meth:`gain` the law's ``K``.
    :meth:`equations` are the plant's (the bond graph has no controller in it)."""

    plant: VehicleModel | None = None
    law: Law | None = None

    def gain(self, **overrides: float) -> np.ndarray:
        return self.law(self.plant.linear(**overrides), self.plant.parameters(**overrides))

    def linear(self, **overrides: float) -> LinearModel:
        lm = self.plant.linear(**overrides)
        K = self.law(lm, self.plant.parameters(**overrides))
        return close_loop(lm, actuators(self.plant), K)

    def open_loop(self, **overrides: float) -> LinearModel:
        """The plant's LinearModel (road and actuator inputs)."""
        return self.plant.linear(**overrides)


def closed_loop(plant: VehicleModel, law: Law, name: str = "") -> ClosedLoopVehicle:
    """``plant`` (built with ``active=True``) under ``law``, as a ride VehicleModel."""
    actuators(plant)
    copied = {f.name: getattr(plant, f.name) for f in fields(VehicleModel)
              if f.init and not f.name.startswith("_")}
    copied.update(name=name or f"{plant.name}, closed loop", inputs=tuple(road_inputs(plant)),
                  info={**plant.info, "controlled": True})
    return ClosedLoopVehicle(**copied, plant=plant, law=law)


def mean_actuator_power(car: ClosedLoopVehicle, road_class: str | float, speed: float,
                        **overrides: float) -> dict[str, float]:
    """Mean power each actuator *delivers* on an ISO 8608 road, ``E[-F_a v_susp]`` (W),
    from the Lyapunov covariance: negative when on average it only absorbs (a damper can
    do that alone).
    """
    from ...inputs import roads
    from ..ride_random import random_road_model

    lm = random_road_model(car, speed, **overrides)
    P = lm.mean_square_response(roads.white_velocity_intensity(road_class, speed)).covariance
    out = {}
    for corner in car.info["corners"].values():
        f = lm.C[lm.outputs.index(corner["actuator"])]
        v = lm.C[lm.outputs.index(corner["v_susp"])]
        out[corner["actuator"]] = float(-f @ P @ v)
    return out
