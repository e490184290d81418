"""One small graph per step of the procedure (every name in RULES), read from the trace.

Each test builds a graph where that step must happen and asserts that the trace names it with
the element and bond, and why. The hidden derivative causality of the chapter's "ring of
junctions" and of graphs whose integral choice dead-ends later are here too, with bridge
circuits that the procedure must solve without a causal loop.
"""

from __future__ import annotations

import pytest
import sympy as sp

import bondgraph_teach as bgt
from bondgraph_teach import examples as ex
from bondgraph_teach.causality import RULES, assign_causality, procedure


def steps(result, rule):
    return [s for s in result.trace if s.rule == rule]


def graph(name, elements, bonds):
    """A graph from [(id, type, param)] and [(source, target, id, port)]."""
    g = bgt.BondGraph(name)
    for eid, kind, param in elements:
        g.add(kind, param, id=eid)
    for source, target, bid, port in bonds:
        g.connect(source, target, bid, port=port)
    return g


def chapter_ring() -> bgt.BondGraph:
    """The causality chapter's "ring of junctions" (book/causality.ipynb, section 3.6)."""
    ring = bgt.BondGraph("a ring of junctions")
    for j, kind in (("A", "0"), ("B", "1"), ("Cj", "0"), ("D", "1")):
        ring.add(kind, id=j)
    ring.add("Se", "V", id="V")
    ring.add("R", "R_1", id="R1")
    ring.add("R", "R_2", id="R2")
    ring.add("C", "C_1", id="C1")
    for a, b in (("V", "B"), ("A", "B"), ("B", "Cj"), ("Cj", "D"), ("D", "A"), ("A", "R1"),
                 ("Cj", "R2"), ("D", "C1")):
        ring.connect(a, b)
    return ring


def wheatstone(meter: str) -> bgt.BondGraph:
    """A voltage source across a Wheatstone bridge R1-R3 / R2-R4 with a C or an I as the
    bridge arm between the nodes b and c (ground eliminated)."""
    g = bgt.BondGraph("Wheatstone bridge")
    g.add("Se", "V", id="V")
    for node in "abc":
        g.add("0", id=node)
    g.connect("V", "a")
    for r, x, y in (("R1", "a", "b"), ("R2", "a", "c")):
        g.add("1", id=f"J{r}")
        g.add("R", r, id=r)
        g.chain(x, f"J{r}", y)
        g.connect(f"J{r}", r)
    for r, x in (("R3", "b"), ("R4", "c")):
        g.add("R", r, id=r)
        g.connect(x, r)
    g.add("1", id="Jm")
    g.add(meter, "L" if meter == "I" else "C_m", id="meter")
    g.chain("b", "Jm", "c")
    g.connect("Jm", "meter")
    return g


def gyrator_ring() -> bgt.BondGraph:
    """Two 0-junctions joined by a bond and, around a ring, by a GY, with a mass on one."""
    return graph("gyrator ring", [("J0", "0", None), ("J1", "0", None), ("GY", "GY", "g"),
                                  ("mass", "I", "m")],
                 [("J1", "J0", "b1", None), ("GY", "J0", "b2", 1), ("J1", "GY", "b3", 2),
                  ("mass", "J1", "b4", None)])


# -- one test per rule ------------------------------------------------------------------------
def test_every_rule_has_a_test_below():
    assert set(RULES) == {"source", "open junction", "junction", "junction-last", "two-port",
                          "storage", "R arbitrary", "R reversal", "internal bond",
                          "causal loop check"}


def test_source():
    first = assign_causality(ex.series_rlc()).trace[0]
    assert (first.rule, first.element, first.bond, first.assigned) == \
        ("source", "source", "b1", "stroke at J")
    assert first.why.startswith("Se source imposes the effort of bond 1")


def test_open_junction():
    g = graph("open end", [("F", "Se", "F"), ("J", "1", None), ("mass", "I", "m"),
                           ("split", "0", None), ("end", "1", None)],
              [("F", "J", "b1", None), ("J", "mass", "b2", None), ("J", "split", "b3", None),
               ("split", "end", "b4", None)])
    (step,) = steps(assign_causality(g), "open junction")
    assert (step.element, step.bond, step.assigned) == ("end", "b4", "stroke at split")
    assert "has bond 4 only" in step.why and "its effort zero" in step.why


def test_storage_and_junction():
    r = assign_causality(ex.mass_spring_damper())
    storage = steps(r, "storage")
    assert [(s.element, s.bond) for s in storage] == [("mass", "b2")]
    assert "I mass gets integral causality" in storage[0].why
    junction = steps(r, "junction")
    assert [(s.element, s.bond) for s in junction] == [("J", "b3"), ("J", "b4")]
    assert "1-junction J takes its flow from bond 2" in junction[0].why


