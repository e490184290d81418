"""The checkers on awkward and hostile answers: tolerances, duplicate keys, messages, no raise.

A checker reads every string through the package's expression reader, answers every input
with a Feedback, and speaks in the student's words: never a Python exception's name or text.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest
import sympy as sp
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from bondgraph_teach.teaching.examples import mass_spring_damper, rigid_masses
from bondgraph_teach.teaching.exercises import (
    Feedback,
    check_causality,
    check_expression,
    check_matrix,
    check_number,
    check_state_equations,
    check_states,
)

MSD_RHS = ["F - k*q_spring - c*p_mass/m", "p_mass/m"]
PYTHON_WORDS = re.compile(r"(Error|Exception|Traceback|object at 0x|<class )")


def assert_plain(fb: object) -> None:
    """A Feedback whose text shows nothing of Python's internals."""
    assert isinstance(fb, Feedback)
    assert not PYTHON_WORDS.search(str(fb)), str(fb)


# -- check_matrix: relative tolerance per entry ----------------------------------------------
def test_an_entry_50_percent_off_next_to_a_huge_one_is_wrong():
    key = np.array([[0.0, 1.0], [-1e9, -2.0]])  # kt = 1e9 next to entries of order 1
    answer = key.copy()
    answer[1, 1] = -3.0  # 50 % off
    fb = check_matrix(answer, key)
    assert not fb and "entry (2, 2)" in str(fb).lower() and "50 %" in str(fb)
    assert check_matrix(key * (1 + 1e-7), key)  # every entry within the relative tolerance
    answer = key.copy()
    answer[1, 0] *= 1 + 1e-5
    assert not check_matrix(answer, key)  # 1e-5 relative on the 1e9 entry: wrong


def test_a_zero_entry_has_an_absolute_floor_only():
    key = np.array([[0.0, 1.0], [-1e9, -2.0]])
    noisy = key.copy()
    noisy[0, 0] = 1e-7  # round-off of a numerical inversion: zero within 1e-12 * 1e9
    assert check_matrix(noisy, key)
    noisy[0, 0] = 0.5
    fb = check_matrix(noisy, key)
    assert not fb and "should be zero" in str(fb)
    assert check_matrix(noisy, key, abs_tol=1.0)
    assert not check_matrix([[1e-9]], [[0.0]], abs_tol=1e-12)


def test_complex_entries_are_compared_relatively():
    key = [[complex(-1, 2)], [complex(0, 0)]]
    assert check_matrix([[complex(-1, 2 + 1e-9)], [0]], key)
    assert not check_matrix([[complex(-1, 2.1)], [0]], key)


# -- check_state_equations: one key per state -------------------------------------------------
def test_a_state_given_under_two_keys_is_refused_with_a_hint():
    g = mass_spring_damper()
    fb = check_state_equations(g, {"p_mass": MSD_RHS[0], "dp_mass": "0", "q_spring": MSD_RHS[1]})
    assert not fb and not fb.pending
    assert "rate of p_mass is given twice" in fb.message
    assert "'p_mass'" in fb.message and "'dp_mass'" in fb.message
    assert "once" in fb.hint
    fb = check_state_equations(g, {sp.Symbol("q_spring"): MSD_RHS[1], "q_spring ": "1",
                                   "p_mass": MSD_RHS[0]})
    assert not fb and "given twice" in fb.message


# -- reading ------------------------------------------------------------------------------------
def test_pi_is_the_number_unless_the_model_has_a_symbol_pi():
    assert check_number("2*pi", 2 * math.pi)
    f = sp.Symbol("f", real=True)
    assert check_expression("2*pi*f", 2 * sp.pi * f)
    pi = sp.Symbol("pi", real=True)
    assert check_expression("2*pi*f", 2 * pi * f)
    assert not check_expression("2*pi*f", 2 * sp.pi * f * 1.5)


@pytest.mark.parametrize("text", ["p_mass/m", "dq/dt = p_mass/m", "p_mass*m^-1",
                                  "p_mass\u00b7m**-1", " p_mass / m "])
def test_written_forms_of_one_rate(text):
    assert check_state_equations(mass_spring_damper(), [MSD_RHS[0], text])


@pytest.mark.parametrize("text, words", [
    ("p_mass m", "two terms side by side"),
    ("p_mass/(m", "brackets"),
    ("p_mass.conjugate()", "not a valid expression"),
    ("__import__('os').system('true')", "characters"),
    ("lambda: p_mass", "characters"),
    ("p_mass[0]", "characters"),
    ("10**10**8", "not a valid expression"),
    ("(" * 300 + "p_mass" + ")" * 300, "not a valid expression"),
    ("p_mass/0", "not a valid expression"),
])
def test_unreadable_rates_say_why_in_plain_words(text, words):
    fb = check_state_equations(mass_spring_damper(), [MSD_RHS[0], text])
    assert not fb and words in str(fb)
    assert_plain(fb)


def test_a_checker_that_meets_something_unexpected_says_so_plainly():
    class Weird:
        def __str__(self):
            raise RuntimeError("boom")

        def __float__(self):
            raise TypeError("no float")

    for fb in (check_number(1, Weird()), check_matrix([[1]], Weird()),
               check_expression("x", Weird()), check_number(Weird(), 1.0)):
        assert not fb and "boom" not in str(fb) and "no float" not in str(fb)
        assert_plain(fb)
    fb = check_number(1, Weird())
    assert "could not read the exercise's key" in fb.message and "teacher" in fb.hint


def test_deeply_nested_answers_are_refused_not_raised():
    deep: list = [1.0]
    for _ in range(5000):
        deep = [deep]
    for fb in (check_matrix(deep, [[1.0]]), check_number(deep, 1.0),
               check_state_equations(mass_spring_damper(), deep)):
        assert not fb
        assert_plain(fb)


ANSWERS = st.one_of(
    st.text(max_size=40),
    st.text(alphabet="pmqkcF_/*+-()^. 0123456789=", max_size=30),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(),
    st.none(),
    st.lists(st.text(alphabet="pmqkc_/*+-() 01", max_size=10), max_size=3),
    st.dictionaries(st.sampled_from(["p_mass", "q_spring", "dp_mass", "b1", "1", "x"]),
                    st.text(alphabet="pmqkcJ_/*+-() 01", max_size=8), max_size=4),
)


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(ANSWERS)
def test_every_checker_answers_anything_with_plain_feedback(answer):
    g = mass_spring_damper()
    for fb in (check_number(answer, 1.0), check_expression(answer, "k*q"),
               check_matrix(answer, [["-c/m", "-k"], ["1/m", "0"]]),
               check_state_equations(g, answer), check_causality(g, answer),
               check_states(g, answer)):
        assert_plain(fb)


# -- causal checkers use the procedure's rules ------------------------------------------------
def test_check_states_uses_the_procedure_with_fixed_storage():
    g = rigid_masses()
    assert check_states(g, ["p_mass2", "q_spring"])
    fb = check_states(g, ["p_mass1", "p_mass2"])  # two states, but not these two
    assert not fb and "cannot all be in integral causality together" in str(fb)
    fb = check_states(g, ["p_mass1", "p_mass2", "q_spring"])
    assert not fb and "only 2 independent states" in str(fb)


def test_many_rule_violations_are_summarised():
    g = rigid_masses()
    strokes = {b: g.bonds[b].source for b in g.bonds}
    fb = check_causality(g, strokes)
    assert not fb and fb.message
    assert_plain(fb)
