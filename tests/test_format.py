"""The ``bg-neutral-1`` file format: round trips, load/save and every validation error."""

from __future__ import annotations

import copy
import json

import pytest
from hypothesis import given, settings
from strategies import graph_specs

import bondgraph_teach as bgt
from bondgraph_teach import examples as ex
from bondgraph_teach.core.elements import symbol

# The example of bondgraph-format.md, verbatim.
FORMAT_EXAMPLE = {
    "format": "bg-neutral-1",
    "id": "quarter_car_1dof",
    "title": "Quarter car, 1 DOF",
    "elements": [
        {"id": "road", "type": "Sf", "param": "v_r"},
        {"id": "J0", "type": "0"},
        {"id": "Jrel", "type": "1"},
        {"id": "spring", "type": "C", "param": "c_s", "state": "q_s"},
        {"id": "damper", "type": "R", "param": "b_s"},
        {"id": "Jbody", "type": "1"},
        {"id": "body", "type": "I", "param": "m_s", "state": "p_m"},
    ],
    "bonds": [
        {"id": "b1", "from": "road", "to": "J0"},
        {"id": "b2", "from": "J0", "to": "Jrel"},
        {"id": "b3", "from": "Jrel", "to": "spring"},
        {"id": "b4", "from": "Jrel", "to": "damper"},
        {"id": "b5", "from": "J0", "to": "Jbody"},
        {"id": "b6", "from": "Jbody", "to": "body"},
    ],
}

# A graph with a two-port, labels and positions, for the two-port rules.
LEVER = {
    "format": "bg-neutral-1",
    "id": "lever",
    "elements": [
        {"id": "push", "type": "Se", "param": "F", "label": "force", "pos": [0.0, 1.0]},
        {"id": "arm", "type": "TF", "param": "a/b", "port1": "b1", "port2": "b2"},
        {"id": "mass", "type": "I", "param": "m"},
    ],
    "bonds": [{"id": "b1", "from": "push", "to": "arm"}, {"id": "b2", "from": "arm", "to": "mass"}],
}


def test_round_trip_of_the_format_example():
    g = bgt.BondGraph.from_dict(copy.deepcopy(FORMAT_EXAMPLE))
    assert g.to_dict() == FORMAT_EXAMPLE
    assert g["spring"].state == "q_s" and g["body"].state == "p_m"
    assert g.to_dict() == ex.quarter_car_1dof().to_dict()  # the builder is the same graph


def test_round_trip_keeps_two_ports_labels_positions_and_omitted_states():
    g = bgt.BondGraph.from_dict(copy.deepcopy(LEVER))
    assert g.to_dict() == LEVER  # no "state" added for the mass: it was not given
    assert g["mass"].state == "p_mass"
    assert (g["arm"].port1, g["arm"].port2) == ("b1", "b2")
    assert g["push"].label == "force" and g["push"].pos == (0.0, 1.0)


def test_ports_may_be_given_against_the_bond_direction():
    doc = copy.deepcopy(LEVER)
    doc["elements"][1].update(port1="b2", port2="b1")
    g = bgt.BondGraph.from_dict(doc)
    assert (g["arm"].port1, g["arm"].port2) == ("b2", "b1")
    assert g.port_sign("arm", "b2") == -1  # out of port 1: against its standard orientation
    assert g.to_dict() == doc


@settings(max_examples=40, deadline=None)
@given(graph_specs())
def test_round_trip_of_random_graphs(spec):
    d = spec.build().to_dict()
    assert bgt.BondGraph.from_dict(json.loads(json.dumps(d))).to_dict() == d


@pytest.mark.parametrize("build", [ex.quarter_car_2dof, ex.dc_motor_gear, ex.two_tanks,
                                   ex.gear_train, lambda: ex.msd_chain(3)])
def test_round_trip_of_the_examples_keeps_their_equations(build, tmp_path):
    g = build()
    path = tmp_path / "graph.json"
    bgt.save(g, path)
    assert json.loads(path.read_text()) == g.to_dict()
    h = bgt.load(path)
    assert h.to_dict() == g.to_dict()
    assert h.state_equations().rhs == g.state_equations().rhs


def test_load_reports_invalid_json(tmp_path):
    path = tmp_path / "broken.json"
    path.write_text('{"format": "bg-neutral-1",\n "elements": [}')
    with pytest.raises(bgt.FormatError, match="broken.json: not valid JSON"):
        bgt.load(path)