def test_junction_last():
    g = graph("push a mass", [("F", "Se", "F"), ("J", "1", None), ("mass", "I", "m")],
              [("F", "J", "b1", None), ("J", "mass", "b2", None)])
    (step,) = steps(assign_causality(g), "junction-last")
    assert (step.element, step.bond, step.assigned) == ("J", "b2", "stroke at mass")
    assert "I mass is in integral causality" in step.why


def test_two_port():
    r = assign_causality(ex.lever())
    (step,) = steps(r, "two-port")
    assert step.element == "lever" and "takes effort in at exactly one port" in step.why
    gy = steps(assign_causality(gyrator_ring()), "junction")
    assert gy  # the gyrator's strokes came through the junctions here


def test_r_arbitrary():
    r = assign_causality(ex.resistor_ladder())
    (step,) = steps(r, "R arbitrary")
    far = r.graph.bonds[step.bond].other("R1")
    assert (step.element, step.assigned) == ("R1", f"stroke at {far}")
    assert "arbitrary causality, resistive" in step.why


def test_r_reversal_after_a_contradiction_later():
    # J0 (a 1-junction) is joined to J1 directly and through a GY; a resistive R1 on J0 runs
    # into the gyrator's rule further on, so it is reversed (conductive).
    g = graph("R reversal", [("J0", "1", None), ("J1", "0", None), ("J2", "0", None),
                             ("GY", "GY", "g"), ("R1", "R", "r"), ("C2", "C", "c")],
              [("J1", "J0", "b1", None), ("J2", "J0", "b2", None), ("GY", "J0", "b3", 1),
               ("J1", "GY", "b4", 2), ("R1", "J0", "b5", None), ("C2", "J2", "b6", None)])
    r = assign_causality(g)
    (step,) = steps(r, "R reversal")
    assert (step.element, step.bond, step.assigned) == ("R1", "b5", "stroke at R1")
    assert "led to a contradiction later" in step.why and "reversed: conductive" in step.why
    assert r.r_causality == {"R1": "conductive"} and r.arbitrary == ["R1"]
    assert r.integral == ["C2"] and not r.causal_loops


def test_internal_bond_and_its_reversal():
    # Three 0-junctions with nothing on them but a GY: only internal bonds, and the first
    # stroke at J0 contradicts the gyrator, so it goes to J1.
    g = graph("internal", [("J0", "0", None), ("J1", "0", None), ("J2", "0", None),
                           ("GY", "GY", "g")],
              [("J1", "J0", "b1", None), ("J2", "J0", "b2", None), ("J2", "J0", "b3", None),
               ("GY", "J0", "b4", 1), ("J1", "GY", "b5", 2)])
    r = assign_causality(g)
    internal = steps(r, "internal bond")
    assert [(s.element, s.bond) for s in internal] == [("J1", "b1"), ("J0", "b2")]
    assert internal[0].why.startswith("reversed (the stroke at J0 led to a contradiction")
    assert "arbitrary stroke at J0" in internal[1].why
    # J0 and J2, joined by two bonds, pass their efforts round: a causal loop nothing avoids
    assert [set(x) for x in r.causal_loops] == [{"J0", "J2"}]


def test_causal_loop_check():
    r = assign_causality(ex.mass_spring_damper())
    last = r.trace[-1]
    assert (last.rule, last.element, last.bond, last.assigned) == \
        ("causal loop check", None, None, "none")
    g = graph("loop", [("s", "Se", "E"), ("A", "1", None), ("B", "0", None), ("f", "Sf", "F")],
              [("s", "A", "b1", None), ("A", "B", "x", None), ("A", "B", "y", None),
               ("f", "B", "b4", None)])
    last = assign_causality(g).trace[-1]
    assert last.assigned == "loops found" and "A -> B" in last.why


# -- hidden derivative causality ----------------------------------------------------------------
def test_the_chapters_ring_has_a_hidden_derivative_not_a_causal_loop():
    # The capacitor sits straight across the ideal source (D and B share the source's loop):
    # it cannot be integral. R1 resistive then sets R2 conductive: one R1-R2 algebraic loop.
    r = assign_causality(chapter_ring())
    assert r.causal_loops == []
    assert r.integral == [] and r.derivative == ["C1"]
    assert r.r_causality == {"R1": "resistive", "R2": "conductive"} and r.arbitrary == ["R1"]
    (storage,) = steps(r, "storage")
    assert (storage.element, storage.bond, storage.assigned) == ("C1", "b8", "stroke at C1")
    assert "leads to a causal loop later" in storage.why
    assert "hidden derivative causality" in storage.why
    eq = chapter_ring().state_equations()
    assert list(eq.states) == []


