"""A path-following driver on the single-track model: the ISO 3888-1 double lane change
(cone layout and a smooth reference path), a pure-pursuit driver, and closed-loop simulation
of the model's own (nonlinear) equations with an optional yaw-rate controller
(:mod:`.yaw_control`) adding to the driver's steer.

Cone layout used here (ISO 3888-1, severe lane change; car width w): section 1 (entry)
15 m long, 1.1 w + 0.25 m wide; section 2, 30 m; section 3 (offset lane) 25 m,
1.2 w + 0.25 m wide, its right edge 3.5 m left of section 1's; section 4, 25 m; section 5
(exit) 15 m, 1.3 w + 0.25 m wide, its right edge on section 1's; then 15 m more. Lengths
and widths agree with two independent public implementations (tests/test_driver.py says
which); where the 3.5 m offset is measured from is the one point they differ on.

>>> course = iso3888_1_course(1.8)
>>> [round(lane.y_right, 2) for lane in course.lanes]
[-1.12, 2.38, -1.12]
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..core.errors import ParameterError
from .handling import Path
from .single_track import SingleTrackModel


@dataclass(frozen=True)
class Lane:
    """A straight gate of cones from ``x_start`` to ``x_end`` between ``y_right`` and
    ``y_right + width`` (m, y to the left)."""

    x_start: float
    x_end: float
    y_right: float
    width: float

    @property
    def y_left(self) -> float:
        return self.y_right + self.width

    @property
    def centre(self) -> float:
        return self.y_right + self.width / 2


@dataclass(frozen=True)
class Course:
    """Lanes of cones and the total length; :meth:`reference` is a smooth centre line."""

    lanes: tuple[Lane, ...]
    length: float

    def reference(self, x) -> np.ndarray:
        """Lateral position of the reference path at ``x``: the lane centres, joined across
        the open sections by half-cosines (continuous slope).

        >>> c = iso3888_1_course(1.8)
        >>> float(c.reference(57.5)) == c.lanes[1].centre
        True
        """
        x = np.asarray(x, dtype=float)
        y = np.full(x.shape, self.lanes[0].centre)
        for before, after in zip(self.lanes[:-1], self.lanes[1:], strict=True):
            s = np.clip((x - before.x_end) / (after.x_start - before.x_end), 0.0, 1.0)
            blend = 0.5 * (1.0 - np.cos(np.pi * s))
            inside = x >= before.x_end
            y = np.where(inside, before.centre + (after.centre - before.centre) * blend, y)
        return y

    def violations(self, path: Path, half_width: float, half_length: float) -> list[str]:
        """Gates whose cones the car touches: its body (a rectangle of the given half
        sizes about the CG, turned by the heading) compared with each gate's edges.

        >>> c = iso3888_1_course(1.8)
        >>> x = np.linspace(0, c.length, 500)
        >>> on_line = Path(x / 20, x, c.reference(x), np.zeros_like(x))
        >>> c.violations(on_line, 0.9, 2.3)
        []
        """
        out = []
        sway = half_width * np.abs(np.cos(path.psi)) + half_length * np.abs(np.sin(path.psi))
        for k, lane in enumerate(self.lanes):
            inside = (path.X >= lane.x_start) & (path.X <= lane.x_end)
            if not inside.any():
                out.append(f"gate {k + 1}: never reached")
                continue
            low = (path.Y - sway)[inside].min() - lane.y_right
            high = lane.y_left - (path.Y + sway)[inside].max()
            if low < 0 or high < 0:
                out.append(f"gate {k + 1}: cones hit by {1000 * max(-low, -high):.0f} mm")
        return out


def iso3888_1_course(width: float = 1.8) -> Course:
    """The double lane change's three gates for a car ``width`` metres wide."""
    if width <= 0:
        raise ParameterError(f"car width must be positive, got {width:g} m")
    w1, w3, w5 = 1.1 * width + 0.25, 1.2 * width + 0.25, 1.3 * width + 0.25
    right = -w1 / 2
    lanes = (Lane(0.0, 15.0, right, w1), Lane(45.0, 70.0, right + 3.5, w3),
             Lane(95.0, 110.0, right, w5))
    return Course(lanes, 125.0)


@dataclass
class Drive:
    """A closed-loop run: path, steer ``delta`` (rad, driver plus controller), the driver's
    own steer ``delta_driver``, states and outputs of the model by name."""

    path: Path
    delta: np.ndarray
    delta_driver: np.ndarray
    signals: dict[str, np.ndarray]

    def __getitem__(self, name: str) -> np.ndarray:
        return self.signals[name]


def pure_pursuit(reference: Callable, preview: float, wheelbase: float,
                 max_steer: float = math.radians(15.0)) -> Callable:
    """The pure-pursuit driver: steer so that the car's arc through its position meets the
    reference path ``preview`` metres ahead, ``delta = atan(2 L sin(eta) / l_p)`` with
    ``eta`` the angle between the heading and the line to the target point; clipped to
    ``max_steer`` (road-wheel angle).

    >>> driver = pure_pursuit(lambda x: 0.0 * x, 10.0, 2.7)
    >>> round(driver(0.0, 0.0, 0.0, 0.0), 12), driver(0.0, 0.0, 1.0, 0.0) < 0
    (0.0, True)
    """
    def steer(t: float, x: float, y: float, psi: float) -> float:
        target_x = x + preview
        eta = math.atan2(float(reference(target_x)) - y, preview) - psi
        angle = math.atan2(2.0 * wheelbase * math.sin(eta), preview)
        return float(np.clip(angle, -max_steer, max_steer))
    return steer


