"""The exercise checkers: right answers, wrong answers with the right hint, malformed answers.

A checker must answer every input with a Feedback (never a traceback).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

import bondgraph_teach as bgt
from bondgraph_teach.teaching.examples import mass_spring_damper, msd_chain, series_rlc
from bondgraph_teach.teaching.exercises import (
    Feedback,
    check_causality,
    check_expression,
    check_matrix,
    check_number,
    check_state_equations,
    check_states,
)

MSD_STROKES = {"b1": "J", "b2": "mass", "b3": "J", "b4": "J"}
MSD_RHS = ["F - k*q_spring - c*p_mass/m", "p_mass/m"]


def rigid_masses() -> bgt.BondGraph:
    g = bgt.BondGraph("rigid masses")
    g.add("Se", "F", id="F")
    g.add("1", id="J")
    g.add("I", "m_1", id="m1")
    g.add("I", "m_2", id="m2")
    g.chain("F", "J", "m1")
    g.connect("J", "m2")
    return g


def lever() -> bgt.BondGraph:
    g = bgt.BondGraph("lever")
    g.add("Se", "F", id="F")
    g.add("1", id="J1")
    g.add("I", "m_1", id="m1")
    g.add("TF", "a", id="lever")
    g.add("1", id="J2")
    g.add("C", "1/k", id="spring")
    g.chain("F", "J1", "m1")
    g.connect("J1", "lever")
    g.connect("lever", "J2")
    g.connect("J2", "spring")
    return g


def motor() -> bgt.BondGraph:
    g = bgt.BondGraph("dc motor")
    g.add("Se", "V", id="V")
    g.add("1", id="Je")
    g.add("R", "R_a", id="Ra")
    g.add("I", "L", id="L")
    g.add("GY", "K", id="gy")
    g.add("1", id="Jm")
    g.add("I", "J", id="rotor")
    g.add("R", "b", id="bear")
    g.chain("V", "Je", "Ra")
    g.connect("Je", "L")
    g.connect("Je", "gy")
    g.connect("gy", "Jm")
    g.connect("Jm", "rotor")
    g.connect("Jm", "bear")
    return g


def ladder() -> bgt.BondGraph:
    """A resistor ladder: every R but one gets its causality from an arbitrary choice."""
    g = bgt.BondGraph("ladder")
    g.add("Se", "V", id="V")
    g.add("1", id="s1")
    g.add("R", "R_1", id="R1")
    g.add("0", id="n1")
    g.add("R", "R_2", id="R2")
    g.add("1", id="s2")
    g.add("R", "R_3", id="R3")
    g.add("0", id="n2")
    g.add("C", "C_2", id="cap")
    g.chain("V", "s1", "R1")
    g.connect("s1", "n1")
    g.connect("n1", "R2")
    g.connect("n1", "s2")
    g.connect("s2", "R3")
    g.connect("s2", "n2")
    g.connect("n2", "cap")
    return g


def ring() -> bgt.BondGraph:
    """A ring of junctions: the procedure finds no causal loop, but one valid assignment has one."""
    g = bgt.BondGraph("ring")
    for j, t in (("A", "0"), ("B", "1"), ("Cj", "0"), ("D", "1")):
        g.add(t, id=j)
    g.chain("A", "B", "Cj", "D", "A")
    g.add("R", "r_a", id="EA")
    g.connect("A", "EA")
    g.add("Sf", "v", id="ECj")
    g.connect("ECj", "Cj")
    g.add("R", "r_d", id="ED")
    g.connect("D", "ED")
    return g


def assert_feedback(fb: object, correct: bool, *words: str) -> None:
    assert isinstance(fb, Feedback)
    assert bool(fb) is correct, str(fb)
    text = str(fb).lower()
    for w in words:
        assert w.lower() in text, f"{w!r} not in {text!r}"


# -- Feedback ---------------------------------------------------------------------------------


def test_unanswered_exercises_are_pending_not_wrong():
    g = mass_spring_damper()
    for fb in (check_number(None, 1.0), check_expression(None, "k"),
               check_matrix(None, _A()), check_matrix([[None] * 2] * 2, _A()),
               check_state_equations(g, None), check_state_equations(g, [None, None]),
               check_causality(g, None), check_states(g, None), check_states(g, [None])):
        assert isinstance(fb, Feedback) and not fb and fb.pending, str(fb)
        assert str(fb).startswith("Your turn. No answer yet")
        assert "#5c6bc0" in fb._repr_html_()
    # a partly filled answer is not pending
    fb = check_state_equations(g, [MSD_RHS[0], None])
    assert not fb.pending and "row 2" in str(fb)
    assert not check_number("abc", 1.0).pending


def test_feedback_prints_and_renders():
    right, wrong = Feedback(True, "Fine."), Feedback(False, "Row 2 is wrong.", "check a sign")
    assert bool(right) and not bool(wrong)
    assert str(right) == "Right. Fine."
    assert str(wrong) == "Not yet. Row 2 is wrong. Hint: check a sign."
    assert "#2e7d32" in right._repr_html_() and "#c62828" in wrong._repr_html_()
    assert repr(wrong) == str(wrong)
    escaped = Feedback(False, "<script>", "a < b")._repr_html_()
    assert "<script>" not in escaped and "&lt;script&gt;" in escaped


# -- check_causality --------------------------------------------------------------------------


def test_causality_right_answer_and_the_procedures_own():
    g = mass_spring_damper()
    assert_feedback(check_causality(g, MSD_STROKES), True, "2 of 2")
    assert_feedback(check_causality(g, g.assign_causality()), True)
    assert_feedback(check_causality(g, {1: "J", 2: "mass", "3": "J", "b4": "J"}), True)
    assert_feedback(check_causality(g, list(MSD_STROKES.items())), True)


@pytest.mark.parametrize("build", [mass_spring_damper, series_rlc, rigid_masses, lever, motor,
                                   ladder, lambda: msd_chain(3)])
def test_causality_accepts_the_procedure_on_many_graphs(build):
    g = build()
    assert check_causality(g, g.assign_causality().strokes)


def test_causality_accepts_the_other_rigid_mass():
    g = rigid_masses()
    assert g.assign_causality().integral == ["m1"]
    fb = check_causality(g, {"b1": "J", "b2": "J", "b3": "m2"})
    assert_feedback(fb, True, "both are valid")


def test_causality_accepts_another_arbitrary_r():
    g = ladder()
    ref = g.assign_causality()
    assert ref.arbitrary == ["R1"]  # an algebraic loop: R choices are free
    # R1 conductive instead of resistive (by hand): s1 takes its flow from R1, so bond 3 is
    # weak at s1; the capacitor sets n2's effort (stroke at n2), so bond 7 is weak at s2; s2
    # takes its flow from bond 5, which sets n1's effort, and R2, R3 follow.
    other = {"b1": "s1", "b2": "R1", "b3": "s1", "b4": "R2", "b5": "n1", "b6": "s2",
             "b7": "s2", "b8": "n2"}
    assert other != ref.strokes
    assert_feedback(check_causality(g, other), True, "both are valid")


def test_causality_source_rule():
    g = mass_spring_damper()
    assert_feedback(check_causality(g, {**MSD_STROKES, "b1": "force"}), False,
                    "effort source force", "far end")
    g = msd_chain(1)
    strokes = dict(g.assign_causality().strokes)
    strokes["b1"] = "N1"
    assert_feedback(check_causality(g, strokes), False, "flow source base")


def test_causality_junction_rules():
    g = mass_spring_damper()
    fb = check_causality(g, {**MSD_STROKES, "b4": "damper"})
    assert_feedback(fb, False, "1-junction J", "2 bonds", "exactly one")
    fb = check_causality(g, {**MSD_STROKES, "b2": "J"})
    assert_feedback(fb, False, "1-junction J", "no bond brings its flow")
    g = msd_chain(1)  # N1 is a 0-junction
    strokes = dict(g.assign_causality().strokes)
    strokes["b2"] = "R1"
    assert_feedback(check_causality(g, strokes), False, "0-junction N1", "effort")


def test_causality_two_port_rules():
    g = lever()
    strokes = dict(g.assign_causality().strokes)
    strokes["b4"] = "J2"
    assert_feedback(check_causality(g, strokes), False, "transformer lever")
    g = motor()
    strokes = dict(g.assign_causality().strokes)
    strokes["b5"] = "gy"
    assert_feedback(check_causality(g, strokes), False, "gyrator gy")


def test_causality_needs_the_most_integral_storage():
    g = mass_spring_damper()
    fb = check_causality(g, {"b1": "J", "b2": "J", "b3": "J", "b4": "damper"})
    assert_feedback(fb, False, "only 1 of 2", "mass in derivative", "integral causality before")


def test_causality_rejects_a_causal_loop_the_procedure_avoids():
    g = ring()
    assert not g.assign_causality().causal_loops
    strokes = {"b1": "A", "b2": "B", "b3": "Cj", "b4": "D", "b5": "EA", "b6": "ECj", "b7": "D"}
    assert_feedback(check_causality(g, strokes), False, "causal loop", "ring")


@pytest.mark.parametrize("answer, words", [
    (None, ["no answer", "dict"]),
    (5, ["an int", "dict"]),
    ("b1: J", ["a str"]),
    ({"b1": "J"}, ["b2, b3, b4", "no stroke"]),
    ({**MSD_STROKES, "b9": "J"}, ["no bond 'b9'", "the bonds are"]),
    ({**MSD_STROKES, "b2": "spring"}, ["joins j and mass", "not at 'spring'"]),
    ({**MSD_STROKES, "b2": 3}, ["not an element id"]),
    ({**MSD_STROKES, "b2": None}, ["not an element id"]),
    ({**MSD_STROKES, (1, 2): "J"}, ["not a bond id"]),
    ({**MSD_STROKES, "2": "J"}, ["given twice"]),
])
def test_causality_malformed_answers(answer, words):
    assert_feedback(check_causality(mass_spring_damper(), answer), False, *words)


def test_causality_bad_graph_argument():
    assert_feedback(check_causality(None, MSD_STROKES), False, "bond graph")
    assert_feedback(check_causality("msd", MSD_STROKES), False, "bond graph")


def test_fixed_storage_causality_is_found_or_refused():
    g = rigid_masses()
    # both masses integral: impossible; m2 integral alone: possible
    with pytest.raises(bgt.CausalityConflict, match="m1 integral, m2 integral"):
        bgt.assign_causality(g, storage={"m1": "integral", "m2": "integral"})
    r = bgt.assign_causality(g, storage={"m2": "integral"})
    assert r.strokes == {"b1": "J", "b2": "J", "b3": "m2"} and r.derivative == ["m1"]


# -- check_state_equations --------------------------------------------------------------------


def test_state_equations_right_in_every_form():
    g = mass_spring_damper()
    m, k, c, F, p, q = (sp.Symbol(n) for n in ("m", "k", "c", "F", "p_mass", "q_spring"))
    forms = [
        MSD_RHS,
        tuple(MSD_RHS),
        sp.Matrix([F - k * q - c * p / m, p / m]),  # plain (not real) symbols are fine
        sp.Matrix([[F - k * q - c * p / m, p / m]]),
        {"p_mass": MSD_RHS[0], "q_spring": MSD_RHS[1]},
        {"dp_mass": MSD_RHS[0], sp.Symbol("q_spring"): MSD_RHS[1]},
        ["dp/dt = F - k*q_spring - c*p_mass/m", "p_mass/m"],
        ["F - k*q_spring - c*p_mass*m^-1", "p_mass/m"],
        np.array(MSD_RHS, dtype=object),
        [sp.Eq(sp.Symbol("dp"), F - k * q - c * p / m), "p_mass/m"],
    ]
    for rhs in forms:
        assert_feedback(check_state_equations(g, rhs), True, "match")
    assert check_state_equations(g.state_equations(), MSD_RHS)


def test_state_equations_one_state_accepts_a_bare_expression():
    # m2 is in derivative causality: the one state is p_m1 and dp_m1/dt = F m_1/(m_1 + m_2)
    assert check_state_equations(rigid_masses(), "F*m_1/(m_1 + m_2)")
    assert check_state_equations(rigid_masses(), ["m_1*F/(m_2 + m_1)"])
    assert_feedback(check_state_equations(rigid_masses(), "F"), False, "term in f")


@pytest.mark.parametrize("rhs, words", [
    (["F + k*q_spring - c*p_mass/m", "p_mass/m"], ["p_mass (row 1)", "q_spring", "wrong sign"]),
    (["F - k*q_spring", "p_mass/m"], ["row 1", "term in p_mass is missing"]),
    (["F - k*q_spring - c*p_mass", "p_mass/m"], ["row 1", "p_mass is m times"]),
    (["F - k*q_spring - c*p_mass/m", "p_mass/m + F"], ["row 2", "term in f does not belong"]),
    (["-F + k*q_spring + c*p_mass/m", "p_mass/m"], ["row 1", "sign is reversed"]),
    (["F - k*q_spring - c*p_mass/m", 0], ["row 2", "it is zero"]),
    (["F - k*q_spring - c*p_mass/m", "2*p_mass/m"], ["row 2", "2 times"]),
    (["F - k*q_spring - c*p_mass/m + m", "p_mass/m"], ["row 1", "without a state or input"]),
    (["p_mass/m", "F - k*q_spring - c*p_mass/m"], ["another order", "p_mass, q_spring"]),
    (["F", "p_mass"], ["rows 1, 2", "row 1", "row 2"]),
])
def test_state_equations_wrong_rows_get_hints(rhs, words):
    fb = check_state_equations(mass_spring_damper(), rhs)
    assert_feedback(fb, False, *words)


def test_state_equations_chain_row_hint():
    g = msd_chain(2)
    eq = g.state_equations()
    rows = [str(r) for r in eq.rhs]
    assert eq.rhs[3].coeff(sp.Symbol("q_2", real=True)) != 0
    rows[3] = str(sp.expand(eq.rhs[3]).subs(sp.Symbol("q_2", real=True), 0))  # spring dropped
    fb = check_state_equations(g, rows)
    assert_feedback(fb, False, "p_2 (row 4)", "term in q_2 is missing")


@pytest.mark.parametrize("rhs, words", [
    (None, ["no answer", "2 expressions"]),
    (5, ["one expression", "2 states"]),
    ("F - k*q_spring", ["one expression", "2 states"]),
    (["F - k*q_spring - c*p_mass/m"], ["2 states", "gave 1 expression"]),
    ([MSD_RHS[0], MSD_RHS[1], "0"], ["gave 3"]),
    ([MSD_RHS[0], "p_m/m"], ["p_m", "did you mean p_mass"]),
    ([MSD_RHS[0], "x/m"], ["uses x", "the states are"]),
    ([MSD_RHS[0], "p_mass/(m"], ["not a valid expression"]),
    ([MSD_RHS[0], "p_mass m"], ["not a valid expression", "*"]),
    ([MSD_RHS[0], "p_mass/m²"], ["characters"]),
    ([MSD_RHS[0], ""], ["empty"]),
    ([MSD_RHS[0], None], ["none"]),
    ([MSD_RHS[0], [1]], ["a list"]),
    ([MSD_RHS[0], True], ["true"]),
    ({"p_mass": MSD_RHS[0]}, ["q_spring is missing"]),
    ({"p_mass": MSD_RHS[0], "x": "1"}, ["'x' is not a state"]),
    (sp.Matrix([[1, 2], [3, 4]]), ["2x2 matrix"]),
    (object(), ["an object"]),
    ({"p_mass", "q_spring"}, ["a set"]),
])
def test_state_equations_malformed(rhs, words):
    assert_feedback(check_state_equations(mass_spring_damper(), rhs), False, *words)


def test_state_equations_bad_graph_argument():
    assert_feedback(check_state_equations(42, MSD_RHS), False, "bond graph")


def test_state_equations_vehicle_model_argument():
    from bondgraph_teach.vehicles import VehicleModel

    model = VehicleModel("msd", mass_spring_damper(), {"m": 1.0, "k": 1.0, "c": 1.0})
    assert check_state_equations(model, MSD_RHS)


# -- check_number -----------------------------------------------------------------------------


@pytest.mark.parametrize("answer", [1.0, 1, "1.004", np.float64(0.995), np.array([1.0]),
                                    sp.Rational(1), "2/2", 1 + 0j])
def test_number_right(answer):
    assert_feedback(check_number(answer, 1.0), True)


def test_number_tolerance_edges_and_zero():
    assert check_number(1.01, 1.0)
    assert not check_number(1.0101, 1.0)
    assert check_number(1.05, 1.0, tol=0.05)
    assert check_number(0.0, 0.0)
    assert check_number(1e-12, 0.0)
    assert_feedback(check_number(0.1, 0.0), False, "should be zero")
    assert check_number(0.1, 0.0, abs_tol=0.2)


@pytest.mark.parametrize("answer, expected, words", [
    (1.2, 1.0, ["too high by 20 %"]),
    (0.9, 1.0, ["too low by 10 %"]),
    (-1.2, -1.0, ["too large in magnitude by 20 %"]),
    (2 * math.pi, 1.0, ["2 pi", "hz"]),
    (1 / (2 * math.pi), 1.0, ["1/(2 pi)", "rad/s"]),
    (-1.0, 1.0, ["sign"]),
    (1000.0, 1.0, ["10^3", "units"]),
    (0.001, 1.0, ["10^-3"]),
    (2.0, 1.0, ["factor 2"]),
    (57.2958, 1.0, ["degrees"]),
])
def test_number_wrong_with_hints(answer, expected, words):
    assert_feedback(check_number(answer, expected), False, *words)


def test_number_custom_hint_and_unit():
    fb = check_number(3.0, 2.0, unit="Hz", hint="divide by 2 pi")
    assert_feedback(fb, False, "3 hz", "divide by 2 pi")


@pytest.mark.parametrize("answer, words", [
    (None, ["no answer"]),
    ("abc", ["symbols", "abc"]),
    ("1 +", ["not a valid expression"]),
    ([1, 2], ["a list of 2"]),
    (np.array([1.0, 2.0]), ["array of 2"]),
    (1 + 2j, ["complex"]),
    (float("nan"), ["nan"]),
    (float("inf"), ["infinite"]),
    (True, ["not a number"]),
    ({}, ["a dict"]),
    (object(), ["an object"]),
    (sp.Symbol("k"), ["symbols"]),
])
def test_number_malformed(answer, words):
    assert_feedback(check_number(answer, 1.0), False, *words)


# -- check_expression -------------------------------------------------------------------------


def test_expression():
    assert check_expression("m_1 + m_2", "m_2 + m_1")
    assert check_expression(sp.Symbol("m_1") + sp.Symbol("m_2"), "m_1 + m_2")
    assert_feedback(check_expression("m_3", "m_1 + m_2"), False, "m_3", "did you mean")
    assert_feedback(check_expression("F/m_1", "F/(m_1 + m_2)", variables=["F"]), False,
                    "term in f")
    assert_feedback(check_expression("-k*x", "k*x"), False, "sign")
    assert_feedback(check_expression(None, "k"), False, "no answer yet")
    assert_feedback(check_expression("k**", "k"), False, "not a valid")
    assert check_expression("a", "k", symbols=["a"]) is not None


# -- check_matrix -----------------------------------------------------------------------------


def _A():
    m, k, c = sp.symbols("m k c", real=True)
    return sp.Matrix([[-c / m, -k], [1 / m, 0]])


def test_matrix_right():
    A = _A()
    assert_feedback(check_matrix(A, A), True, "2x2")
    assert check_matrix([["-c/m", "-k"], ["1/m", "0"]], A)
    assert check_matrix(sp.Matrix([[-sp.Symbol("c") / sp.Symbol("m"), -sp.Symbol("k")],
                                   [1 / sp.Symbol("m"), 0]]), A)
    An = np.array([[-2.0, -100.0], [1.0, 0.0]])
    assert check_matrix(An * (1 + 1e-8), An)
    assert check_matrix(An.tolist(), An)
    assert check_matrix([1, 2], sp.Matrix([1, 2]))  # a flat list is a column


def test_matrix_wrong():
    A = _A()
    fb = check_matrix([["-c/m", "k"], ["1/m", 0]], A, rows=["p", "q"], cols=["p", "q"])
    assert_feedback(fb, False, "entry (1, 2)", "row p, column q", "sign")
    assert_feedback(check_matrix(A.T, A), False, "transpose")
    assert_feedback(check_matrix([["-c", "-k"], ["1", "0"]], A), False, "2 entries", "m times")
    assert_feedback(check_matrix([["-c/m", "-k"], ["1/m", "1"]], A), False, "should be zero")
    An = np.array([[-2.0, -100.0], [1.0, 0.0]])
    assert_feedback(check_matrix(An * 1.1, An), False, "3 entries", "10 %")


@pytest.mark.parametrize("answer, words", [
    (None, ["no answer yet"]),
    ([[None, None], [None, None]], ["no answer yet"]),
    ([["-c/m", "-k"], ["1/m", None]], ["entry (2, 2) is missing"]),
    ([["-c/m", "-k"], ["1/m"]], ["different lengths"]),
    ([["-c/m", "-k", "0"], ["1/m", "0", "0"]], ["2x3", "2x2"]),
    ([["-c/m", "-k"], ["1/m", "z"]], ["uses z"]),
    ([["-c/m", "-k"], ["1/m", "(("]], ["not a valid"]),
    (object(), ["an object"]),
    ("x", ["1x1"]),
])
def test_matrix_malformed(answer, words):
    assert_feedback(check_matrix(answer, _A()), False, *words)


# -- never a traceback ------------------------------------------------------------------------


def test_unexpected_errors_become_feedback():
    class Weird:
        def __str__(self):
            raise RuntimeError("boom")

    for fb in (check_number(1, Weird()), check_matrix([[1]], Weird()),
               check_expression("x", Weird())):
        assert isinstance(fb, Feedback) and not fb
