"""Where the ride models' wheels are, when the rear ones see the road, and the body's and
wheels' displacements as exact combinations of deflections and road heights (the states
are momenta and deflections, not displacements). Used by :mod:`.analysis`.

>>> from bondgraph_teach.vehicles import pitch_plane_4dof
>>> sorted(displacement_outputs(pitch_plane_4dof()))[:3]
['theta', 'z_body', 'z_body_f']
"""

from __future__ import annotations

import numpy as np

from ..core.errors import ParameterError
from ..inputs import roads
from .model import VehicleModel


def _info(model: VehicleModel) -> dict:
    if not isinstance(model, VehicleModel) or model.info.get("kind") != "ride":
        raise ParameterError(f"expected a ride VehicleModel, got {model!r:.60}")
    return model.info


def _coordinate(spec: tuple[float, str], values: dict[str, float]) -> float:
    coefficient, name = spec
    return coefficient * values[name] if name else 0.0


def _wheelbase_delay(model: VehicleModel, values: dict, speed: float | None) -> float:
    """tau = (a + b)/V for models with a rear axle, 0 for the others."""
    info = _info(model)
    if not info["rear"]:
        return 0.0
    if speed is None:
        raise ParameterError(f"{model.name}: give the speed (m/s); the rear wheels see the "
                             "road (a + b)/speed later than the front ones")
    a, b = info["wheelbase"]
    return roads.wheelbase_delay(values[a] + values[b], speed)


def _is_rear(model: VehicleModel, corner: str) -> bool:
    return corner in _info(model)["rear"]


def _is_right(model: VehicleModel, corner: str) -> bool:
    return _info(model)["corners"][corner]["side"] == "right"


def _body_dofs(model: VehicleModel) -> list[str]:
    """The body's degrees of freedom: z, and theta and/or phi if the model has them."""
    angular = _info(model)["angular"]
    return ["z_body"] + [{"pitch": "theta", "roll": "phi"}[k] for k in angular]


def displacement_outputs(model: VehicleModel, **overrides: float) -> dict[str, dict]:
    """Displacements as exact linear combinations of outputs and road displacements.

    Returns ``name -> {output or "z_road<c>": coefficient}`` for ``z_road<c>``,
    ``z_wheel<c>``, ``z_body<c>`` (body point above the wheel) and ``z_body`` (centre of
    mass), ``theta``, ``phi`` (rad) where the model has them.

    >>> from bondgraph_teach.vehicles import quarter_car_2dof
    >>> displacement_outputs(quarter_car_2dof())["z_body"]
    {'z_road': 1.0, 'tyre': -1.0, 'susp': -1.0}
    """
    info, values = _info(model), model.parameters(**overrides)
    rows: dict[str, dict[str, float]] = {}
    points = {}
    for c, corner in info["corners"].items():
        s = f"_{c}" if c else ""
        rows[f"z_road{s}"] = {f"z_road{s}": 1.0}
        wheel = {f"z_road{s}": 1.0}
        if "tyre" in corner:
            wheel[corner["tyre"]] = -1.0
            rows[f"z_wheel{s}"] = dict(wheel)
        points[c] = {**wheel, corner["susp"]: -1.0}
        rows[f"z_body{s}"] = points[c]
    if len(points) > 1:
        rows.update(_rigid_body_rows(model, values, points))
    return rows


def _rigid_body_rows(model, values, points) -> dict[str, dict[str, float]]:
    """z, theta, phi of the body from its points above the wheels: z - x theta + y phi."""
    info, dofs = _info(model), _body_dofs(model)
    design = []
    for c in points:
        corner = info["corners"][c]
        row = {"z_body": 1.0, "theta": -_coordinate(corner["x"], values),
               "phi": _coordinate(corner["y"], values)}
        design.append([row[d] for d in dofs])
    weights = np.linalg.pinv(np.array(design))
    rows = {}
    for i, dof in enumerate(dofs):
        combination: dict[str, float] = {}
        for w, point in zip(weights[i], points.values(), strict=True):
            for name, coefficient in point.items():
                combination[name] = combination.get(name, 0.0) + w * coefficient
        rows[dof] = {k: v for k, v in combination.items() if abs(v) > 1e-15}
    return rows
