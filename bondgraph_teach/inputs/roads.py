"""Road inputs for vehicle ride models.

The ride models take the road's vertical *velocity* under each wheel as a flow source
(``Sf``), and sometimes its displacement too. A :class:`RoadInput` gives both, vectorised
over time, with the velocity always the exact time derivative of the displacement.

Deterministic inputs: :func:`step`, :func:`bump`, :func:`sine`, :func:`swept_sine`.
Random roads after ISO 8608: :func:`iso8608_psd`, :func:`iso8608_profile`,
:func:`iso8608_road`, :func:`two_track_profiles`, :func:`two_track_roads`, and the white
road-velocity model :func:`white_velocity_intensity`. The rear axle sees the front road
later: :func:`wheelbase_delay`, :meth:`RoadInput.delayed` and the rational approximation
:func:`pade_delay` for linear models. :func:`estimate_psd` measures a profile's PSD.

Units: metres, seconds, hertz; spatial frequency ``n`` in cycles/m.

>>> road = bump(height=0.05, length=0.5, speed=10.0, t0=0.1)
>>> float(road.displacement(0.125))   # the crest: x = speed*(t - t0) = L/2
0.05
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
from scipy import interpolate, signal

from ..core.errors import ParameterError

__all__ = [
    "ISO8608_CLASSES",
    "N0",
    "WAVINESS",
    "RoadInput",
    "bump",
    "estimate_psd",
    "iso8608_profile",
    "iso8608_psd",
    "iso8608_road",
    "pade_delay",
    "sine",
    "step",
    "swept_sine",
    "two_track_profiles",
    "two_track_roads",
    "wheelbase_delay",
    "white_velocity_intensity",
]

TimeFunction = Callable[[np.ndarray], np.ndarray]

#: ISO 8608 road classes: the geometric mean of each class's band of Gd(n0), in m^3
#: (m^2 per cycle/m) at n0 = 0.1 cycles/m. Each class spans a factor 4 (its limits are half
#: and twice these values: A < 32e-6, B 32e-6..128e-6, ...), from the road classification
#: table of ISO 8608 (annex). Checked against public implementations that tabulate the
#: class limits (32e-6, 128e-6, ...); the standard itself was not at hand.
ISO8608_CLASSES: dict[str, float] = {
    "A": 16e-6,
    "B": 64e-6,
    "C": 256e-6,
    "D": 1024e-6,
    "E": 4096e-6,
    "F": 16384e-6,
    "G": 65536e-6,
    "H": 262144e-6,
}

#: Reference spatial frequency of ISO 8608, cycles/m.
N0 = 0.1

#: Waviness w of the ISO 8608 fitted PSD Gd(n) = Gd(n0) (n/n0)^-w.
WAVINESS = 2.0


# --------------------------------------------------------------------------- checks


def _number(name: str, value: object, unit: str = "") -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise ParameterError(f"{name} must be a number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ParameterError(f"{name} must be finite, got {value!r}{unit}")
    return value


def _positive(name: str, value: object, unit: str = "") -> float:
    value = _number(name, value, unit)
    if value <= 0.0:
        raise ParameterError(f"{name} must be positive, got {value!r}{unit}")
    return value


def _non_negative(name: str, value: object, unit: str = "") -> float:
    value = _number(name, value, unit)
    if value < 0.0:
        raise ParameterError(f"{name} must not be negative, got {value!r}{unit}")
    return value


def _gd_n0(road_class: str | float) -> float:
    """Gd(n0) of an ISO class letter, or a positive Gd(n0) value in m^3 given directly."""
    if isinstance(road_class, str):
        try:
            return ISO8608_CLASSES[road_class.strip().upper()]
        except KeyError:
            raise ParameterError(
                f"road_class must be one of {', '.join(ISO8608_CLASSES)} "
                f"(or a Gd(n0) value in m^3), got {road_class!r}"
            ) from None
    return _positive("road_class (Gd(n0))", road_class, " m^3")


def _band(n_min: object, n_max: object) -> tuple[float, float]:
    n_min = _positive("n_min", n_min, " cycles/m")
    n_max = _positive("n_max", n_max, " cycles/m")
    if n_max <= n_min:
        raise ParameterError(f"n_max ({n_max} cycles/m) must exceed n_min ({n_min} cycles/m)")
    return n_min, n_max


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
        tau = _non_negative("tau", tau, " s")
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
    h = _number("height", height, " m")
    t0 = _number("t0", t0, " s")
    rise = _positive("rise_time", rise_time, " s")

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
    h = _number("height", height, " m")
    length = _positive("length", length, " m")
    speed = _positive("speed", speed, " m/s")
    t0 = _number("t0", t0, " s")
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
    a = _number("amplitude", amplitude, " m")
    f = _positive("frequency_hz", frequency_hz, " Hz")
    phase = _number("phase", phase, " rad")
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
    a = _number("amplitude", amplitude, " m")
    f0 = _positive("f0", f0, " Hz")
    f1 = _positive("f1", f1, " Hz")
    duration = _positive("duration", duration, " s")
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


# --------------------------------------------------------------------------- ISO 8608


def iso8608_psd(n: float | np.ndarray, road_class: str | float) -> np.ndarray:
    """ISO 8608 fitted displacement PSD Gd(n) = Gd(n0) (n/n0)^-2, one-sided, m^3.

    ``road_class`` is a letter 'A'..'H' or a Gd(n0) value in m^3.

    >>> float(iso8608_psd(0.1, "C")), float(iso8608_psd(0.2, "C"))
    (0.000256, 6.4e-05)
    """
    n = np.asarray(n, dtype=float)
    if np.any(~(n > 0.0)):
        raise ParameterError("n (spatial frequency) must be positive, in cycles/m")
    return _scalar_or_array(_gd_n0(road_class) * (n / N0) ** -WAVINESS)


def _psd_integral(gd0: float, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Integral of Gd(n0) (n/n0)^-2 from lo to hi (closed form)."""
    return gd0 * N0**2 * (1.0 / lo - 1.0 / hi)


