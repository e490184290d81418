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


def _bump(speed: float, height: float, length: float, delays: list[float]) -> tuple:
    """Samples of the road velocity under each wheel (columns), each delayed by its time."""
    t = np.linspace(0.0, DURATION, int(DURATION * RATE) + 1)
    bump = roads.bump(height, length, speed, t0=0.2)
    return t, np.column_stack([bump.velocity(t - tau) for tau in delays])


def quarter_car_1dof_page(speed: float = 10.0, height: float = 0.05,
                          length: float = 1.0) -> PageFigure:
    """Mass, spring and damper of the 1-DOF quarter car."""
    model = quarter_car_1dof()
    t, u = _bump(speed, height, length, [0.0])
    return page_explorer(
        model, [around(model, "m", 2.5, "body mass m"), around(model, "k", 3.0, "spring k"),
                around(model, "c", 6.0, "damper c")],
        frequency_outputs=["v_body"], frequency_label="|z_body / z_road|",
        time_outputs=["z_body", "z_road"], t=t, u=u, time_scale=100.0,
        time_label="height (cm)", integrals={"z_body": "v_body", "z_road": "v_r"},
        freqs=FREQS, labels={"v_body": "body", "z_body": "body", "z_road": "road"})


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
    t, u = _bump(speed, height, length, [0.0, wheelbase / speed])
    return page_explorer(
        model, [around(model, "ksf", 2.5, "front springs k_sf"),
                around(model, "ksr", 2.5, "rear springs k_sr"),
                around(model, "csf", 4.0, "front dampers c_sf"),
                around(model, "csr", 4.0, "rear dampers c_sr")],
        frequency_outputs=["v_body_f", "v_body_r"], frequency_label="|z / z_road, front|",
        time_outputs=["z_front", "z_rear"], t=t, u=u, time_scale=100.0,
        time_label="body height (cm)", freqs=FREQS,
        integrals={"z_front": "v_body_f", "z_rear": "v_body_r"},
        labels={"v_body_f": "body over front axle", "v_body_r": "body over rear axle",
                "z_front": "body over front axle", "z_rear": "body over rear axle"})


def half_car_page(speed: float = 10.0, height: float = 0.05,
                  length: float = 1.0) -> PageFigure:
    """Springs, dampers and the roll inertia of the roll-plane half car, the bump under the
    left wheel only (so that it rolls)."""
    model = half_car_roll_4dof()
    t, u = _bump(speed, height, length, [0.0, 0.0])
    u[:, 1] = 0.0
    return page_explorer(
        model, [around(model, "ks", 3.0, "springs k_s"), around(model, "cs", 6.0, "dampers c_s"),
                around(model, "Ix", 2.5, "roll inertia I_x")],
        frequency_outputs=["v_body_l", "v_body_r"], frequency_label="|z / z_road, left|",
        time_outputs=["z_left", "z_right"], t=t, u=u, time_scale=100.0,
        time_label="body height (cm)", freqs=FREQS,
        integrals={"z_left": "v_body_l", "z_right": "v_body_r"},
        labels={"v_body_l": "body, left side", "v_body_r": "body, right side",
                "z_left": "body, left side", "z_right": "body, right side"})


def full_car_page(speed: float = 15.0, height: float = 0.05,
                  length: float = 1.0) -> PageFigure:
    """Front and rear dampers and springs of the full car, the bump under the left wheels."""
    model = full_car_7dof()
    lag = (model.defaults["a"] + model.defaults["b"]) / speed
    t, u = _bump(speed, height, length, [0.0, 0.0, lag, lag])
    u[:, [1, 3]] = 0.0  # inputs: front left, front right, rear left, rear right
    return page_explorer(
        model, [around(model, "ksf", 2.5, "front springs k_sf"),
                around(model, "ksr", 2.5, "rear springs k_sr"),
                around(model, "csf", 4.0, "front dampers c_sf"),
                around(model, "csr", 4.0, "rear dampers c_sr")],
        frequency_outputs=["v_body", "v_body_fl"], frequency_label="|z / z_road, front left|",
        time_outputs=["z_fl", "z_fr", "z_rl"], t=t, u=u, time_scale=100.0,
        time_label="body height (cm)", freqs=FREQS,
        integrals={"z_fl": "v_body_fl", "z_fr": "v_body_fr", "z_rl": "v_body_rl"},
        labels={"v_body": "centre of mass", "v_body_fl": "over front left wheel",
                "z_fl": "front left", "z_fr": "front right", "z_rl": "rear left"})


PAGE_EXPLORERS = {
    "quarter_car_1dof": quarter_car_1dof_page,
    "quarter_car_2dof": quarter_car_2dof_page,
    "pitch_plane_4dof": pitch_plane_page,
    "half_car_roll_4dof": half_car_page,
    "full_car_7dof": full_car_page,
}
