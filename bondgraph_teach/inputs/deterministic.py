"""Deterministic road inputs under one wheel: :class:`RoadInput` (displacement and its exact
velocity, vectorised over time), :func:`step`, :func:`bump`, :func:`sine`,
:func:`swept_sine`, and the rear wheel's delay :func:`wheelbase_delay`.

Units: metres, seconds, hertz.

>>> road = bump(height=0.05, length=0.5, speed=10.0, t0=0.1)
>>> float(road.displacement(0.125))   # the crest: x = speed*(t - t0) = L/2
0.05
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from ..core.errors import ParameterError
from ..core.values import as_number

__all__ = ["RoadInput", "bump", "sine", "step", "swept_sine", "wheelbase_delay"]

TimeFunction = Callable[[np.ndarray], np.ndarray]


def _scalar_or_array(values: np.ndarray) -> np.ndarray:
    return values[()]  # a 0-d result becomes a NumPy scalar


# --------------------------------------------------------------------------- RoadInput


class RoadInput:
    """A road input under one wheel: displacement z_r(t) and velocity dz_r/dt.

    Both accept a float or a NumPy array of times and return the same shape. Calling the
    input returns the velocity, the flow a ride model's ``Sf`` imposes.

    >>> r = step(0.02, t0=0.0, rise_time=0.01)
    >>> float(r.displacement(1.0)), float(r(1.0))
    (0.02, 0.0)
    >>> rear = r.delayed(0.25)          # the same step, 0.25 s later
    >>> round(float(rear.displacement(0.25 + 0.005)), 12)   # half way up
    0.01
    """

    def __init__(self, displacement: TimeFunction, velocity: TimeFunction, name: str = "road"):
        self._displacement = displacement
        self._velocity = velocity
        self.name = name

    def displacement(self, t: float | np.ndarray) -> np.ndarray:
        """Road height z_r(t) in m (positive upward)."""
        return _scalar_or_array(self._displacement(np.asarray(t, dtype=float)))

    def velocity(self, t: float | np.ndarray) -> np.ndarray:
        """Road vertical velocity dz_r/dt in m/s."""
        return _scalar_or_array(self._velocity(np.asarray(t, dtype=float)))

    def __call__(self, t: float | np.ndarray) -> np.ndarray:
        return self.velocity(t)

    def delayed(self, tau: float, *, zero_before: bool = True) -> RoadInput:
        """The same input ``tau`` seconds later: z(t - tau), and zero for t < tau.

        Every input built here starts from z = 0, so the cut at t = tau never makes the
        displacement jump (the velocity may). With ``zero_before=False`` the input is only
        shifted, which suits a rear wheel on a road that exists before t = 0.

        >>> r = sine(0.01, 1.0).delayed(0.5)
        >>> float(r.displacement(0.25)), round(float(r.displacement(0.75)), 12)
        (0.0, 0.01)
        """
        tau = as_number(tau, "tau", nonnegative=True, unit=" s")
        z, v = self._displacement, self._velocity
        if zero_before:

            def shifted(f: TimeFunction) -> TimeFunction:
                return lambda t: np.where(t >= tau, f(t - tau), 0.0)

        else:

            def shifted(f: TimeFunction) -> TimeFunction:
                return lambda t: f(t - tau)

        return RoadInput(shifted(z), shifted(v), f"{self.name}, delayed {tau:g} s")

    def __repr__(self) -> str:
        return f"RoadInput({self.name!r})"

# --------------------------------------------------------------------------- deterministic


def step(height: float, t0: float = 0.0, rise_time: float = 0.01) -> RoadInput:
    """A step of ``height`` m smoothed by a half-cosine ramp of ``rise_time`` s from ``t0``.

    z = h/2 (1 - cos(pi (t - t0)/T)) for t0 <= t <= t0 + T, 0 before, h after, so the
    velocity h pi/(2T) sin(pi (t - t0)/T) is finite and continuous (peak h pi/(2T)).

    >>> float(step(0.1, rise_time=0.02).velocity(0.01))   # peak: 0.1*pi/0.04
    7.853981633974483
    """
    h = as_number(height, "height", unit=" m")
    t0 = as_number(t0, "t0", unit=" s")
    rise = as_number(rise_time, "rise_time", positive=True, unit=" s")

    def phase(t: np.ndarray) -> np.ndarray:
        return np.pi * np.clip((t - t0) / rise, 0.0, 1.0)

    def displacement(t: np.ndarray) -> np.ndarray:
        return 0.5 * h * (1.0 - np.cos(phase(t)))

    def velocity(t: np.ndarray) -> np.ndarray:
        ramp = (t > t0) & (t < t0 + rise)  # exactly zero outside, not sin(pi) ~ 1e-16
        return np.where(ramp, 0.5 * h * np.pi / rise * np.sin(phase(t)), 0.0)

    return RoadInput(displacement, velocity, f"step {h:g} m")


def bump(height: float, length: float, speed: float, t0: float = 0.0) -> RoadInput:
    """A (1 - cos) bump crossed at constant speed.

    z = h/2 (1 - cos(2 pi x/L)) for 0 <= x = speed (t - t0) <= L, zero elsewhere; the peak
    z = h is at x = L/2. A negative height is a dip.

    >>> round(float(bump(0.1, 1.0, 5.0).velocity(0.05)), 6)   # h pi V / L at x = L/4
    1.570796
    """
    h = as_number(height, "height", unit=" m")
    length = as_number(length, "length", positive=True, unit=" m")
    speed = as_number(speed, "speed", positive=True, unit=" m/s")
    t0 = as_number(t0, "t0", unit=" s")
    wavenumber = 2.0 * np.pi / length

    def position(t: np.ndarray) -> np.ndarray:
        return np.clip(speed * (t - t0), 0.0, length)

    def displacement(t: np.ndarray) -> np.ndarray:
        return 0.5 * h * (1.0 - np.cos(wavenumber * position(t)))

    def velocity(t: np.ndarray) -> np.ndarray:
        on = (t > t0) & (t < t0 + length / speed)
        return np.where(on, 0.5 * h * wavenumber * speed * np.sin(wavenumber * position(t)), 0.0)

    return RoadInput(displacement, velocity, f"bump {h:g} m x {length:g} m at {speed:g} m/s")


def sine(amplitude: float, frequency_hz: float, phase: float = 0.0) -> RoadInput:
    """z = A sin(2 pi f t + phase) for all t (a steady harmonic input).

    >>> r = sine(0.01, 2.0)
    >>> round(float(r.velocity(0.0)), 12)   # A * 2 pi f
    0.125663706144
    """
    a = as_number(amplitude, "amplitude", unit=" m")
    f = as_number(frequency_hz, "frequency_hz", positive=True, unit=" Hz")
    phase = as_number(phase, "phase", unit=" rad")
    omega = 2.0 * np.pi * f

    return RoadInput(
        lambda t: a * np.sin(omega * t + phase),
        lambda t: a * omega * np.cos(omega * t + phase),
        f"sine {a:g} m at {f:g} Hz",
    )


def swept_sine(
    amplitude: float, f0: float, f1: float, duration: float, method: str = "linear"
) -> RoadInput:
    """z = A sin(phi(t)), a sine whose frequency goes from ``f0`` to ``f1`` in ``duration``.

    ``method="linear"``: f(t) = f0 + (f1 - f0) t/T; ``method="log"``: f(t) = f0 (f1/f0)^(t/T)
    (equal time per octave). The phase phi = 2 pi * integral of f is exact, and so is the
    velocity A cos(phi) 2 pi f(t). Before t = 0 the sine runs at f0, after T at f1, with the
    phase continuous, so z(0) = 0 and the input is smooth everywhere.

    >>> r = swept_sine(0.01, 1.0, 10.0, 10.0)
    >>> round(float(r.velocity(10.0) / r.velocity(0.0)), 6)   # cos(phi(T)) f1/f0
    10.0
    """
    a = as_number(amplitude, "amplitude", unit=" m")
    f0 = as_number(f0, "f0", positive=True, unit=" Hz")
    f1 = as_number(f1, "f1", positive=True, unit=" Hz")
    duration = as_number(duration, "duration", positive=True, unit=" s")
    if method not in ("linear", "log"):
        raise ParameterError(f"method must be 'linear' or 'log', got {method!r}")
    ratio = f1 / f0
    log_sweep = method == "log" and not math.isclose(ratio, 1.0)

    def frequency(t: np.ndarray) -> np.ndarray:
        s = np.clip(t / duration, 0.0, 1.0)
        return f0 * ratio**s if log_sweep else f0 + (f1 - f0) * s

    def sweep_phase(s: np.ndarray) -> np.ndarray:  # cycles done at s = t/T in [0, 1]
        if log_sweep:
            return f0 * duration * (ratio**s - 1.0) / math.log(ratio)
        return duration * (f0 * s + 0.5 * (f1 - f0) * s**2)

    def phase(t: np.ndarray) -> np.ndarray:
        s = np.clip(t / duration, 0.0, 1.0)
        before = f0 * np.minimum(t, 0.0)
        after = f1 * np.maximum(t - duration, 0.0)
        return 2.0 * np.pi * (before + sweep_phase(s) + after)

    return RoadInput(
        lambda t: a * np.sin(phase(t)),
        lambda t: a * np.cos(phase(t)) * 2.0 * np.pi * frequency(t),
        f"{method} sweep {a:g} m, {f0:g}-{f1:g} Hz in {duration:g} s",
    )


def wheelbase_delay(wheelbase: float, speed: float) -> float:
    """Time for the rear wheel to reach the front wheel's place: tau = L/V, in s.

    >>> wheelbase_delay(2.5, 20.0)
    0.125
    """
    wheelbase = as_number(wheelbase, "wheelbase", positive=True, unit=" m")
    return wheelbase / as_number(speed, "speed", positive=True, unit=" m/s")