def _harmonic_amplitudes(gd0, length, n_min, n_max, points) -> tuple[np.ndarray, np.ndarray]:
    """Harmonic numbers k (n_k = k/length) and amplitudes of the cosine sum.

    Each harmonic carries the PSD of its cell [n_k - dn/2, n_k + dn/2] clipped to the band,
    a_k = sqrt(2 * integral of Gd over the cell) (~ sqrt(2 Gd(n_k) dn)), so the profile's
    variance is exactly the PSD's integral over [n_min, n_max].
    """
    if length * n_min < 1.0:
        raise ParameterError(
            f"length ({length:g} m) is shorter than the longest wavelength 1/n_min = "
            f"{1.0 / n_min:g} m; lengthen the profile or raise n_min"
        )
    k = np.arange(math.ceil(n_min * length - 0.5), math.floor(n_max * length + 0.5) + 1)
    if k[-1] >= points // 2:
        raise ParameterError(
            f"the sample spacing is too coarse for n_max = {n_max:g} cycles/m: it must be "
            f"below 1/(2 n_max) = {0.5 / n_max:g} m"
        )
    lo = np.maximum((k - 0.5) / length, n_min)
    hi = np.minimum((k + 0.5) / length, n_max)
    return k, np.sqrt(2.0 * _psd_integral(gd0, lo, hi))


