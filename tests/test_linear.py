"""LinearModel against closed forms and independent SciPy computations.

Every reference here is computed without LinearModel: hand-derived formulas, scipy.signal's
transfer-function route (ss2tf + freqs), scipy.integrate.solve_ivp, or numerical quadrature.
"""

from __future__ import annotations

import numpy as np
import pytest
import scipy.integrate as si
import scipy.signal as ssig

from bondgraph_teach.analysis.linear import LinearModel, magnitude, phase
from bondgraph_teach.core.errors import ParameterError


def msd(m: float, k: float, c: float, **kwargs) -> LinearModel:
    """Mass-spring-damper in bond-graph states: momentum p = m v, spring displacement q.

    p' = F - k q - (c / m) p,   q' = p / m.
    """
    A = [[-c / m, -k], [1 / m, 0.0]]
    return LinearModel(A, [[1.0], [0.0]], states=("p", "q"), inputs=("F",), **kwargs)


def quarter_car(ms=300.0, mu=40.0, ks=2e4, cs=1500.0, kt=2e5) -> LinearModel:
    """2-DOF quarter car, states (p_s, p_u, q_s, q_t), inputs (road velocity, actuator force).

    p_s' = ks q_s + cs (p_u/mu - p_s/ms) + F       (body)
    p_u' = -ks q_s - cs (p_u/mu - p_s/ms) + kt q_t - F   (wheel)
    q_s' = p_u/mu - p_s/ms   (suspension compression z_u - z_s)
    q_t' = v_r - p_u/mu       (tyre compression)
    """
    A = np.array(
        [
            [-cs / ms, cs / mu, ks, 0.0],
            [cs / ms, -cs / mu, -ks, kt],
            [-1 / ms, 1 / mu, 0.0, 0.0],
            [0.0, -1 / mu, 0.0, 0.0],
        ]
    )
    B = np.array([[0.0, 1.0], [0.0, -1.0], [0.0, 0.0], [1.0, 0.0]])
    C = np.array([[1 / ms, 0, 0, 0], [0, 0, 1.0, 0], [0, 0, 0, 1.0]])
    return LinearModel(
        A,
        B,
        C,
        states=("p_s", "p_u", "q_s", "q_t"),
        inputs=("v_r", "F"),
        outputs=("v_body", "q_s", "q_t"),
        name="quarter car",
    )


# ---- construction --------------------------------------------------------------------------


def test_defaults_outputs_are_the_states_and_repr_names_them():
    model = msd(1.0, 4.0, 0.5)
    assert model.outputs == ("p", "q")
    np.testing.assert_array_equal(model.C, np.eye(2))
    np.testing.assert_array_equal(model.D, np.zeros((2, 1)))
    assert "2 states [p, q]" in repr(model) and "1 input [F]" in repr(model)
    with pytest.raises(ValueError):
        model.A[0, 0] = 1.0  # read-only, so cached decompositions stay valid


@pytest.mark.parametrize(
    ("kwargs", "words"),
    [
        ({"A": np.ones((2, 3)), "B": np.ones((2, 1))}, ["A", "square"]),
        ({"A": np.eye(2), "B": np.ones((3, 1))}, ["B", "2 x m"]),
        ({"A": np.eye(2), "B": np.ones((2, 1)), "C": np.ones((1, 3))}, ["C", "1 x 2"]),
        ({"A": np.eye(2), "B": np.ones((2, 1)), "D": np.ones((2, 2))}, ["D", "2 x 1"]),
        ({"A": np.eye(2), "B": np.ones((2, 1)), "states": ["a"]}, ["state", "2"]),
        ({"A": [["k", 0], [0, 1]], "B": [[1], [0]]}, ["A", "real numbers", "substitute"]),
    ],
)
def test_bad_shapes_and_names_raise_parameter_error_naming_the_matrix(kwargs, words):
    with pytest.raises(ParameterError) as info:
        LinearModel(**kwargs)
    for word in words:
        assert word in str(info.value)


def test_unknown_input_or_output_name_is_a_parameter_error():
    model = quarter_car()
    with pytest.raises(ParameterError, match="z_road"):
        model.frequency_response([1.0], input="z_road")
    with pytest.raises(ParameterError, match="a_body"):
        model.frequency_response([1.0], output="a_body")


# ---- modes ---------------------------------------------------------------------------------