def test_names_like_e_i_s_n_stay_plain_symbols():
    doc = copy.deepcopy(FORMAT_EXAMPLE)
    doc["elements"][3]["param"] = "1/(E*I)"
    doc["elements"][4]["param"] = "S"
    doc["elements"][6]["param"] = "N"
    g = bgt.BondGraph.from_dict(doc)
    E, I, S, N = (symbol(n) for n in "EISN")  # noqa: E741
    assert g["spring"].param == 1 / (E * I)
    assert g["damper"].param == S and g["body"].param == N
    assert g.to_dict() == doc
    eq = g.state_equations()
    assert set(eq.parameters) == {E, I, S, N}
    assert eq.rhs[1].subs({E: 1, I: 1, S: 0, N: 1, symbol("q_s"): 2}) == 2


def test_a_nonlinear_law_cannot_be_written():
    g = ex.mass_spring_damper()
    g.add("C", "1/k2", id="hard", law="k2*q_hard + k3*q_hard**3")
    g.connect("J", "hard")
    with pytest.raises(bgt.FormatError, match="element hard: has a nonlinear law"):
        g.to_dict()
    with pytest.raises(bgt.FormatError, match="element hard"):
        bgt.save(g, "/nonexistent/never-written.json")


# -- every error a reader must report ----------------------------------------------------------
def mutated(base, change):
    doc = copy.deepcopy(base)
    change(doc)
    return doc


def element(doc, eid):
    return next(e for e in doc["elements"] if e["id"] == eid)


ERRORS = [
    # unknown format or type
    ("format", lambda d: d.update(format="bg-neutral-2"), "unknown format 'bg-neutral-2'"),
    ("no format", lambda d: d.pop("format"), "unknown format None"),
    ("type", lambda d: element(d, "damper").update(type="Q"), "element damper: unknown type 'Q'"),
    # duplicate ids
    ("duplicate element", lambda d: d["elements"].append({"id": "J0", "type": "1"}),
     "element J0: duplicate id"),
    ("duplicate bond", lambda d: d["bonds"].append({"id": "b2", "from": "J0", "to": "Jbody"}),
     "bond b2: duplicate id"),
    # a bond naming a missing element, a bond from an element to itself
    ("missing element", lambda d: d["bonds"][3].update(to="dashpot"),
     "bond b4: element 'dashpot' does not exist"),
    ("self bond", lambda d: d["bonds"].append({"id": "b7", "from": "J0", "to": "J0"}),
     "bond b7: joins element J0 to itself"),
    # a one-port with other than one bond
    ("one-port, two bonds", lambda d: d["bonds"].append({"id": "b7", "from": "J0", "to": "body"}),
     r"element body: an I is a one-port and has more than one bond \(b6, b7\)"),
    ("one-port, no bond", lambda d: d["elements"].append({"id": "m2", "type": "I",
                                                           "param": "m"}),
     "element m2: an I is a one-port and has 0 bonds"),
    # a junction with no bond
    ("junction, no bond", lambda d: d["elements"].append({"id": "J9", "type": "0"}),
     "element J9: a 0-junction has no bond"),
    # a param or state that is not a valid name or expression
    ("param", lambda d: element(d, "damper").update(param="b s"),
     "element damper, field param: 'b s' is not a valid name or expression: two terms"),
    ("param power", lambda d: element(d, "damper").update(param="b_s^2"),
     r"element damper, field param: 'b_s\^2' is not a valid .* write \*\*"),
    ("param code", lambda d: element(d, "damper").update(param="__import__('os')"),
     "element damper, field param: .* is not a valid .*__import__ is not a known function"),
    ("param not a string", lambda d: element(d, "damper").update(param=3),
     "element damper: param must be a string, not 3"),
    ("param missing", lambda d: element(d, "damper").pop("param"),
     "element damper: an R needs a 'param'"),
    ("state", lambda d: element(d, "spring").update(state="q s"),
     "element spring: state 'q s' is not allowed"),
    ("state not a string", lambda d: element(d, "spring").update(state=7),
     "element spring: state 7 is not allowed"),
    ("state on an R", lambda d: element(d, "damper").update(state="x"),
     r"element damper: state 'x' is not allowed \(only I and C have a state\)"),
    ("duplicate state", lambda d: element(d, "body").update(state="q_s"),
     "state name 'q_s' is used by two storage elements"),
    # other malformed documents
    ("element id", lambda d: element(d, "damper").update(id="dam per"),
     "element 'dam per': id is not a valid name"),
    ("bond id", lambda d: d["bonds"][0].update(id="b 1"), "bond 'b 1': id is not a valid name"),
    ("bond end", lambda d: d["bonds"][0].update({"from": ["road"]}),
     r"bond b1: 'from' must be an element id, not \['road'\]"),
    ("bond fields", lambda d: d["bonds"][0].pop("to"), r"bonds\[0\] needs 'id', 'from' and 'to'"),
    ("element fields", lambda d: d["elements"][0].pop("type"),
     r"elements\[0\] needs an 'id' and a 'type'"),
    ("elements list", lambda d: d.update(elements={}), "the document needs a list 'elements'"),
    ("junction param", lambda d: element(d, "J0").update(param="x"),
     "element J0: a 0-junction takes no parameter"),
    ("label", lambda d: element(d, "body").update(label=5),
     "element body: label must be a string"),
    ("pos", lambda d: element(d, "body").update(pos=[1]), r"element body: pos must be \[x, y\]"),
    ("pos too large", lambda d: element(d, "body").update(pos=[10**400, 0]),
     r"element body: pos must be \[x, y\] with two finite numbers"),
    ("graph id", lambda d: d.update(id="quarter car"), "the document's id 'quarter car' is not"),
]