def _cosine_sum(points, length, k, coefficients) -> tuple[np.ndarray, np.ndarray]:
    """z_j = Re sum_k c_k exp(2 pi i k j/N) and dz/dx on x_j = j length/N, by inverse FFT."""
    spectrum = np.zeros(points // 2 + 1, dtype=complex)
    spectrum[k] = 0.5 * points * coefficients  # irfft halves and doubles as it sums
    slope = spectrum * (2j * np.pi * np.arange(spectrum.size) / length)
    return np.fft.irfft(spectrum, n=points), np.fft.irfft(slope, n=points)


def _random_phases(rng: np.random.Generator, count: int) -> np.ndarray:
    return np.exp(2j * np.pi * rng.random(count))


def _track_coefficients(amplitudes, seed, correlation) -> tuple[np.ndarray, np.ndarray]:
    """Complex cosine-sum coefficients of a left and a right track."""
    left = amplitudes * _random_phases(np.random.default_rng(seed), amplitudes.size)
    if isinstance(correlation, str):
        table = {"identical": 1.0, "independent": 0.0}
        if correlation not in table:
            raise ParameterError(
                "correlation must be 'identical', 'independent' or a number in [0, 1], "
                f"got {correlation!r}"
            )
        rho = table[correlation]
    else:
        rho = _number("correlation", correlation)
        if not 0.0 <= rho <= 1.0:
            raise ParameterError(f"correlation must lie in [0, 1], got {rho!r}")
    if rho == 1.0:
        return left, left.copy()
    # An independent stream derived from the same seed, so the pair is reproducible too.
    other_rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(1)[0])
    other = amplitudes * _random_phases(other_rng, amplitudes.size)
    return left, rho * left + math.sqrt(1.0 - rho**2) * other


def _profile_grid(length: object, dx: object) -> tuple[int, float]:
    length = _positive("length", length, " m")
    dx = _positive("dx", dx, " m")
    points = round(length / dx)
    if points < 4:
        raise ParameterError(f"dx ({dx:g} m) must be much smaller than length ({length:g} m)")
    return points, points * dx


def _tracks(road_class, length, dx, seed, correlation, n_min, n_max):
    gd0 = _gd_n0(road_class)
    n_min, n_max = _band(n_min, n_max)
    points, length = _profile_grid(length, dx)
    k, amplitudes = _harmonic_amplitudes(gd0, length, n_min, n_max, points)
    left, right = _track_coefficients(amplitudes, seed, correlation)
    x = np.arange(points) * (length / points)
    return x, length, _cosine_sum(points, length, k, left), _cosine_sum(points, length, k, right)


def iso8608_profile(
    road_class: str | float,
    length: float,
    dx: float,
    seed: int | None = 0,
    n_min: float = 0.011,
    n_max: float = 2.83,
) -> tuple[np.ndarray, np.ndarray]:
    """A random road profile z(x) with the ISO 8608 PSD of ``road_class`` on [n_min, n_max].

    z(x) = sum_k a_k cos(2 pi n_k x + phi_k) with n_k = k/L (L the length rounded to a whole
    number of samples), phases phi_k uniform from ``seed`` (same seed, same road) and
    a_k = sqrt(2 * integral of Gd over the cell of n_k) ~ sqrt(2 Gd(n_k) dn), dn = 1/L.
    The harmonics are orthogonal over L, so the variance of z over the samples equals
    Gd(n0) n0^2 (1/n_min - 1/n_max) to rounding. Summed by inverse FFT. The profile is
    periodic with period L; ``x`` holds its N samples 0, dx, ..., L - dx.

    Needs length >= 1/n_min (the longest wave must fit) and dx < 1/(2 n_max).

    >>> x, z = iso8608_profile("C", length=200.0, dx=0.1, seed=1)
    >>> x.size, round(float(np.var(z) / (256e-6 * 0.01 * (1/0.011 - 1/2.83))), 9)
    (2000, 1.0)
    """
    x, _, (z, _), _ = _tracks(road_class, length, dx, seed, "identical", n_min, n_max)
    return x, z