def test_mass_spring_damper_natural_frequency_damping_and_shape():
    m, k, c = 2.0, 800.0, 8.0
    model = msd(m, k, c)
    omega = np.sqrt(k / m)
    zeta = c / (2 * np.sqrt(k * m))
    (mode,) = model.modes()
    assert mode.oscillatory
    assert mode.frequency_hz == pytest.approx(omega / (2 * np.pi), rel=1e-12)
    assert mode.damping_ratio == pytest.approx(zeta, rel=1e-12)
    assert mode.damped_frequency_hz == pytest.approx(
        omega * np.sqrt(1 - zeta**2) / (2 * np.pi), rel=1e-12
    )
    lam = complex(-zeta * omega, omega * np.sqrt(1 - zeta**2))
    assert mode.eigenvalue == pytest.approx(lam, rel=1e-12)
    # q' = p/m gives p = m lambda q; |p| = m |lambda| |q| = 40 |q|, so p is the unit component
    assert mode.shape[0] == 1.0
    assert mode.shape[1] == pytest.approx(1 / (m * lam), rel=1e-12)
    assert mode.dominant_state == "p"
    np.testing.assert_allclose(model.natural_frequencies(), [omega / (2 * np.pi)], rtol=1e-12)
    np.testing.assert_allclose(model.damping_ratios(), [zeta], rtol=1e-12)
    assert model.mode_shapes().shape == (2, 1)


def test_overdamped_system_reports_two_real_poles_sorted_by_frequency():
    m, k, c = 1.0, 100.0, 50.0  # zeta = 2.5
    model = msd(m, k, c)
    roots = sorted(np.roots([m, c, k]), key=abs)  # closed form of m s^2 + c s + k = 0
    modes = model.modes()
    assert [mode.oscillatory for mode in modes] == [False, False]
    for mode, root in zip(modes, roots, strict=True):
        assert mode.eigenvalue == pytest.approx(root, rel=1e-10)
        assert mode.frequency_hz == pytest.approx(abs(root) / (2 * np.pi), rel=1e-10)
        assert mode.damping_ratio == 1.0
        assert mode.damped_frequency_hz == 0.0
    assert model.natural_frequencies().size == 0
    assert model.mode_shapes().shape == (2, 0)


def test_critically_damped_pair_is_two_real_poles_not_a_spurious_oscillation():
    m, k = 1.0, 100.0
    modes = msd(m, k, 2 * np.sqrt(k * m)).modes()
    assert [mode.oscillatory for mode in modes] == [False, False]
    for mode in modes:
        assert mode.eigenvalue.real == pytest.approx(-10.0, rel=1e-6)


def test_zero_and_unstable_real_poles():
    free_mass = LinearModel([[0.0, 0.0], [1 / 3.0, 0.0]], [[1.0], [0.0]], states=("p", "q"))
    modes = free_mass.modes()
    assert len(modes) == 2
    for mode in modes:
        assert mode.eigenvalue == 0 and mode.frequency_hz == 0.0
        assert not mode.oscillatory and mode.damping_ratio == 0.0
    (growing,) = LinearModel([[2.0]], [[1.0]]).modes()
    assert growing.damping_ratio == -1.0
    assert growing.frequency_hz == pytest.approx(2 / (2 * np.pi))


def test_quarter_car_modes_near_the_textbook_estimates():
    model = quarter_car(cs=0.0)
    body, wheel = model.natural_frequencies()
    ms, mu, ks, kt = 300.0, 40.0, 2e4, 2e5
    # undamped 2-DOF: omega^2 are the roots of ms mu w^4 - (ms(ks+kt) + mu ks) w^2 + ks kt = 0
    w2 = np.sort(np.roots([ms * mu, -(ms * (ks + kt) + mu * ks), ks * kt]).real)
    np.testing.assert_allclose([body, wheel], np.sqrt(w2) / (2 * np.pi), rtol=1e-10)
    np.testing.assert_allclose(model.damping_ratios(), [0, 0], atol=1e-12)


# ---- frequency response --------------------------------------------------------------------


def _reference_response(model: LinearModel, freqs, i: int, o: int) -> np.ndarray:
    num, den = ssig.ss2tf(model.A, model.B, model.C, model.D, input=i)
    _, H = ssig.freqs(num[o], den, worN=2 * np.pi * np.asarray(freqs))
    return H


@pytest.mark.parametrize(("i", "o"), [(0, 0), (0, 1), (0, 2), (1, 0), (1, 2)])
def test_frequency_response_matches_transfer_function(i, o):
    model = quarter_car()
    freqs = np.logspace(-1, 2, 300)
    H = model.frequency_response(freqs, input=i, output=o)
    # the polynomial route loses digits where H nearly cancels (F -> q_t near 0 Hz): atol
    ref = _reference_response(model, freqs, i, o)
    np.testing.assert_allclose(H, ref, rtol=1e-8, atol=1e-8 * np.abs(ref).max())
    # the definition C (sI - A)^-1 B + D, one dense solve per frequency, is accurate everywhere
    direct = [
        model.C[o] @ np.linalg.solve(2j * np.pi * f * np.eye(4) - model.A, model.B[:, i])
        + model.D[o, i]
        for f in freqs
    ]
    np.testing.assert_allclose(H, direct, rtol=1e-11)


