"""simulate() on small stand-in equation objects, against independent references.

References: LinearModel's exact discretisation (for a linear system), the closed-form period of
a purely cubic oscillator, energy conservation, a DOP853 solve written out here, and closed
forms of forced first-order systems.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import pytest
import scipy.integrate as si
import sympy as sp
from scipy.special import gamma

import bondgraph_teach.analysis
from bondgraph_teach.analysis.linear import LinearModel
from bondgraph_teach.analysis.simulation import SimulationError, compile_equations, simulate
from bondgraph_teach.core.errors import (
    BondGraphError,
    DerivationError,
    ExpressionError,
    ParameterError,
)


@dataclass
class StandIn:
    """The attributes simulate() reads from the package's StateEquations."""

    states: list
    inputs: list
    parameters: list
    rhs: sp.Matrix
    outputs: dict = field(default_factory=dict)
    input_rates: list = field(default_factory=list)


def real(names: str):
    return sp.symbols(names, real=True)


p, q, F, m, k, c, k3 = real("p_mass q_spring F m k c k3")
MSD = StandIn(
    states=[p, q],
    inputs=[F],
    parameters=[c, k, m],
    rhs=sp.Matrix([F - k * q - c * p / m, p / m]),
    outputs={"v_mass": p / m, "spring_force": k * q},
)
MSD_VALUES = {"m": 2.0, "k": 800.0, "c": 8.0}


# ---- linear system against the exact discretisation ---------------------------------------


def test_linear_system_matches_linear_model_time_response():
    mv, kv, cv = MSD_VALUES["m"], MSD_VALUES["k"], MSD_VALUES["c"]
    model = LinearModel([[-cv / mv, -kv], [1 / mv, 0.0]], [[1.0], [0.0]],
                        states=("p_mass", "q_spring"))
    t = np.linspace(0.0, 4.0, 20001)  # dt = 2e-4: first-order-hold error ~ (2 dt)^2 / 12

    def force(tk):
        return 2.0 + 0.5 * tk + np.sin(2.0 * tk)

    x0 = {"p_mass": 0.4, "q_spring": -0.01}
    res = simulate(MSD, MSD_VALUES, (0.0, 4.0), inputs={"F": force}, x0=x0, t_eval=t,
                   rtol=1e-11, atol=1e-13)
    ref = model.time_response(t, force(t), x0=[0.4, -0.01])
    for name in ("p_mass", "q_spring"):
        scale = np.abs(ref[name]).max()
        np.testing.assert_allclose(res[name] / scale, ref[name] / scale, rtol=0, atol=1e-7)
    np.testing.assert_allclose(res["v_mass"], res["p_mass"] / mv, rtol=1e-14)
    np.testing.assert_allclose(res["spring_force"], kv * res["q_spring"], rtol=1e-14)
    np.testing.assert_allclose(res["F"], force(t), rtol=1e-14)
    assert res.success and res.x.shape == (t.size, 2) and res.y.shape == (t.size, 2)


# ---- nonlinear spring ----------------------------------------------------------------------


CUBIC = StandIn(
    states=[p, q],
    inputs=[],
    parameters=[k3, m],
    rhs=sp.Matrix([-k3 * q**3, p / m]),
    outputs={"energy": p**2 / (2 * m) + k3 * q**4 / 4},
)


def test_cubic_spring_period_against_the_closed_form():
    """m q'' = -k3 q^3 from q(0) = A at rest.

    Energy: m q'^2 / 2 + k3 q^4 / 4 = k3 A^4 / 4, so T = 4 sqrt(2 m / k3) / A * I with
    I = integral_0^1 du / sqrt(1 - u^4) = Gamma(1/4)^2 / (4 sqrt(2 pi)).
    """
    mv, k3v, amplitude = 1.5, 4.0e4, 0.05
    period = 4 * np.sqrt(2 * mv / k3v) / amplitude * gamma(0.25) ** 2 / (4 * np.sqrt(2 * np.pi))
    res = simulate(CUBIC, {"m": mv, "k3": k3v}, (0.0, period), x0={"q_spring": amplitude},
                   t_eval=[0.0, period / 2, period], rtol=1e-11, atol=1e-14)
    p_max = np.sqrt(2 * mv * k3v * amplitude**4 / 4)
    assert res["q_spring"][1] == pytest.approx(-amplitude, rel=1e-7)  # half a period
    assert res["q_spring"][2] == pytest.approx(amplitude, rel=1e-7)
    assert abs(res["p_mass"][2]) < 1e-6 * p_max
    energy = res["energy"]
    np.testing.assert_allclose(energy, k3v * amplitude**4 / 4, rtol=1e-8)


