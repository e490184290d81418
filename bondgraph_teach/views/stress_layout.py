"""The stress layout: a junction structure with cycles placed by stress majorization (bonds
as long as their labels and one-ports need), one-ports in the widest free directions around
their node, the structure spread until nothing collides that spreading can separate.

>>> d = 2 ** 0.5  # the unit square's distances are met exactly
>>> square = np.array([[0, 1, d, 1], [1, 0, 1, d], [d, 1, 0, 1], [1, d, 1, 0]])
>>> bool(_stress(square, _stress_majorization(square, _classical_mds(square))) < 1e-9)
True
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from scipy.sparse.csgraph import shortest_path

from .junction_structure import JunctionStructure
from .layout_parts import GAP, Layout, Part, Point, min_distance


class StressLayout:
    """Junction structures with cycles: the junctions and two-ports by stress majorization
    (bonds as long as their labels and one-ports need), the one-ports in the widest free
    directions around their node, the structure spread until nothing collides that spreading
    can separate. Several starts are tried; the clearest picture at book size wins."""

    def __init__(self, planner: JunctionStructure, nodes: list[str]):
        self.p = planner
        self.nodes = nodes
        self.node_set = set(nodes)
        self.edges = [(a, b) for a in nodes for b in planner.node_adj(a, self.node_set)
                      if nodes.index(a) < nodes.index(b)]
        self.ones = [e for n in nodes for e in planner.leaves(n, self.node_set)]

    def length(self, a: str, b: str) -> float:
        """Wanted distance between two joined nodes: room for labels, bond and one-ports."""
        crowd = sum(len(self.p.leaves(e, self.node_set))
                    + 0.5 * max(0, len(self.p.node_adj(e, self.node_set)) - 2) for e in (a, b))
        return min_distance(self.p.sizes[a], self.p.sizes[b], (1, 0)) + 1.2 * crowd

    def candidates(self, keep: int = 3) -> list[dict[str, Point]]:
        """Stress layouts from several starts, fewest crossings first."""
        dist = self._distances()
        n = len(self.nodes)
        rng = np.random.default_rng(1)
        starts = [_classical_mds(dist), self._ring(dist.max() / 2)]
        starts += [rng.normal(size=(n, 2)) * dist.max() / 2 for _ in range(5)]
        found = []
        for start in starts:
            x = _stress_majorization(dist, start)
            pos = {v: (float(x[i, 0]), float(x[i, 1])) for i, v in enumerate(self.nodes)}
            found.append(((len(self._crossings(pos)), round(_stress(dist, x), 3)), pos))
        found.sort(key=lambda item: item[0])
        out, seen = [], set()
        for key, pos in found:
            if key not in seen:
                seen.add(key)
                out.append(pos)
        return out[:keep]

    def _distances(self):
        """Shortest-path distances over the structure, each bond as long as it wants."""
        n = len(self.nodes)
        index = {v: i for i, v in enumerate(self.nodes)}
        lengths = np.zeros((n, n))  # dense csgraph input: 0 = no bond
        for a, b in self.edges:
            lengths[index[a], index[b]] = lengths[index[b], index[a]] = self.length(a, b)
        # Floyd-Warshall by csgraph: 0.24 ms against 0.13 ms by numpy by hand on the full car's
        # 27 nodes, once per stress layout of about 2 s; the same distances to the last bit.
        return shortest_path(lengths, method="FW", directed=False)

    def _crossings(self, pos: Mapping[str, Point]) -> list:
        return self.p.part_crossings(Part(dict(pos), list(self.edges)))

    def _ring(self, radius: float):
        """Nodes on a circle in depth-first order (cycles stay together)."""
        order, seen, todo = [], set(), [self.nodes[0]]
        while todo:
            n = todo.pop()
            if n in seen:
                continue
            seen.add(n)
            order.append(n)
            todo.extend(reversed(self.p.node_adj(n, self.node_set)))
        angle = {n: 2 * math.pi * i / len(order) for i, n in enumerate(order)}
        return np.array([(radius * math.cos(angle[n]), radius * math.sin(angle[n]))
                         for n in self.nodes])

    def part(self) -> Part:
        best, best_score = None, math.inf
        for base in self.candidates():
            part = self._spread(base)
            score = self.p.score(part) + 20.0 * len(self._crossings(part.pos))
            if score < best_score:
                best, best_score = part, score
        assert best is not None
        return best

    def _spread(self, base: dict[str, Point]) -> Part:
        inherent = len(self._crossings(base))
        best, best_bad = None, math.inf
        scale = 1.0
        for _ in range(14):
            placed = {n: (x * scale, y * scale) for n, (x, y) in base.items()}
            pos = self.p.hang_one_ports(placed, self.ones)
            part = Part(pos, [(b.source, b.target) for b in self.p.g.bonds.values()
                               if b.source in pos and b.target in pos])
            lay = Layout(pos, self.p.sizes)
            bad = len(lay.overlaps(GAP / 2)) + len(self.p.part_through(part)) + \
                len(self.p.part_crossings(part)) - inherent
            if bad < best_bad:
                best, best_bad = part, bad
            if bad <= 0:
                break
            scale *= 1.12
        assert best is not None
        return best


def _classical_mds(dist):
    """Two-dimensional classical scaling of a distance matrix (a good first guess)."""
    n = len(dist)
    if n < 3:
        return np.array([[dist[0, i], 0.0] for i in range(n)])
    j = np.eye(n) - 1.0 / n
    b = -0.5 * j @ (dist ** 2) @ j
    values, vectors = np.linalg.eigh(b)
    top = np.argsort(values)[::-1][:2]
    return vectors[:, top] * np.sqrt(np.maximum(values[top], 1e-9))


def _stress(dist, x) -> float:
    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    mask = ~np.eye(len(dist), dtype=bool)
    return float((((d - dist) / np.where(mask, dist, 1.0)) ** 2)[mask].sum() / 2)


def _stress_majorization(dist, start, iterations: int = 300):
    """Gansner, Koren and North's stress majorization (weights 1/d^2)."""
    n = len(dist)
    x = np.array(start, dtype=float)
    if n < 2:
        return x
    with np.errstate(divide="ignore"):
        w = np.where(np.eye(n, dtype=bool), 0.0, 1.0 / dist ** 2)
    laplacian = np.diag(w.sum(axis=1)) - w
    inverse = np.linalg.pinv(laplacian)
    size = float(np.abs(dist).max())
    for _ in range(iterations):
        d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
        with np.errstate(divide="ignore", invalid="ignore"):
            b = np.where(d > 1e-9, -w * dist / d, 0.0)
        np.fill_diagonal(b, 0.0)
        np.fill_diagonal(b, -b.sum(axis=1))
        new = inverse @ (b @ x)
        moved = float(np.abs(new - x).max())
        x = new
        if moved < 1e-4 * size:
            break
    return x
