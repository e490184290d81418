"""Handling analyses against closed forms written out here."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bondgraph_teach import ParameterError
from bondgraph_teach.vehicles import handling as H
from bondgraph_teach.vehicles import single_track
from bondgraph_teach.vehicles.single_track import DEFAULTS

OVERSTEER = {"a": 1.58, "b": 1.1}  # the default car with its CG 0.48 m further back


@pytest.fixture(scope="module")
def car():
    return single_track()


@pytest.fixture(scope="module")
def magic():
    return single_track("magic")


def newton_matrix(m, Iz, a, b, Cf, Cr, u):
    """A of the classical model in (v, r): m (v' + u r) = Fyf + Fyr, Iz r' = a Fyf - b Fyr."""
    return np.array([[-(Cf + Cr) / (m * u), (b * Cr - a * Cf) / (m * u) - u],
                     [(b * Cr - a * Cf) / (Iz * u), -(a**2 * Cf + b**2 * Cr) / (Iz * u)]])


def test_steady_state_curves_against_closed_forms(car):
    speeds = np.array([5.0, 15.0, 25.0, 45.0])
    c = H.steady_state_curves(car, speeds)
    m, a, b, Cf, Cr = (DEFAULTS[n] for n in ("m", "a", "b", "Cf", "Cr"))
    L = a + b
    K = m / L * (b / Cf - a / Cr)
    denominator = L + K * speeds**2
    np.testing.assert_allclose(c.yaw_rate_gain, speeds / denominator, rtol=1e-10)
    np.testing.assert_allclose(c.lateral_acceleration_gain, speeds**2 / denominator, rtol=1e-10)
    np.testing.assert_allclose(c.curvature_gain, 1 / denominator, rtol=1e-10)
    np.testing.assert_allclose(c.sideslip_gain, (b - m * a * speeds**2 / (Cr * L)) / denominator,
                               rtol=1e-10)


def test_gains_at_all_speeds_at_once_are_the_gains_speed_by_speed(car):
    magic = single_track("magic")
    v_crit = car.critical_speed(**OVERSTEER)
    speeds = np.array([1.0, 7.5, 0.999 * v_crit, 1.001 * v_crit, 60.0])
    for model, over in ((car, OVERSTEER), (car, {"Cr": 90e3, "u": 3.0}), (magic, {})):
        at_once = model.steady_state_gains_at(speeds, **over)
        for k, u in enumerate(speeds):
            alone = model.steady_state_gains(**{**over, "u": float(u)})
            assert list(at_once) == list(alone)
            for name, value in alone.items():
                assert at_once[name][k] == pytest.approx(value, rel=1e-12, abs=1e-12)



def test_a_singular_speed_among_many_keeps_the_speed_by_speed_answers(car, monkeypatch):
    # the stacked solve refuses if any matrix is singular (the critical speed, hit exactly):
    # then each speed is solved alone, the singular one answering inf as before
    solve = np.linalg.solve

    def refuse_stacks(a, b):
        if np.ndim(a) == 3:
            raise np.linalg.LinAlgError("Singular matrix")
        return solve(a, b)

    monkeypatch.setattr(np.linalg, "solve", refuse_stacks)
    speeds = [10.0, 20.0, 30.0]
    at_once = car.steady_state_gains_at(speeds, **OVERSTEER)
    alone = [car.steady_state_gains(**{**OVERSTEER, "u": u}) for u in speeds]
    assert at_once["a_y"].tolist() == [g["a_y"] for g in alone]


def test_oversteer_gain_changes_sign_through_the_critical_speed(car):
    v_crit = car.critical_speed(**OVERSTEER)
    c = H.steady_state_curves(car, [0.9 * v_crit, 1.1 * v_crit], **OVERSTEER)
    assert c.yaw_rate_gain[0] > 0 > c.yaw_rate_gain[1]


def test_eigenvalues_sum_and_product_against_the_characteristic_equation(car):
    speeds = np.array([8.0, 20.0, 40.0])
    lam = H.eigenvalues_vs_speed(car, speeds)
    m, Iz, a, b, Cf, Cr = (DEFAULTS[n] for n in ("m", "Iz", "a", "b", "Cf", "Cr"))
    L = a + b
    K = m / L * (b / Cf - a / Cr)
    trace = -(Cf + Cr) / (m * speeds) - (a**2 * Cf + b**2 * Cr) / (Iz * speeds)
    det = Cf * Cr * L**2 / (m * Iz * speeds**2) * (1 + K * speeds**2 / L)
    np.testing.assert_allclose(lam.sum(axis=1).real, trace, rtol=1e-10)
    np.testing.assert_allclose(lam.prod(axis=1).real, det, rtol=1e-10)
    assert np.all(lam[:, 0].real <= lam[:, 1].real)


def test_speeds_must_be_positive(car):
    with pytest.raises(ParameterError, match="speeds"):
        H.steady_state_curves(car, [0.0, 10.0])


def test_steering_inputs():
    step = H.step_steer(0.03, t_start=1.0, ramp=0.5)
    np.testing.assert_allclose(step(np.array([0.0, 1.0, 1.25, 1.5, 9.0])),
                               [0, 0, 0.015, 0.03, 0.03])
    assert float(H.step_steer(0.02, ramp=0.0)(0.0)) == 0.02
    # one sample at a time (a simulation step) is the array's own value, bit for bit
    grid = np.linspace(0.0, 2.0, 81)
    for ramp in (0.5, 0.0):
        steer = H.step_steer(0.03, t_start=1.0, ramp=ramp)
        assert [steer(s) for s in grid.tolist()] == steer(grid).tolist()
    sine = H.sine_steer(0.02, 0.25, t_start=1.0, cycles=1)
    np.testing.assert_allclose(sine(np.array([0.5, 2.0, 4.0, 5.5])), [0, 0.02, -0.02, 0],
                               atol=1e-15)
    with pytest.raises(ParameterError, match="frequency"):
        H.sine_steer(0.01, 0.0)
    with pytest.raises(ParameterError, match="ramp"):
        H.step_steer(0.01, ramp=-1.0)


def test_path_of_a_steady_turn_is_the_closed_form_circle():
    u, v, r = 20.0, -0.4, 0.3
    t = np.linspace(0.0, 15.0, 6001)
    path = H.vehicle_path(t, u, np.full_like(t, v), np.full_like(t, r))
    X = (u * np.sin(r * t) + v * (np.cos(r * t) - 1)) / r
    Y = (u * (1 - np.cos(r * t)) + v * np.sin(r * t)) / r
    np.testing.assert_allclose(path.psi, r * t, rtol=1e-12)
    np.testing.assert_allclose(path.X, X, atol=1e-4)
    np.testing.assert_allclose(path.Y, Y, atol=1e-4)
    radius = np.hypot(path.X - (-v / r), path.Y - u / r)  # centre at (-v/r, u/r)
    np.testing.assert_allclose(radius, math.hypot(u, v) / r, rtol=1e-6)


def test_linear_and_nonlinear_responses_have_the_same_interface(car, magic):
    t = np.linspace(0, 2, 41)
    lin = H.linear_response(car, H.step_steer(0.01), t)
    non = H.nonlinear_response(magic, H.step_steer(0.01), t)
    assert lin["r"].shape == non["r"].shape == t.shape
    np.testing.assert_allclose(non["r"], lin["r"], atol=0.02 * lin["r"].max())


def test_steady_turn_is_an_equilibrium_of_the_model(magic):
    for a_y in (0.5, 4.0, 8.0):
        turn = H.steady_turn(magic, a_y)
        p = magic.parameters()
        x = {"p_v": p["m"] * turn.v, "p_r": p["Iz"] * turn.r}
        res = magic.simulate((0, 1.0), turn.delta, x0=x, t_eval=[1.0])
        assert res["r"][0] == pytest.approx(turn.r, rel=1e-6)
        assert res["a_y"][0] == pytest.approx(a_y, rel=1e-6)
        assert res["alpha_r"][0] == pytest.approx(turn.alpha_r, rel=1e-6)


def test_small_steady_turn_matches_the_linear_gain(car, magic):
    turn = H.steady_turn(magic, 0.05)
    gains = car.steady_state_gains()
    assert turn.delta == pytest.approx(0.05 / gains["a_y"], rel=1e-3)
    assert turn.beta == pytest.approx(turn.delta * gains["beta"], rel=2e-3)


def test_steady_turn_eigenvalues_are_those_of_the_local_slopes(magic):
    p = {**magic.parameters(), **OVERSTEER}
    turn = H.steady_turn(magic, 6.0, **OVERSTEER)
    local = newton_matrix(p["m"], p["Iz"], p["a"], p["b"], turn.slope_f, turn.slope_r, p["u"])
    np.testing.assert_allclose(np.sort_complex(turn.eigenvalues),
                               np.sort_complex(np.linalg.eigvals(local)), rtol=1e-6)


def test_oversteering_car_loses_stability_as_the_rear_saturates(magic):
    """The local understeer gradient K* = (m/L)(b/Cf* - a/Cr*) with the tyres' local slopes:
    the steady turn turns unstable where L + K* u^2 changes sign."""
    p = {**magic.parameters(), **OVERSTEER}
    L, u = p["a"] + p["b"], p["u"]
    limit = H.lateral_limit(magic, **OVERSTEER)
    assert limit == pytest.approx(p["mu"] * p["g"], rel=1e-12)
    assert H.steady_turn(magic, 1.0, **OVERSTEER).stable
    assert not H.steady_turn(magic, 0.97 * limit, **OVERSTEER).stable
    for a_y in np.linspace(0.5, 0.97 * limit, 12):
        turn = H.steady_turn(magic, a_y, **OVERSTEER)
        K_local = p["m"] / L * (p["b"] / turn.slope_f - p["a"] / turn.slope_r)
        assert turn.stable == (L + K_local * u**2 > 0)
    # the default (understeering) car stays stable up to the limit
    assert H.steady_turn(magic, 0.97 * limit).stable


def test_steady_turn_beyond_the_limit_is_refused(magic):
    with pytest.raises(ParameterError, match="beyond the tyre's peak"):
        H.steady_turn(magic, 1.01 * H.lateral_limit(magic))


def test_shape_factor_changes_only_the_large_input_response(magic):
    """Same cornering stiffness (B = C_alpha/(C D)): small steps do not see C; a large step
    (0.085 rad at 20 m/s) settles with a flat-topped tyre (C = 1.1) and spins the car with a
    peaky one (C = 1.9), whose force drops past the peak."""
    t = np.linspace(0, 8, 81)
    small = H.shape_factor_study(magic, [1.1, 1.9], H.step_steer(1e-4), t[:31])
    large = H.shape_factor_study(magic, [1.1, 1.9], H.step_steer(0.085, 0.5, 0.1), t)
    r_small = [res["r"] for res in small.values()]
    np.testing.assert_allclose(r_small[0], r_small[1], rtol=1e-4, atol=1e-9)
    flat, peaky = large[1.1], large[1.9]
    assert abs(flat["beta"][-1]) < 0.1
    assert abs(flat["beta"][-1] - flat["beta"][-21]) < 1e-3  # steady over the last 2 s
    assert abs(peaky["beta"][-1]) > 1.0


def test_tyre_curve_slope_and_peak():
    alpha = np.linspace(0, 0.6, 60001)
    f = H.tyre_curve(alpha, B=8.0, C=1.5, D=2000.0, E=0.0)
    assert (f[1] - f[0]) / (alpha[1] - alpha[0]) == pytest.approx(8.0 * 1.5 * 2000.0, rel=1e-4)
    assert alpha[np.argmax(f)] == pytest.approx(math.tan(math.pi / 3) / 8.0, abs=2e-5)


def test_rearward_cg_keeps_the_wheelbase(car):
    shifted = H.rearward_cg(car, 0.3)
    assert shifted["a"] + shifted["b"] == pytest.approx(DEFAULTS["a"] + DEFAULTS["b"])
    with pytest.raises(ParameterError, match="outside the wheelbase"):
        H.rearward_cg(car, 2.0)