def test_frequency_response_by_name_and_state_name():
    model = quarter_car()
    freqs = np.array([0.5, 1.2, 9.0])
    by_name = model.frequency_response(freqs, input="v_r", output="q_t")
    np.testing.assert_allclose(by_name, model.frequency_response(freqs, 0, 2), rtol=1e-14)
    # a state that is not an output: p_u (wheel momentum)
    H = model.frequency_response(freqs, input="v_r", output="p_u")
    ref = model.with_outputs(["p_u"]).frequency_response(freqs)
    np.testing.assert_allclose(H, ref, rtol=1e-14)


def test_frequency_response_of_critically_damped_system_against_closed_form():
    m, k = 1.5, 600.0
    model = msd(m, k, 2 * np.sqrt(k * m))  # a double pole: eigenvectors nearly parallel
    f = np.logspace(-2, 3, 200)
    s = 2j * np.pi * f
    expected = 1 / (m * s**2 + 2 * np.sqrt(k * m) * s + k)  # q / F
    np.testing.assert_allclose(model.frequency_response(f, output="q"), expected, rtol=1e-8)


def test_frequency_response_at_a_pole_is_inf_only_when_the_output_sees_it():
    # x1' = u (integrator), x2' = -2 x2 + u
    model = LinearModel([[0.0, 0.0], [0.0, -2.0]], [[1.0], [1.0]], states=("x1", "x2"))
    assert np.isinf(model.frequency_response(0.0, output="x1"))
    assert model.frequency_response(0.0, output="x2") == pytest.approx(0.5, rel=1e-14)
    gains = model.dc_gain()
    assert np.isinf(gains[0, 0]) and gains[1, 0] == pytest.approx(0.5, rel=1e-14)


def test_magnitude_and_phase_helpers():
    H = np.array([1.0, 1j, -1.0, -1j, 1.0])
    np.testing.assert_allclose(phase(H), [0, 90, 180, 270, 360])
    np.testing.assert_allclose(magnitude(10 * H, db=True), 20.0)
    assert LinearModel.phase(np.array([1j]), deg=False)[0] == pytest.approx(np.pi / 2)


# ---- time response -------------------------------------------------------------------------


def test_exact_for_piecewise_linear_input_first_order():
    a, x0 = 3.0, 0.7
    model = LinearModel([[-a]], [[1.0]], states=("x",), inputs=("u",))
    t = np.linspace(0.0, 4.0, 17)  # coarse on purpose: exactness does not need small steps
    # x' = -a x + t  =>  x = t/a - 1/a^2 + (x0 + 1/a^2) exp(-a t)
    expected = t / a - 1 / a**2 + (x0 + 1 / a**2) * np.exp(-a * t)
    r = model.time_response(t, t, x0=[x0])
    np.testing.assert_allclose(r["x"], expected, rtol=1e-12, atol=1e-14)
    # the same on a non-uniform grid (one exponential per step size)
    tn = np.array([0.0, 0.1, 0.35, 0.4, 1.0, 2.5, 4.0])
    rn = model.time_response(tn, tn, x0={"x": x0})
    expected_n = tn / a - 1 / a**2 + (x0 + 1 / a**2) * np.exp(-a * tn)
    np.testing.assert_allclose(rn["x"], expected_n, rtol=1e-12, atol=1e-14)


def test_time_response_matches_solve_ivp_for_a_smooth_input():
    model = quarter_car()
    omega = 3.0
    t = np.arange(0.0, 3.0 + 1e-12, 2e-4)
    x0 = np.array([3.0, -1.0, 0.01, -0.002])

    def u(tk):
        return np.array([0.2 * np.sin(omega * tk), 50.0 * np.cos(0.5 * omega * tk)])

    def rhs(tk, x):
        return model.A @ x + model.B @ u(tk)

    ref = si.solve_ivp(rhs, (t[0], t[-1]), x0, method="DOP853", t_eval=t, rtol=1e-12,
                       atol=1e-14)
    r = model.time_response(t, np.array([u(tk) for tk in t]), x0=x0)
    scale = np.abs(ref.y.T).max(axis=0)
    np.testing.assert_allclose(r.x / scale, ref.y.T / scale, rtol=0, atol=1e-7)
    np.testing.assert_allclose(r["q_t"], r.x[:, 3], rtol=1e-14)
    assert r.y.shape == (t.size, 3) and r.u.shape == (t.size, 2)


