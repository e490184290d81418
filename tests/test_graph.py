"""Building bond graphs in Python: elements, bonds, ports, signs and the checks on them."""

from __future__ import annotations

import pytest
import sympy as sp

import bondgraph_teach as bgt
from bondgraph_teach import examples as ex
from bondgraph_teach.core.elements import Element, article, is_name, parse_expr, symbol


def test_add_and_connect_return_ids():
    g = bgt.BondGraph("demo")
    assert g.add("Se", "F") == "Se1"
    assert g.add("1") == "J1_1"
    assert g.add("0") == "J0_1"
    assert g.add("I", "m", id="mass") == "mass"
    assert g.connect("Se1", "J1_1") == "b1"
    assert g.chain("J1_1", "J0_1") == ["b2"]
    assert g.connect("J0_1", "mass", "named") == "named"
    assert list(g.bonds) == ["b1", "b2", "named"]
    assert g.connect("J1_1", "J0_1") == "b4"
    assert repr(g) == "BondGraph('demo': 4 elements, 4 bonds)"


def test_an_element_records_its_bonds_and_default_state():
    g = ex.mass_spring_damper()
    assert g["J"].bonds == ["b1", "b2", "b3", "b4"]
    assert g["mass"].state == "p_mass" and g["spring"].state == "q_spring"
    assert g["mass"].energy_symbol == symbol("p_mass")
    assert g["damper"].state is None and g["damper"].energy_symbol is None
    assert g["spring"].param == 1 / symbol("k")
    assert g["spring"].text() == "C : 1/k" and g["J"].text() == "1"
    assert g.state_symbols() == [symbol("p_mass"), symbol("q_spring")]


@pytest.mark.parametrize("call, message", [
    (lambda g: g.add("X", "p", id="x"), "element x: unknown type 'X'"),
    (lambda g: g.add("I", "m", id="J"), "element J: the id is used twice"),
    (lambda g: g.add("I", "m", id="2bad"), "element '2bad': an id must be a name"),
    (lambda g: g.add("0", "p", id="z"), "element z: a 0-junction takes no parameter"),
    (lambda g: g.add("R", id="r"), "element r: an R element needs a parameter"),
    (lambda g: g.add("C", "1/ k s", id="c"), "element c, field param: '1/ k s' is not a valid"),
    (lambda g: g.add("C", "k^2", id="c"),
     "element c, field param: 'k\\^2' is not a valid .* write \\*\\*"),
    (lambda g: g.add("R", "r", id="r", state="q"), "element r: state 'q' is not allowed"),
    (lambda g: g.add("I", "m", id="i", state="p i"), "element i: state 'p i' is not allowed"),
    (lambda g: g.add("TF", "n", id="t", law="n*x"), "element t: only I, C and R elements"),
    (lambda g: g.add("I", "m", id="i", pos="here"), "element i: pos must be"),
    (lambda g: g.connect("J", "nowhere"), "bond b1: element 'nowhere' does not exist"),
    (lambda g: g.connect("J", "J"), "bond b1: joins element J to itself"),
    (lambda g: g.connect("J", "F", "b 1"), "bond 'b 1': an id must be a name"),
], ids=lambda x: x if isinstance(x, str) else "")
def test_building_errors_name_the_element_or_bond(call, message):
    g = bgt.BondGraph()
    g.add("1", id="J")
    g.add("Se", "F0", id="F")
    with pytest.raises(bgt.GraphError, match=message):
        call(g)


def test_a_one_port_takes_one_bond_and_a_two_port_two():
    g = bgt.BondGraph()
    g.add("1", id="A")
    g.add("0", id="B")
    g.add("I", "m", id="mass")
    g.add("TF", "n", id="tf")
    g.connect("A", "mass")
    with pytest.raises(bgt.GraphError, match="bond b2: I element mass is a one-port and has "
                                             "bond b1 already"):
        g.connect("B", "mass")
    g.connect("A", "tf")
    g.connect("tf", "B")
    with pytest.raises(bgt.GraphError, match="two-port tf has two bonds already"):
        g.connect("A", "tf")


