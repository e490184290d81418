"""The single-track bond graph against a Newtonian derivation written out here."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from bondgraph_teach import ParameterError
from bondgraph_teach.vehicles import single_track
from bondgraph_teach.vehicles.single_track import DEFAULTS, single_track_graph

S = {n: sp.Symbol(n, real=True) for n in "m Iz a b Cf Cr u delta p_v p_r".split()}

# Parameter sets: the default (understeer), neutral, oversteer, and an odd one.
CARS = [
    dict(DEFAULTS),
    {**DEFAULTS, "a": 1.34, "b": 1.34},
    {**DEFAULTS, "a": 1.58, "b": 1.1},
    {"m": 900.0, "Iz": 1100.0, "a": 0.9, "b": 1.5, "Cf": 70e3, "Cr": 95e3, "u": 13.0},
]


def newton_matrices(m, Iz, a, b, Cf, Cr, u):
    """Classical single-track model in x = (v, r), written from Newton's laws:

    m (v' + u r) = Fyf + Fyr,  Iz r' = a Fyf - b Fyr,
    Fyf = Cf (delta - (v + a r)/u),  Fyr = -Cr (v - b r)/u.
    """
    A = [[-(Cf + Cr) / (m * u), (b * Cr - a * Cf) / (m * u) - u],
         [(b * Cr - a * Cf) / (Iz * u), -(a**2 * Cf + b**2 * Cr) / (Iz * u)]]
    B = [[Cf / m], [a * Cf / Iz]]
    return A, B


def in_momenta(A, B, m, Iz):
    """The same system in the bond graph's states p = (m v, Iz r): A_p = T A T^-1, B_p = T B."""
    T = np.diag([m, Iz])
    return T @ np.array(A) @ np.linalg.inv(T), T @ np.array(B)


def understeer_gradient(m, a, b, Cf, Cr, **_):
    """K = (m/L) (b/Cf - a/Cr) in rad/(m/s^2): delta = L/R + K a_y."""
    return m / (a + b) * (b / Cf - a / Cr)


@pytest.fixture(scope="module")
def car():
    return single_track()


@pytest.fixture(scope="module")
def magic():
    return single_track("magic")


def test_graph_has_the_expected_states_and_causality(car):
    eq = car.equations()
    assert [s.name for s in eq.states] == ["p_v", "p_r"]
    assert [s.name for s in eq.inputs] == ["delta"]
    assert eq.causality.derivative == ["mass_x"]  # the speed source fixes p_u = m u
    assert not eq.is_linear  # the MGY modulus m p_r/Iz depends on a state


def test_symbolic_linearisation_is_the_newtonian_model(car):
    A, B = car.equations().linearize()
    m, Iz, a, b, Cf, Cr, u = (S[n] for n in "m Iz a b Cf Cr u".split())
    An, Bn = newton_matrices(m, Iz, a, b, Cf, Cr, u)
    T = sp.diag(m, Iz)
    assert sp.simplify(A - T * sp.Matrix(An) * T.inv()) == sp.zeros(2, 2)
    assert sp.simplify(B - T * sp.Matrix(Bn)) == sp.zeros(2, 1)


def test_rhs_is_the_newtonian_rhs_also_away_from_zero(car):
    """The state equations are exact (not only linearised): compare at an arbitrary state."""
    eq = car.equations()
    m, Iz, a, b, Cf, Cr, u, delta = (S[n] for n in "m Iz a b Cf Cr u delta".split())
    v, r = S["p_v"] / m, S["p_r"] / Iz
    Fyf = Cf * (delta - (v + a * r) / u)
    Fyr = -Cr * (v - b * r) / u
    expected = sp.Matrix([Fyf + Fyr - m * u * r, a * Fyf - b * Fyr])
    assert sp.simplify(eq.rhs - expected) == sp.zeros(2, 1)


@pytest.mark.parametrize("p", CARS, ids=["understeer", "neutral", "oversteer", "small"])
def test_numeric_linear_model_and_eigenvalues(car, p):
    model = car.linear(**p)
    A, B = in_momenta(*newton_matrices(**p), p["m"], p["Iz"])
    np.testing.assert_allclose(model.A, A, rtol=1e-12)
    np.testing.assert_allclose(model.B, B, rtol=1e-12)
    An, _ = newton_matrices(**p)
    expected = np.sort_complex(np.linalg.eigvals(np.array(An)))
    np.testing.assert_allclose(np.sort_complex(model.eigenvalues()), expected, rtol=1e-10)


def test_outputs_are_the_handling_quantities(car):
    p = CARS[3]
    model = car.linear(**p)
    x = np.array([0.3 * p["m"], -0.05 * p["Iz"]])  # v = 0.3 m/s, r = -0.05 rad/s
    delta = 0.02
    y = dict(zip(model.outputs, model.C @ x + model.D[:, 0] * delta, strict=True))
    v, r, u = 0.3, -0.05, p["u"]
    alpha_f, alpha_r = delta - (v + p["a"] * r) / u, -(v - p["b"] * r) / u
    Fyf, Fyr = p["Cf"] * alpha_f, p["Cr"] * alpha_r
    assert y["r"] == pytest.approx(r)
    assert y["v"] == pytest.approx(v)
    assert y["beta"] == pytest.approx(v / u)
    assert y["alpha_f"] == pytest.approx(alpha_f)
    assert y["alpha_r"] == pytest.approx(alpha_r)
    assert y["Fy_f"] == pytest.approx(Fyf)
    assert y["Fy_r"] == pytest.approx(Fyr)
    assert y["a_y"] == pytest.approx((Fyf + Fyr) / p["m"])  # v' + u r = F/m
    assert y["Fx"] == pytest.approx(0.0)  # -m v r is second order


@pytest.mark.parametrize("p", CARS, ids=["understeer", "neutral", "oversteer", "small"])
def test_understeer_gradient_and_speeds_against_closed_forms(car, p):
    K = understeer_gradient(**p)
    L = p["a"] + p["b"]
    assert car.understeer_gradient(**p) == pytest.approx(K, rel=1e-9, abs=1e-15)
    assert car.understeer_gradient_deg_per_g(**p) == pytest.approx(
        math.degrees(K * 9.81), rel=1e-9, abs=1e-12)
    if K > 1e-12:
        assert car.characteristic_speed(**p) == pytest.approx(math.sqrt(L / K), rel=1e-9)
        assert car.critical_speed(**p) == math.inf
    elif K < -1e-12:
        assert car.characteristic_speed(**p) is None
        assert car.critical_speed(**p) == pytest.approx(math.sqrt(-L / K), rel=1e-9)
    else:  # neutral steer: K is exactly zero, not round-off
        assert car.understeer_gradient(**p) == 0.0
        assert car.characteristic_speed(**p) == math.inf
        assert car.critical_speed(**p) == math.inf


def test_understeer_gradient_does_not_depend_on_the_speed(car):
    values = [car.understeer_gradient(u=s) for s in (5.0, 20.0, 55.0)]
    np.testing.assert_allclose(values, values[0], rtol=1e-9)


def test_oversteering_car_is_unstable_just_above_its_critical_speed(car):
    p = CARS[2]
    v_crit = car.critical_speed(**p)
    below = car.linear(**{**p, "u": 0.98 * v_crit}).eigenvalues()
    above = car.linear(**{**p, "u": 1.02 * v_crit}).eigenvalues()
    assert np.all(below.real < 0)
    assert np.sum(above.real > 0) == 1  # one real pole crosses zero (divergence)
    # det A = 0 exactly at the critical speed (a zero pole): independent check
    An, _ = newton_matrices(**{**p, "u": v_crit})
    assert abs(np.linalg.det(np.array(An))) < 1e-9 * np.abs(An).max() ** 2


def test_understeering_car_yaw_gain_is_largest_at_the_characteristic_speed(car):
    v_char = car.characteristic_speed()
    gain = [car.steady_state_gains(u=s)["r"] for s in (0.9 * v_char, v_char, 1.1 * v_char)]
    assert gain[1] > gain[0] and gain[1] > gain[2]
    L = DEFAULTS["a"] + DEFAULTS["b"]
    assert gain[1] == pytest.approx(v_char / (2 * L), rel=1e-9)  # u/(L + K u^2) = u/(2L)


def test_steady_state_gains_against_closed_forms(car):
    p = CARS[3]
    m, a, b, Cr, u = p["m"], p["a"], p["b"], p["Cr"], p["u"]
    L, K = a + b, understeer_gradient(**p)
    g = car.steady_state_gains(**p)
    assert g["r"] == pytest.approx(u / (L + K * u**2), rel=1e-10)
    assert g["a_y"] == pytest.approx(u**2 / (L + K * u**2), rel=1e-10)
    assert g["beta"] == pytest.approx((b - m * a * u**2 / (Cr * L)) / (L + K * u**2), rel=1e-10)


def test_steering_left_turns_left(car):
    g = car.steady_state_gains()
    assert g["r"] > 0 and g["a_y"] > 0 and g["Fy_f"] > 0 and g["Fy_r"] > 0


def test_energy_balance_holds_and_the_tyres_dissipate(car):
    eq = car.equations()
    balance = eq.energy_balance()
    assert balance.holds
    m, Iz, u = S["m"], S["Iz"], S["u"]
    assert sp.simplify(balance.H - (S["p_v"] ** 2 / (2 * m) + S["p_r"] ** 2 / (2 * Iz)
                                    + m * u**2 / 2)) == 0
    v, r = S["p_v"] / m, S["p_r"] / Iz
    slip_f = u * S["delta"] - v - S["a"] * r  # u alpha_f
    slip_r = S["b"] * r - v  # u alpha_r
    assert sp.simplify(balance.dissipated_power["tyre_f"] - S["Cf"] / u * slip_f**2) == 0
    assert sp.simplify(balance.dissipated_power["tyre_r"] - S["Cr"] / u * slip_r**2) == 0
    # The speed source supplies u Fx = -m v r u; the gyrator itself neither adds nor removes.
    assert sp.simplify(balance.source_power["speed"] + m * v * r * u) == 0


def test_magic_model_linearises_to_the_linear_model(car, magic):
    p = CARS[3]
    np.testing.assert_allclose(magic.linear(**p).A, car.linear(**p).A, rtol=1e-12)
    np.testing.assert_allclose(magic.linear(**p).B, car.linear(**p).B, rtol=1e-12)
    np.testing.assert_allclose(magic.linear(**p).C, car.linear(**p).C, rtol=1e-12, atol=1e-15)


def test_magic_tyre_law_slope_peak_and_asymptote(magic):
    """The R law used in the graph, evaluated directly: slope Cf at zero, peak mu Fz."""
    law = magic.graph["tyre_f"].law
    f = sp.Symbol("f_tyre_f", real=True)
    p = {sp.Symbol(k, real=True): v for k, v in magic.defaults.items()}
    slope = sp.diff(law, f).subs(f, 0).subs(p)
    assert float(slope) * p[S["u"]] == pytest.approx(magic.defaults["Cf"], rel=1e-12)
    d = magic.defaults
    peak_load = d["mu"] * d["m"] * d["g"] * d["b"] / (d["a"] + d["b"])
    fn = sp.lambdify(f, law.subs(p))
    alphas = np.linspace(0, 1.0, 20001)
    forces = np.array([fn(d["u"] * x) for x in alphas])
    assert forces.max() == pytest.approx(peak_load, rel=1e-6)
    # E < 1: far out the force tends to D sin(C pi/2)
    far = fn(d["u"] * 1e6)
    assert far == pytest.approx(peak_load * math.sin(d["shape_f"] * math.pi / 2), rel=1e-4)
    # the package's MagicFormula of this axle is the same curve
    mf = magic.magic_formula("f")
    np.testing.assert_allclose(mf.force(alphas[::500]), forces[::500], rtol=1e-12, atol=1e-9)


def test_simulated_linear_tyre_model_equals_the_linear_model(car):
    """The graph's own nonlinear equations (with the MGY) against LinearModel.time_response."""
    t = np.linspace(0, 3, 301)
    delta = 0.01 * np.clip(t / 0.2, 0, 1)
    lin = car.linear().time_response(t, delta.reshape(-1, 1))
    sim = car.simulate((0, 3), lambda s: 0.01 * min(s / 0.2, 1.0), t_eval=t, max_step=0.01)
    np.testing.assert_allclose(sim["r"], lin["r"], atol=1e-6 * np.abs(lin["r"]).max())
    np.testing.assert_allclose(sim["a_y"], lin["a_y"], atol=1e-6 * np.abs(lin["a_y"]).max())


def test_magic_model_reduces_to_the_linear_one_for_small_steering(car, magic):
    t = np.linspace(0, 3, 151)

    def gap(amplitude):
        lin = car.linear().time_response(t, amplitude * np.clip(t / 0.2, 0, 1).reshape(-1, 1))
        sim = magic.simulate((0, 3), lambda s: amplitude * min(s / 0.2, 1.0), t_eval=t,
                             max_step=0.01)
        return np.abs(sim["r"] - lin["r"]).max() / np.abs(lin["r"]).max()

    small, large = gap(1e-4), gap(0.04)
    assert small < 1e-5
    assert large > 0.02  # large inputs saturate the tyres: the responses part
    assert large > 100 * small


def test_lateral_acceleration_output_is_v_dot_plus_u_r(magic):
    t = np.linspace(0, 2, 2001)
    res = magic.simulate((0, 2), lambda s: 0.05 * math.sin(math.pi * s), t_eval=t,
                         max_step=0.005)  # a smooth input: np.gradient is accurate
    v_dot = np.gradient(res["v"], t)
    expected = v_dot + magic.defaults["u"] * res["r"]
    np.testing.assert_allclose(res["a_y"][1:-1], expected[1:-1], atol=1e-4)


def test_saturation_limits_the_steady_lateral_acceleration(magic):
    d = magic.defaults
    res = magic.simulate((0, 6), lambda s: 0.08 * min(s / 0.3, 1.0), t_eval=[6.0],
                         max_step=0.02)
    assert res["a_y"][-1] < d["mu"] * d["g"]
    assert res["a_y"][-1] > 0.8 * d["mu"] * d["g"]


def test_parameter_errors_name_the_parameter():
    with pytest.raises(ParameterError, match="tyres"):
        single_track("brush")
    with pytest.raises(ParameterError, match="parameter m"):
        single_track(m=-1.0)
    with pytest.raises(ParameterError, match="curv_f"):
        single_track("magic", curv_f=1.5)
    with pytest.raises(ParameterError, match="unknown parameter 'mu'"):
        single_track(mu=0.5)
    with pytest.raises(ParameterError, match="tyres='magic'"):
        single_track().magic_formula("f")


def test_fresh_graph_is_valid_and_round_trips_when_linear():
    """A file makes every symbol of a source an input, so saving refuses the declared input
    delta (u is a parameter); saved without it and declared again, the equations are equal."""
    from bondgraph_teach.core.errors import FormatError
    from bondgraph_teach.core.graph import BondGraph

    g = single_track_graph()
    g.validate()
    with pytest.raises(FormatError, match=r"declares its inputs \(delta\)"):
        g.to_dict()
    g.input_names = None
    again = BondGraph.from_dict(g.to_dict())
    again.declare_inputs("delta")
    assert sorted(again.elements) == sorted(g.elements)
    found, expected = again.state_equations(), single_track_graph().state_equations()
    assert [s.name for s in found.inputs] == ["delta"]
    assert sp.simplify(found.rhs - expected.rhs) == sp.zeros(*expected.rhs.shape)


def test_force_driven_graph_is_the_three_degree_of_freedom_newton_model():
    """Se : F_x instead of Sf : u: p_u becomes a state; the steering is MTF : delta.

    m (u' - v r) = F_x - delta Fyf,  m (v' + u r) = Fyf + Fyr,  Iz r' = a Fyf - b Fyr.
    """
    eq = single_track_graph(drive="force").state_equations()
    assert [s.name for s in eq.states] == ["p_u", "p_v", "p_r"]
    assert [s.name for s in eq.inputs] == ["F_x"]
    assert eq.causality.derivative == []
    m, Iz, a, b, Cf, Cr, delta = (S[n] for n in "m Iz a b Cf Cr delta".split())
    p_u, F_x = sp.Symbol("p_u", real=True), sp.Symbol("F_x", real=True)
    u, v, r = p_u / m, S["p_v"] / m, S["p_r"] / Iz
    Fyf = Cf * (delta - (v + a * r) / u)
    Fyr = Cr * (b * r - v) / u
    expected = sp.Matrix([F_x - delta * Fyf + m * v * r, Fyf + Fyr - m * u * r,
                          a * Fyf - b * Fyr])
    assert sp.simplify(eq.rhs - expected) == sp.zeros(3, 1)
    assert eq.energy_balance().holds
    with pytest.raises(ParameterError, match="drive"):
        single_track_graph(drive="torque")


# simulate() evaluates the equations as plain ``math`` code where that agrees with NumPy
# at the start; these hold the fast path against the NumPy one it replaced.
def _numpy_only(compiled):
    import dataclasses

    return dataclasses.replace(compiled, scalar_rhs=None, scalar_jacobian=None,
                               scalar_outputs=None)


def test_simulate_with_math_code_equals_simulate_with_numpy_at_the_limit(magic):
    from bondgraph_teach.analysis.simulation import simulate

    compiled = magic.compiled()
    assert compiled.scalar_rhs is not None and compiled.scalar_jacobian is not None
    values = magic.parameters(u=20.0)
    params = {k: v for k, v in values.items() if k in compiled.parameter_names}
    t = np.linspace(0.0, 3.0, 121)

    def steer(s):
        return math.radians(6.0) * min(max((s - 0.3) / 0.1, 0.0), 1.0)

    fast = simulate(compiled, params, (0.0, 3.0), inputs={"delta": steer}, t_eval=t,
                    max_step=0.02)
    slow = simulate(_numpy_only(compiled), params, (0.0, 3.0), inputs={"delta": steer},
                    t_eval=t, max_step=0.02)
    assert np.abs(fast["a_y"]).max() > 0.6 * 9.81  # well into the tyres' saturation
    np.testing.assert_allclose(fast.x, slow.x, rtol=1e-9, atol=1e-9 * np.abs(slow.x).max())
    np.testing.assert_allclose(fast.y, slow.y, rtol=1e-9, atol=1e-9 * np.abs(slow.y).max())


def test_simulate_of_a_hardening_spring_is_the_numpy_path_and_a_domain_error_falls_back():
    from types import SimpleNamespace

    from bondgraph_teach.analysis.simulation import SimulationError, compile_equations, simulate

    p, q, m, k, k3 = sp.symbols("p q m k k_3", real=True)
    duffing = compile_equations(SimpleNamespace(  # the elements chapter's free motion
        states=[p, q], inputs=[], parameters=[m, k, k3],
        rhs=sp.Matrix([-k * q - k3 * q**3, p / m]), outputs={}))
    args = ({"m": 300.0, "k": 16000.0, "k_3": 3.0e6}, (0.0, 2.5))
    t = np.linspace(0.0, 2.5, 500)
    fast = simulate(duffing, *args, x0={"q": 0.125}, t_eval=t)
    slow = simulate(_numpy_only(duffing), *args, x0={"q": 0.125}, t_eval=t)
    np.testing.assert_allclose(fast["q"], slow["q"], rtol=0, atol=1e-10)
    # energy m v^2/2 + k q^2/2 + k3 q^4/4 is kept (undamped) to the tolerance
    energy = fast["p"] ** 2 / 600.0 + 8000.0 * fast["q"] ** 2 + 0.75e6 * fast["q"] ** 4
    assert np.ptp(energy) < 1e-6 * energy[0]
    # sqrt of a negative state: math raises, NumPy gives NaN, and simulate says where
    root = compile_equations(SimpleNamespace(states=[q], inputs=[], parameters=[],
                                             rhs=sp.Matrix([-sp.sqrt(q)]), outputs={}))
    with pytest.raises(SimulationError, match="non-finite"):
        simulate(root, {}, (0.0, 5.0), x0={"q": 1.0})