def test_forced_damped_duffing_against_a_direct_dop853_solve():
    duffing = StandIn(
        states=[p, q],
        inputs=[F],
        parameters=[c, k, k3, m],
        rhs=sp.Matrix([F - k * q - k3 * q**3 - c * p / m, p / m]),
    )
    values = {"m": 1.0, "k": 100.0, "k3": 2.0e5, "c": 0.8}
    t = np.linspace(0.0, 2.0, 201)

    def force(tk):
        return 30.0 * np.sin(9.0 * tk)

    def rhs(tk, x):  # the same physics written out by hand
        pv, qv = x
        return [force(tk) - 100.0 * qv - 2.0e5 * qv**3 - 0.8 * pv, pv]

    ref = si.solve_ivp(rhs, (0, 2), [0.0, 0.0], method="DOP853", t_eval=t, rtol=1e-13,
                       atol=1e-15)
    for method in ("LSODA", "DOP853"):
        res = simulate(duffing, values, (0, 2), inputs={"F": force}, t_eval=t, method=method,
                       rtol=1e-10, atol=1e-13)
        for i in range(2):
            scale = np.abs(ref.y[i]).max()
            np.testing.assert_allclose(res.x[:, i] / scale, ref.y[i] / scale, atol=1e-6)


# ---- stiff quarter car ---------------------------------------------------------------------


def quarter_car_standin():
    ps, pu, qs, qt, vr = real("p_s p_u q_s q_t v_r")
    ms, mu, ks, cs, kt = real("m_s m_u k_s c_s k_t")
    rel = pu / mu - ps / ms  # suspension compression rate
    return StandIn(
        states=[ps, pu, qs, qt],
        inputs=[vr],
        parameters=[cs, kt, ks, ms, mu],
        rhs=sp.Matrix([ks * qs + cs * rel, -ks * qs - cs * rel + kt * qt, rel, vr - pu / mu]),
        outputs={"v_body": ps / ms, "tyre_force": kt * qt},
    )


def test_stiff_quarter_car_completes_and_matches_the_linear_model():
    values = {"m_s": 300.0, "m_u": 40.0, "k_s": 2e4, "c_s": 1500.0, "k_t": 2e6}
    height, duration = 0.02, 0.1  # a half-cosine bump, 2 cm over 0.1 s

    def road_velocity(tk):
        inside = (tk >= 0) & (tk <= duration)
        return np.where(inside, height * np.pi / duration * np.sin(2 * np.pi * tk / duration),
                        0.0)

    t = np.linspace(0.0, 1.5, 15001)
    res = simulate(quarter_car_standin(), values, (0.0, 1.5), inputs={"v_r": road_velocity},
                   t_eval=t, max_step=0.01)
    assert res.success
    ms, mu, ks, cs, kt = (values[n] for n in ("m_s", "m_u", "k_s", "c_s", "k_t"))
    A = [[-cs / ms, cs / mu, ks, 0], [cs / ms, -cs / mu, -ks, kt], [-1 / ms, 1 / mu, 0, 0],
         [0, -1 / mu, 0, 0]]
    ref = LinearModel(A, [[0], [0], [0], [1]]).time_response(t, road_velocity(t))
    for i in range(4):
        scale = np.abs(ref.x[:, i]).max()
        np.testing.assert_allclose(res.x[:, i] / scale, ref.x[:, i] / scale, atol=2e-5)
    np.testing.assert_allclose(res["tyre_force"], kt * res["q_t"], rtol=1e-14)


# ---- time, input rates, compiled equations -------------------------------------------------


