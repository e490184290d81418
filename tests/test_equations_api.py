"""The equations layer's edges: operating points, outputs, loops and the causal order.

Each test states what a student or a chapter may pass and what comes back, or which error
names the culprit; the expected values are derived by hand in the test.
"""

from __future__ import annotations

from types import SimpleNamespace

import pytest
import sympy as sp
from test_equations import cubic_spring_graph

import bondgraph_teach as bgt
from bondgraph_teach import examples as ex
from bondgraph_teach.core.elements import parse_expr, symbol
from bondgraph_teach.equations import state_equations
from bondgraph_teach.equations.derivation import evaluation_order
from bondgraph_teach.equations.lincomb import LinComb, lowest_terms


def syms(names: str):
    return [symbol(n) for n in names.split()]


# -- linearize: one spelling, strings read by the package's parser ------------------------------
def test_linearize_reads_strings_symbols_and_numbers_at_the_operating_point():
    # m x'' = F - c x' - (k x + k3 x**3): the stiffness at x0 is k + 3 k3 x0**2.
    m, k, k3, c, x, a = syms("m k k3 c q_spring a")
    eq = state_equations(cubic_spring_graph())
    A, B = eq.linearize({x: "2*a"}, {"F": 1.5})
    assert sp.expand(A[0, 1] + k + 12 * k3 * a**2) == 0
    assert A[0, 0] == -c / m and B == sp.Matrix([[1], [0]])
    A_num, _ = eq.linearize({"q_spring": sp.Rational(1, 2)})
    assert sp.expand(A_num[0, 1] + k + 3 * k3 / 4) == 0


@pytest.mark.parametrize("point, message", [
    ({"q_spring": "__import__('os')"}, "linearize: the value of q_spring"),
    ({"q_spring": [1, 2]}, "linearize: the value of q_spring"),
    ({3: 1.0}, "linearize: 3 is neither a state nor an input"),
    ({"speed": 1}, "linearize: 'speed' is neither a state nor an input"),
])
def test_linearize_refuses_what_is_not_a_value_naming_the_key(point, message):
    eq = state_equations(cubic_spring_graph())
    with pytest.raises(bgt.ParameterError, match=message):
        eq.linearize(point)


def test_linearize_of_a_linear_graph_is_its_matrices_with_outputs():
    eq = state_equations(ex.mass_spring_damper(), outputs={"v": ("flow", "mass"),
                                                           "x": ("state", "spring")})
    A, B, C, D = eq.linearize(outputs=True)
    assert (A, B, C, D) == (eq.A, eq.B, eq.C, eq.D)
    assert eq.linearize() == (eq.A, eq.B)


def test_linearize_with_outputs_of_a_nonlinear_graph():
    # The spring force k x + k3 x**3 as an output: its slope at x0 is k + 3 k3 x0**2.
    k, k3 = syms("k k3")
    g = cubic_spring_graph()
    eq = state_equations(g, outputs={"force": ("effort", "spring")})
    _, _, C, D = eq.linearize({"q_spring": 1}, outputs=True)
    assert C == sp.Matrix([[0, k + 3 * k3]]) and D == sp.zeros(1, 1)


def test_linearize_without_inputs_or_states():
    g = bgt.BondGraph("free mass")
    g.add("I", "m", id="mass")
    g.add("1", id="J")
    g.add("R", "c", id="drag")
    g.chain("mass", "J", "drag")
    A, B = state_equations(g).linearize()
    assert A == sp.Matrix([[-symbol("c") / symbol("m")]]) and B.shape == (1, 0)


# -- outputs -------------------------------------------------------------------------------------
def test_outputs_of_junctions_powers_and_rates_by_name():
    # On the 1-junction every bond carries the mass's velocity p/m; the source's power is F p/m.
    F, m, p, k, q, c = syms("F m p_mass k q_spring c")
    eq = state_equations(ex.mass_spring_damper(), outputs={
        "v": ("flow", "J"), "P_in": ("power", "force"), "F_spring": ("effort", "b3"),
        "acceleration": "dp_mass/m",
    })
    assert eq.outputs["v"] == p / m
    assert sp.expand(eq.outputs["P_in"] - F * p / m) == 0
    assert eq.outputs["F_spring"] == k * q
    assert sp.expand(eq.outputs["acceleration"] - (F - c * p / m - k * q) / m) == 0


@pytest.mark.parametrize("spec, message", [
    (("flow", "lever"), "output bad: name a bond of two-port lever"),
    (("state", "b1"), "output bad: a state belongs to a storage element, not to bond b1"),
    (42, r"output bad: give \(kind, id\) or an expression, not 42"),
])
def test_more_output_errors_name_the_output(spec, message):
    with pytest.raises(bgt.ParameterError, match=message):
        state_equations(ex.lever(), outputs={"bad": spec})


# -- the causal order ----------------------------------------------------------------------------
def test_the_causal_order_puts_every_variable_after_what_it_uses():
    g = ex.quarter_car_2dof()
    eq = state_equations(g)
    position = {var: i for i, var in enumerate(eq.values)}
    assert len(position) == 2 * len(g.bonds)
    laws = bgt.equations.laws.ElementLaws(g, eq.causality, lambda s: s, True, eq.inputs)
    for var, (_, uses) in laws.deps.items():
        assert all(position[u] < position[var] for u in uses)


