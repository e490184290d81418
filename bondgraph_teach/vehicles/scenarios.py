"""Vehicle scenarios for activity, reduction and partitioning: a bump, an ISO 8608 road of a
class at a speed, a step steer; each an :class:`~bondgraph_teach.analysis.activity.Scenario`.

Ride scenarios give every wheel its road velocity (rear wheels (a + b)/speed after the
front ones), so the same scenario drives the quarter, half and full car.

>>> from bondgraph_teach.vehicles import quarter_car_2dof
>>> s = bump(quarter_car_2dof(), height=0.05, length=0.5, speed=10.0)
>>> sorted(s.inputs), float(s.t[-1])
(['v_r'], 3.0)
"""

from __future__ import annotations

import numpy as np

from ..analysis.activity import Scenario
from ..core.errors import ParameterError
from ..inputs import roads
from .handling import step_steer as steer_input
from .model import VehicleModel
from .ride_geometry import _info, _is_rear, _is_right, _wheelbase_delay


def _grid(duration: float, fs: float) -> np.ndarray:
    if duration <= 0 or fs <= 0:
        raise ParameterError(f"duration and fs must be positive, got {duration}, {fs}")
    return np.arange(round(duration * fs) + 1) / fs


def road_scenario(model: VehicleModel, left: roads.RoadInput, t: np.ndarray, *,
                  right: roads.RoadInput | None = None, speed: float | None = None,
                  name: str = "", **params: float) -> Scenario:
    """The road velocities under every wheel of a ride ``model`` for the tracks ``left``
    (and ``right``, default the same), rear wheels delayed by the wheelbase over ``speed``."""
    values = model.parameters(**params)
    tau = _wheelbase_delay(model, values, speed)
    inputs = {}
    for corner, info in _info(model)["corners"].items():
        track = right if (right is not None and _is_right(model, corner)) else left
        track = track.delayed(tau) if _is_rear(model, corner) else track
        inputs[info["input"]] = np.asarray(track.velocity(t), dtype=float)
    return Scenario(t, inputs, params, name=name or left.name)


def bump(model: VehicleModel, height: float = 0.05, length: float = 0.5, speed: float = 10.0,
         duration: float = 3.0, fs: float = 1000.0, t0: float = 0.1, sides: str = "both",
         **params: float) -> Scenario:
    """A (1 - cos) bump of ``height`` and ``length`` (m) crossed at ``speed`` (m/s) from
    ``t0``, under both tracks or one (``sides`` = 'left' or 'right')."""
    road = roads.bump(height, length, speed, t0)
    flat = roads.step(0.0)
    if sides not in ("both", "left", "right"):
        raise ParameterError(f"sides must be 'both', 'left' or 'right', got {sides!r}")
    left, right = {"both": (road, None), "left": (road, flat), "right": (flat, road)}[sides]
    name = f"bump {100 * height:g} cm x {length:g} m at {speed:g} m/s" + \
        ("" if sides == "both" else f", {sides} side")
    return road_scenario(model, left, _grid(duration, fs), right=right, speed=speed,
                         name=name, **params)


def iso_road(model: VehicleModel, road_class: str = "C", speed: float = 20.0,
             duration: float = 10.0, fs: float = 500.0, seed: int = 0,
             correlation: str | float = "identical", **params: float) -> Scenario:
    """A random ISO 8608 road of ``road_class`` driven at ``speed`` for ``duration`` s,
    sampled at ``fs`` (the road's band reaches speed x 2.83 cycles/m; ``fs`` is raised to
    eight times that when lower); ``correlation`` of the left and right tracks as in
    :func:`~bondgraph_teach.inputs.roads.two_track_roads`."""
    fs = max(fs, 8.0 * speed * 2.83)
    left, right = roads.two_track_roads(road_class, speed, duration, fs=fs, seed=seed,
                                        correlation=correlation)
    name = f"ISO class {road_class} at {speed:g} m/s"
    if correlation != "identical":
        name += f" ({correlation} tracks)"
    return road_scenario(model, left, _grid(duration, fs), right=right, speed=speed,
                         name=name, **params)


def step_steer(model: VehicleModel, amplitude_deg: float = 2.0, duration: float = 3.0,
               fs: float = 200.0, t_start: float = 0.2, ramp: float = 0.1,
               **params: float) -> Scenario:
    """A step steer of ``amplitude_deg`` degrees at the road wheels (ramped over ``ramp`` s
    from ``t_start``) for the single-track ``model``; ``params`` may set the speed ``u``."""
    delta = steer_input(np.radians(amplitude_deg), t_start, ramp)
    t = _grid(duration, fs)
    name = f"step steer {amplitude_deg:g} deg at {model.parameters(**params)['u']:g} m/s"
    return Scenario(t, {"delta": delta(t)}, params, name=name)