def test_explicit_time_symbol_and_a_plain_t_are_the_same_time():
    x, a = real("x a")
    for time in (sp.Symbol("t", real=True), sp.Symbol("t")):
        forced = StandIn([x], [], [a], sp.Matrix([-a * x + sp.sin(time)]))
        t = np.linspace(0, 3, 7)
        res = simulate(forced, {a: 1.0}, (0, 3), t_eval=t)
        # x' = -x + sin t, x(0) = 0: x = (sin t - cos t) / 2 + exp(-t) / 2
        np.testing.assert_allclose(res["x"], (np.sin(t) - np.cos(t) + np.exp(-t)) / 2,
                                   atol=1e-8)


def test_input_rate_given_or_differentiated_numerically():
    x, vr, dvr = real("x v_r dv_r")
    eq = StandIn([x], [vr], [], sp.Matrix([-x + dvr]), input_rates=[dvr])
    t = np.linspace(0, 3, 7)
    expected = (np.cos(t) + np.sin(t) - np.exp(-t)) / 2  # x' = -x + cos t, x(0) = 0
    given = simulate(eq, {}, (0, 3), inputs={"v_r": np.sin, "dv_r": np.cos}, t_eval=t)
    derived = simulate(eq, {}, (0, 3), inputs={"v_r": np.sin}, t_eval=t)
    np.testing.assert_allclose(given["x"], expected, atol=1e-8)
    np.testing.assert_allclose(derived["x"], expected, atol=1e-6)


def test_compiled_equations_are_reused_and_use_the_jacobian():
    compiled = compile_equations(MSD)
    assert compiled.states == ("p_mass", "q_spring")
    assert compiled.parameter_names == ("c", "k", "m")
    r1 = simulate(compiled, MSD_VALUES, (0, 1), inputs={"F": 1.0}, method="Radau")
    r2 = simulate(compiled, {**MSD_VALUES, "k": 200.0}, (0, 1), inputs={"F": 1.0})
    assert r1.njev > 0  # Radau was given the symbolic Jacobian
    assert r1["q_spring"][-1] != pytest.approx(r2["q_spring"][-1])
    # static deflection F / k after the transient (zeta = 0.1, long enough to settle)
    settled = simulate(compiled, MSD_VALUES, (0, 20), inputs={"F": 1.0}, t_eval=[20.0])
    assert settled["q_spring"][0] == pytest.approx(1 / 800.0, rel=1e-6)
    assert "LSODA" in repr(settled)


# ---- errors --------------------------------------------------------------------------------


def test_missing_and_unknown_parameters_are_named():
    with pytest.raises(ParameterError, match=r"missing value for parameter\(s\) k"):
        simulate(MSD, {"m": 1.0, "c": 1.0}, (0, 1), inputs={"F": 0.0})
    with pytest.raises(ParameterError, match="kk"):
        simulate(MSD, {**MSD_VALUES, "kk": 1.0}, (0, 1), inputs={"F": 0.0})
    with pytest.raises(ParameterError, match=r"F \(an input, give it in inputs=\)"):
        simulate(MSD, {**MSD_VALUES, "F": 1.0}, (0, 1))
    with pytest.raises(ParameterError, match="parameter m must be finite"):
        simulate(MSD, {**MSD_VALUES, "m": np.nan}, (0, 1), inputs={"F": 0.0})


def test_missing_inputs_unknown_states_and_bad_options():
    with pytest.raises(ParameterError, match=r"missing input\(s\) F"):
        simulate(MSD, MSD_VALUES, (0, 1))
    with pytest.raises(ParameterError, match="q_body"):
        simulate(MSD, MSD_VALUES, (0, 1), inputs={"F": 0.0}, x0={"q_body": 1.0})
    with pytest.raises(ParameterError, match="method"):
        simulate(MSD, MSD_VALUES, (0, 1), inputs={"F": 0.0}, method="Euler")
    with pytest.raises(ParameterError, match="t_span"):
        simulate(MSD, MSD_VALUES, (1, 0), inputs={"F": 0.0})
    res = simulate(MSD, MSD_VALUES, (0, 1), inputs={"F": 0.0})
    with pytest.raises(ParameterError, match="v_body"):
        res["v_body"]