def test_callable_inputs_vectorised_or_not_give_the_same_samples():
    model = msd(1.0, 40.0, 2.0)
    t = np.linspace(0, 2, 201)
    r1 = model.time_response(t, np.sin)
    r2 = model.time_response(t, lambda tk: 1.0 if tk >= 0.5 else 0.0)  # scalar-only callable
    np.testing.assert_allclose(r1.u[:, 0], np.sin(t))
    assert r2.u[:, 0].tolist() == [1.0 if tk >= 0.5 else 0.0 for tk in t]


def test_step_response_of_underdamped_oscillator_against_closed_form():
    m, k, c = 2.0, 200.0, 4.0
    wn, zeta = np.sqrt(k / m), c / (2 * np.sqrt(k * m))
    wd = wn * np.sqrt(1 - zeta**2)
    t = np.linspace(0, 3, 301)
    q = (1 - np.exp(-zeta * wn * t) * (np.cos(wd * t) + zeta / np.sqrt(1 - zeta**2)
                                       * np.sin(wd * t))) / k
    np.testing.assert_allclose(msd(m, k, c).step_response(t)["q"], q, rtol=1e-10, atol=1e-14)


def test_step_response_of_critically_damped_oscillator_against_closed_form():
    """A double pole (one eigenvector): q = (1 - (1 + w t) exp(-w t)) / k for a unit step."""
    m, k = 1.5, 600.0
    w = np.sqrt(k / m)
    t = np.linspace(0, 1, 201)
    q = (1 - (1 + w * t) * np.exp(-w * t)) / k
    r = msd(m, k, 2 * np.sqrt(k * m)).step_response(t)
    np.testing.assert_allclose(r["q"], q, rtol=1e-10, atol=1e-15)


def test_time_response_input_validation():
    model = quarter_car()
    t = np.linspace(0, 1, 11)
    with pytest.raises(ParameterError, match="shape"):
        model.time_response(t, np.zeros((11, 3)))
    with pytest.raises(ParameterError, match="increasing"):
        model.time_response(t[::-1], None)
    with pytest.raises(ParameterError, match="q_x"):
        model.time_response(t, None, x0={"q_x": 1.0})


# ---- mean-square response ------------------------------------------------------------------


def test_first_order_white_noise_variance():
    a, W = 3.0, 0.5
    ms = LinearModel([[-a]], [[1.0]], states=("x",)).mean_square_response(W)
    assert ms["x"] == pytest.approx(W / (2 * a), rel=1e-12)
    assert ms.rms["x"] == pytest.approx(np.sqrt(W / (2 * a)), rel=1e-12)
    assert not ms.reasons


@pytest.mark.parametrize("form", ["scalar", "vector", "matrix"])
def test_mass_spring_damper_under_white_force_noise(form):
    """m q'' + c q' + k q = w,  E[w(t) w(s)] = W delta(t - s).

    Stationary Lyapunov equation for (q, v): d/dt E[q^2] = 2 E[q v] = 0; d/dt E[q v] =
    E[v^2] - (k/m) E[q^2] - (c/m) E[q v] = 0; d/dt E[v^2] = -2 (c/m) E[v^2] + W/m^2 = 0 (using
    E[q v] = 0). Hence E[v^2] = W/(2 c m) and E[q^2] = (m/k) E[v^2] = W/(2 c k).
    """
    m, k, c, W = 250.0, 1.6e4, 900.0, 40.0
    model = msd(m, k, c).with_outputs(np.array([[0.0, 1.0], [1 / m, 0.0]]),
                                      outputs=("q", "v"))
    W_given = {"scalar": W, "vector": [W], "matrix": [[W]]}[form]
    ms = model.mean_square_response(W_given)
    assert ms["q"] == pytest.approx(W / (2 * c * k), rel=1e-10)
    assert ms["v"] == pytest.approx(W / (2 * c * m), rel=1e-10)
    P = ms.covariance  # states (p, q): E[p^2] = m^2 E[v^2], E[p q] = m E[v q] = 0
    np.testing.assert_allclose(P, [[m * W / (2 * c), 0], [0, W / (2 * c * k)]],
                               rtol=1e-10, atol=1e-12 * m * W / c)


