"""Derived results are cached on the graph and on the equations, and an edit clears them.

``state_equations(g)`` is remembered by ``g.derived`` under a key made of its options;
every edit of ``g`` (a new element or bond, a changed parameter) bumps ``g.version`` so the
next call derives again. What a :class:`StateEquations` computes from itself (matrices, the
numeric function) is kept on it.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

import bondgraph_teach as bgt
from bondgraph_teach import examples as ex
from bondgraph_teach.core.elements import parse_expr, symbol
from bondgraph_teach.equations import result, state_equations


def test_the_same_equations_come_back_while_the_graph_is_unchanged():
    g = ex.mass_spring_damper()
    eq = state_equations(g)
    assert state_equations(g) is eq
    assert g.state_equations() is eq
    assert eq.causality is g.derived("causality", lambda: None)  # the graph's own causality


def test_adding_a_spring_gives_new_equations():
    # Mass, damper and force on one 1-junction, then a second spring k2 in parallel:
    # dp/dt = F - c p/m - k q1 - k2 q2.
    F, m, c, k, k2, p, q1, q2 = (symbol(n) for n in "F m c k k2 p_mass q_spring q_spring2".split())
    g = ex.mass_spring_damper()
    before = state_equations(g)
    assert len(before.states) == 2
    g.add("C", "1/k2", id="spring2")
    g.connect("J", "spring2")
    after = state_equations(g)
    assert after is not before
    assert after.states == [p, q1, q2]
    assert sp.expand(after.rhs[0] - (F - c * p / m - k * q1 - k2 * q2)) == 0
    assert after.A.shape == (3, 3) and before.A.shape == (2, 2)


def test_changing_a_parameter_gives_new_equations():
    g = ex.mass_spring_damper()
    k, ks = symbol("k"), symbol("k_s")
    assert state_equations(g).A[0, 1] == -k
    g.elements["spring"].param = parse_expr("1/k_s")
    eq = state_equations(g)
    assert eq.A[0, 1] == -ks
    assert ks in eq.parameters and k not in eq.parameters


def test_the_options_are_part_of_the_key():
    g = ex.mass_spring_damper()
    plain = state_equations(g)
    v = state_equations(g, outputs={"v": ("flow", "mass")})
    assert v is not plain and list(v.outputs) == ["v"] and plain.outputs == {}
    assert state_equations(g, outputs={"v": ("flow", "mass")}) is v
    assert state_equations(g, outputs={"v": ["flow", "mass"]}) is v  # a list reads as a tuple
    other = state_equations(g, outputs={"x": ("state", "spring")})
    assert other.outputs == {"x": symbol("q_spring")}
    assert state_equations(g, inputs=["F"]) is not plain


def test_options_that_cannot_be_hashed_are_derived_each_time():
    g = ex.mass_spring_damper()
    spec = np.array(["flow", "mass"])  # a valid (kind, id) pair, but not hashable
    one, two = state_equations(g, outputs={"v": spec}), state_equations(g, outputs={"v": spec})
    assert one is not two
    assert one.outputs == two.outputs == {"v": symbol("p_mass") / symbol("m")}
    with pytest.raises(bgt.ParameterError, match="output v: kind must be"):
        state_equations(g, outputs={"v": (["flow"], "mass")})


def test_a_given_causality_is_not_cached():
    g = ex.mass_spring_damper()
    c = bgt.assign_causality(g)
    one, two = state_equations(g, causality=c), state_equations(g, causality=c)
    assert one is not two and one.rhs == two.rhs


def test_matrices_and_the_numeric_function_are_kept_on_the_equations(monkeypatch):
    eq = state_equations(ex.mass_spring_damper(), outputs={"v": ("flow", "mass")})
    assert eq.A is eq.A and eq.B is eq.B and eq.C is eq.C and eq.D is eq.D
    made = []
    lambdify = sp.lambdify

    def counting(*args, **kwargs):
        made.append(args)
        return lambdify(*args, **kwargs)

    monkeypatch.setattr(result.sp, "lambdify", counting)
    eq.linear(m=1, k=1, c=1)
    eq.linear(m=2, k=3, c=4)
    assert len(made) == 1
    assert eq.energy_balance() is eq.energy_balance()


def test_an_edited_vehicle_graph_gives_new_equations():
    g = ex.quarter_car_2dof()
    before = state_equations(g)
    body = next(e for e in g.elements.values() if e.type == "I" and "body" in e.id)
    body.param = parse_expr("m_b")
    after = state_equations(g)
    assert after is not before
    assert symbol("m_b") in after.parameters and symbol("m_b") not in before.parameters