def test_solver_failure_raises_simulation_error_with_the_time_reached():
    x = sp.Symbol("x", real=True)
    blow_up = StandIn([x], [], [], sp.Matrix([x**2]))  # x = 1 / (1 - t): infinite at t = 1
    with pytest.raises(SimulationError) as info:
        simulate(blow_up, {}, (0, 2), x0=[1.0])
    assert isinstance(info.value, DerivationError) and isinstance(info.value, BondGraphError)
    assert "t = " in str(info.value)
    assert 0.9 < info.value.t_reached <= 1.0 + 1e-6


def test_non_finite_rates_at_the_start_are_reported_by_state():
    x, a = real("x a")
    eq = StandIn([x], [], [a], sp.Matrix([-a * sp.log(x)]))
    with pytest.raises(SimulationError, match="rates of x are not finite"):
        simulate(eq, {"a": 1.0}, (0, 1), x0=[0.0])


def test_the_package_attribute_simulate_is_callable():
    import bondgraph_teach as bgt

    res = bgt.simulate(MSD, MSD_VALUES, (0, 0.1), inputs={"F": 1.0}, t_eval=[0.1])
    assert res["q_spring"][0] > 0
    assert bgt.analysis.TimeResponse is type(res)


def test_simulation_and_linear_time_responses_are_one_class():
    linear = LinearModel([[-1.0]], [[1.0]], states=["x"]).time_response([0.0, 1.0])
    simulated = simulate(MSD, MSD_VALUES, (0, 0.1), inputs={"F": 1.0}, t_eval=[0.1])
    assert type(linear) is type(simulated)
    assert simulated.method == "LSODA" and simulated.nfev > 0 and linear.method == ""
    assert "LSODA" in repr(simulated) and "LSODA" not in repr(linear)
    assert not hasattr(bondgraph_teach.analysis, "SimulationResult")


# ---- outputs given as text go through the package's one reader ---------------------------


def test_string_outputs_are_read_with_the_equations_own_symbols():
    eq = StandIn(MSD.states, MSD.inputs, MSD.parameters, MSD.rhs,
                 outputs={"v": "p_mass/m", "twice": 2, "energy": p**2 / (2 * m)})
    res = simulate(eq, MSD_VALUES, (0, 0.5), inputs={"F": 1.0}, t_eval=[0.5])
    v = res["p_mass"][0] / MSD_VALUES["m"]
    assert res["v"][0] == pytest.approx(v, rel=1e-12)
    assert res["twice"][0] == 2.0
    assert res["energy"][0] == pytest.approx(res["p_mass"][0] ** 2 / (2 * MSD_VALUES["m"]))


@pytest.mark.parametrize("text", ["__import__('os').system('true')", "p_mass.subs(m, 1)",
                                  "(lambda: 1)()", "10**10**8"])
def test_hostile_output_strings_are_refused_naming_the_output(text, tmp_path):
    eq = StandIn(MSD.states, MSD.inputs, MSD.parameters, MSD.rhs, outputs={"bad": text})
    with pytest.raises(ExpressionError, match="output bad"):
        compile_equations(eq)


@pytest.mark.parametrize("value", [True, None, [1.0], float("nan")])
def test_outputs_that_are_not_expressions_are_refused(value):
    eq = StandIn(MSD.states, MSD.inputs, MSD.parameters, MSD.rhs, outputs={"odd": value})
    with pytest.raises(ParameterError, match="output odd"):
        compile_equations(eq)


@pytest.mark.parametrize("bad", [True, "1.0", float("inf"), 1j])
def test_parameters_inputs_and_spans_refuse_non_numbers(bad):
    with pytest.raises(ParameterError, match="parameter m"):
        simulate(MSD, {**MSD_VALUES, "m": bad}, (0, 1), inputs={"F": 0.0})
    with pytest.raises(ParameterError, match="input F"):
        simulate(MSD, MSD_VALUES, (0, 1), inputs={"F": bad})
    with pytest.raises(ParameterError, match="t_span"):
        simulate(MSD, MSD_VALUES, (0, bad), inputs={"F": 0.0})
    with pytest.raises(ParameterError, match="x0"):
        simulate(MSD, MSD_VALUES, (0, 1), inputs={"F": 0.0}, x0={"q_spring": bad})
