"""Who computes what once the strokes are placed, and the search for causal loops.

A causal loop is a ring of junctions (and two-ports) whose variables determine each other
with no element in between: the junction equations then cannot be solved in causal order.
The rings are the strongly connected components of the dependency graph of the junction
structure's variables (``scipy.sparse.csgraph``).

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph(); _ = [g.add("Sf", "v", id="S"), g.add("R", "b", id="R")]
>>> _ = g.connect("S", "R")
>>> computed_variables(g, {"b1": "S"})[("e", "b1")]
('R', [('f', 'b1')])
>>> find_causal_loops(g, {"b1": "S"})
[]
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ..core.graph import BondGraph
from .rules import gives_effort, is_integral, strong_bonds

Variable = tuple[str, str]  # ("e" | "f", bond id)
Dependencies = dict[Variable, tuple[str, list[Variable]]]


def computed_variables(graph: BondGraph, strokes: Mapping[str, str]) -> Dependencies:
    """For each bond variable, the element that computes it and the variables it uses.

    The effort of a bond is computed by the element *without* the stroke, the flow by the
    element *with* it. Storage elements in integral causality use no variable (their
    output comes from their state); in derivative causality they use their input.
    """
    out: Dependencies = {}
    for el in graph.elements.values():
        if el.is_junction:
            out.update(_junction_outputs(graph, el.id, strokes))
        elif el.is_two_port:
            out.update(_two_port_outputs(graph, el.id, strokes))
        else:
            b = el.bonds[0]
            kind = "e" if gives_effort(el.id, b, strokes) else "f"
            given = "f" if kind == "e" else "e"
            uses_input = el.type == "R" or (el.is_storage and not is_integral(graph, el.id,
                                                                                strokes))
            out[(kind, b)] = (el.id, [(given, b)] if uses_input else [])
    return out


def _junction_outputs(graph: BondGraph, junction: str, strokes: Mapping[str, str]) -> Dependencies:
    # A 0-junction passes the effort of its strong bond to the others and sums their flows
    # into the strong bond's flow; a 1-junction does the same with flow and effort swapped.
    el = graph.elements[junction]
    common, summed = ("e", "f") if el.type == "0" else ("f", "e")
    strong = strong_bonds(graph, junction, strokes)[0]
    out: Dependencies = {(common, b): (junction, [(common, strong)])
                         for b in el.bonds if b != strong}
    out[(summed, strong)] = (junction, [(summed, b) for b in el.bonds if b != strong])
    return out


def _two_port_outputs(graph: BondGraph, two_port: str, strokes: Mapping[str, str]) -> Dependencies:
    # A TF maps effort to effort and flow to flow; a GY effort to flow and flow to effort.
    el = graph.elements[two_port]
    transformer = el.type in ("TF", "MTF")
    out: Dependencies = {}
    for port, other in ((el.port1, el.port2), (el.port2, el.port1)):
        if gives_effort(two_port, port, strokes):
            out[("e", port)] = (two_port, [("e" if transformer else "f", other)])
        else:
            out[("f", port)] = (two_port, [("f" if transformer else "e", other)])
    return out


def find_causal_loops(graph: BondGraph, strokes: Mapping[str, str]) -> list[list[str]]:
    """Rings of junctions and two-ports whose variables determine each other.

    Only the junction structure is followed (no R, no storage element), so every ring
    found is a causal loop in the sense of the procedure's last step. Each loop lists its
    junctions and two-ports in the order the variables pass around it.
    """
    deps = computed_variables(graph, strokes)
    structural = {v: eid for v, (eid, _) in deps.items() if not graph.elements[eid].is_one_port}
    if not structural:
        return []
    index = {v: i for i, v in enumerate(structural)}
    feeds: dict[int, list[int]] = {}
    rows, cols = [], []
    for v, i in index.items():
        for u in deps[v][1]:
            if u in index:  # u (computed in the junction structure) is used to compute v
                rows.append(index[u])
                cols.append(i)
                feeds.setdefault(index[u], []).append(i)
    n = len(index)
    adjacency = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(n, n)).tocsr()
    count, labels = connected_components(adjacency, directed=True, connection="strong")
    sizes = np.bincount(labels, minlength=count)
    variables = list(index)
    loops, seen = [], set()
    for start in range(n):
        if sizes[labels[start]] < 2 or labels[start] in seen:
            continue
        seen.add(labels[start])
        ids = _walk_ring(start, labels, feeds, [structural[v] for v in variables])
        if frozenset(ids) not in {frozenset(x) for x in loops}:  # effort ring and flow ring
            loops.append(ids)
    return loops


def _walk_ring(start: int, labels, feeds: dict[int, list[int]], owner: list[str]) -> list[str]:
    """The elements of one strongly connected component, in the order its variables flow."""
    ids, stack, visited = [], [start], {start}
    while stack:
        v = stack.pop()
        if owner[v] not in ids:
            ids.append(owner[v])
        for w in reversed(feeds.get(v, [])):
            if w not in visited and labels[w] == labels[start]:
                visited.add(w)
                stack.append(w)
    return ids


def junction_structure_is_forest(graph: BondGraph) -> bool:
    """True when the bonds between junctions and two-ports close no ring.

    A forest has no causal loop, so the procedure need not search one. A graph with ``n``
    nodes and ``c`` connected components is a forest exactly when it has ``n - c`` edges.
    """
    inner = [(b.source, b.target) for b in graph.bonds.values()
             if not (graph.elements[b.source].is_one_port or graph.elements[b.target].is_one_port)]
    if not inner:
        return True
    nodes = {eid: i for i, eid in enumerate({e for pair in inner for e in pair})}
    rows = [nodes[a] for a, _ in inner]
    cols = [nodes[b] for _, b in inner]
    adjacency = coo_matrix((np.ones(len(inner)), (rows, cols)), shape=(len(nodes),) * 2)
    count, _ = connected_components(adjacency, directed=False)
    return len(inner) == len(nodes) - count
