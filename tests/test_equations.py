"""State equations against derivations by hand (Newton, Kirchhoff).

Each expected right-hand side is written from the physics, in the states the package uses
(momentum ``p = m v`` of an I, displacement or charge ``q`` of a C); A and B are then its
Jacobians, so a wrong sign or a wrong factor anywhere shows.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import bondgraph_teach as bgt
from bondgraph_teach import examples as ex
from bondgraph_teach.core.elements import symbol
from bondgraph_teach.equations import state_equations


def syms(names: str):
    return [symbol(n) for n in names.split()]


def is_zero(M) -> bool:
    """Every entry is zero (rational functions: ``cancel`` decides exactly)."""
    return all(sp.cancel(x) == 0 for x in sp.Matrix(M))


def check_against_hand(eq, expected: dict[str, sp.Expr]) -> None:
    """rhs, A and B of ``eq`` against a hand derivation {state name: d(state)/dt}."""
    names = [s.name for s in eq.states]
    assert sorted(names) == sorted(expected), f"states {names}"
    f = sp.Matrix([expected[n] for n in names])
    assert is_zero(eq.rhs - f)
    assert is_zero(eq.A - f.jacobian(eq.states))
    assert is_zero(eq.B - f.jacobian(eq.inputs))
    # a linear model: no constant term
    assert is_zero(f.xreplace({s: 0 for s in eq.states + eq.inputs}))


def characteristic_polynomial(A: sp.Matrix, s: sp.Symbol) -> sp.Expr:
    return sp.factor(sp.cancel((s * sp.eye(A.rows) - A).det()))


def transfer_function(eq, s: sp.Symbol) -> sp.Matrix:
    n = len(eq.states)
    return (eq.C * (s * sp.eye(n) - eq.A).inv() * eq.B + eq.D).applyfunc(sp.cancel)


# -- eight graphs, all storage integral --------------------------------------------------------
def test_series_rlc():
    # Kirchhoff's voltage law round the loop: V = R i + L di/dt + q/Cap, with i = dq/dt.
    # States: the flux linkage p = L i of the inductor and the charge q of the capacitor.
    V, R, L, Cap, p, q = syms("V R L Cap p_inductor q_capacitor")
    i = p / L
    check_against_hand(state_equations(ex.series_rlc()), {
        "p_inductor": V - R * i - q / Cap,
        "q_capacitor": i,
    })


def test_parallel_rlc():
    # Kirchhoff's current law at the node: I_s = v/R + i_L + Cap dv/dt; L di_L/dt = v.
    I_s, R, L, Cap, p, q = syms("I_s R L Cap p_inductor q_capacitor")
    v, i_L = q / Cap, p / L
    check_against_hand(state_equations(ex.parallel_rlc()), {
        "q_capacitor": I_s - v / R - i_L,
        "p_inductor": v,
    })


def test_mass_spring_damper():
    # Newton: m x'' = F - c x' - k x.
    F, m, k, c, p, x = syms("F m k c p_mass q_spring")
    check_against_hand(state_equations(ex.mass_spring_damper()), {
        "p_mass": F - c * p / m - k * x,
        "q_spring": p / m,
    })


def test_quarter_car_1dof_with_a_road_velocity():
    # Newton for the body: m_s x'' = (x_r - x)/c_s + b_s (v_r - x'), c_s the compliance;
    # the spring's displacement q_s = x_r - x grows with v_r - x'.
    v_r, c_s, b_s, m_s, q, p = syms("v_r c_s b_s m_s q_s p_m")
    v = p / m_s
    check_against_hand(state_equations(ex.quarter_car_1dof()), {
        "q_s": v_r - v,
        "p_m": q / c_s + b_s * (v_r - v),
    })


def test_quarter_car_2dof_with_a_road_velocity():
    # Wheel: m_u x_u'' = k_t (x_r - x_u) - k_s (x_u - x_s) - c_s (x_u' - x_s');
    # body:  m_s x_s'' = k_s (x_u - x_s) + c_s (x_u' - x_s').
    # Tyre deflection q_t = x_r - x_u, suspension deflection q_s = x_u - x_s.
    v_r, k_t, k_s, c_s, m_u, m_s = syms("v_r k_t k_s c_s m_u m_s")
    q_t, p_u, q_s, p_s = syms("q_tyre p_wheel q_spring p_body")
    v_u, v_s = p_u / m_u, p_s / m_s
    suspension_force = k_s * q_s + c_s * (v_u - v_s)
    check_against_hand(state_equations(ex.quarter_car_2dof()), {
        "q_tyre": v_r - v_u,
        "p_wheel": k_t * q_t - suspension_force,
        "q_spring": v_u - v_s,
        "p_body": suspension_force,
    })


def test_dc_motor_driving_an_inertia_through_a_gear():
    # Armature: L_a di/dt = V - R_a i - K w_m; motor torque K i; shaft friction b_m w_m;
    # gear: w_L = n w_m, torque at the load = (K i - b_m w_m)/n;
    # load: J_L dw_L/dt = (K i - b_m w_m)/n - b_L w_L.
    V, R_a, L_a, K, b_m, n, J_L, b_L = syms("V R_a L_a K b_m n J_L b_L")
    lam, p_L = syms("p_armature_L p_load")
    i, w_L = lam / L_a, p_L / J_L
    w_m = w_L / n
    check_against_hand(state_equations(ex.dc_motor_gear()), {
        "p_armature_L": V - R_a * i - K * w_m,
        "p_load": (K * i - b_m * w_m) / n - b_L * w_L,
    })


def test_two_hydraulic_tanks():
    # Volumes V_1, V_2; pressures P_i = V_i / C_i; pipe flow (P_1 - P_2)/R_1, drain P_2/R_2.
    Q_in, C_1, C_2, R_1, R_2, V_1, V_2 = syms("Q_in C_1 C_2 R_1 R_2 V_1 V_2")
    P_1, P_2 = V_1 / C_1, V_2 / C_2
    pipe = (P_1 - P_2) / R_1
    check_against_hand(state_equations(ex.two_tanks()), {
        "V_1": Q_in - pipe,
        "V_2": pipe - P_2 / R_2,
    })


def test_two_mass_chain_on_a_moving_base():
    # m1 x1'' = k1 (x0 - x1) + c1 (v0 - v1) - k2 (x1 - x2) - c2 (v1 - v2)
    # m2 x2'' = k2 (x1 - x2) + c2 (v1 - v2); q_i the stretch of spring i.
    v_0, k_1, k_2, c_1, c_2, m_1, m_2 = syms("v_0 k_1 k_2 c_1 c_2 m_1 m_2")
    q_1, q_2, p_1, p_2 = syms("q_1 q_2 p_1 p_2")
    v_1, v_2 = p_1 / m_1, p_2 / m_2
    lower = k_1 * q_1 + c_1 * (v_0 - v_1)
    upper = k_2 * q_2 + c_2 * (v_1 - v_2)
    check_against_hand(state_equations(ex.msd_chain(2)), {
        "q_1": v_0 - v_1, "p_1": lower - upper, "q_2": v_1 - v_2, "p_2": upper,
    })


def test_longer_chain_matches_the_band_structure():
    n = 5
    eq = state_equations(ex.msd_chain(n))
    A = eq.A
    assert A.shape == (2 * n, 2 * n) and eq.B.shape == (2 * n, 1)
    # v_0 moves the base end of spring 1 and damper 1 only
    assert list(eq.B[:2]) == [1, symbol("c_1")] and all(b == 0 for b in eq.B[2:])
    k, m = symbol(f"k_{n}"), symbol(f"m_{n}")
    i_p, i_q = eq.states.index(symbol(f"p_{n}")), eq.states.index(symbol(f"q_{n}"))
    assert A[i_p, i_q] == k and A[i_q, i_p] == -1 / m


# -- derivative causality: characteristic polynomial against the combined inertia ------------
s = sp.Symbol("s")


def test_rigidly_joined_masses_act_as_one_mass():
    # Implicit equations: m1 v' = F - f_12 - c v - k x, m2 v' = f_12 (same v):
    # (m1 + m2) x'' + c x' + k x = F.
    F, m1, m2, k, c = syms("F m1 m2 k c")
    eq = state_equations(ex.rigid_masses(), outputs={"v1": ("flow", "mass1"),
                                                       "v2": ("flow", "mass2")})
    assert [x.name for x in eq.states] == ["p_mass1", "q_spring"]
    M = m1 + m2
    assert sp.cancel(characteristic_polynomial(eq.A, s) - (s**2 + c / M * s + k / M)) == 0
    G = transfer_function(eq, s)
    expected = s / (M * s**2 + c * s + k)
    assert sp.cancel(G[0] - expected) == 0 and sp.simplify(G[1] - expected) == 0


def test_lever_between_two_inertias():
    # v2 = n v1 and F1 = n F2: (m1 + n**2 m2) x1'' + n**2 k x1 = F.
    F, m1, m2, k, n = syms("F m1 m2 k n")
    eq = state_equations(ex.lever(), outputs={"v1": ("flow", "mass1"), "v2": ("flow", "mass2")})
    M = m1 + n**2 * m2
    assert sp.cancel(characteristic_polynomial(eq.A, s) - (s**2 + n**2 * k / M)) == 0
    G = transfer_function(eq, s)
    assert sp.cancel(G[0] - s / (M * s**2 + n**2 * k)) == 0
    assert sp.cancel(G[1] - n * G[0]) == 0


def test_gear_train_of_three_inertias():
    # w2 = n1 w1, w3 = n2 w2: J_eq w1' + b_eq w1 = T with
    # J_eq = J1 + n1**2 J2 + n1**2 n2**2 J3 and b_eq = n1**2 n2**2 b.
    T, J1, J2, J3, n1, n2, b = syms("T J1 J2 J3 n1 n2 b")
    eq = state_equations(ex.gear_train(), outputs={"w1": ("flow", "inertia1"),
                                                    "w3": ("flow", "inertia3")})
    J_eq = J1 + n1**2 * J2 + n1**2 * n2**2 * J3
    b_eq = n1**2 * n2**2 * b
    assert sp.cancel(characteristic_polynomial(eq.A, s) - (s + b_eq / J_eq)) == 0
    G = transfer_function(eq, s)
    assert sp.cancel(G[0] - 1 / (J_eq * s + b_eq)) == 0
    assert sp.cancel(G[1] - n1 * n2 * G[0]) == 0


def test_capacitor_across_a_voltage_source_has_no_state():
    # q = Cap V: the source delivers Cap dV/dt + V/R.
    V, Cap, R = syms("V Cap R")
    eq = state_equations(ex.capacitor_on_source(), outputs={"i": ("flow", "source")})
    assert eq.states == [] and eq.rhs.shape[0] == 0
    dV = symbol("dV")
    assert eq.input_rates == [dV]
    assert sp.cancel(eq.outputs["i"] - (Cap * dV + V / R)) == 0


# -- algebraic loops --------------------------------------------------------------------------
def test_resistor_ladder_with_a_capacitor_matches_thevenin():
    # Seen from the capacitor: V_th = V R2/(R1 + R2), R_th = R3 + R1 R2/(R1 + R2);
    # Cap dv/dt = (V_th - v)/R_th.
    V, R1, R2, R3, Cap, q = syms("V R1 R2 R3 Cap q_cap")
    V_th = V * R2 / (R1 + R2)
    R_th = R3 + R1 * R2 / (R1 + R2)
    eq = state_equations(ex.resistor_ladder(capacitor=True))
    assert eq.causality.arbitrary == ["R1"]
    check_against_hand(eq, {"q_cap": (V_th - q / Cap) / R_th})


def test_resistor_ladder_output_current():
    V, R1, R2, R3 = syms("V R1 R2 R3")
    eq = state_equations(ex.resistor_ladder(), outputs={"i3": ("flow", "R3"),
                                                         "i1": ("flow", "R1")})
    i3 = V * R2 / (R1 * R2 + R1 * R3 + R2 * R3)
    i1 = V / (R1 + R2 * R3 / (R2 + R3))
    assert is_zero(eq.D - sp.Matrix([[i3 / V], [i1 / V]]))
    assert eq.C.shape == (2, 0)


def test_nonlinear_algebraic_loop_names_the_resistors():
    g = bgt.BondGraph("cubic ladder")
    g.add("Se", "V", id="V")
    g.add("1", id="J1")
    g.add("R", "R1", id="R1", law="R1*f_R1 + r3*f_R1**3")
    g.add("0", id="J2")
    g.add("R", "R2", id="R2")
    g.chain("V", "J1", "R1")
    g.chain("J1", "J2", "R2")
    with pytest.raises(bgt.DerivationError, match="R1") as info:
        state_equations(g)
    assert "small storage element" in str(info.value)


# -- outputs -------------------------------------------------------------------------------
def test_outputs_velocity_spring_force_and_tyre_deflection_rate():
    v_r, k_s, m_u, m_s = syms("v_r k_s m_u m_s")
    eq = state_equations(ex.quarter_car_2dof(), outputs={
        "v_body": ("flow", "body"), "F_spring": ("effort", "spring"),
        "tyre_rate": ("rate", "tyre"), "q_tyre": ("state", "tyre"),
    })
    names = [x.name for x in eq.states]
    assert names == ["q_tyre", "p_wheel", "q_spring", "p_body"]
    expected_C = sp.Matrix([
        [0, 0, 0, 1 / m_s],
        [0, 0, k_s, 0],
        [0, -1 / m_u, 0, 0],
        [1, 0, 0, 0],
    ])
    assert is_zero(eq.C - expected_C)
    assert eq.D == sp.Matrix([[0], [0], [1], [0]])
    assert eq.output_names == ["v_body", "F_spring", "tyre_rate", "q_tyre"]
    assert eq.outputs["tyre_rate"] == eq.rhs[0]
    del v_r


def test_outputs_by_bond_and_by_expression():
    eq = state_equations(ex.mass_spring_damper(), outputs={
        "v_spring": ("flow", "b3"), "stretch_rate": "f_3", "momentum": "p_mass",
        "kinetic": "p_mass**2/(2*m)",
    })
    p, m = syms("p_mass m")
    assert eq.outputs["v_spring"] == p / m
    assert sp.cancel(eq.outputs["stretch_rate"] - p / m) == 0
    assert eq.outputs["momentum"] == p
    assert eq.outputs["kinetic"] == p**2 / (2 * m)


def test_a_power_output_is_an_expression_but_not_a_linear_output():
    eq = state_equations(ex.quarter_car_2dof(), outputs={"P_damper": ("power", "damper")})
    c_s, m_u, m_s, p_u, p_s = syms("c_s m_u m_s p_wheel p_body")
    assert sp.cancel(eq.outputs["P_damper"] - c_s * (p_u / m_u - p_s / m_s)**2) == 0
    with pytest.raises(bgt.NonlinearModelError, match="output P_damper is not linear"):
        _ = eq.C
    assert eq.A.shape == (4, 4)  # the state matrices are still there


@pytest.mark.parametrize("spec, message", [
    (("flow", "nowhere"), "output bad: no bond or element 'nowhere'"),
    (("speed", "mass"), "output bad: kind must be effort, flow, power, state or rate"),
    (("state", "damper"), "output bad: damper has no state in integral causality"),
    (("flow", "b9", "x"), r"output bad: give \(kind, id\) or an expression"),
    ("p_mass*zeta", "output bad: unknown symbol"),
])
def test_output_errors_name_the_output(spec, message):
    with pytest.raises(bgt.ParameterError, match=message):
        state_equations(ex.mass_spring_damper(), outputs={"bad": spec})


# -- nonlinear models ---------------------------------------------------------------------------
def cubic_spring_graph() -> bgt.BondGraph:
    g = ex.mass_spring_damper()
    g.elements.pop("spring")
    g.bonds.pop("b3")
    g["J"].bonds.remove("b3")
    g.add("C", "1/k", id="spring", law="k*q_spring + k3*q_spring**3")
    g.connect("J", "spring", "b3")
    return g


def test_linearisation_of_a_cubic_spring():
    # m x'' = F - c x' - (k x + k3 x**3); at x0 the stiffness is k + 3 k3 x0**2.
    F, m, k, k3, c, p, x = syms("F m k k3 c p_mass q_spring")
    eq = state_equations(cubic_spring_graph())
    assert not eq.is_linear
    assert sp.expand(eq.rhs[0] - (F - c * p / m - k * x - k3 * x**3)) == 0
    x0 = sp.Rational(1, 10)
    A, B = eq.linearize({"q_spring": x0}, {"F": 2})
    assert is_zero(A - sp.Matrix([[-c / m, -(k + 3 * k3 * x0**2)], [1 / m, 0]]))
    assert B == sp.Matrix([[1], [0]])
    with pytest.raises(bgt.NonlinearModelError, match="linearize"):
        _ = eq.A
    with pytest.raises(bgt.ParameterError, match="'speed' is neither a state nor an input"):
        eq.linearize({"speed": 1})


def test_modulated_transformer_with_a_state_dependent_modulus():
    # A damper b seen through a lever whose ratio r0 + a x changes with the position x:
    # m x'' = F - k x - b (r0 + a x)**2 x'.
    F, m, k, b, r0, a, p, x = syms("F m k b r0 a p_mass q_x")
    eq = state_equations(ex.modulated_lever())
    assert not eq.is_linear
    assert sp.expand(eq.rhs[0] - (F - k * x - b * (r0 + a * x)**2 * p / m)) == 0
    with pytest.raises(bgt.NonlinearModelError, match="linearize"):
        _ = eq.A
    p0, x0 = 2, 3
    A, _ = eq.linearize({"p_mass": p0, "q_x": x0})
    assert sp.cancel(A[0, 1] - (-k - 2 * a * b * (r0 + a * x0) * p0 / m)) == 0
    assert sp.cancel(A[0, 0] + b * (r0 + a * x0)**2 / m) == 0


def test_modulated_gyrator_with_a_state_dependent_modulus():
    # A motor whose constant K0 + K1 x changes with the position x of what it drives:
    # L i' = V - (K0 + K1 x) v, m v' = (K0 + K1 x) i - k x.
    V, L, m, k, K0, K1, lam, p, x = syms("V L m k K0 K1 p_coil p_mass q_x")
    g = bgt.BondGraph("MGY")
    g.add("Se", "V", id="supply")
    g.add("1", id="E")
    g.add("I", "L", id="coil")
    g.add("MGY", "K0 + K1*q_x", id="motor")
    g.add("1", id="M")
    g.add("I", "m", id="mass")
    g.add("C", "1/k", id="spring", state="q_x")
    g.chain("supply", "E", "coil")
    g.chain("E", "motor", "M", "mass")
    g.connect("M", "spring")
    eq = state_equations(g)
    K = K0 + K1 * x
    expected = {"p_coil": V - K * p / m, "p_mass": K * lam / L - k * x, "q_x": p / m}
    for state, rate in zip(eq.states, eq.rhs, strict=True):
        assert sp.expand(rate - expected[state.name]) == 0
    with pytest.raises(bgt.NonlinearModelError, match="linearize"):
        _ = eq.B


# -- numbers and readings of the derivation ----------------------------------------------------
def test_linear_model_with_numbers():
    eq = state_equations(ex.mass_spring_damper(), outputs={"v": ("flow", "mass")})
    model = eq.linear({"m": 2.0, "k": 8.0}, c=1.0)
    np.testing.assert_allclose(model.A, [[-0.5, -8.0], [0.5, 0.0]])
    np.testing.assert_allclose(model.B, [[1.0], [0.0]])
    np.testing.assert_allclose(model.C, [[0.5, 0.0]])
    with pytest.raises(bgt.ParameterError, match="missing value for parameter"):
        eq.linear({"m": 1.0})
    unknown = r"unknown parameter\(s\) mass \(parameters: c, k, m\)"
    with pytest.raises(bgt.ParameterError, match=unknown):
        eq.linear({"m": 1.0, "k": 1.0, "c": 1.0, "mass": 3.0})


def test_derivation_steps_end_at_the_rhs():
    eq = state_equations(ex.quarter_car_2dof())
    steps = eq.derivation()
    assert [st.storage for st in steps] == ["tyre", "wheel", "spring", "body"]
    for st in steps:
        i = eq.states.index(st.lhs)
        assert sp.cancel(st.stages[-1] - eq.rhs[i]) == 0
        assert st.stages[0].free_symbols <= {symbol(f"e_{k}") for k in range(1, 12)} | \
            {symbol(f"f_{k}") for k in range(1, 12)}
    assert steps[0].reason == "C tyre receives the flow of bond 3"
    latex = eq.derivation_latex()
    assert latex.count("\\begin{aligned}") == 4 and r"\dot{q}_{tyre}" in latex
    assert eq.latex().startswith("\\begin{aligned}") and "p_{body}" in eq.latex()


def test_element_equations_give_one_law_per_bond_variable():
    g = ex.mass_spring_damper()
    laws = state_equations(g).element_equations()
    assert len(laws) == 2 * len(g.bonds)
    by_lhs = {eq.lhs: (eid, eq.rhs) for eid, eq in laws}
    assert by_lhs[symbol("e_1")] == ("force", symbol("F"))
    assert by_lhs[symbol("f_2")] == ("mass", symbol("p_mass") / symbol("m"))
    assert by_lhs[symbol("e_4")] == ("damper", symbol("c") * symbol("f_4"))
    eid, rhs = by_lhs[symbol("e_2")]
    assert eid == "J" and sp.expand(rhs - (symbol("e_1") - symbol("e_3") - symbol("e_4"))) == 0


def test_derivative_law_reads_as_a_time_derivative():
    laws = dict((eq.lhs, eq.rhs) for _, eq in state_equations(ex.rigid_masses())
                .element_equations())
    e3 = laws[symbol("e_3")]
    assert e3.has(sp.Derivative) and symbol("m2") in e3.free_symbols


def test_inputs_can_be_chosen_among_the_source_symbols():
    g = bgt.BondGraph("steer")
    g.add("Sf", "u*delta", id="steer")
    g.add("0", id="J")
    g.add("C", "c", id="cap")
    g.chain("steer", "J", "cap")
    eq = state_equations(g, inputs=["delta"])
    assert eq.inputs == [symbol("delta")] and symbol("u") in eq.parameters
    assert eq.B == sp.Matrix([[symbol("u")]])
    with pytest.raises(bgt.ParameterError, match="input 'speed'"):
        state_equations(g, inputs=["speed"])


def test_derivation_of_an_algebraic_loop_stops_where_it_comes_back():
    eq = state_equations(ex.resistor_ladder(capacitor=True))
    (step,) = eq.derivation()
    assert "algebraic loop" in step.reason
    assert step.stages[-1] == eq.rhs[0]
    assert len(step.stages) <= 2 * len(eq.graph.bonds)
    inner = step.stages[:-1]
    assert all(x.name.startswith(("e_", "f_")) or x.name in {"V", "R1", "R2", "R3", "Cap",
                                                               "q_cap"}
               for stage in inner for x in stage.free_symbols)


def test_a_constant_source_is_named_when_it_holds_no_input():
    g = bgt.BondGraph("weight")
    g.add("Se", "F", id="push")
    g.add("Se", "m*g0", id="gravity")
    g.add("1", id="J")
    g.add("I", "m", id="mass")
    g.connect("push", "J")
    g.connect("gravity", "J")
    g.connect("J", "mass")
    with pytest.raises(bgt.DerivationError, match="Se gravity: the term g0\\*m .* holds no input"):
        state_equations(g, inputs=["F"])
    eq = state_equations(g, inputs=["F", "g0"])
    assert eq.B == sp.Matrix([[1, symbol("m")]])
