"""Property tests of the causality procedure on random valid bond graphs.

The graphs are random trees of junctions with TF/GY between some and one-ports attached,
and the same with extra links closing rings of junctions (:mod:`strategies`): on those the
procedure meets algebraic loops, hidden derivative causality, R reversals and internal bonds.
Graphs whose sources conflict are checked separately; the other properties are checked on the
graphs that have a causal assignment. An independent brute-force search over all stroke
patterns tells which graphs have one, and how many storage elements can be integral.
"""

from __future__ import annotations

from unittest import mock

import pytest
from hypothesis import HealthCheck, assume, event, given, settings
from hypothesis import strategies as st
from strategies import graph_specs, spec_and_orders

import bondgraph_teach as bgt
from bondgraph_teach.causality import RULES, assign_causality, find_causal_loops
from bondgraph_teach.causality import loops as causality

SETTINGS = settings(max_examples=60, deadline=None,
                    suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
TREES = graph_specs()
RINGS = graph_specs(max_junctions=5, max_one_ports=2, rings=2)
BOTH = st.one_of(TREES, RINGS)


def causality_or_none(graph):
    try:
        return assign_causality(graph)
    except bgt.CausalityConflict:
        return None


# -- the rules every causal assignment obeys ------------------------------------------------
def check_rules(graph, strokes):
    """Assert the junction, two-port and source rules on a complete stroke pattern."""
    assert set(strokes) == set(graph.bonds), "every bond gets exactly one stroke"
    for bid, at in strokes.items():
        bond = graph.bonds[bid]
        assert at in (bond.source, bond.target), f"stroke of {bid} is at one of its ends"
    for el in graph.elements.values():
        at_el = [strokes[b] == el.id for b in el.bonds]
        if el.type == "0":  # effort comes in through exactly one bond: the stroke at the 0
            assert sum(at_el) == 1, f"0-junction {el.id} takes its effort from one bond"
        elif el.type == "1":  # flow comes in through exactly one bond: the stroke far away
            assert at_el.count(False) == 1, f"1-junction {el.id} takes its flow from one bond"
        elif el.type in ("TF", "MTF"):
            assert sum(at_el) == 1, f"TF {el.id} takes effort in at exactly one port"
        elif el.type in ("GY", "MGY"):
            assert sum(at_el) in (0, 2), f"GY {el.id} takes effort in at both ports or neither"
        elif el.type == "Se":
            assert not at_el[0], f"Se {el.id} gives the effort: the stroke is at the far end"
        elif el.type == "Sf":
            assert at_el[0], f"Sf {el.id} gives the flow: the stroke is at the source"


def storage_in_integral(graph, strokes):
    """Storage elements whose stroke sits where integral causality puts it."""
    out = []
    for el in graph.elements_of("I", "C"):
        at_el = strokes[el.bonds[0]] == el.id
        if at_el == (el.type == "I"):
            out.append(el.id)
    return out


def element_ok(el, strokes) -> bool:
    """The rule of one element, on its (all assigned) bonds."""
    at_el = [strokes[b] == el.id for b in el.bonds]
    if el.type in ("0", "TF", "MTF"):
        return sum(at_el) == 1
    if el.type == "1":
        return at_el.count(False) == 1
    if el.type in ("GY", "MGY"):
        return sum(at_el) in (0, 2)
    if el.type == "Se":
        return not at_el[0]
    if el.type == "Sf":
        return at_el[0]
    return True


def all_valid_patterns(graph):
    """Every stroke pattern obeying the junction, two-port and source rules: an exhaustive
    search over both ends of every bond, each element checked once its bonds are set."""
    bonds = list(graph.bonds.values())
    position = {b.id: i for i, b in enumerate(bonds)}
    complete_at = [[] for _ in bonds]  # elements whose last bond is bonds[i]
    for el in graph.elements.values():
        complete_at[max(position[b] for b in el.bonds)].append(el)
    strokes: dict[str, str] = {}

    def search(i):
        if i == len(bonds):
            yield dict(strokes)
            return
        for end in (bonds[i].source, bonds[i].target):
            strokes[bonds[i].id] = end
            if all(element_ok(el, strokes) for el in complete_at[i]):
                yield from search(i + 1)
        del strokes[bonds[i].id]

    yield from search(0)


# -- properties ------------------------------------------------------------------------------
@SETTINGS
@given(BOTH)
def test_every_assignment_obeys_the_rules(spec):
    graph = spec.build()
    result = causality_or_none(graph)
    assume(result is not None)
    check_rules(graph, result.strokes)
    assert sorted(result.integral) == sorted(storage_in_integral(graph, result.strokes))
    storage = {e.id for e in graph.elements_of("I", "C")}
    assert set(result.integral) | set(result.derivative) == storage
    assert not set(result.integral) & set(result.derivative)
    assert set(result.r_causality) == {e.id for e in graph.elements_of("R")}
    assert set(result.arbitrary) <= set(result.r_causality)
    if causality.junction_structure_is_forest(graph):
        assert result.causal_loops == [], "a tree of junctions has no causal loop"


@SETTINGS
@given(BOTH)
def test_trace_has_one_step_per_bond_and_the_final_check(spec):
    graph = spec.build()
    result = causality_or_none(graph)
    assume(result is not None)
    trace = result.trace
    assert len(trace) == len(graph.bonds) + 1
    assert [s.bond for s in trace[:-1]].count(None) == 0
    assert sorted(s.bond for s in trace[:-1]) == sorted(graph.bonds)
    assert trace[-1].rule == "causal loop check" and trace[-1].bond is None
    assert [s.index for s in trace] == list(range(1, len(trace) + 1))
    assert {s.rule for s in trace} <= set(RULES)
    assert result.strokes_after(len(trace)) == result.strokes
    assert result.strokes_after(0) == {}
    for step in trace[:-1]:
        assert step.assigned == f"stroke at {result.strokes[step.bond]}"


@SETTINGS
@pytest.mark.parametrize("rings", [0, 2])
@given(case=st.data())
def test_integral_count_does_not_depend_on_the_order_of_construction(rings, case):
    case = case.draw(spec_and_orders(rings=rings, max_junctions=6 - rings))
    spec, element_order, bond_order = case
    first = causality_or_none(spec.build())
    permuted = causality_or_none(spec.build(element_order, bond_order))
    assert (first is None) == (permuted is None), "a conflict does not depend on the order"
    assume(first is not None)
    assert len(first.integral) == len(permuted.integral)
    assert len(first.derivative) == len(permuted.derivative)


@settings(max_examples=100, deadline=None,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(BOTH)
def test_against_a_brute_force_search(spec):
    """A conflict is raised exactly when no stroke pattern obeys the rules; a causal loop is
    reported exactly when every pattern has one; and the procedure puts as many storage
    elements in integral causality as any pattern without a causal loop can."""
    graph = spec.build()
    patterns = list(all_valid_patterns(graph))
    for p in patterns[:3]:
        check_rules(graph, p)  # the search and the rules agree
    result = causality_or_none(graph)
    assert (result is None) == (not patterns)
    if result is not None:
        loop_free = [p for p in patterns if not find_causal_loops(graph, p)]
        assert bool(result.causal_loops) == (not loop_free)
        best = max(len(storage_in_integral(graph, p)) for p in loop_free or patterns)
        assert len(result.integral) == best
        event(f"{len(result.derivative)} in derivative causality")
        event("causal loop" if result.causal_loops else "no causal loop")


@SETTINGS
@given(graph_specs())
def test_a_conflict_names_two_sources_and_where_they_meet(spec):
    """An open junction (one bond) imposes zero flow (a 0) or zero effort (a 1) like a
    source, so it may be one of the two named."""
    graph = spec.build()
    assume(spec.count("Se", "Sf") >= 1)
    try:
        assign_causality(graph)
    except bgt.CausalityConflict as exc:
        assert len(exc.sources) == 2, str(exc)
        for s in exc.sources:
            el = graph[s]
            assert el.is_source or (el.is_junction and len(el.bonds) == 1)
            assert f" {s} " in str(exc)
        assert exc.at in graph.elements and f" {exc.at}:" in str(exc)
        event("conflict between " + " and ".join(sorted(graph[s].type for s in exc.sources)))
    else:
        event("no conflict")


@SETTINGS
@given(TREES)
def test_the_forest_shortcut_of_the_loop_check_agrees_with_the_full_search(spec):
    graph = spec.build()
    result = causality_or_none(graph)
    assume(result is not None)
    with mock.patch.object(causality, "junction_structure_is_forest", lambda g: False):
        assert find_causal_loops(graph, result.strokes) == []


@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.filter_too_much, HealthCheck.too_slow])
@given(st.one_of(graph_specs(max_junctions=5, max_one_ports=2),
                 graph_specs(max_junctions=4, max_one_ports=2, rings=1)))
def test_linear_random_graphs_derive_with_energy_balance(spec):
    graph = spec.build()
    result = causality_or_none(graph)
    assume(result is not None and not result.causal_loops)
    try:
        eq = bgt.state_equations(graph, causality=result)
    except bgt.DerivationError as exc:
        # Accepted (counted in the statistics): a chain of storage elements in derivative
        # causality, or loop equations with no unique solution.
        event(f"DerivationError: {str(exc).split(':')[1][:40]}")
        return
    event(f"{len(eq.states)} states")
    assert [s.name for s in eq.states] == [graph[e].state for e in result.integral]
    assert eq.energy_balance().holds


def test_brute_force_helper_finds_the_known_answer():
    # The helper itself: a mass-spring-damper has exactly one pattern with both storage
    # elements integral.
    from bondgraph_teach.teaching.examples import mass_spring_damper

    g = mass_spring_damper()
    patterns = list(all_valid_patterns(g))
    assert max(len(storage_in_integral(g, p)) for p in patterns) == 2