def drive(model: SingleTrackModel, driver: Callable, duration: float, *, dt: float = 0.005,
          controller: Callable | None = None, y0: float = 0.0, **overrides: float) -> Drive:
    """Simulate the model's own equations (compiled once) with the driver in the loop.

    ``driver(t, X, Y, psi) -> delta`` (rad): a path follower such as :func:`pure_pursuit`,
    or an open-loop steer such as ``lambda t, *_: step(t)``. The driver and the
    ``controller(delta_driver, signals) -> delta`` are sampled every
    ``dt`` and their steer held until the next sample (a digital controller); each sample
    interval is a classical Runge-Kutta step of the momenta and of the ground-plane
    position X' = u cos psi - v sin psi, Y' = u sin psi + v cos psi, psi' = r. The steps
    run on plain floats with the equations' ``math`` code (``scalar_rhs``): the numbers of
    the former NumPy loop (equal to the last bit when measured; tests/test_driver.py holds
    them to 1e-12) in about a fifth of its time.
    """
    compiled = model.compiled()
    values = model.parameters(**overrides)
    p = [values[k] for k in compiled.parameter_names]
    m, iz, u = values["m"], values["Iz"], values["u"]
    steps = int(round(duration / dt))
    t = np.arange(steps + 1) * dt
    momenta, outputs = _scalar_laws(compiled, p)

    def rates(pv: float, pr: float, psi: float, steer: float) -> tuple[float, ...]:
        dpv, dpr = momenta(pv, pr, steer)  # X and Y do not enter the rates
        v, r = pv / m, pr / iz
        cos, sin = math.cos(psi), math.sin(psi)
        return dpv, dpr, u * cos - v * sin, u * sin + v * cos, r

    # plain floats, written out for the five states: the arithmetic of x + dt / 2 * k1 on
    # arrays, in the same order, without NumPy's cost per operation on tiny arrays
    half, sixth = dt / 2, dt / 6
    x = (0.0, 0.0, 0.0, float(y0), 0.0)
    rows, delta, delta_driver = [x], [], []
    for tk in t[:-1].tolist():
        pv, pr, x_ground, y_ground, psi = x
        d_driver = float(driver(tk, x_ground, y_ground, psi))
        steer = d_driver
        if controller is not None:
            steer = float(controller(d_driver, outputs(pv, pr, steer)))
        delta_driver.append(d_driver)
        delta.append(steer)
        k1 = rates(pv, pr, psi, steer)
        k2 = rates(pv + half * k1[0], pr + half * k1[1], psi + half * k1[4], steer)
        k3 = rates(pv + half * k2[0], pr + half * k2[1], psi + half * k2[4], steer)
        k4 = rates(pv + dt * k3[0], pr + dt * k3[1], psi + dt * k3[4], steer)
        x = (pv + sixth * (k1[0] + 2 * k2[0] + 2 * k3[0] + k4[0]),
             pr + sixth * (k1[1] + 2 * k2[1] + 2 * k3[1] + k4[1]),
             x_ground + sixth * (k1[2] + 2 * k2[2] + 2 * k3[2] + k4[2]),
             y_ground + sixth * (k1[3] + 2 * k2[3] + 2 * k3[3] + k4[3]),
             psi + sixth * (k1[4] + 2 * k2[4] + 2 * k3[4] + k4[4]))
        rows.append(x)
    X = np.array(rows)
    delta_a = np.array(delta + delta[-1:]) if delta else np.zeros(1)
    driver_a = np.array(delta_driver + delta_driver[-1:]) if delta else np.zeros(1)
    with np.errstate(all="ignore"):
        Y = compiled.outputs(0.0, [X[:, 0], X[:, 1]], [delta_a], p)  # every sample at once
    signals = {n: np.broadcast_to(np.asarray(y, float), t.shape).copy()
               for n, y in zip(compiled.output_names, Y, strict=True)}
    signals.update(p_v=X[:, 0], p_r=X[:, 1])
    return Drive(Path(t, X[:, 2], X[:, 3], X[:, 4]), delta_a, driver_a, signals)


def _scalar_laws(compiled, p: list[float]) -> tuple[Callable, Callable]:
    """``momenta(p_v, p_r, delta) -> (dp_v, dp_r)`` and ``outputs(p_v, p_r, delta) -> dict``
    for one sample, through :meth:`~bondgraph_teach.analysis.simulation.CompiledEquations.sample`
    (plain ``math`` code, NumPy where it raises)."""
    names = compiled.output_names

    def momenta(pv: float, pr: float, steer: float) -> list[float]:
        return compiled.sample("rhs", 0.0, (pv, pr), (steer,), p)

    def outputs(pv: float, pr: float, steer: float) -> dict[str, float]:
        return dict(zip(names, compiled.sample("outputs", 0.0, (pv, pr), (steer,), p),
                        strict=True))

    return momenta, outputs


def double_lane_change(model: SingleTrackModel | None = None, speed: float = 20.0,
                       duration: float | None = None, preview_time: float = 0.6,
                       width: float = 1.8, controller: Callable | None = None,
                       **overrides: float) -> tuple[Drive, Course]:
    """The pure-pursuit driver through the ISO 3888-1 course at ``speed`` (m/s; default car:
    the Magic Formula single-track model), for the course length unless ``duration``."""
    from .single_track import single_track

    model = model or single_track("magic")
    course = iso3888_1_course(width)
    values = model.parameters(**overrides)
    driver = pure_pursuit(course.reference, preview_time * speed, values["a"] + values["b"])
    run = drive(model, driver, duration or course.length / speed, controller=controller,
                **{**overrides, "u": speed})
    return run, course
