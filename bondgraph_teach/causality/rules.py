"""The causal rules: where each element puts the strokes of its bonds, and which strokes break them.

``strokes[bond]`` names the element at the stroke end of a bond: it receives the effort and
gives the flow. The SCAP procedure, the causal-loop search and the exercise checkers all read
the rules from here.

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph()
>>> _ = [g.add("Se", "F", id="F"), g.add("1", id="J"), g.add("I", "m", id="mass")]
>>> _ = g.chain("F", "J", "mass")
>>> source_end(g, "F"), integral_end(g, "mass")
('J', 'mass')
>>> [v.message for v in rule_violations(g, {"b1": "J", "b2": "J"})]
['1-junction J: no bond brings its flow in']
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from ..core.graph import BondGraph

JUNCTION_VARIABLE = {"0": "effort", "1": "flow"}  # what a junction takes in from one bond
GYRATORS = ("GY", "MGY")


def only_bond(graph: BondGraph, element: str) -> str:
    """The bond of a one-port."""
    return graph.elements[element].bonds[0]


def source_end(graph: BondGraph, source: str) -> str:
    """The stroke end a source fixes: an Se gives effort (stroke far away), an Sf receives it."""
    el = graph.elements[source]
    return graph.bonds[el.bonds[0]].other(source) if el.type == "Se" else source


def integral_end(graph: BondGraph, storage: str) -> str:
    """The stroke end of a storage element in integral causality.

    An integral I receives the effort (stroke at the I); an integral C gives it (stroke away).
    """
    el = graph.elements[storage]
    return storage if el.type == "I" else graph.bonds[el.bonds[0]].other(storage)


def derivative_end(graph: BondGraph, storage: str) -> str:
    """The stroke end of a storage element in derivative causality."""
    return graph.bonds[only_bond(graph, storage)].other(integral_end(graph, storage))


def is_integral(graph: BondGraph, storage: str, strokes: Mapping[str, str]) -> bool:
    """True when the storage element's stroke is where integral causality puts it."""
    return strokes[only_bond(graph, storage)] == integral_end(graph, storage)


def gives_effort(element: str, bond: str, strokes: Mapping[str, str]) -> bool:
    """True when ``element`` sets the effort of ``bond`` (the stroke is at the other end)."""
    return strokes[bond] != element


def is_strong(graph: BondGraph, junction: str, bond: str, stroke_at: str) -> bool:
    """True when a stroke at ``stroke_at`` makes ``bond`` bring the junction's variable in.

    A 0-junction takes its effort from the bond whose stroke is at the junction; a 1-junction
    takes its flow from the bond whose stroke is away from it.
    """
    at_junction = stroke_at == junction
    return at_junction if graph.elements[junction].type == "0" else not at_junction


def strong_end(graph: BondGraph, junction: str, bond: str, strong: bool = True) -> str:
    """The stroke end that makes ``bond`` the junction's strong bond (or a weak one)."""
    at_junction = strong if graph.elements[junction].type == "0" else not strong
    return junction if at_junction else graph.bonds[bond].other(junction)


def strong_bonds(graph: BondGraph, junction: str, strokes: Mapping[str, str]) -> list[str]:
    """The bonds of a junction that bring its common variable in (exactly one when valid)."""
    return [b for b in graph.elements[junction].bonds
            if b in strokes and is_strong(graph, junction, b, strokes[b])]


def two_port_end(graph: BondGraph, two_port: str, bond: str, stroke_at: str) -> str:
    """The stroke end of the other port of a TF or GY, given the stroke of ``bond``.

    A TF takes effort in at exactly one port; a GY at both ports or at neither.
    """
    el = graph.elements[two_port]
    other = el.port2 if bond == el.port1 else el.port1
    at_this = stroke_at == two_port
    at_other = at_this if el.type in GYRATORS else not at_this
    return two_port if at_other else graph.bonds[other].other(two_port)


