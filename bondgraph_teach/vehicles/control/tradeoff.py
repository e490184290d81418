"""Trade-offs of a suspension on an ISO 8608 road: comfort (ISO 2631-1 weighted RMS body
acceleration), suspension travel and road holding (RMS dynamic tyre load) of one corner,
over a grid of passive parameters or controller weights (a carpet).

>>> from bondgraph_teach.vehicles import quarter_car_2dof
>>> s = ride_summary(quarter_car_2dof(), "C", 20.0)
>>> sorted(s)
['comfort', 'road_holding', 'travel']
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from ..comfort import append_weighting
from ..model import VehicleModel

SUMMARY = ("comfort", "travel", "road_holding")
"""The three numbers of :func:`ride_summary`: m/s^2 (Wk-weighted), m and N."""


def ride_summary(model: VehicleModel, road_class: str | float = "C", speed: float = 20.0,
                 corner: str | None = None, **overrides: float) -> dict[str, float]:
    """Weighted RMS body acceleration (``comfort``), RMS travel and RMS dynamic tyre load
    (``road_holding``) of ``corner`` (default: the first), from one Lyapunov solution."""
    from ...inputs import roads
    from ..ride_random import random_road_model

    corners = model.info["corners"]
    info = corners[corner if corner is not None else next(iter(corners))]
    lm = append_weighting(random_road_model(model, speed, **overrides), "a_body", "Wk")
    rms = lm.mean_square_response(roads.white_velocity_intensity(road_class, speed),
                                  outputs=["a_body_Wk", info["susp"], info["Ft"]]).rms
    return {"comfort": rms["a_body_Wk"], "travel": rms[info["susp"]],
            "road_holding": rms[info["Ft"]]}


@dataclass
class Carpet:
    """Results over a grid: ``values[name][i, j]`` at ``y[i]``, ``x[j]``."""

    x_name: str
    y_name: str
    x: np.ndarray
    y: np.ndarray
    values: dict[str, np.ndarray]

    def best(self, objective: str, limits: dict[str, float] | None = None) -> dict:
        """The grid point with the least ``objective`` among those within ``limits``
        (``{"travel": 0.015}``); ``None`` values when none is.

        >>> c = Carpet("a", "b", np.array([1.0, 2.0]), np.array([0.0]),
        ...            {"cost": np.array([[3.0, 1.0]]), "travel": np.array([[0.0, 9.0]])})
        >>> c.best("cost", {"travel": 1.0})["a"]
        1.0
        """
        ok = np.ones_like(self.values[objective], dtype=bool)
        for name, limit in (limits or {}).items():
            ok &= self.values[name] <= limit
        if not ok.any():
            return {self.x_name: None, self.y_name: None, objective: None}
        cost = np.where(ok, self.values[objective], np.inf)
        i, j = np.unravel_index(int(np.argmin(cost)), cost.shape)
        out = {self.x_name: float(self.x[j]), self.y_name: float(self.y[i])}
        out.update({k: float(v[i, j]) for k, v in self.values.items()})
        return out


def carpet(evaluate: Callable[[float, float], dict[str, float]], x: Sequence[float],
           y: Sequence[float], x_name: str = "x", y_name: str = "y") -> Carpet:
    """``evaluate(x, y)`` over the grid, collected per result name.

    >>> c = carpet(lambda a, b: {"sum": a + b}, [1.0, 2.0], [10.0], "a", "b")
    >>> c.values["sum"].tolist()
    [[11.0, 12.0]]
    """
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    values: dict[str, np.ndarray] = {}
    for i, yi in enumerate(y):
        for j, xj in enumerate(x):
            for name, value in evaluate(float(xj), float(yi)).items():
                values.setdefault(name, np.full((len(y), len(x)), np.nan))[i, j] = value
    return Carpet(x_name, y_name, x, y, values)
