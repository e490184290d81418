"""The junction structure of a bond graph, as the layouts see it: junctions and two-ports are
its nodes, one-ports hang from them; connected components, and how a placed part is scored
(label overlaps, bond crossings, bonds through labels, then font size on a page).

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> s = JunctionStructure(mass_spring_damper(), {})
>>> s.components, s.nodes_of(s.components[0]), s.leaves("J", {"J"})
([['force', 'J', 'mass', 'spring', 'damper']], ['J'], ['force', 'mass', 'spring', 'damper'])
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np
from scipy.sparse.csgraph import connected_components

from ..core.graph import BondGraph
from .geometry import Box, Point, segment_hits_box, segments_cross
from .layout_parts import STEP, Layout, Part, Scene, Size, collisions, free_directions, min_distance


class JunctionStructure:
    """Adjacency of ``graph``'s elements and the label ``sizes`` (em) a layout places."""

    def __init__(self, graph: BondGraph, sizes: Mapping[str, Size]):
        self.g = graph
        self.sizes = dict(sizes)
        self.adj: dict[str, list[str]] = {e: [] for e in graph.elements}
        for b in graph.bonds.values():
            self.adj[b.source].append(b.target)
            self.adj[b.target].append(b.source)
        self.components = self._components()

    def adjacency(self, ids: Sequence[str]) -> np.ndarray:
        """The dense 0/1 adjacency matrix of ``ids`` (in that order), for
        :mod:`scipy.sparse.csgraph`."""
        index = {e: i for i, e in enumerate(ids)}
        matrix = np.zeros((len(ids), len(ids)))
        for e in ids:
            for n in self.adj[e]:
                if n in index:
                    matrix[index[e], index[n]] = 1.0
        return matrix

    def _components(self) -> list[list[str]]:
        """Connected components, each in the graph's element order, ordered by first element."""
        # scipy.sparse.csgraph rather than a hand-written search. Measured on 12-50 elements:
        # 0.3-0.4 ms a call against 0.003-0.04 ms by hand, which is at most 1 ms of a layout
        # taking 3 ms (quarter car) to 2 s (full car); the layouts came out identical.
        ids = list(self.g.elements)
        if not ids:
            return []
        _, labels = connected_components(self.adjacency(ids), directed=False)
        groups: dict[int, list[str]] = {}
        for e, label in zip(ids, labels, strict=True):
            groups.setdefault(int(label), []).append(e)
        return list(groups.values())

    def is_node(self, e: str) -> bool:
        """Junctions and two-ports form the structure; one-ports hang from it."""
        return not self.g.elements[e].is_one_port

    def nodes_of(self, comp: list[str]) -> list[str]:
        nodes = [e for e in comp if self.is_node(e)]
        return nodes or [comp[0]]

    def node_adj(self, e: str, nodes: set[str]) -> list[str]:
        return [n for n in self.adj[e] if n in nodes]

    def leaves(self, e: str, nodes: set[str]) -> list[str]:
        """One-ports hanging from node ``e``: sources first (they go behind), then the rest."""
        ones = [n for n in self.adj[e] if n not in nodes]
        return sorted(ones, key=lambda n: (not self.g.elements[n].is_source,))

    def is_tree(self, comp: list[str]) -> bool:
        nodes = set(self.nodes_of(comp))
        edges = sum(len(self.node_adj(n, nodes)) for n in nodes) // 2
        return edges == len(nodes) - 1

    def score(self, part: Part) -> float:
        """Lower is better: collisions first, then how large the font can be on a page."""
        lay = Layout(part.pos, self.sizes)
        bad = len(lay.overlaps()) + len(self.part_crossings(part)) + \
            len(self.part_through(part))
        return 100.0 * bad - min(lay.fit_fontsize(), 12.0)

    def part_crossings(self, part: Part) -> list:
        out = []
        for i, (a, b) in enumerate(part.edges):
            for c, d in part.edges[i + 1:]:
                if {a, b}.isdisjoint((c, d)) and segments_cross(
                        part.pos[a], part.pos[b], part.pos[c], part.pos[d]):
                    out.append((a, b, c, d))
        return out

    def part_through(self, part: Part) -> list:
        out = []
        for a, b in part.edges:
            for e, (x, y) in part.pos.items():
                if e not in (a, b) and segment_hits_box(part.pos[a], part.pos[b],
                                                        Box(x, y, *self.sizes[e])):
                    out.append((a, b, e))
        return out

    def hang_one_ports(self, placed: dict[str, Point], missing: list[str]) -> dict[str, Point]:
        """Place each one-port in ``missing`` next to its (placed) node, in the free direction
        farthest from the node's other bonds, as close as it fits."""
        whole = Part(dict(placed), [(b.source, b.target) for b in self.g.bonds.values()
                                     if b.source in placed and b.target in placed])
        for one in missing:
            node = next((n for n in self.adj[one] if n in whole.pos), None)
            if node is None:
                whole.pos[one] = (max(x for x, _ in whole.pos.values()) + 6.0, 0.0)
                continue
            here = whole.pos[node]
            used = [math.atan2(whole.pos[m][1] - here[1], whole.pos[m][0] - here[0])
                    for m in self.adj[node] if m in whole.pos]
            best, best_hits = None, math.inf
            old = Scene(whole, self.sizes)
            for direction in free_directions(used)[:5]:
                t = min_distance(self.sizes[node], self.sizes[one], direction)
                norm = math.hypot(*direction)
                for k in range(16):
                    r = (t + k * STEP) / norm
                    spot = Part({one: (here[0] + direction[0] * r, here[1] + direction[1] * r)})
                    extra = [(node, one, here, spot.pos[one])]
                    hits = collisions(Scene(spot, self.sizes, extra), old)
                    if hits < best_hits:
                        best, best_hits = spot, hits
                    if hits == 0:
                        break
                if best_hits == 0:
                    break
            whole.merge(best, (node, one))
        return whole.pos
