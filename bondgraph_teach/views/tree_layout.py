"""The tree planner: a junction structure without cycles drawn as blocks (see
:mod:`bondgraph_teach.views.layout`): the longest path as a straight spine, side branches
perpendicular to it, one-ports around their junction, blocks slid apart until nothing collides;
several roots are tried and the best-scored picture wins.

>>> from bondgraph_teach.teaching.examples import series_rlc
>>> g = series_rlc()
>>> part = TreePlanner(g, {e: (1.5, 1.0) for e in g.elements}).best_tree(["J"])
>>> sorted(part.pos) == sorted(g.elements)
True
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import numpy as np
from scipy.sparse.csgraph import shortest_path

from ..core.graph import BondGraph
from .junction_structure import JunctionStructure
from .layout_parts import STEP, E, Part, Point, Scene, Size, collisions, min_distance


class TreePlanner(JunctionStructure):
    """Lays out the tree-shaped components of a junction structure as blocks."""

    def __init__(self, graph: BondGraph, sizes: Mapping[str, Size]):
        super().__init__(graph, sizes)
        self._heights: dict[tuple[str, str | None], int] = {}

    def best_tree(self, nodes: list[str]) -> Part:
        best, best_score = None, math.inf
        for root in self._root_candidates(nodes):
            part = self.block(root, None, E, set(nodes))
            score = self.score(part)
            if score < best_score - 1e-9:
                best, best_score = part, score
        assert best is not None
        return best

    def _root_candidates(self, nodes: list[str]) -> list[str]:
        node_set = set(nodes)
        if len(nodes) == 1:
            return nodes
        ends = self._diameter_ends(nodes)
        near_source = [n for n in nodes for one in self.leaves(n, node_set)
                       if self.g.elements[one].is_source]
        out: list[str] = []
        for n in near_source + ends + nodes[:1]:
            if n not in out:
                out.append(n)
        return out[:6]

    def _diameter_ends(self, nodes: list[str]) -> list[str]:
        """Two ends of a longest path: the node farthest from the first, and the node
        farthest from that one (breadth-first distances, ties to the earlier node)."""
        # csgraph's unweighted shortest_path is the breadth-first search: 0.3-0.6 ms a call
        # against 0.003-0.014 ms by hand on 6-27 nodes, twice per tree (see JunctionStructure).
        matrix = self.adjacency(nodes)

        def farthest(start: int) -> int:
            hops = shortest_path(matrix, directed=False, unweighted=True, indices=start)
            hops = np.where(np.isinf(hops), -1.0, hops)
            return max(range(len(nodes)), key=lambda i: (hops[i], -i))

        a = farthest(0)
        return [nodes[a], nodes[farthest(a)]]

    # -- trees of blocks -------------------------------------------------------------------
    def height(self, e: str, came_from: str | None, nodes: set[str]) -> int:
        key = (e, came_from)
        if key not in self._heights:
            kids = [n for n in self.node_adj(e, nodes) if n != came_from]
            self._heights[key] = 1 + max((self.height(k, e, nodes) for k in kids), default=0)
        return self._heights[key]

    def weight(self, e: str, came_from: str | None, nodes: set[str]) -> int:
        """Number of elements in the subtree of ``e`` (entered from ``came_from``)."""
        kids = [n for n in self.node_adj(e, nodes) if n != came_from]
        return 1 + len(self.leaves(e, nodes)) + sum(self.weight(k, e, nodes) for k in kids)

    def spine(self, v: str, came_from: str | None, nodes: set[str]) -> list[str]:
        path, prev = [v], came_from
        while True:
            kids = [n for n in self.node_adj(path[-1], nodes) if n != prev]
            if not kids:
                return path
            best = max(kids, key=lambda k: (self.height(k, path[-1], nodes),
                                            self.weight(k, path[-1], nodes)))
            prev = path[-1]
            path.append(best)

    def block(self, v: str, came_from: str | None, d: tuple[int, int], nodes: set[str]) -> Part:
        """The subtree of ``v`` with its spine along direction ``d``, ``v`` at the origin."""
        spine = self.spine(v, came_from, nodes)
        block = Part()
        for i, u in enumerate(spine):
            prev = spine[i - 1] if i else came_from
            nxt = spine[i + 1] if i + 1 < len(spine) else None
            cluster = self.cluster(u, d, prev, nxt, nodes, flip=i % 2 == 1)
            if i == 0:
                block.merge(cluster)
                continue
            start = block.pos[spine[i - 1]]
            t = min_distance(self.sizes[spine[i - 1]], self.sizes[u], d)
            placed, _ = self.slide(cluster, start, d, t, block, link=spine[i - 1], root=u)
            block.merge(placed, (spine[i - 1], u))
        return block

    def cluster(self, u: str, d: tuple[int, int], prev: str | None, nxt: str | None,
                nodes: set[str], flip: bool) -> Part:
        """Node ``u`` at the origin with its side branches and one-ports around it."""
        left = (-d[1], d[0])
        right = (d[1], -d[0])
        back = (-d[0], -d[1])
        sides = [right, left] if flip else [left, right]
        kids = [n for n in self.node_adj(u, nodes) if n not in (prev, nxt)]
        others = kids + [e for e in self.leaves(u, nodes) if not self.g.elements[e].is_source]
        ends = ([d] if nxt is None else []) + ([back] if prev is None else [])
        # a spine end with one thing on it continues the line; with more, they go sideways
        free = ends + list(sides) if len(others) == 1 else list(sides) + ends
        diagonals = [_add(d, sides[0]), _add(d, sides[1]), _add(back, sides[0]),
                     _add(back, sides[1])]
        options = free + diagonals
        part = Part({u: (0.0, 0.0)})
        kids.sort(key=lambda k: -self.weight(k, u, nodes))
        # subtrees get the straight directions first, but the small one-ports are placed
        # first, close to the node; the subtrees then slide out until they clear them
        reserved = {kid: options.pop(0) if options else (1, 2) for kid in kids}
        for one in self.leaves(u, nodes):
            self._place(part, u, one, options, self._preferred(u, one, d, back), d, nodes)
        for kid in kids:
            options.insert(0, reserved[kid])
            self._place(part, u, kid, options, [reserved[kid]], d, nodes)
        return part

    def _place(self, part: Part, u: str, item: str, options: list, prefer: list,
               d: tuple[int, int], nodes: set[str]) -> None:
        """Put ``item`` (a one-port, or a subtree root) next to ``u`` in the first direction
        of ``options`` (``prefer`` first) where it collides with nothing; use it up."""
        order = [o for o in prefer if o in options] + [o for o in options if o not in prefer]
        order += [v for v in ((1, 2), (-1, 2), (1, -2), (-1, -2)) if v not in order]
        best, best_hits, best_dir = None, math.inf, None
        for direction in order:
            if self.is_node(item):
                axis = direction if 0 in direction else _side_of(direction, d)
                sub = self.block(item, u, axis, nodes)
            else:
                sub = Part({item: (0.0, 0.0)})
            t = min_distance(self.sizes[u], self.sizes[item], direction)
            # out along the direction; for a diagonal, also along the spine (a comb)
            slides = [None] if 0 in direction else [None, _along_spine(direction, d)]
            for along in slides:
                moved, hits = self.slide(sub, (0.0, 0.0), direction, t, part, link=u,
                                         root=item, limit=40, along=along)
                if hits < best_hits:
                    best, best_hits, best_dir = moved, hits, direction
                if hits == 0:
                    break
            if best_hits == 0:
                break
        assert best is not None
        if best_dir in options:
            options.remove(best_dir)
        part.merge(best, (u, item))

    def _preferred(self, u: str, one: str, d: tuple[int, int], back: tuple[int, int]) -> list:
        if self.g.elements[u].is_two_port:
            return [back, d]  # a two-port's one-ports continue its line
        if self.g.elements[one].is_source:
            return [back]
        return []

    def slide(self, sub: Part, origin: Point, direction: tuple[int, int], t: float,
              into: Part, *, link: str | None, root: str, limit: int = 120,
              along: tuple[int, int] | None = None) -> tuple[Part, int]:
        """``sub`` moved along ``direction`` from ``origin`` (its ``root`` at distance ``t``
        and beyond; or, with ``along``, at distance ``t`` and then sideways along ``along``)
        to the first place where it does not collide with ``into``; also how many collisions
        are left there (0 unless no free place was found)."""
        norm = math.hypot(*direction)
        ux, uy = direction[0] / norm, direction[1] / norm
        vx, vy = (ux, uy) if along is None else along
        old = Scene(into, self.sizes)
        rx, ry = sub.pos[root]
        best, best_hits = None, math.inf
        for k in range(limit):
            x = origin[0] + ux * t + vx * k * STEP
            y = origin[1] + uy * t + vy * k * STEP
            moved = sub.moved(x - rx, y - ry)
            extra = []
            if link is not None:
                extra = [(link, root, into.pos[link], moved.pos[root])]
            hits = collisions(Scene(moved, self.sizes, extra), old)
            if hits == 0:
                return moved, 0
            if hits < best_hits:
                best, best_hits = moved, hits
        assert best is not None
        return best, best_hits


def _add(a: tuple[int, int], b: tuple[int, int]) -> tuple[int, int]:
    return (a[0] + b[0], a[1] + b[1])


def _along_spine(diagonal: tuple[int, int], d: tuple[int, int]) -> tuple[int, int]:
    """The component of a diagonal direction along the spine direction ``d``."""
    return (diagonal[0], 0) if d[1] == 0 else (0, diagonal[1])


def _side_of(diagonal: tuple[int, int], d: tuple[int, int]) -> tuple[int, int]:
    """The component of a diagonal direction perpendicular to ``d``."""
    return (diagonal[0], 0) if d[0] == 0 else (0, diagonal[1])