def test_a_cycle_in_the_causal_order_names_its_variables_and_elements():
    # A hand-made dependency ring e_1 -> f_2 -> e_1 through junctions A and B (the causality
    # procedure reports such rings first; this is the derivation's own guard).
    g = bgt.BondGraph("ring")
    g.add("1", id="A")
    g.add("0", id="B")
    g.connect("A", "B")
    g.connect("B", "A")
    deps = {("e", "b1"): ("A", [("f", "b2")]), ("f", "b2"): ("B", [("e", "b1")])}
    laws = SimpleNamespace(deps=deps, torn={})
    with pytest.raises(bgt.DerivationError, match=r"e_1, f_2|f_2, e_1") as info:
        evaluation_order(g, laws)
    assert "A" in str(info.value) and "B" in str(info.value)
    torn = SimpleNamespace(deps=deps, torn={("e", "b1"): symbol("z")})
    assert evaluation_order(g, torn) == [("e", "b1"), ("f", "b2")]


# -- loops and derivative causality --------------------------------------------------------------
def _ladder_with(law: str) -> bgt.BondGraph:
    """The resistor ladder (V, R1, R2 across, R3, Cap), R1 given a nonlinear law ``e(f)``."""
    g = ex.resistor_ladder(capacitor=True)
    g.elements["R1"].law = parse_expr(law)
    return g


def test_a_nonlinear_conductive_resistor_is_inverted():
    # The ladder without its loop (R1 put after the capacitor's node): R1's law e = a f + b
    # inverted, f = (e - b)/a, with e = V - q/Cap across it, and R2 draws q/(Cap R2).
    a, b, V, Cap, q, R2 = syms("a b V Cap q_cap R2")
    g = bgt.BondGraph("nonlinear conductance")
    g.add("Se", "V", id="V")
    g.add("1", id="J1")
    g.add("R", "R1", id="R1", law="a*f_R1 + b")
    g.add("0", id="J2")
    g.add("R", "R2", id="R2")
    g.add("C", "Cap", id="cap")
    g.chain("V", "J1", "R1")
    g.chain("J1", "J2", "R2")
    g.connect("J2", "cap")
    eq = state_equations(g)
    assert not eq.is_linear
    assert sp.simplify(eq.rhs[0] - ((V - q / Cap - b) / a - q / (Cap * R2))) == 0


def test_a_nonlinear_loop_with_one_solution_is_solved():
    # R1 = a f + b in the loop: the ladder's Thevenin current with R1 -> a and V -> V - b.
    # R1 carries f1 = f2 + f3 with R2 f2 = R3 f3 + q/Cap and V = a f1 + b + R2 f2.
    a, b, V, Cap, q, R2, R3 = syms("a b V Cap q_cap R2 R3")
    eq = state_equations(_ladder_with("a*f_R1 + b"))
    assert not eq.is_linear and eq.causality.arbitrary == ["R1"]
    f2, f3 = sp.symbols("f2 f3")
    hand = sp.solve([sp.Eq(V, a * (f2 + f3) + b + R2 * f2), sp.Eq(R2 * f2, R3 * f3 + q / Cap)],
                    [f2, f3], dict=True)[0]
    assert sp.simplify(eq.rhs[0] - hand[f3]) == 0


def test_a_polynomial_loop_of_degree_two_is_refused_with_advice():
    with pytest.raises(bgt.DerivationError, match="R1: the loop equations are polynomial of "
                                                  "degree 2 .* small storage element"):
        state_equations(_ladder_with("R1*f_R1**2"))


def test_a_loop_sympy_cannot_solve_is_refused_with_advice():
    with pytest.raises(bgt.DerivationError, match="R1: cannot solve .* small storage element"):
        state_equations(_ladder_with("sin(f_R1)"))


def test_derivative_causality_in_a_nonlinear_graph():
    # Two masses on one 1-junction and a cubic spring: one inertia m1 + m2, x' = p/m1.
    F, m1, m2, k, k3, p, x = syms("F m1 m2 k k3 p_mass1 q_spring")
    g = bgt.BondGraph("rigid masses, cubic spring")
    g.add("Se", "F", id="F")
    g.add("1", id="J")
    g.add("I", "m1", id="mass1")
    g.add("I", "m2", id="mass2")
    g.add("C", "1/k", id="spring", law="k*q_spring + k3*q_spring**3")
    g.chain("F", "J", "mass1")
    g.connect("J", "mass2")
    g.connect("J", "spring")
    eq = state_equations(g)
    assert not eq.is_linear and eq.causality.derivative == ["mass2"]
    expected = (F - k * x - k3 * x**3) * m1 / (m1 + m2)
    assert sp.simplify(eq.rhs[eq.states.index(p)] - expected) == 0