def storage_split(graph: BondGraph, strokes: Mapping[str, str]) -> tuple[list[str], list[str]]:
    """The storage elements in integral and in derivative causality, in graph order."""
    integral, derivative = [], []
    for el in graph.elements.values():
        if el.is_storage:
            (integral if is_integral(graph, el.id, strokes) else derivative).append(el.id)
    return integral, derivative


def r_causality(graph: BondGraph, strokes: Mapping[str, str]) -> dict[str, str]:
    """Each R element: 'resistive' (given the flow) or 'conductive' (given the effort)."""
    return {el.id: "conductive" if strokes[el.bonds[0]] == el.id else "resistive"
            for el in graph.elements.values() if el.type == "R"}


@dataclass(frozen=True)
class Violation:
    """A rule that a stroke pattern breaks: where, what is wrong, and the rule itself."""

    element: str
    bonds: tuple[str, ...]
    message: str
    rule: str


def rule_violations(graph: BondGraph, strokes: Mapping[str, str]) -> list[Violation]:
    """Every source, junction and two-port rule that a complete stroke pattern breaks.

    Sources come first, then junctions, then two-ports, each in graph order.
    """
    out = [v for el in graph.elements.values() if el.is_source
           for v in _source_violation(graph, el.id, strokes)]
    out += [v for el in graph.elements.values() if el.is_junction
            for v in _junction_violation(graph, el.id, strokes)]
    out += [v for el in graph.elements.values() if el.is_two_port
            for v in _two_port_violation(graph, el.id, strokes)]
    return out


def _source_violation(graph: BondGraph, source: str, strokes: Mapping[str, str]):
    b = only_bond(graph, source)
    if strokes[b] == source_end(graph, source):
        return
    n = graph.bond_number(b)
    rule = "a source's causality is fixed: Se gives effort, Sf gives flow"
    if graph.elements[source].type == "Se":
        far = graph.bonds[b].other(source)
        yield Violation(source, (b,), f"Bond {n}: the effort source {source} must give the "
                        f"effort, so the stroke goes at the far end ({far})", rule)
    else:
        yield Violation(source, (b,), f"Bond {n}: the flow source {source} gives the flow, so "
                        f"it receives the effort and the stroke is at {source}", rule)


def _junction_violation(graph: BondGraph, junction: str, strokes: Mapping[str, str]):
    el = graph.elements[junction]
    strong = strong_bonds(graph, junction, strokes)
    if len(strong) == 1:
        return
    var = JUNCTION_VARIABLE[el.type]
    place = ("strokes at the junction" if el.type == "0"
             else "bonds with the stroke away from the junction")
    which = ", ".join(graph.bond_number(b) for b in strong)
    count = f"{len(strong)} bonds ({which}) bring" if strong else "no bond brings"
    yield Violation(junction, tuple(strong or el.bonds), f"{el.type}-junction {junction}: "
                    f"{count} its {var} in", f"a {el.type}-junction has one common {var}, so "
                    f"exactly one bond sets it (exactly one of its {place})")


def _two_port_violation(graph: BondGraph, two_port: str, strokes: Mapping[str, str]):
    el = graph.elements[two_port]
    if strokes[el.port2] == two_port_end(graph, two_port, el.port1, strokes[el.port1]):
        return
    bonds = (el.port1, el.port2)
    n1, n2 = graph.bond_number(el.port1), graph.bond_number(el.port2)
    if el.type in GYRATORS:
        yield Violation(two_port, bonds, f"Gyrator {two_port}: only one of bonds {n1} and {n2} "
                        "has its stroke at the GY", "a GY turns flow into effort: the strokes "
                        "are at the GY on both bonds or on neither")
    else:
        both = strokes[el.port1] == two_port
        yield Violation(two_port, bonds, f"Transformer {two_port}: bonds {n1} and {n2} "
                        f"{'both bring' if both else 'both take'} the effort "
                        f"{'in' if both else 'out'}", "a TF passes effort through: the stroke "
                        "is at the TF on exactly one of its two bonds")