def test_two_port_ports_follow_the_bond_direction_unless_given():
    g = bgt.BondGraph()
    for j in ("A", "B", "C", "D"):
        g.add("1", id=j)
    g.add("TF", "n", id="in_out")
    g.add("GY", "r", id="both_in")
    g.add("TF", "m", id="given")
    g.connect("A", "in_out", "p")
    g.connect("in_out", "B", "q")
    assert (g["in_out"].port1, g["in_out"].port2) == ("p", "q")
    g.connect("C", "both_in", "r1")
    g.connect("D", "both_in", "r2")  # port 1 is taken: the second bond in is port 2
    assert (g["both_in"].port1, g["both_in"].port2) == ("r1", "r2")
    g.connect("given", "A", "s", port=1)
    g.connect("B", "given", "t", port=2)
    assert (g["given"].port1, g["given"].port2) == ("s", "t")
    g.add("TF", "k", id="bad")
    with pytest.raises(bgt.GraphError, match="port must be 1 or 2"):
        g.connect("C", "bad", port=3)


def test_port_signs_follow_the_standard_orientation():
    g = bgt.BondGraph()
    g.add("Se", "E", id="src")
    g.add("1", id="J")
    g.add("R", "r", id="res")
    g.add("TF", "n", id="tf")
    g.add("C", "c", id="cap")
    g.connect("src", "J", "b_out_of_source")
    g.connect("res", "J", "b_out_of_R")
    g.connect("J", "tf", "b_into_port1")
    g.connect("tf", "cap", "b_out_of_port2")
    assert g.port_sign("src", "b_out_of_source") == 1
    assert g.port_sign("J", "b_out_of_source") == 1  # a junction: +1 for a bond into it
    assert g.port_sign("res", "b_out_of_R") == -1
    assert g.port_sign("J", "b_out_of_R") == 1
    assert g.port_sign("J", "b_into_port1") == -1
    assert g.port_sign("tf", "b_into_port1") == 1
    assert g.port_sign("tf", "b_out_of_port2") == 1
    assert g.port_sign("cap", "b_out_of_port2") == 1
    g2 = bgt.BondGraph()
    g2.add("Sf", "v", id="src")
    g2.add("0", id="J")
    g2.connect("J", "src")  # into a source: not its standard orientation
    assert g2.port_sign("src", "b1") == -1


def test_validate_reports_incomplete_graphs():
    g = bgt.BondGraph()
    g.add("0", id="J")
    with pytest.raises(bgt.GraphError, match="element J: a 0-junction has no bond"):
        g.validate()
    g.add("TF", "n", id="tf")
    g.connect("J", "tf")
    with pytest.raises(bgt.GraphError, match="element tf: a TF is a two-port and has 1 bonds"):
        g.validate()
    g.add("1", id="K")
    g.connect("tf", "K")
    g.add("C", "c", id="c1", state="x")
    g.add("C", "c", id="c2", state="x")
    g.connect("J", "c1")
    g.connect("K", "c2")
    with pytest.raises(bgt.GraphError, match="state name 'x' is used by two storage elements "
                                             r"\(c1, c2\)"):
        g.validate()


def test_a_state_may_not_be_named_like_a_parameter():
    g = bgt.BondGraph()
    g.add("Se", "F", id="push")
    g.add("1", id="J")
    g.add("I", "m", id="mass", state="m")
    g.chain("push", "J", "mass")
    with pytest.raises(bgt.GraphError, match="element mass: its parameter uses 'm', which is "
                                             "the state of mass"):
        g.validate()