@pytest.mark.parametrize("change, message", [e[1:] for e in ERRORS], ids=[e[0] for e in ERRORS])
def test_validation_errors_name_the_element_or_bond(change, message):
    with pytest.raises(bgt.FormatError, match=message):
        bgt.BondGraph.from_dict(mutated(FORMAT_EXAMPLE, change))


TWO_PORT_ERRORS = [
    ("port1 missing", lambda d: element(d, "arm").pop("port1"),
     "element arm: a TF needs 'port1' and 'port2'"),
    ("port2 missing", lambda d: element(d, "arm").pop("port2"),
     "element arm: a TF needs 'port1' and 'port2'"),
    ("port not its bond", lambda d: element(d, "arm").update(port2="b9"),
     r"bond b2: joins two-port arm but is neither its port1 \(b1\) nor its port2 \(b9\)"),
    ("port names a bond elsewhere", lambda d: (
        d["elements"].extend([{"id": "J", "type": "1"}, {"id": "m2", "type": "I",
                                                         "param": "m2"}]),
        d["bonds"].append({"id": "b3", "from": "J", "to": "m2"}),
        element(d, "mass").update(type="0"), element(d, "mass").pop("param"),
        d["bonds"].append({"id": "b4", "from": "mass", "to": "J"}),
        element(d, "arm").update(port2="b3")),
     "bond b2: joins two-port arm but is neither its port1"),
    ("same bond twice", lambda d: element(d, "arm").update(port2="b1"),
     "element arm: port1 and port2 are the same bond b1"),
    ("port not a name", lambda d: element(d, "arm").update(port1=["b1"]),
     r"element arm: port1 \['b1'\] is not a bond id"),
    ("third bond", lambda d: (d["elements"].append({"id": "m3", "type": "I", "param": "m3"}),
                              d["bonds"].append({"id": "b3", "from": "arm", "to": "m3"})),
     "bond b3: joins two-port arm but is neither its port1"),
    ("one bond only", lambda d: (d["bonds"].pop(), d["elements"].pop()),
     "element arm: port2 'b2' is not one of its bonds"),
    ("modulus", lambda d: element(d, "arm").update(type="MTF", param="r*cos(theta"),
     "element arm, field param: 'r\\*cos\\(theta' is not a valid name or expression"),
]


@pytest.mark.parametrize("change, message", [e[1:] for e in TWO_PORT_ERRORS],
                         ids=[e[0] for e in TWO_PORT_ERRORS])
def test_two_port_errors(change, message):
    with pytest.raises(bgt.FormatError, match=message):
        bgt.BondGraph.from_dict(mutated(LEVER, change))


def test_a_modulated_two_port_takes_an_expression():
    doc = mutated(LEVER, lambda d: element(d, "arm").update(type="MTF", param="r*cos(theta)"))
    g = bgt.BondGraph.from_dict(doc)
    assert g["arm"].param.free_symbols == {symbol("r"), symbol("theta")}
    assert g.to_dict() == doc


def test_not_a_document():
    with pytest.raises(bgt.FormatError, match="must be a JSON object"):
        bgt.BondGraph.from_dict([FORMAT_EXAMPLE])
