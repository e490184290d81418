"""Random roads after ISO 8608: the class PSDs (:func:`iso8608_psd`), profiles by a cosine
sum (:func:`iso8608_profile`, :func:`two_track_profiles`), roads driven at constant speed
(:func:`iso8608_road`, :func:`two_track_roads`), the equivalent white road velocity
(:func:`white_velocity_intensity`) and the PSD of a measured profile (:func:`estimate_psd`).

Units: metres, seconds, hertz; spatial frequency ``n`` in cycles/m.

>>> float(iso8608_psd(0.1, "C"))
0.000256
"""

from __future__ import annotations

import math

import numpy as np
from scipy import interpolate

from ..core.errors import ParameterError
from ..core.values import as_finite_array, as_number
from .deterministic import RoadInput

__all__ = [
    "ISO8608_CLASSES", "N0", "WAVINESS", "estimate_psd", "iso8608_profile", "iso8608_psd",
    "iso8608_road", "two_track_profiles", "two_track_roads", "white_velocity_intensity",
]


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
    return as_number(road_class, "road_class (Gd(n0))", positive=True, unit=" m^3")


def _band(n_min: object, n_max: object) -> tuple[float, float]:
    n_min = as_number(n_min, "n_min", positive=True, unit=" cycles/m")
    n_max = as_number(n_max, "n_max", positive=True, unit=" cycles/m")
    if n_max <= n_min:
        raise ParameterError(f"n_max ({n_max} cycles/m) must exceed n_min ({n_min} cycles/m)")
    return n_min, n_max


# --------------------------------------------------------------------------- ISO 8608


def iso8608_psd(n: float | np.ndarray, road_class: str | float) -> np.ndarray:
    """ISO 8608 fitted displacement PSD Gd(n) = Gd(n0) (n/n0)^-2, one-sided, m^3.

    ``road_class`` is a letter 'A'..'H' or a Gd(n0) value in m^3.

    >>> float(iso8608_psd(0.1, "C")), float(iso8608_psd(0.2, "C"))
    (0.000256, 6.4e-05)
    """
    n = as_finite_array(n, "n (spatial frequency)")
    if np.any(~(n > 0.0)):
        raise ParameterError("n (spatial frequency) must be positive, in cycles/m")
    return (_gd_n0(road_class) * (n / N0) ** -WAVINESS)[()]  # 0-d: a NumPy scalar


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
        rho = as_number(correlation, "correlation")
        if not 0.0 <= rho <= 1.0:
            raise ParameterError(f"correlation must lie in [0, 1], got {rho!r}")
    if rho == 1.0:
        return left, left.copy()
    # An independent stream derived from the same seed, so the pair is reproducible too.
    other_rng = np.random.default_rng(np.random.SeedSequence(seed).spawn(1)[0])
    other = amplitudes * _random_phases(other_rng, amplitudes.size)
    return left, rho * left + math.sqrt(1.0 - rho**2) * other


def _profile_grid(length: object, dx: object) -> tuple[int, float]:
    length = as_number(length, "length", positive=True, unit=" m")
    dx = as_number(dx, "dx", positive=True, unit=" m")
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


def iso8608_profile(road_class: str | float, length: float, dx: float, seed: int | None = 0,
                    n_min: float = 0.011, n_max: float = 2.83) -> tuple[np.ndarray, np.ndarray]:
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


def two_track_profiles(road_class: str | float, length: float, dx: float,
                       seed: int | None = 0, correlation: str | float = "identical",
                       n_min: float = 0.011, n_max: float = 2.83,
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
    speed = as_number(speed, "speed", positive=True, unit=" m/s")
    duration = as_number(duration, "duration", positive=True, unit=" s")
    n_min, n_max = _band(n_min, n_max)
    top = speed * n_max  # highest temporal frequency of the road, Hz
    fs = 20.0 * top if fs is None else as_number(fs, "fs", positive=True, unit=" Hz")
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


def iso8608_road(road_class: str | float, speed: float, duration: float,
                 fs: float | None = None, seed: int | None = 0, n_min: float = 0.011,
                 n_max: float = 2.83) -> RoadInput:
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


def two_track_roads(road_class: str | float, speed: float, duration: float,
                    fs: float | None = None, seed: int | None = 0,
                    correlation: str | float = "identical", n_min: float = 0.011,
                    n_max: float = 2.83) -> tuple[RoadInput, RoadInput]:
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
    speed = as_number(speed, "speed", positive=True, unit=" m/s")
    return 2.0 * np.pi**2 * _gd_n0(road_class) * N0**2 * speed


# --------------------------------------------------------------------------- measurement


def estimate_psd(x_or_t: np.ndarray, z: np.ndarray, nperseg: int | None = None,
                 window: str = "hann") -> tuple[np.ndarray, np.ndarray]:
    """One-sided PSD of uniformly sampled ``z`` by Welch's method (``scipy.signal.welch``).

    Given positions in m it returns (n in cycles/m, G in m^3); given times in s,
    (f in Hz, G in m^2/Hz). ``nperseg`` defaults to the largest power of two not above
    len(z)/8 (eight segments, averaged with 50 % overlap).

    >>> x, z = iso8608_profile("C", 1000.0, 0.05, seed=0)
    >>> n, G = estimate_psd(x, z)
    >>> bool(0.5 < G[np.searchsorted(n, 0.1)] / 256e-6 < 2.0)
    True
    """
    x_or_t = as_finite_array(x_or_t, "x_or_t", where="estimate_psd")
    z = as_finite_array(z, "z", where="estimate_psd")
    if x_or_t.ndim != 1 or x_or_t.shape != z.shape or x_or_t.size < 16:
        raise ParameterError("x_or_t and z must be 1-D arrays of the same length (>= 16)")
    steps = np.diff(x_or_t)
    spacing = float(np.mean(steps))
    if spacing <= 0.0 or np.max(np.abs(steps - spacing)) > 1e-6 * spacing:
        raise ParameterError("x_or_t must be uniformly spaced and increasing")
    if nperseg is None:
        nperseg = 2 ** int(math.log2(max(z.size // 8, 16)))
    # imported here: scipy.signal is a third of `import bondgraph_teach` (0.4 of 1.3 s)
    from scipy import signal

    return signal.welch(z, fs=1.0 / spacing, window=window, nperseg=nperseg, detrend="constant")
