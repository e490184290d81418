"""The ride chapters' page-computed explorers: one function per chapter, each a
:func:`~.page_figure.page_explorer` of the chapter's model with continuous sliders whose
default sits in the middle (logarithmic ranges from the default divided by a factor to the
default times it), a transmissibility panel and a bump response in displacements.

>>> fig = quarter_car_1dof_page()
>>> [s["name"] for s in fig.config["sliders"]], fig.config["sliders"][0]["steps"]
(['m', 'k', 'c'], 60)
"""

from __future__ import annotations

import numpy as np

from ..inputs import roads
from ..vehicles import (
    full_car_7dof,
    half_car_roll_4dof,
    pitch_plane_4dof,
    quarter_car_1dof,
    quarter_car_2dof,
)
from ..vehicles.model import VehicleModel
from .page_figure import PageFigure, Slider, page_explorer

__all__ = ["PAGE_EXPLORERS", "full_car_page", "half_car_page", "pitch_plane_page",
           "quarter_car_1dof_page", "quarter_car_2dof_page"]

DURATION, RATE = 3.0, 200.0  # s, Hz: the bump response's samples
FREQS = np.logspace(-1, np.log10(30.0), 240)


def around(model: VehicleModel, name: str, factor: float, label: str | None = None) -> Slider:
    """A logarithmic slider from default/factor to default*factor: the default in the middle."""
    d = model.defaults[name]
    return Slider(name, d / factor, d * factor, label=label)


def _axle_sliders(model: VehicleModel) -> list[Slider]:
    """Front and rear springs and dampers: the pitch-plane and the full car's sliders."""
    return [around(model, f"{kind}{axle}", factor, f"{where} {what} {kind[0]}_s{axle}")
            for kind, factor, what in (("ks", 2.5, "springs"), ("cs", 4.0, "dampers"))
            for axle, where in (("f", "front"), ("r", "rear"))]


def _bump(speed: float, height: float, length: float, delays: list[float]) -> tuple:
    """Samples of the road velocity under each wheel (columns), each delayed by its time."""
    t = np.linspace(0.0, DURATION, int(DURATION * RATE) + 1)
    bump = roads.bump(height, length, speed, t0=0.2)
    return t, np.column_stack([bump.velocity(t - tau) for tau in delays])


def _heights_page(model: VehicleModel, sliders: list[Slider], road: tuple,
                  frequency: dict[str, str], heights: dict[str, tuple[str, str]],
                  ratio: str) -> PageFigure:
    """Transmissibility of the ``frequency`` outputs (name -> label) and the bump response
    of ``heights`` (new name -> (velocity output or input it integrates, label)), in cm."""
    t, u = road
    labels = {**frequency, **{name: label for name, (_, label) in heights.items()}}
    return page_explorer(
        model, sliders, frequency_outputs=list(frequency), frequency_label=ratio,
        time_outputs=list(heights), t=t, u=u, time_scale=100.0, time_label="height (cm)",
        freqs=FREQS, integrals={name: rate for name, (rate, _) in heights.items()},
        labels=labels)


def quarter_car_1dof_page(speed: float = 10.0, height: float = 0.05,
                          length: float = 1.0) -> PageFigure:
    """Mass, spring and damper of the 1-DOF quarter car."""
    model = quarter_car_1dof()
    return _heights_page(
        model, [around(model, "m", 2.5, "body mass m"), around(model, "k", 3.0, "spring k"),
                around(model, "c", 6.0, "damper c")],
        _bump(speed, height, length, [0.0]), {"v_body": "body"},
        {"z_body": ("v_body", "body"), "z_road": ("v_r", "road")}, "|z_body / z_road|")


def quarter_car_2dof_page(speed: float = 10.0, height: float = 0.05,
                          length: float = 2.0) -> PageFigure:
    """Suspension stiffness and damping, wheel mass and tyre stiffness of the 2-DOF car."""
    model = quarter_car_2dof()
    t, u = _bump(speed, height, length, [0.0])
    return page_explorer(
        model, [around(model, "ks", 3.0, "spring k_s"), around(model, "cs", 6.0, "damper c_s"),
                around(model, "mu", 2.5, "wheel mass m_u"),
                around(model, "kt", 2.0, "tyre k_t")],
        frequency_outputs=["v_body", "v_wheel"], frequency_label="|z / z_road|",
        time_outputs=["susp", "tyre"], t=t, u=u, time_scale=1000.0,
        time_label="deflection (mm)", freqs=FREQS,
        labels={"v_body": "body", "v_wheel": "wheel", "susp": "suspension travel",
                "tyre": "tyre deflection"})


def pitch_plane_page(speed: float = 15.0, height: float = 0.05,
                     length: float = 1.0) -> PageFigure:
    """Front and rear springs and dampers of the pitch-plane car over a bump."""
    model = pitch_plane_4dof()
    wheelbase = model.defaults["a"] + model.defaults["b"]
    front, rear = "body over front axle", "body over rear axle"
    return _heights_page(
        model, _axle_sliders(model), _bump(speed, height, length, [0.0, wheelbase / speed]),
        {"v_body_f": front, "v_body_r": rear},
        {"z_front": ("v_body_f", front), "z_rear": ("v_body_r", rear)},
        "|z / z_road, front|")


def half_car_page(speed: float = 10.0, height: float = 0.05,
                  length: float = 1.0) -> PageFigure:
    """Springs, dampers and the roll inertia of the roll-plane half car, the bump under the
    left wheel only (so that it rolls)."""
    model = half_car_roll_4dof()
    t, u = _bump(speed, height, length, [0.0, 0.0])
    u[:, 1] = 0.0
    left, right = "body, left side", "body, right side"
    return _heights_page(
        model, [around(model, "ks", 3.0, "springs k_s"), around(model, "cs", 6.0, "dampers c_s"),
                around(model, "Ix", 2.5, "roll inertia I_x")],
        (t, u), {"v_body_l": left, "v_body_r": right},
        {"z_left": ("v_body_l", left), "z_right": ("v_body_r", right)}, "|z / z_road, left|")


def full_car_page(speed: float = 15.0, height: float = 0.05,
                  length: float = 1.0) -> PageFigure:
    """Front and rear dampers and springs of the full car, the bump under the left wheels."""
    model = full_car_7dof()
    lag = (model.defaults["a"] + model.defaults["b"]) / speed
    t, u = _bump(speed, height, length, [0.0, 0.0, lag, lag])
    u[:, [1, 3]] = 0.0  # inputs: front left, front right, rear left, rear right
    return _heights_page(
        model, _axle_sliders(model), (t, u),
        {"v_body": "centre of mass", "v_body_fl": "over front left wheel"},
        {"z_fl": ("v_body_fl", "front left"), "z_fr": ("v_body_fr", "front right"),
         "z_rl": ("v_body_rl", "rear left")}, "|z / z_road, front left|")


PAGE_EXPLORERS = {
    "quarter_car_1dof": quarter_car_1dof_page,
    "quarter_car_2dof": quarter_car_2dof_page,
    "pitch_plane_4dof": pitch_plane_page,
    "half_car_roll_4dof": half_car_page,
    "full_car_7dof": full_car_page,
}