def two_track_profiles(
    road_class: str | float,
    length: float,
    dx: float,
    seed: int | None = 0,
    correlation: str | float = "identical",
    n_min: float = 0.011,
    n_max: float = 2.83,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Left and right wheel-track profiles ``(x, z_left, z_right)``.

    ``correlation="identical"``: both tracks are the same (pure heave/pitch input, no roll);
    ``"independent"``: independent phases (the right track from a stream spawned from the
    same seed); a number rho in [0, 1] mixes the two, z_right = rho z_left + sqrt(1 - rho^2)
    z_other, harmonic by harmonic: its expected PSD is the ISO one and its expected
    correlation with the left track is rho at every wavelength (a frequency-independent
    coherence, a simplification: real tracks decorrelate at short wavelengths).
    The left track equals ``iso8608_profile`` with the same arguments.

    >>> x, zl, zr = two_track_profiles("B", 200.0, 0.1, seed=3, correlation="identical")
    >>> bool(np.array_equal(zl, zr))
    True
    """
    x, _, (left, _), (right, _) = _tracks(
        road_class, length, dx, seed, correlation, n_min, n_max
    )
    return x, left, right


def _profile_road(x, length, z, slope, speed, name) -> RoadInput:
    """Cubic Hermite interpolation of a periodic profile in time, starting from z(0) = 0."""
    x = np.append(x, length)  # close the period: z(L) = z(0)
    heights = np.append(z, z[0]) - z[0]
    spline = interpolate.CubicHermiteSpline(x, heights, np.append(slope, slope[0]))
    rate = spline.derivative()

    def displacement(t: np.ndarray) -> np.ndarray:
        return spline(np.mod(speed * t, length))

    def velocity(t: np.ndarray) -> np.ndarray:
        return speed * rate(np.mod(speed * t, length))

    return RoadInput(displacement, velocity, name)


def _road_grid(speed, duration, fs, n_min, n_max) -> tuple[float, float, float, float, float]:
    speed = _positive("speed", speed, " m/s")
    duration = _positive("duration", duration, " s")
    n_min, n_max = _band(n_min, n_max)
    top = speed * n_max  # highest temporal frequency of the road, Hz
    fs = 20.0 * top if fs is None else _positive("fs", fs, " Hz")
    if fs <= 2.0 * top:
        raise ParameterError(
            f"fs ({fs:g} Hz) must exceed twice the highest road frequency speed*n_max = "
            f"{top:g} Hz; the default, 20 times it, interpolates the velocity to ~1e-4"
        )
    # The road must contain its longest wave (a longer road costs nothing) and a whole
    # number of samples.
    dx = speed / fs
    length = math.ceil(max(speed * duration, 1.0 / n_min) / dx - 1e-9) * dx
    return speed, length, dx, n_min, n_max


def iso8608_road(
    road_class: str | float,
    speed: float,
    duration: float,
    fs: float | None = None,
    seed: int | None = 0,
    n_min: float = 0.011,
    n_max: float = 2.83,
) -> RoadInput:
    """A random ISO 8608 road driven at constant ``speed``, as a :class:`RoadInput`.

    The profile of :func:`iso8608_profile` (length max(speed*duration, 1/n_min), sampled at
    dx = speed/fs) and its exact slope dz/dx (the analytic derivative of the cosine sum, also
    by FFT) are joined by a cubic Hermite spline: the displacement is the spline at
    x = speed*t, and the velocity is speed times the spline's derivative, so it is the exact
    derivative of the displacement and equals the analytic one at every sample.
    The interpolation error grows like (speed n_max / fs)^3: against the exact cosine sum,
    the RMS velocity error is about 1e-4 of the RMS velocity at the default
    fs = 20 speed n_max, 5e-4 at 10 speed n_max and 1 % at 4 speed n_max.

    The road starts at z(0) = 0 (the vehicle's static equilibrium) and repeats with period
    length/speed beyond ``duration``.

    >>> road = iso8608_road("C", speed=20.0, duration=10.0, seed=2)
    >>> float(road.displacement(0.0))
    0.0
    """
    speed, length, dx, n_min, n_max = _road_grid(speed, duration, fs, n_min, n_max)
    x, length, (z, slope), _ = _tracks(road_class, length, dx, seed, "identical", n_min, n_max)
    return _profile_road(x, length, z, slope, speed, f"ISO 8608 {road_class} at {speed:g} m/s")


def two_track_roads(
    road_class: str | float,
    speed: float,
    duration: float,
    fs: float | None = None,
    seed: int | None = 0,
    correlation: str | float = "identical",
    n_min: float = 0.011,
    n_max: float = 2.83,
) -> tuple[RoadInput, RoadInput]:
    """Left and right :class:`RoadInput` of :func:`two_track_profiles`, as in :func:`iso8608_road`.

    >>> left, right = two_track_roads("C", 20.0, 10.0, correlation="independent")
    >>> bool(np.allclose(left(1.0), right(1.0)))
    False
    """
    speed, length, dx, n_min, n_max = _road_grid(speed, duration, fs, n_min, n_max)
    x, length, (zl, sl), (zr, sr) = _tracks(
        road_class, length, dx, seed, correlation, n_min, n_max
    )
    name = f"ISO 8608 {road_class} at {speed:g} m/s"
    return (
        _profile_road(x, length, zl, sl, speed, name + ", left"),
        _profile_road(x, length, zr, sr, speed, name + ", right"),
    )


def white_velocity_intensity(road_class: str | float, speed: float) -> float:
    """Intensity W of the white road velocity equivalent to the ISO 8608 PSD at ``speed``.

    W = 2 pi^2 Gd(n0) n0^2 V, in m^2/s, with E[w(t) w(s)] = W delta(t - s) (W is the
    two-sided PSD of w in Hz, the W of the Lyapunov equation A P + P A^T + B W B^T = 0).

    Derivation. Driving at V over a road of spatial PSD Gd(n) (one-sided, m^3) gives the
    temporal PSD Gz(f) = Gd(n)/V with n = f/V. The velocity dz/dt has the one-sided PSD
    (2 pi f)^2 Gz(f) = 4 pi^2 f^2 Gd(n0) n0^2 V^2/f^2 / V = 4 pi^2 Gd(n0) n0^2 V, the same
    at every f: white. A one-sided PSD is twice the two-sided one, so W = 2 pi^2 Gd(n0) n0^2 V.
    (Over a finite band the velocity variance is 2 W (f_max - f_min).)

    >>> round(white_velocity_intensity("C", 20.0), 12)
    0.001010647491
    """
    speed = _positive("speed", speed, " m/s")
    return 2.0 * np.pi**2 * _gd_n0(road_class) * N0**2 * speed


# --------------------------------------------------------------------------- delay


def wheelbase_delay(wheelbase: float, speed: float) -> float:
    """Time for the rear wheel to reach the front wheel's place: tau = L/V, in s.

    >>> wheelbase_delay(2.5, 20.0)
    0.125
    """
    return _positive("wheelbase", wheelbase, " m") / _positive("speed", speed, " m/s")


def _allpass_section(poles: np.ndarray) -> tuple[np.ndarray, ...]:
    """Balanced realisation of one all-pass section prod (-s - p)/(s - p) (gramians = I).

    A first-order section (a - s)/(a + s), a = -p: A = -a, B = C = sqrt(2a), D = -1.
    A second-order section (s^2 - 2 sig s + w0^2)/(s^2 + 2 sig s + w0^2):
    A = [[-2 sig, w0], [-w0, 0]], B = [2 sqrt(sig), 0]^T, C = -B^T, D = 1.
    Both satisfy A + A^T + B B^T = 0 and C = -D B^T, the balanced all-pass conditions.
    """
    if poles.size == 1:
        a = -poles[0].real
        b = math.sqrt(2.0 * a)
        return np.array([[-a]]), np.array([[b]]), np.array([[b]]), np.array([[-1.0]])
    sigma, w0 = -poles[0].real, abs(poles[0])
    b = 2.0 * math.sqrt(sigma)
    a_matrix = np.array([[-2.0 * sigma, w0], [-w0, 0.0]])
    b_column = np.array([[b], [0.0]])
    return a_matrix, b_column, -b_column.T, np.array([[1.0]])


def _cascade(first: tuple[np.ndarray, ...], second: tuple[np.ndarray, ...]):
    """Series connection: the output of ``first`` drives ``second``."""
    a1, b1, c1, d1 = first
    a2, b2, c2, d2 = second
    a = np.block([[a1, np.zeros((a1.shape[0], a2.shape[1]))], [b2 @ c1, a2]])
    return a, np.vstack([b1, b2 @ d1]), np.hstack([d2 @ c1, c2]), d2 @ d1


def pade_delay(tau: float, order: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """State space (A, B, C, D) of the [order/order] Pade approximant of exp(-s tau).

    The approximant is the all-pass Q(-s tau)/Q(s tau) with Q(x) proportional to the reverse
    Bessel polynomial theta_N(x/2); its poles are 2 p_k/tau, p_k the roots of theta_N, which
    are the poles of the delay-normalised Bessel filter (``scipy.signal.bessel``, computed
    by SciPy to machine precision at any order). No polynomial coefficients are formed.
    The realisation is a cascade of balanced first- and second-order all-pass sections;
    the cascade is itself balanced (both gramians are the identity), so it stays
    well-conditioned at high order (tested to order 20). The magnitude is 1 at every
    frequency; the phase error is at most its leading term (N!)^2/((2N)! (2N+1)!)
    (omega tau)^(2N+1), which stays below 1e-6 up to omega tau = 0.023 (N = 1), 2.3 (5),
    8.0 (10) and 21.5 (20). ``tau = 0`` gives the identity (no states).

    >>> A, B, C, D = pade_delay(0.1, 1)     # (1 - s tau/2)/(1 + s tau/2)
    >>> round(A.item(), 9), D.item()
    (-20.0, -1.0)
    """
    tau = _non_negative("tau", tau, " s")
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 1:
        raise ParameterError(f"order must be a positive integer, got {order!r}")
    if tau == 0.0:
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
    _, bessel_poles, _ = signal.bessel(int(order), 1.0, analog=True, norm="delay", output="zpk")
    poles = 2.0 * bessel_poles / tau
    scale = np.max(np.abs(poles))
    real = poles[np.abs(poles.imag) <= 1e-12 * scale]
    upper = poles[poles.imag > 1e-12 * scale]
    sections = [np.array([p.real]) for p in real] + [np.array([p, p.conj()]) for p in upper]
    system = _allpass_section(sections[0])
    for section in sections[1:]:
        system = _cascade(system, _allpass_section(section))
    return system


# --------------------------------------------------------------------------- measurement


def estimate_psd(
    x_or_t: np.ndarray, z: np.ndarray, nperseg: int | None = None, window: str = "hann"
) -> tuple[np.ndarray, np.ndarray]:
    """One-sided PSD of uniformly sampled ``z`` by Welch's method (``scipy.signal.welch``).

    Given positions in m it returns (n in cycles/m, G in m^3); given times in s,
    (f in Hz, G in m^2/Hz). ``nperseg`` defaults to the largest power of two not above
    len(z)/8 (eight segments, averaged with 50 % overlap).

    >>> x, z = iso8608_profile("C", 1000.0, 0.05, seed=0)
    >>> n, G = estimate_psd(x, z)
    >>> bool(0.5 < G[np.searchsorted(n, 0.1)] / 256e-6 < 2.0)
    True
    """
    x_or_t = np.asarray(x_or_t, dtype=float)
    z = np.asarray(z, dtype=float)
    if x_or_t.ndim != 1 or x_or_t.shape != z.shape or x_or_t.size < 16:
        raise ParameterError("x_or_t and z must be 1-D arrays of the same length (>= 16)")
    steps = np.diff(x_or_t)
    spacing = float(np.mean(steps))
    if spacing <= 0.0 or np.max(np.abs(steps - spacing)) > 1e-6 * spacing:
        raise ParameterError("x_or_t must be uniformly spaced and increasing")
    if nperseg is None:
        nperseg = 2 ** int(math.log2(max(z.size // 8, 16)))
    return signal.welch(z, fs=1.0 / spacing, window=window, nperseg=nperseg, detrend="constant")
