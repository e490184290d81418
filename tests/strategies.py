"""Hypothesis strategies: random valid bond graphs.

A graph is drawn as a :class:`GraphSpec` (plain tuples), so that the same graph can be
built with its elements and bonds added in any order:

* a random tree of 0- and 1-junctions; some tree edges pass through a TF or a GY;
* with ``rings`` > 0, up to that many extra links between junctions (bonds, TFs or GYs) that
  close rings of junctions, so that the procedure meets algebraic loops, hidden derivative
  causality and internal bonds it must choose;
* one-ports I, C, R, Se, Sf hung on the junctions (every junction has a bond);
* every bond has a random power direction.

>>> from hypothesis import find
>>> spec = find(graph_specs(), lambda s: len(s.bonds) > 3)
>>> spec.build().validate()
"""

from __future__ import annotations

from dataclasses import dataclass

from hypothesis import strategies as st

from bondgraph_teach import BondGraph

ONE_PORT_TYPES = ("I", "C", "R", "I", "C", "R", "Se", "Sf")  # storage and R more often
PARAMETER_STEM = {"I": "m", "C": "c", "R": "r", "Se": "u", "Sf": "u", "TF": "n", "GY": "g"}


@dataclass(frozen=True)
class ElementSpec:
    id: str
    type: str
    param: str | None


@dataclass(frozen=True)
class BondSpec:
    id: str
    source: str
    target: str
    port: int | None = None  # the port of the two-port at one end, when there is one


@dataclass(frozen=True)
class GraphSpec:
    """A bond graph as data; :meth:`build` adds the elements and bonds in a given order."""

    elements: tuple[ElementSpec, ...]
    bonds: tuple[BondSpec, ...]

    def build(self, element_order: list[int] | None = None,
              bond_order: list[int] | None = None) -> BondGraph:
        g = BondGraph("random graph")
        for i in element_order or range(len(self.elements)):
            e = self.elements[i]
            g.add(e.type, e.param, id=e.id)
        for i in bond_order or range(len(self.bonds)):
            b = self.bonds[i]
            g.connect(b.source, b.target, b.id, port=b.port)
        return g

    def count(self, *types: str) -> int:
        return sum(e.type in types for e in self.elements)


@st.composite
def graph_specs(
    draw,
    max_junctions: int = 6,
    max_one_ports: int = 3,
    sources: bool = True,
    two_ports: bool = True,
    rings: int = 0,
) -> GraphSpec:
    """A random tree of junctions (plus up to ``rings`` links closing rings), with two-ports
    between some junctions and one-ports attached."""
    n = draw(st.integers(1, max_junctions))
    elements = [ElementSpec(f"J{i}", draw(st.sampled_from("01")), None) for i in range(n)]
    bonds: list[BondSpec] = []

    def bond(a: str, b: str, forward: bool, port: int | None = None) -> None:
        src, dst = (a, b) if forward else (b, a)
        bonds.append(BondSpec(f"b{len(bonds) + 1}", src, dst, port))

    def link(a: str, b: str, name: str) -> None:
        kind = draw(st.sampled_from(("bond", "bond", "TF", "GY") if two_ports else ("bond",)))
        if kind == "bond":
            bond(a, b, draw(st.booleans()))
            return
        tp = f"{kind}{name}"
        elements.append(ElementSpec(tp, kind, f"{PARAMETER_STEM[kind]}{name}"))
        bond(a, tp, draw(st.booleans()), port=1)
        bond(tp, b, draw(st.booleans()), port=2)

    for child in range(1, n):
        link(f"J{draw(st.integers(0, child - 1))}", f"J{child}", str(child))
    if n > 1:
        for k in range(draw(st.integers(0, rings))):
            a, b = draw(st.lists(st.integers(0, n - 1), min_size=2, max_size=2, unique=True))
            link(f"J{a}", f"J{b}", f"r{k}")
    types = ONE_PORT_TYPES if sources else tuple(t for t in ONE_PORT_TYPES if t[0] != "S")
    count = 0
    for j in range(n):
        # A junction left with one bond is an open end (it imposes zero flow or effort, like
        # a source); let that happen now and then, not as often as a bare tree would.
        lowest = 1 if n == 1 or draw(st.integers(0, 4)) else 0
        for t in draw(st.lists(st.sampled_from(types), min_size=lowest, max_size=max_one_ports)):
            count += 1
            eid = f"{t}{count}"
            elements.append(ElementSpec(eid, t, f"{PARAMETER_STEM[t]}{count}"))
            bond(f"J{j}", eid, draw(st.booleans()))
    return GraphSpec(tuple(elements), tuple(bonds))


@st.composite
def spec_and_orders(draw, **options) -> tuple[GraphSpec, list[int], list[int]]:
    """A graph spec with a random order of its elements and of its bonds."""
    spec = draw(graph_specs(**options))
    elements = draw(st.permutations(range(len(spec.elements))))
    bonds = draw(st.permutations(range(len(spec.bonds))))
    return spec, list(elements), list(bonds)