def test_quarter_car_mean_square_against_quadrature_of_the_transfer_function():
    """E[y^2] = (W / 2 pi) * integral of |H(j w)|^2 over all w, H from ss2tf (independent)."""
    model = quarter_car()
    W = 2.5e-3  # white road velocity intensity
    ms = model.mean_square_response([W, 0.0])
    num, den = ssig.ss2tf(model.A, model.B, model.C, model.D, input=0)
    for o, name in enumerate(model.outputs):
        def power(w, o=o):
            return abs(np.polyval(num[o], 1j * w) / np.polyval(den, 1j * w)) ** 2

        edges = [0, 1, 5, 10, 30, 60, 100, 300, 1e3, np.inf]
        integral = sum(si.quad(power, lo, hi, limit=400, epsabs=0, epsrel=1e-11)[0]
                       for lo, hi in zip(edges[:-1], edges[1:], strict=True))
        assert ms[name] == pytest.approx(W * 2 * integral / (2 * np.pi), rel=1e-7)


def test_direct_feedthrough_output_is_infinite_with_a_reason():
    model = LinearModel([[-1.0]], [[1.0]], C=[[1.0], [1.0]], D=[[0.0], [0.3]],
                        states=("x",), outputs=("x", "x_plus_w"))
    ms = model.mean_square_response(1.0)
    assert ms["x"] == pytest.approx(0.5)
    assert ms["x_plus_w"] == np.inf
    assert "through D" in ms.reasons["x_plus_w"]
    assert "x" not in ms.reasons


def test_undamped_and_integrating_modes_seen_by_the_output_are_infinite():
    undamped = msd(1.0, 100.0, 0.0).mean_square_response(1.0)
    assert undamped["q"] == np.inf and "undamped mode at 1.592 Hz" in undamped.reasons["q"]
    assert undamped.covariance is None
    free_mass = LinearModel([[0.0, 0.0], [0.5, 0.0]], [[1.0], [0.0]], states=("p", "q"))
    ms = free_mass.mean_square_response(1.0)
    assert ms["q"] == np.inf and "integrating" in ms.reasons["q"]
    unstable = LinearModel([[0.5]], [[1.0]]).mean_square_response(1.0)
    assert unstable["x0"] == np.inf and "unstable" in unstable.reasons["x0"]


def test_marginal_modes_the_output_does_not_see_or_the_noise_does_not_excite():
    # x1' = w (integrator, excited); x2' = -2 x2 + w; (x3, x4) an undamped oscillator, not excited
    A = np.zeros((4, 4))
    A[1, 1] = -2.0
    A[2, 3], A[3, 2] = 1.0, -25.0
    model = LinearModel(A, [[1.0], [1.0], [0.0], [0.0]], states=("x1", "x2", "x3", "x4"))
    ms = model.mean_square_response(0.8)
    assert ms["x1"] == np.inf and "integrating" in ms.reasons["x1"]
    assert ms["x2"] == pytest.approx(0.8 / 4, rel=1e-12)
    assert ms["x3"] == 0.0 and ms["x4"] == 0.0
    assert all(not np.isnan(v) for v in ms.values.values())
    # without the integrator the excited part is stable: a full covariance exists
    stable_part = LinearModel(A[1:, 1:], [[1.0], [0.0], [0.0]], states=("x2", "x3", "x4"))
    P = stable_part.mean_square_response(0.8).covariance
    np.testing.assert_allclose(P, np.diag([0.2, 0.0, 0.0]), atol=1e-14)


def test_mean_square_rejects_a_bad_noise_intensity():
    model = quarter_car()
    with pytest.raises(ParameterError, match="semi-definite"):
        model.mean_square_response([[1.0, 0.0], [0.0, -1.0]])
    with pytest.raises(ParameterError, match="W"):
        model.mean_square_response(np.ones(3))
    assert "rms" in repr(model.mean_square_response([1e-3, 0.0]))


# ---- conversions ---------------------------------------------------------------------------


def test_to_scipy_and_to_control_round_trip():
    model = quarter_car()
    expected = np.sort_complex(np.roots(np.poly(model.A)))
    sys = model.to_scipy()
    back = LinearModel(sys.A, sys.B, sys.C, sys.D)
    np.testing.assert_allclose(np.sort_complex(back.eigenvalues()), expected, rtol=1e-8)
    pytest.importorskip("control")
    csys = model.to_control()
    assert list(csys.state_labels) == list(model.states)
    assert list(csys.input_labels) == list(model.inputs)
    assert list(csys.output_labels) == list(model.outputs)
    back = LinearModel(csys.A, csys.B, csys.C, csys.D)
    np.testing.assert_allclose(np.sort_complex(back.eigenvalues()), expected, rtol=1e-8)
    np.testing.assert_array_equal(back.A, model.A)