def test_parameters_inputs_and_declared_inputs():
    g = bgt.BondGraph()
    g.add("Sf", "u*delta", id="steer")
    g.add("1", id="J")
    g.add("R", "c", id="tyre")
    g.add("I", "m", id="body")
    g.chain("steer", "J", "tyre")
    g.connect("J", "body")
    names = lambda syms: [s.name for s in syms]  # noqa: E731
    assert names(g.inputs()) == ["delta", "u"]
    assert names(g.parameters()) == ["c", "m"]
    g.declare_inputs("delta")
    assert names(g.inputs()) == ["delta"]
    assert names(g.parameters()) == ["c", "m", "u"]
    with pytest.raises(bgt.GraphError, match="input 'speed' is not a symbol of any source"):
        g.declare_inputs("speed")


def test_copy_is_independent_and_equal():
    g = ex.dc_motor_gear()
    h = g.copy()
    assert h.to_dict() == g.to_dict()
    h.add("R", "extra", id="extra")
    assert "extra" not in g.elements
    assert h["gear"].port1 == g["gear"].port1 and h["gear"] is not g["gear"]


def test_getitem_names_the_missing_element():
    with pytest.raises(bgt.GraphError, match="no element 'ghost' in graph"):
        ex.series_rlc()["ghost"]


def test_bond_numbers_are_the_drawn_labels():
    g = ex.series_rlc()
    assert g.bond_number("b3") == "3" and g.bond_index("b3") == 3
    g.add("R", "r2", id="r2")
    g.connect("J", "r2", "extra")
    assert g.bond_number("extra") == "extra" and g.bond_index("extra") == 5


# -- names and expressions -------------------------------------------------------------------
@pytest.mark.parametrize("text", ["E", "I", "S", "N", "Q", "O", "pi", "beta", "gamma", "zeta"])
def test_every_name_is_a_plain_real_symbol(text):
    expr = parse_expr(text)
    assert expr == sp.Symbol(text, real=True)
    assert isinstance(expr, sp.Symbol)


def test_expressions_with_builtin_looking_names_stay_symbolic():
    expr = parse_expr("E*I/(S + N)")
    E, I, S, N = (symbol(n) for n in "EISN")  # noqa: E741
    assert expr == E * I / (S + N)
    assert expr.subs({E: 2, I: 3, S: 1, N: 0}) == 6  # not Euler's number nor sqrt(-1)
    assert parse_expr("sqrt(k)*cos(theta)") == sp.sqrt(symbol("k")) * sp.cos(symbol("theta"))
    assert parse_expr("0.5") == sp.Rational(1, 2)
    assert parse_expr(2) == 2


@pytest.mark.parametrize("text", ["", "a b", "k^2", "__import__('os')", "a,b", "sin", "1/(k",
                                  "lambda"])
def test_invalid_expressions_are_refused(text):
    with pytest.raises(bgt.GraphError, match="not"):
        parse_expr(text, "element x: parameter")


def test_names_and_articles():
    assert is_name("p_body") and is_name("E") and not is_name("1a") and not is_name("for")
    assert not is_name(3) and not is_name("a-b")
    assert [article(t) for t in ("I", "R", "Se", "Sf", "MTF", "C", "TF", "GY", "0")] == \
        ["an", "an", "an", "an", "an", "a", "a", "a", "a"]
    assert Element("m", "I", parse_expr("m")).article == "an"


def test_a_nonlinear_law_is_parsed_in_the_element_variable():
    g = bgt.BondGraph()
    g.add("C", "1/k", id="spring", law="k*q_spring + k3*q_spring**3")
    el = g["spring"]
    assert el.law_variable == symbol("q_spring") and not el.is_linear
    assert el.law.free_symbols == {symbol("k"), symbol("k3"), symbol("q_spring")}
    g.add("R", "c", id="d", law="c2*f_d*Abs(f_d)")
    assert g["d"].law_variable == symbol("f_d")
    assert symbol("f_d") not in g.parameters() and symbol("q_spring") not in g.parameters()
