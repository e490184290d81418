"""Road inputs: derivatives, closed forms, ISO 8608 statistics and the Pade delay."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy import linalg, signal

from bondgraph_teach import ParameterError
from bondgraph_teach import roads as R

C_CLASS = 256e-6  # Gd(n0) of class C, m^3


def band_variance(gd0: float, n_min: float = 0.011, n_max: float = 2.83) -> float:
    """Closed-form integral of Gd(n0) (n/n0)^-2 over [n_min, n_max]."""
    return gd0 * 0.1**2 * (1.0 / n_min - 1.0 / n_max)


def assert_velocity_is_derivative(road: R.RoadInput, t: np.ndarray, h: float = 1e-6) -> None:
    """Central finite differences of the displacement against the velocity."""
    numeric = (road.displacement(t + h) - road.displacement(t - h)) / (2 * h)
    exact = road.velocity(t)
    scale = max(np.max(np.abs(exact)), 1e-12)
    np.testing.assert_allclose(numeric, exact, rtol=0, atol=1e-6 * scale)


def frequency_response(system, omega: np.ndarray) -> np.ndarray:
    a, b, c, d = system
    eye = np.eye(a.shape[0])
    return np.array([(c @ np.linalg.solve(1j * w * eye - a, b) + d).item() for w in omega])


def pade_error_constant(order: int) -> float:
    """Leading coefficient of the [N/N] Pade phase error, (N!)^2 / ((2N)! (2N+1)!)."""
    f = math.factorial
    return f(order) ** 2 / (f(2 * order) * f(2 * order + 1))


# --------------------------------------------------------------------------- deterministic

# Offset so that no sample falls within h of a kink of the acceleration (ramp ends...).
T = np.linspace(-0.2, 3.0, 2001) + 3.1e-4


@pytest.mark.parametrize(
    "road",
    [
        R.step(0.05, t0=0.3, rise_time=0.04),
        R.step(-0.02, t0=0.0, rise_time=0.5),
        R.bump(0.08, 0.6, 12.0, t0=0.5),
        R.sine(0.01, 3.0, phase=0.4),
        R.swept_sine(0.01, 0.5, 8.0, 2.5, method="linear"),
        R.swept_sine(0.01, 0.5, 8.0, 2.5, method="log"),
        R.swept_sine(0.01, 6.0, 1.0, 2.0, method="log"),
    ],
    ids=lambda r: r.name,
)
def test_velocity_is_the_derivative_of_displacement(road):
    assert_velocity_is_derivative(road, T)


def test_bump_peak_is_the_height_at_half_length():
    height, length, speed, t0 = 0.07, 0.8, 10.0, 0.2
    road = R.bump(height, length, speed, t0)
    assert road.displacement(t0 + length / (2 * speed)) == pytest.approx(height, abs=1e-15)
    t = np.linspace(0, 1, 100001)
    assert np.max(road.displacement(t)) == pytest.approx(height, rel=1e-9)
    outside = (t < t0) | (t > t0 + length / speed)
    assert np.all(road.displacement(t[outside]) == 0.0)
    assert np.all(road.velocity(t[outside]) == 0.0)
    # peak velocity h pi V / L at x = L/4
    peak = height * np.pi * speed / length
    assert road.velocity(t0 + length / (4 * speed)) == pytest.approx(peak)


def test_step_reaches_its_height_with_the_cosine_ramp_peak_velocity():
    height, t0, rise = 0.03, 0.1, 0.02
    road = R.step(height, t0, rise)
    assert road.displacement(t0 - 1e-9) == 0.0
    assert road.displacement(t0 + rise) == pytest.approx(height)
    assert road.displacement(5.0) == height
    assert road.velocity(t0 + rise / 2) == pytest.approx(height * np.pi / (2 * rise))
    t = np.linspace(0, 1, 200001)
    # The area under the velocity is the height.
    assert np.trapezoid(road.velocity(t), t) == pytest.approx(height, rel=1e-6)


def test_sine_closed_form():
    road = R.sine(0.02, 1.5)
    t = np.linspace(0, 2, 7)
    np.testing.assert_allclose(road.displacement(t), 0.02 * np.sin(3 * np.pi * t))
    np.testing.assert_allclose(road(t), 0.02 * 3 * np.pi * np.cos(3 * np.pi * t))


@pytest.mark.parametrize("method", ["linear", "log"])
def test_swept_sine_does_the_closed_form_number_of_cycles(method):
    f0, f1, duration = 1.0, 9.0, 4.0
    road = R.swept_sine(0.01, f0, f1, duration, method=method)
    t = np.linspace(0, duration, 400001)
    z = road.displacement(t)
    upward = np.count_nonzero((z[:-1] < 0) & (z[1:] >= 0))
    cycles = duration * (f0 + f1) / 2 if method == "linear" else (
        f0 * duration * (f1 / f0 - 1) / math.log(f1 / f0)
    )
    assert abs(upward - cycles) <= 1
    # Outside the sweep the sine runs on at f0 before and f1 after.
    late = np.array([duration + 0.3])
    assert road.velocity(late)[0] == pytest.approx(
        0.01 * 2 * np.pi * f1 * np.cos(2 * np.pi * (cycles + f1 * 0.3)), abs=1e-9
    )


def test_delayed_shifts_and_is_zero_before():
    road = R.bump(0.05, 0.5, 5.0, t0=0.1)
    tau = 0.37
    rear = road.delayed(tau)
    t = np.linspace(0, 2, 501)
    np.testing.assert_allclose(rear.displacement(t + tau), road.displacement(t))
    np.testing.assert_allclose(rear.velocity(t + tau), road.velocity(t))
    sine = R.sine(0.01, 2.0).delayed(tau)
    before = t[t < tau]
    assert np.all(sine.displacement(before) == 0) and np.all(sine(before) == 0)
    away = t[np.abs(t - tau) > 1e-3]
    assert_velocity_is_derivative(sine, away)
    shifted = R.sine(0.01, 2.0).delayed(tau, zero_before=False)
    assert shifted.displacement(0.0) == pytest.approx(0.01 * np.sin(-4 * np.pi * tau))


def test_inputs_keep_the_shape_of_time():
    road = R.bump(0.05, 0.5, 5.0)
    assert np.ndim(road.velocity(0.01)) == 0
    assert isinstance(float(road(0.01)), float)
    grid = np.zeros((3, 4)) + 0.05
    assert road.displacement(grid).shape == (3, 4)


# --------------------------------------------------------------------------- ISO 8608


def test_iso_class_table_is_the_geometric_mean_series():
    letters = "ABCDEFGH"
    assert list(R.ISO8608_CLASSES) == list(letters)
    for i, letter in enumerate(letters):
        assert R.ISO8608_CLASSES[letter] == pytest.approx(16e-6 * 4**i, rel=1e-12)
    assert R.N0 == 0.1
    n = np.array([0.01, 0.1, 1.0])
    np.testing.assert_allclose(R.iso8608_psd(n, "c"), C_CLASS * np.array([100, 1, 0.01]))
    assert R.iso8608_psd(0.1, 5e-5) == pytest.approx(5e-5)


def test_iso_profile_is_reproducible_from_the_seed():
    x1, z1 = R.iso8608_profile("D", 300.0, 0.1, seed=11)
    x2, z2 = R.iso8608_profile("D", 300.0, 0.1, seed=11)
    _, z3 = R.iso8608_profile("D", 300.0, 0.1, seed=12)
    assert np.array_equal(x1, x2) and np.array_equal(z1, z2)
    assert np.max(np.abs(z1 - z3)) > 0.5 * np.std(z1)
    assert x1.size == 3000 and x1[1] - x1[0] == pytest.approx(0.1)


@pytest.mark.parametrize(
    "road_class, n_min, n_max", [("A", 0.011, 2.83), ("C", 0.011, 2.83), ("F", 0.05, 1.0)]
)
def test_profile_variance_is_the_integral_of_the_psd(road_class, n_min, n_max):
    _, z = R.iso8608_profile(road_class, 1000.0, 0.1, seed=5, n_min=n_min, n_max=n_max)
    expected = band_variance(R.ISO8608_CLASSES[road_class], n_min, n_max)
    assert np.var(z) == pytest.approx(expected, rel=0.01)
    assert abs(np.mean(z)) < 1e-12  # no constant term


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_estimated_psd_matches_the_iso_psd(seed):
    x, z = R.iso8608_profile("C", 2000.0, 0.05, seed=seed)
    n, g = R.estimate_psd(x, z, nperseg=8192)
    band = (n >= 0.03) & (n <= 2.0)  # away from the band edges [0.011, 2.83]
    log_ratio = np.log10(g[band] / R.iso8608_psd(n[band], "C"))
    assert abs(np.mean(log_ratio)) < 0.05
    slope = np.polyfit(np.log10(n[band]), np.log10(g[band]), 1)[0]
    assert slope == pytest.approx(-R.WAVINESS, abs=0.1)


def test_white_velocity_intensity_closed_form_and_meaning():
    speed = 15.0
    w = R.white_velocity_intensity("C", speed)
    assert w == pytest.approx(2 * np.pi**2 * C_CLASS * 0.1**2 * speed, rel=1e-14)
    assert R.white_velocity_intensity("D", speed) == pytest.approx(4 * w)
    # A synthesised road driven at that speed: velocity variance 2 W (f_max - f_min), and a
    # flat one-sided velocity PSD of 2 W in the band.
    fs = 400.0
    road = R.iso8608_road("C", speed, 200.0, fs=fs, seed=3)
    t = np.arange(round(200.0 * fs)) / fs
    v = road.velocity(t)
    assert np.mean(v**2) == pytest.approx(2 * w * speed * (2.83 - 0.011), rel=0.01)
    f, g = R.estimate_psd(t, v, nperseg=4096)
    band = (f > 1.0) & (f < 0.9 * speed * 2.83)
    assert abs(np.mean(np.log10(g[band] / (2 * w)))) < 0.05


def test_iso_road_interpolates_the_exact_cosine_sum():
    speed, duration, seed = 20.0, 50.0, 4
    road = R.iso8608_road("C", speed, duration, seed=seed)
    length = speed * duration
    # The same harmonics sampled ten times finer, differentiated spectrally (exactly).
    x, z = R.iso8608_profile("C", length, 0.01, seed=seed)
    k = np.arange(z.size // 2 + 1)
    slope = np.fft.irfft(np.fft.rfft(z) * 2j * np.pi * k / length, n=z.size)
    t = x / speed
    assert road.displacement(0.0) == 0.0
    np.testing.assert_allclose(road.displacement(t), z - z[0], atol=1e-4 * np.std(z))
    error = road.velocity(t) - speed * slope
    assert np.sqrt(np.mean(error**2)) < 1e-3 * np.std(speed * slope)
    assert_velocity_is_derivative(road, np.linspace(0.01, 3.0, 997))
    # periodic beyond the synthesised length
    np.testing.assert_allclose(road.displacement(t[:50] + duration), road.displacement(t[:50]))


def test_iso_road_shorter_than_the_longest_wave_is_extended():
    road = R.iso8608_road("B", speed=10.0, duration=1.0, seed=0)  # 10 m < 1/n_min
    assert np.all(np.isfinite(road.velocity(np.linspace(0, 1, 11))))


def test_two_tracks_identical_and_independent():
    x, left, right = R.two_track_profiles("C", 2000.0, 0.05, seed=8, correlation="identical")
    assert np.array_equal(left, right)
    _, single = R.iso8608_profile("C", 2000.0, 0.05, seed=8)
    assert np.array_equal(left, single)

    def slope_correlation(correlation):
        _, zl, zr = R.two_track_profiles("C", 2000.0, 0.05, seed=8, correlation=correlation)
        # Slopes have a flat spectrum: thousands of harmonics, a sharp correlation estimate.
        return np.corrcoef(np.diff(zl), np.diff(zr))[0, 1]

    assert abs(slope_correlation("independent")) < 0.05
    assert slope_correlation(0.6) == pytest.approx(0.6, abs=0.03)
    _, zl, zr = R.two_track_profiles("C", 2000.0, 0.05, seed=8, correlation="independent")
    assert np.var(zr) == pytest.approx(band_variance(C_CLASS), rel=0.01)
    left_road, right_road = R.two_track_roads("C", 20.0, 100.0, seed=8, correlation=1.0)
    t = np.linspace(0, 5, 101)
    np.testing.assert_array_equal(left_road(t), right_road(t))


# --------------------------------------------------------------------------- delay


def test_wheelbase_delay():
    assert R.wheelbase_delay(2.6, 20.0) == pytest.approx(0.13)


@pytest.mark.parametrize("order", range(1, 21))
def test_pade_is_an_all_pass_with_the_delay_phase(order):
    tau = 0.35
    system = R.pade_delay(tau, order)
    a, b, c, d = system
    assert a.shape == (order, order) and d.item() == (-1) ** order
    # Balanced: both gramians are the identity, the realisation is well-conditioned.
    gram_c = linalg.solve_continuous_lyapunov(a, -b @ b.T)
    gram_o = linalg.solve_continuous_lyapunov(a.T, -c.T @ c)
    np.testing.assert_allclose(gram_c, np.eye(order), atol=1e-10)
    np.testing.assert_allclose(gram_o, np.eye(order), atol=1e-10)

    wide = np.geomspace(1e-3, 1e3, 400) * order / tau
    assert np.max(np.abs(np.abs(frequency_response(system, wide)) - 1)) < 1e-12
    # Phase error >= 0 and below its leading term, hence < 1e-6, for w tau <= x_bound.
    constant = pade_error_constant(order)
    x_bound = (1e-6 / constant) ** (1 / (2 * order + 1))
    x = np.linspace(1e-3, x_bound, 300)
    error = np.angle(frequency_response(system, x / tau) * np.exp(1j * x))
    assert np.all(error > -1e-13)
    assert np.all(error <= constant * x ** (2 * order + 1) * (1 + 1e-6) + 1e-13)
    assert np.max(error) < 1e-6


@pytest.mark.parametrize("order", [1, 2, 3, 5, 8])
def test_pade_equals_the_closed_form_approximant(order):
    tau = 0.2
    f = math.factorial
    coefficients = [
        f(2 * order - k) * f(order) / (f(2 * order) * f(k) * f(order - k)) for k in range(order + 1)
    ]
    q = np.polynomial.Polynomial(coefficients)  # Q(x), H = Q(-s tau)/Q(s tau)
    omega = np.linspace(0.1, 2 * order, 50) / tau
    s_tau = 1j * omega * tau
    np.testing.assert_allclose(
        frequency_response(R.pade_delay(tau, order), omega), q(-s_tau) / q(s_tau), rtol=1e-10
    )


@pytest.mark.parametrize("order", [1, 2, 4, 10, 20])
def test_pade_step_response_is_delayed_by_tau(order):
    tau = 0.5
    t = np.linspace(0, 30 * tau, 12001)
    _, y = signal.step(signal.StateSpace(*R.pade_delay(tau, order)), T=t)
    # The area between the unit step and the response is -H'(0) = tau, for any order.
    assert np.trapezoid(1 - y, t) == pytest.approx(tau, rel=1e-3)
    assert y[-1] == pytest.approx(1.0, abs=1e-9)
    # The response rises through 1/2 (for the last time) near tau; empirical bound 0.5/N.
    last = t[np.nonzero((y[:-1] < 0.5) & (y[1:] >= 0.5))[0][-1]]
    assert abs(last / tau - 1) < 0.5 / order


def test_pade_of_zero_delay_is_the_identity():
    a, b, c, d = R.pade_delay(0.0, 4)
    assert a.shape == (0, 0) and d.item() == 1.0


def test_estimate_psd_of_a_sine_integrates_to_its_mean_square():
    fs, amplitude = 200.0, 0.03
    t = np.arange(20000) / fs
    f, g = R.estimate_psd(t, amplitude * np.sin(2 * np.pi * 7.0 * t))
    assert np.trapezoid(g, f) == pytest.approx(amplitude**2 / 2, rel=0.02)
    assert f[np.argmax(g)] == pytest.approx(7.0, abs=fs / 2048)


# --------------------------------------------------------------------------- errors


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: R.bump(0.1, 1.0, -5.0), "speed"),
        (lambda: R.bump(0.1, 0.0, 5.0), "length"),
        (lambda: R.step(0.1, rise_time=0.0), "rise_time"),
        (lambda: R.sine(0.1, -1.0), "frequency_hz"),
        (lambda: R.swept_sine(0.1, 1.0, 2.0, 1.0, method="cubic"), "method"),
        (lambda: R.iso8608_psd(0.1, "Z"), "road_class"),
        (lambda: R.iso8608_psd(-0.1, "A"), "n"),
        (lambda: R.iso8608_profile("Z", 100.0, 0.1), "road_class"),
        (lambda: R.iso8608_profile("C", 0.0, 0.1), "length"),
        (lambda: R.iso8608_profile("C", 50.0, 0.1), "length"),
        (lambda: R.iso8608_profile("C", 100.0, -0.1), "dx"),
        (lambda: R.iso8608_profile("C", 100.0, 0.5), "n_max"),
        (lambda: R.iso8608_profile("C", 100.0, 0.1, n_min=0.5, n_max=0.2), "n_max"),
        (lambda: R.iso8608_road("C", -1.0, 10.0), "speed"),
        (lambda: R.iso8608_road("C", 20.0, 10.0, fs=50.0), "fs"),
        (lambda: R.iso8608_road("C", 20.0, 0.0), "duration"),
        (lambda: R.two_track_profiles("C", 100.0, 0.1, correlation="some"), "correlation"),
        (lambda: R.two_track_profiles("C", 100.0, 0.1, correlation=1.5), "correlation"),
        (lambda: R.white_velocity_intensity("C", -3.0), "speed"),
        (lambda: R.white_velocity_intensity("Z", 3.0), "road_class"),
        (lambda: R.wheelbase_delay(0.0, 20.0), "wheelbase"),
        (lambda: R.wheelbase_delay(2.5, 0.0), "speed"),
        (lambda: R.pade_delay(-0.1, 3), "tau"),
        (lambda: R.pade_delay(0.1, 0), "order"),
        (lambda: R.pade_delay(0.1, 2.5), "order"),
        (lambda: R.sine(0.1, 1.0).delayed(-1.0), "tau"),
        (lambda: R.estimate_psd(np.r_[0.0, np.cumsum(np.ones(99))] ** 2, np.ones(100)), "x_or_t"),
        # numbers are finite reals: no text, booleans, NaN or infinities (core.values)
        (lambda: R.bump("0.1", 1.0, 5.0), "height"),
        (lambda: R.bump(0.1, True, 5.0), "length"),
        (lambda: R.sine(0.1, np.inf), "frequency_hz"),
        (lambda: R.step(np.nan), "height"),
        (lambda: R.iso8608_psd(["0.1"], "C"), "n"),
        (lambda: R.iso8608_psd(np.inf, "C"), "n"),
        (lambda: R.iso8608_road("C", "20", 10.0), "speed"),
        (lambda: R.two_track_profiles("C", 100.0, 0.1, correlation=True), "correlation"),
        (lambda: R.pade_delay(1e-320, 2), "tau"),
        (lambda: R.pade_delay(2.3e-308, 3), "too small"),
        (lambda: R.estimate_psd(np.arange(100.0), np.r_[np.ones(99), np.nan]), "z"),
        (lambda: R.white_velocity_intensity(True, 3.0), "road_class"),
    ],
)
def test_bad_parameters_raise_parameter_error_naming_them(call, name):
    with pytest.raises(ParameterError, match=name):
        call()
