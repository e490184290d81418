"""check_states: which energy variables are the states (any valid choice is accepted)."""

from __future__ import annotations

import pytest
import sympy as sp
from test_exercises import assert_feedback, rigid_masses

import bondgraph_teach as bgt
from bondgraph_teach.teaching.examples import mass_spring_damper
from bondgraph_teach.teaching.exercises import check_states


def test_states_right_in_any_order_and_by_element():
    g = mass_spring_damper()
    assert_feedback(check_states(g, ["q_spring", "p_mass"]), True)
    assert_feedback(check_states(g, ["mass", sp.Symbol("q_spring")]), True)
    g = rigid_masses()
    assert_feedback(check_states(g, ["p_m1"]), True)
    assert_feedback(check_states(g, ["p_m2"]), True)


def test_states_wrong():
    assert_feedback(check_states(mass_spring_damper(), ["q_spring"]), False, "2 states", "mass")
    assert_feedback(check_states(rigid_masses(), ["p_m1", "p_m2"]), False, "only 1",
                    "derivative causality")
    g = bgt.BondGraph("cap across source")
    g.add("Se", "V", id="V")
    g.add("0", id="n")
    g.add("C", "C_1", id="cap")
    g.add("R", "R_1", id="res")
    g.chain("V", "n", "cap")
    g.connect("n", "res")
    assert_feedback(check_states(g, ["q_cap"]), False, "only 0")
    assert check_states(g, [])


@pytest.mark.parametrize("answer, words", [
    (None, ["no answer"]),
    (3, ["an int"]),
    (["p_mas"], ["did you mean p_mass"]),
    (["J"], ["1-junction", "no state"]),
    (["damper"], ["r element"]),
    ([1.5], ["not a state name"]),
    (["p_mass", "mass"], ["twice"]),
])
def test_states_malformed(answer, words):
    assert_feedback(check_states(mass_spring_damper(), answer), False, *words)


def test_states_single_string():
    assert_feedback(check_states(rigid_masses(), "p_m2"), True)