def test_a_dead_end_later_puts_the_storage_element_in_derivative_causality():
    r = assign_causality(gyrator_ring())
    (storage,) = steps(r, "storage")
    assert storage.element == "mass" and "leads to a contradiction later" in storage.why
    assert r.derivative == ["mass"] and not r.causal_loops


@pytest.mark.parametrize("meter", ["C", "I"])
def test_wheatstone_bridges_are_solvable(meter):
    g = wheatstone(meter)
    r = assign_causality(g)
    assert r.integral == ["meter"] and r.derivative == [] and r.causal_loops == []
    assert r.arbitrary  # the bridge's resistors form algebraic loops
    eq = g.state_equations()
    (state,) = eq.states
    V, R1, R2, R3, R4 = (sp.Symbol(n, real=True) for n in ("V", "R1", "R2", "R3", "R4"))
    # Thevenin between b and c: V_th = V (R2 R3 - R1 R4) / ((R1 + R3)(R2 + R4)),
    # R_th = R1 || R3 + R2 || R4.
    v_th = V * (R2 * R3 - R1 * R4) / ((R1 + R3) * (R2 + R4))
    r_th = R1 * R3 / (R1 + R3) + R2 * R4 / (R2 + R4)
    if meter == "C":  # dq/dt = (V_th - q/C) / R_th
        expected = (v_th - state / sp.Symbol("C_m", real=True)) / r_th
    else:  # dp/dt = V_th - R_th p / L
        expected = v_th - r_th * state / sp.Symbol("L", real=True)
    assert sp.simplify(eq.rhs[0] - expected) == 0


# -- options, limits and refusals -------------------------------------------------------------
def test_fixed_storage_causality():
    g = ex.rigid_masses()
    r = assign_causality(g, storage={"mass2": "integral"})
    assert r.integral == ["mass2", "spring"] and r.derivative == ["mass1"]
    assert "given integral causality, as asked" in steps(r, "storage")[0].why
    with pytest.raises(bgt.CausalityConflict, match="mass1 integral, mass2 integral"):
        assign_causality(g, storage={"mass1": "integral", "mass2": "integral"})
    with pytest.raises(bgt.GraphError, match="'J' is not a storage element"):
        assign_causality(g, storage={"J": "integral"})
    with pytest.raises(bgt.GraphError, match="neither 'integral' nor 'derivative'"):
        assign_causality(g, storage={"mass1": "derivativ"})


def test_fixed_derivative_storage_that_propagation_makes_integral_is_refused():
    g = graph("push a mass", [("F", "Se", "F"), ("J", "1", None), ("mass", "I", "m")],
              [("F", "J", "b1", None), ("J", "mass", "b2", None)])
    with pytest.raises(bgt.CausalityConflict, match="reached by propagation in integral"):
        assign_causality(g, storage={"mass": "derivative"})


def test_without_budget_the_first_assignment_is_kept(monkeypatch):
    # With no backtracking budget the procedure keeps its first complete assignment and
    # reports its causal loop; with no runs left for the hidden search, likewise.
    monkeypatch.setattr(procedure, "HIDDEN_BUDGET", 0)
    r = assign_causality(chapter_ring())
    assert r.integral == ["C1"] and r.causal_loops
    monkeypatch.setattr(procedure, "CHOICE_BUDGET", 0)
    assert assign_causality(chapter_ring()).causal_loops


def test_a_dead_end_without_a_way_out_is_a_conflict(monkeypatch):
    monkeypatch.setattr(procedure, "HIDDEN_BUDGET", 0)
    with pytest.raises(bgt.CausalityConflict, match="no causal assignment exists"):
        assign_causality(gyrator_ring())


def test_the_hidden_search_keeps_looking_for_more_integral_storage():
    # Found by the property test: in one insertion order the first storage element tried in
    # derivative causality forces three more into it; putting two others in derivative
    # causality leaves two integral, and the search must find that whatever the order.
    elements = [("J0", "1", None), ("J1", "0", None), ("J2", "1", None), ("J3", "0", None),
                ("C1", "C", "c1"), ("I2", "I", "m2"), ("I3", "I", "m3"), ("I4", "I", "m4")]
    bonds = [("J1", "J0", "b1", None), ("J2", "J1", "b2", None), ("J3", "J0", "b3", None),
             ("J1", "J0", "b4", None), ("J1", "J0", "b5", None), ("C1", "J0", "b6", None),
             ("I2", "J2", "b7", None), ("I3", "J2", "b8", None), ("I4", "J3", "b9", None)]
    swapped = elements[:6] + [elements[7], elements[6]]
    for order in (elements, swapped):
        r = assign_causality(graph("two orders", order, bonds))
        assert len(r.integral) == 2 and not r.causal_loops, r