def test_derivative_causality_on_an_input_needs_its_rate():
    # A capacitor on a voltage source V: its charge is Cap V, and the source's current is
    # Cap dV/dt (B_rate); with a series R and a C in integral causality as well.
    V, dV, Cap = syms("V dV Cap")
    eq = state_equations(ex.capacitor_on_source())
    assert eq.input_rates == [dV]
    assert eq.B_rate.shape == (len(eq.states), 1)
    balance = eq.energy_balance()
    assert balance.holds and balance.H.has(Cap) and balance.H.has(V)


# -- the linear fast path ------------------------------------------------------------------------
def test_lincomb_sums_scales_and_substitutes():
    x, y, k = sp.symbols("x y k")
    v = LinComb({x: k, y: 1})
    assert (v + LinComb({y: -1})).terms == {x: k}
    assert (0 * v).terms == {} and (1 * v) is v
    assert v.substitute({y: LinComb({x: 2})}).coefficient(x) == k + 2
    assert v.map_coefficients(lambda c: c - 1).terms == {x: k - 1}
    assert repr(LinComb.of(x)) == "LinComb(x)"


def test_lowest_terms_falls_back_to_cancel_outside_rational_functions():
    x = sp.Symbol("x")
    assert lowest_terms([]) == []
    assert lowest_terms([(sp.sin(x)**2 - 1) / (sp.sin(x) - 1)]) == [sp.sin(x) + 1]


def test_a_nonlinear_law_in_derivative_causality_is_refused():
    g = ex.rigid_masses()
    g.elements["mass2"].law = parse_expr("p_mass2/m2 + p_mass2**3")
    with pytest.raises(bgt.DerivationError, match="I mass2: a nonlinear law in derivative"):
        state_equations(g)


def test_a_conductive_law_with_several_inverses_is_refused():
    g = bgt.BondGraph("quadratic conductance")
    g.add("Se", "V", id="V")
    g.add("R", "R1", id="R1", law="R1*f_R1**2")
    g.connect("V", "R1")
    with pytest.raises(bgt.DerivationError, match="R R1: its law .* cannot be inverted uniquely"):
        state_equations(g)


def test_derivative_causality_on_an_input_in_a_nonlinear_graph():
    # The capacitor across V holds Cap V, so the source delivers Cap dV/dt, plus the current
    # (V - b)/a of a resistor with law e = a f + b: no state at all.
    V, dV, Cap, a, b = syms("V dV Cap a b")
    g = ex.capacitor_on_source()
    g.elements["resistor"].law = parse_expr("a*f_resistor + b")
    eq = state_equations(g)
    assert eq.states == [] and eq.input_rates == [dV] and not eq.is_linear
    assert sp.simplify(eq.values[("f", "b1")] - (Cap * dV + (V - b) / a)) == 0


def test_a_gyrator_gives_each_port_the_flow_from_the_other_effort():
    # Se V -> GY r -> 0 -> C: e1 = r f2, so the capacitor charges at f2 = V/r.
    V, r = syms("V r")
    g = bgt.BondGraph("gyrator")
    g.add("Se", "V", id="V")
    g.add("GY", "r", id="gy")
    g.add("0", id="n")
    g.add("C", "Cap", id="cap")
    g.chain("V", "gy", "n", "cap")
    eq = state_equations(g)
    assert eq.rhs == sp.Matrix([[V / r]])


@pytest.mark.parametrize("param", ["u*delta", "sin(delta)"])
def test_a_source_not_linear_in_its_inputs_makes_a_nonlinear_model(param):
    g = bgt.BondGraph("steer")
    g.add("Sf", param, id="steer")
    g.add("0", id="J")
    g.add("C", "c", id="cap")
    g.chain("steer", "J", "cap")
    g.declare_inputs(*sorted(s.name for s in parse_expr(param).free_symbols))
    eq = state_equations(g)
    assert not eq.is_linear and eq.rhs[0] == parse_expr(param)
    assert [u.name for u in eq.inputs] == list(g.input_names)


def test_declared_inputs_are_used_without_naming_them_again():
    g = bgt.BondGraph("steer")
    g.add("Sf", "u*delta", id="steer")
    g.add("0", id="J")
    g.add("C", "c", id="cap")
    g.chain("steer", "J", "cap")
    g.declare_inputs("delta")
    eq = state_equations(g)
    assert eq.inputs == [symbol("delta")] and eq.is_linear and eq.B == sp.Matrix([[symbol("u")]])


def test_equations_show_as_latex_in_a_notebook():
    latex = state_equations(ex.mass_spring_damper())._repr_latex_()
    assert latex.startswith("$$\\begin{aligned}") and r"\dot{p}_{mass}" in latex


def test_a_ring_of_junctions_is_refused_before_the_derivation():
    # Junctions A, B, C joined in a ring (A-B-C and A-C): their variables determine each other.
    g = bgt.BondGraph("ring")
    g.add("Se", "F", id="F")
    g.add("1", id="A")
    g.add("0", id="B")
    g.add("1", id="C")
    g.add("I", "m", id="m")
    g.chain("F", "A", "B", "C", "m")
    g.connect("A", "C")
    with pytest.raises(bgt.DerivationError, match="causal loop among junctions A -> C -> B"):
        state_equations(g)
