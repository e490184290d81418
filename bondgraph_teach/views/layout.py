"""Where to draw each element of a bond graph.

A :class:`Layout` gives every element the centre of its label, in *em* (1 = the font size),
so that label sizes and distances compare directly; :mod:`bondgraph_teach.views.draw` uses em as
its data unit. :func:`compute_layout` makes one:

* from the elements' ``pos`` when all have one, scaled so that no labels overlap and every
  bond is long enough for its half-arrow, number and stroke (when a few elements drawn too
  close together would make the picture wider than a page, the scale stays page-sized and
  just those are pushed apart);
* otherwise from the *junction structure*: the graph of junctions and two-ports. When it is a
  tree, the longest path is drawn as a straight horizontal spine, the side branches run
  perpendicular to it (their own spines, their own side branches, alternating), two-ports sit
  in line between the junctions they join, and each one-port goes into a free direction
  around its junction. Blocks slide apart until no labels overlap, no bond crosses another and
  none passes through a label; several roots are tried and the layout that fits a book page
  with the largest font wins; the picture is mirrored so that power flows mostly left to
  right. When the junction structure has cycles, its nodes are placed by stress
  majorization (bond lengths from the labels and the one-ports to fit; own numpy code, no
  networkx needed), the one-ports go into the widest free directions, and the picture is
  spread until nothing collides that spreading can separate (crossings the structure forces,
  as in a full car whose corners all meet bounce, pitch and roll, remain: few, not none);
* partly given ``pos`` are kept; the other elements are placed around them.

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph(); _ = [g.add("Se", "F", id="F"), g.add("1", id="J"), g.add("I", "m", id="m")]
>>> _ = g.chain("F", "J", "m")
>>> lay = compute_layout(g, {e: (1.5, 1.0) for e in g.elements})
>>> lay.positions["F"][0] < lay.positions["J"][0], lay.overlaps(), lay.crossings(g)
(True, [], [])
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache

from ..core.errors import GraphError
from ..core.graph import BondGraph
from .geometry import Box, Point, clear_length, segment_hits_box, segments_cross

GAP = 0.9
"""Least free space between two label boxes (em)."""
BOND = 3.6
"""Least visible length of a bond: room for the half-arrow, the number and the stroke (em)."""
PAD = 0.35
"""A bond passes no closer than this to a label it does not end at (em)."""
STEP = 0.5
"""How far a block slides per try while looking for a free place (em)."""
MAX_EXTENT = (100.0, 95.0)
"""Hand layouts wider or taller than this (em; about a book page at 6.8 pt) are not scaled
up further: the elements drawn too close together are moved apart instead."""
BOOK_WIDTH, BOOK_HEIGHT = 9.5 * 72, 7.5 * 72
"""The page area (points) a layout is fitted into when candidates are compared."""

Size = tuple[float, float]
E, N, W, S = (1, 0), (0, 1), (-1, 0), (0, -1)


@dataclass
class Layout:
    """Label centres and sizes in em, and how they were found.

    >>> lay = Layout({"a": (0.0, 0.0), "b": (1.0, 0.0)}, {"a": (2.0, 1.0), "b": (2.0, 1.0)})
    >>> lay.overlaps()
    [('a', 'b')]
    """

    positions: dict[str, Point]
    sizes: dict[str, Size]
    method: str = "given"

    def box(self, element_id: str) -> Box:
        (x, y), (w, h) = self.positions[element_id], self.sizes[element_id]
        return Box(x, y, w, h)

    def bounds(self) -> tuple[float, float, float, float]:
        """``(xmin, ymin, xmax, ymax)`` of all label boxes."""
        boxes = [self.box(e) for e in self.positions]
        return (min(b.left for b in boxes), min(b.bottom for b in boxes),
                max(b.right for b in boxes), max(b.top for b in boxes))

    def overlaps(self, gap: float = 0.0) -> list[tuple[str, str]]:
        """Pairs of elements whose label boxes overlap (or come closer than ``gap``)."""
        ids = list(self.positions)
        return [(a, b) for i, a in enumerate(ids) for b in ids[i + 1:]
                if self.box(a).overlaps(self.box(b), gap)]

    def crossings(self, graph: BondGraph) -> list[tuple[str, str]]:
        """Pairs of bonds (without a common element) whose lines cross."""
        bonds = list(graph.bonds.values())
        out = []
        for i, a in enumerate(bonds):
            for b in bonds[i + 1:]:
                if {a.source, a.target} & {b.source, b.target}:
                    continue
                if segments_cross(self.positions[a.source], self.positions[a.target],
                                  self.positions[b.source], self.positions[b.target]):
                    out.append((a.id, b.id))
        return out

    def bonds_through_labels(self, graph: BondGraph) -> list[tuple[str, str]]:
        """Pairs (bond, element) where a bond passes through a label it does not end at."""
        out = []
        for b in graph.bonds.values():
            p, q = self.positions[b.source], self.positions[b.target]
            for e in self.positions:
                if e not in (b.source, b.target) and segment_hits_box(p, q, self.box(e)):
                    out.append((b.id, e))
        return out

    def fit_fontsize(self, width: float = BOOK_WIDTH, height: float = BOOK_HEIGHT) -> float:
        """The font size (points) at which the layout fills ``width`` x ``height`` points."""
        x0, y0, x1, y1 = self.bounds()
        return min(width / max(x1 - x0 + 2, 1e-9), height / max(y1 - y0 + 2, 1e-9))

    def shifted(self, dx: float, dy: float) -> Layout:
        moved = {e: (x + dx, y + dy) for e, (x, y) in self.positions.items()}
        return Layout(moved, dict(self.sizes), self.method)


def compute_layout(graph: BondGraph, sizes: Mapping[str, Size], mode: str = "auto") -> Layout:
    """Place every element of ``graph``; ``sizes`` are the label sizes in em.

    ``mode`` is ``"auto"`` (the elements' ``pos`` when all have one, the computed layout
    completing partial ``pos`` otherwise), ``"pos"`` (every element must have a ``pos``) or
    ``"computed"`` (ignore ``pos``).
    """
    sizes = {e: tuple(sizes[e]) for e in graph.elements}
    given = {e.id: e.pos for e in graph.elements.values() if e.pos is not None}
    if mode not in ("auto", "pos", "computed"):
        raise GraphError(f"graph {graph.id}: layout must be 'auto', 'pos', 'computed' or a "
                         f"mapping element id -> (x, y), not {mode!r}")
    if mode == "pos":
        missing = [e for e in graph.elements if e not in given]
        if missing:
            raise GraphError(f"element {missing[0]}: has no pos (layout='pos' needs one for "
                             "every element; use layout='auto' to compute the others)")
    if mode == "computed" or not given:
        return _Planner(graph, sizes).layout()
    placed = scale_positions(given, sizes, graph)
    if len(given) == len(graph.elements):
        return Layout(placed, sizes, "given")
    return _complete(graph, sizes, placed)


def scale_positions(given: Mapping[str, Point], sizes: Mapping[str, Size],
                    graph: BondGraph | None = None) -> dict[str, Point]:
    """Hand-drawn positions (any unit) scaled to em: the least uniform scale at which no two
    labels overlap and every bond between two of them is at least :data:`BOND` long.

    >>> scale_positions({"a": (0, 0), "b": (1, 0)}, {"a": (1, 1), "b": (1, 1)})
    {'a': (0.0, 0.0), 'b': (1.9, 0.0)}
    """
    ids = list(given)
    scale = 1e-9
    for i, a in enumerate(ids):
        for b in ids[i + 1:]:
            dx = abs(given[a][0] - given[b][0])
            dy = abs(given[a][1] - given[b][1])
            if dx < 1e-12 and dy < 1e-12:
                raise GraphError(f"elements {a} and {b} have the same pos {tuple(given[a])}")
            need_x = ((sizes[a][0] + sizes[b][0]) / 2 + GAP) / dx if dx > 1e-12 else math.inf
            need_y = ((sizes[a][1] + sizes[b][1]) / 2 + GAP) / dy if dy > 1e-12 else math.inf
            scale = max(scale, min(need_x, need_y))
    bonds = [(b.source, b.target) for b in (graph.bonds.values() if graph else ())
             if b.source in given and b.target in given]
    for a, b in bonds:
        scale = max(scale, _bond_scale(given[a], sizes[a], given[b], sizes[b]))
    cap = _scale_cap(given)
    if scale <= cap:
        return {e: (round(given[e][0] * scale, 9), round(given[e][1] * scale, 9)) for e in ids}
    # A few elements drawn too close together would blow the whole picture up: keep a
    # page-sized scale and move just those apart.
    return _relax({e: (given[e][0] * cap, given[e][1] * cap) for e in ids}, sizes, bonds)


def _scale_cap(given: Mapping[str, Point]) -> float:
    """The largest scale at which the hand layout stays page-sized (:data:`MAX_EXTENT`)."""
    xs = [p[0] for p in given.values()]
    ys = [p[1] for p in given.values()]
    width, height = max(xs) - min(xs), max(ys) - min(ys)
    return min(MAX_EXTENT[0] / width if width > 1e-12 else math.inf,
               MAX_EXTENT[1] / height if height > 1e-12 else math.inf)


def _relax(pos: dict[str, Point], sizes: Mapping[str, Size], bonds: list[tuple[str, str]],
           rounds: int = 400) -> dict[str, Point]:
    """Push overlapping labels and too-short bonds apart, a little at a time, until none is
    left (or ``rounds`` passes are made)."""
    pos = dict(pos)
    ids = list(pos)
    for _ in range(rounds):
        moved = False
        for a, b in bonds:
            (ax, ay), (bx, by) = pos[a], pos[b]
            short = BOND - clear_length(pos[a], Box(ax, ay, *sizes[a]).padded(PAD),
                                        pos[b], Box(bx, by, *sizes[b]).padded(PAD))
            if short > 1e-6:
                d = math.hypot(bx - ax, by - ay) or 1.0
                ux, uy = (bx - ax) / d, (by - ay) / d
                k = short / 2 + 0.05
                pos[a], pos[b] = (ax - ux * k, ay - uy * k), (bx + ux * k, by + uy * k)
                moved = True
        for i, a in enumerate(ids):
            for b in ids[i + 1:]:
                (ax, ay), (bx, by) = pos[a], pos[b]
                over_x = (sizes[a][0] + sizes[b][0]) / 2 + GAP - abs(bx - ax)
                over_y = (sizes[a][1] + sizes[b][1]) / 2 + GAP - abs(by - ay)
                if over_x <= 1e-6 or over_y <= 1e-6:
                    continue
                if over_x < over_y:
                    k = math.copysign(over_x / 2 + 0.05, bx - ax or 1.0)
                    pos[a], pos[b] = (ax - k, ay), (bx + k, by)
                else:
                    k = math.copysign(over_y / 2 + 0.05, by - ay or 1.0)
                    pos[a], pos[b] = (ax, ay - k), (bx, by + k)
                moved = True
        if not moved:
            break
    return pos


def _bond_scale(p: Point, size_p: Size, q: Point, size_q: Size) -> float:
    """The least scale at which the bond ``pq`` shows :data:`BOND` em outside the labels."""
    d = math.hypot(q[0] - p[0], q[1] - p[1])
    ux, uy = (q[0] - p[0]) / d, (q[1] - p[1]) / d

    def reach(size: Size) -> float:  # centre to padded box edge along the bond
        w, h = size[0] / 2 + PAD, size[1] / 2 + PAD
        return min(w / abs(ux) if abs(ux) > 1e-12 else math.inf,
                   h / abs(uy) if abs(uy) > 1e-12 else math.inf)

    return (BOND + reach(size_p) + reach(size_q)) / d


# ---------------------------------------------------------------------------------------------
# Parts: positioned pieces of a drawing that are slid apart until they do not collide
# ---------------------------------------------------------------------------------------------


@dataclass
class _Part:
    """Element positions and the bonds (pairs of element ids) drawn between them."""

    pos: dict[str, Point] = field(default_factory=dict)
    edges: list[tuple[str, str]] = field(default_factory=list)

    def moved(self, dx: float, dy: float) -> _Part:
        return _Part({e: (x + dx, y + dy) for e, (x, y) in self.pos.items()}, list(self.edges))

    def merge(self, other: _Part, *edges: tuple[str, str]) -> None:
        self.pos.update(other.pos)
        self.edges.extend(other.edges)
        self.edges.extend(edges)


class _Scene:
    """The boxes and segments of a part, for fast collision counts."""

    def __init__(self, part: _Part, sizes: Mapping[str, Size], extra: Iterable = ()):
        self.boxes = {e: Box(x, y, *sizes[e]) for e, (x, y) in part.pos.items()}
        self.segs = [(a, b, part.pos[a], part.pos[b]) for a, b in part.edges]
        self.extra = list(extra)  # segments whose ends may lie outside this part

    def frame(self) -> tuple[float, float, float, float]:
        xs = [v for b in self.boxes.values() for v in (b.left, b.right)]
        ys = [v for b in self.boxes.values() for v in (b.bottom, b.top)]
        for _, _, p, q in self.segs + self.extra:
            xs += [p[0], q[0]]
            ys += [p[1], q[1]]
        return (min(xs), min(ys), max(xs), max(ys))


def _near(box: Box, frame: tuple[float, float, float, float], margin: float) -> bool:
    return not (box.right < frame[0] - margin or box.left > frame[2] + margin
                or box.top < frame[1] - margin or box.bottom > frame[3] + margin)


def _seg_near(p: Point, q: Point, frame: tuple[float, float, float, float]) -> bool:
    return not (max(p[0], q[0]) < frame[0] or min(p[0], q[0]) > frame[2]
                or max(p[1], q[1]) < frame[1] or min(p[1], q[1]) > frame[3])


def _collisions(new: _Scene, old: _Scene) -> int:
    """How many label overlaps, bond crossings and bonds through labels ``new`` adds."""
    if not old.boxes and not old.segs:
        return 0
    frame = new.frame()
    if old.boxes or old.segs:
        o = old.frame()
        m = GAP + PAD
        if o[2] < frame[0] - m or o[0] > frame[2] + m or o[3] < frame[1] - m or \
                o[1] > frame[3] + m:
            return 0
    boxes = {e: b for e, b in old.boxes.items() if _near(b, frame, GAP + PAD)}
    segs = [s for s in old.segs if _seg_near(s[2], s[3], frame)]
    hits = 0
    for a in new.boxes.values():
        hits += sum(a.overlaps(b, GAP) for b in boxes.values())
    new_segs = new.segs + new.extra
    for a1, a2, p, q in new_segs:
        for b1, b2, r, s in segs:
            if {a1, a2}.isdisjoint((b1, b2)) and segments_cross(p, q, r, s):
                hits += 1
        for e, box in boxes.items():
            if e not in (a1, a2) and segment_hits_box(p, q, box.padded(PAD)):
                hits += 1
    for b1, b2, r, s in segs:
        for e, box in new.boxes.items():
            if e not in (b1, b2) and segment_hits_box(r, s, box.padded(PAD)):
                hits += 1
    for i, (a1, a2, p, q) in enumerate(new.extra):  # new links against the new part itself
        for e, box in new.boxes.items():
            if e not in (a1, a2) and segment_hits_box(p, q, box.padded(PAD)):
                hits += 1
        for b1, b2, r, s in new.segs + new.extra[i + 1:]:
            if {a1, a2}.isdisjoint((b1, b2)) and segments_cross(p, q, r, s):
                hits += 1
    return hits


@lru_cache(maxsize=4096)
def _min_distance(size_a: Size, size_b: Size, direction: tuple[int, int]) -> float:
    """How far apart (along ``direction``) two labels must be for a bond of :data:`BOND`."""
    dx, dy = direction
    norm = math.hypot(dx, dy)
    t = 0.0
    while True:
        t += 0.25
        q = (dx * t / norm, dy * t / norm)
        a, b = Box(0, 0, *size_a).padded(PAD), Box(q[0], q[1], *size_b).padded(PAD)
        if not a.overlaps(b, GAP) and clear_length((0, 0), a, q, b) >= BOND:
            return t


# ---------------------------------------------------------------------------------------------
# The planner: junction structure -> blocks -> positions
# ---------------------------------------------------------------------------------------------


class _Planner:
    """Computes a layout of ``graph`` from its junction structure (see the module docstring)."""

    def __init__(self, graph: BondGraph, sizes: Mapping[str, Size]):
        self.g = graph
        self.sizes = dict(sizes)
        self.adj: dict[str, list[str]] = {e: [] for e in graph.elements}
        for b in graph.bonds.values():
            self.adj[b.source].append(b.target)
            self.adj[b.target].append(b.source)
        self.components = self._components()
        self._heights: dict[tuple[str, str | None], int] = {}

    # -- structure -----------------------------------------------------------------------
    def _components(self) -> list[list[str]]:
        seen: set[str] = set()
        out = []
        for start in self.g.elements:
            if start in seen:
                continue
            comp, todo = [], [start]
            seen.add(start)
            while todo:
                e = todo.pop()
                comp.append(e)
                for n in self.adj[e]:
                    if n not in seen:
                        seen.add(n)
                        todo.append(n)
            out.append(sorted(comp, key=list(self.g.elements).index))
        return out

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

    # -- the whole graph -------------------------------------------------------------------
    def layout(self) -> Layout:
        parts = [self._component(comp) for comp in self.components]
        pos: dict[str, Point] = {}
        x = 0.0
        for part in parts:  # components side by side, left to right
            lay = Layout(part.pos, self.sizes)
            x0, y0, x1, y1 = lay.bounds()
            dy = -(y0 + y1) / 2
            pos.update(lay.shifted(x - x0, dy).positions)
            x += x1 - x0 + 3 * GAP
        pos = self._power_left_to_right(pos)
        method = "tree" if all(self._is_tree(c) for c in self.components) else "stress"
        return Layout(pos, self.sizes, method)

    def _power_left_to_right(self, pos: dict[str, Point]) -> dict[str, Point]:
        """Mirror the picture when more bonds point left than right (sources on the left)."""
        flow = sum(math.copysign(1.0, pos[b.target][0] - pos[b.source][0])
                   for b in self.g.bonds.values()
                   if abs(pos[b.target][0] - pos[b.source][0]) > 1e-6)
        if flow >= 0:
            return pos
        return {e: (-x, y) for e, (x, y) in pos.items()}

    def _is_tree(self, comp: list[str]) -> bool:
        nodes = set(self.nodes_of(comp))
        edges = sum(len(self.node_adj(n, nodes)) for n in nodes) // 2
        return edges == len(nodes) - 1

    def _component(self, comp: list[str]) -> _Part:
        nodes = self.nodes_of(comp)
        if self._is_tree(comp):
            return self._best_tree(nodes)
        return _StressLayout(self, nodes).part()

    def _best_tree(self, nodes: list[str]) -> _Part:
        best, best_score = None, math.inf
        for root in self._root_candidates(nodes):
            part = self.block(root, None, E, set(nodes))
            score = self.score(part)
            if score < best_score - 1e-9:
                best, best_score = part, score
        assert best is not None
        return best

    def score(self, part: _Part) -> float:
        """Lower is better: collisions first, then how large the font can be on a page."""
        lay = Layout(part.pos, self.sizes)
        bad = len(lay.overlaps()) + len(self._part_crossings(part)) + \
            len(self._part_through(part))
        return 100.0 * bad - min(lay.fit_fontsize(), 12.0)

    def _part_crossings(self, part: _Part) -> list:
        out = []
        for i, (a, b) in enumerate(part.edges):
            for c, d in part.edges[i + 1:]:
                if {a, b}.isdisjoint((c, d)) and segments_cross(
                        part.pos[a], part.pos[b], part.pos[c], part.pos[d]):
                    out.append((a, b, c, d))
        return out

    def _part_through(self, part: _Part) -> list:
        out = []
        for a, b in part.edges:
            for e, (x, y) in part.pos.items():
                if e not in (a, b) and segment_hits_box(part.pos[a], part.pos[b],
                                                        Box(x, y, *self.sizes[e])):
                    out.append((a, b, e))
        return out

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
        node_set = set(nodes)

        def farthest(start: str) -> str:
            dist = {start: 0}
            todo = [start]
            while todo:
                e = todo.pop(0)
                for n in self.node_adj(e, node_set):
                    if n not in dist:
                        dist[n] = dist[e] + 1
                        todo.append(n)
            return max(nodes, key=lambda n: (dist.get(n, -1), -nodes.index(n)))

        a = farthest(nodes[0])
        return [a, farthest(a)]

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

    def block(self, v: str, came_from: str | None, d: tuple[int, int], nodes: set[str]) -> _Part:
        """The subtree of ``v`` with its spine along direction ``d``, ``v`` at the origin."""
        spine = self.spine(v, came_from, nodes)
        block = _Part()
        for i, u in enumerate(spine):
            prev = spine[i - 1] if i else came_from
            nxt = spine[i + 1] if i + 1 < len(spine) else None
            cluster = self.cluster(u, d, prev, nxt, nodes, flip=i % 2 == 1)
            if i == 0:
                block.merge(cluster)
                continue
            start = block.pos[spine[i - 1]]
            t = _min_distance(self.sizes[spine[i - 1]], self.sizes[u], d)
            placed, _ = self.slide(cluster, start, d, t, block, link=spine[i - 1], root=u)
            block.merge(placed, (spine[i - 1], u))
        return block

    def cluster(self, u: str, d: tuple[int, int], prev: str | None, nxt: str | None,
                nodes: set[str], flip: bool) -> _Part:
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
        part = _Part({u: (0.0, 0.0)})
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

    def _place(self, part: _Part, u: str, item: str, options: list, prefer: list,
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
                sub = _Part({item: (0.0, 0.0)})
            t = _min_distance(self.sizes[u], self.sizes[item], direction)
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

    def slide(self, sub: _Part, origin: Point, direction: tuple[int, int], t: float,
              into: _Part, *, link: str | None, root: str, limit: int = 120,
              along: tuple[int, int] | None = None) -> tuple[_Part, int]:
        """``sub`` moved along ``direction`` from ``origin`` (its ``root`` at distance ``t``
        and beyond; or, with ``along``, at distance ``t`` and then sideways along ``along``)
        to the first place where it does not collide with ``into``; also how many collisions
        are left there (0 unless no free place was found)."""
        norm = math.hypot(*direction)
        ux, uy = direction[0] / norm, direction[1] / norm
        vx, vy = (ux, uy) if along is None else along
        old = _Scene(into, self.sizes)
        rx, ry = sub.pos[root]
        best, best_hits = None, math.inf
        for k in range(limit):
            x = origin[0] + ux * t + vx * k * STEP
            y = origin[1] + uy * t + vy * k * STEP
            moved = sub.moved(x - rx, y - ry)
            extra = []
            if link is not None:
                extra = [(link, root, into.pos[link], moved.pos[root])]
            hits = _collisions(_Scene(moved, self.sizes, extra), old)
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


# ---------------------------------------------------------------------------------------------
# Junction structures with cycles
# ---------------------------------------------------------------------------------------------


class _StressLayout:
    """Junction structures with cycles: the junctions and two-ports by stress majorization
    (bonds as long as their labels and one-ports need), the one-ports in the widest free
    directions around their node, the structure spread until nothing collides that spreading
    can separate. Several starts are tried; the clearest picture at book size wins."""

    def __init__(self, planner: _Planner, nodes: list[str]):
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
        return _min_distance(self.p.sizes[a], self.p.sizes[b], (1, 0)) + 1.2 * crowd

    def candidates(self, keep: int = 3) -> list[dict[str, Point]]:
        """Stress layouts from several starts, fewest crossings first."""
        import numpy as np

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
        import numpy as np

        n = len(self.nodes)
        index = {v: i for i, v in enumerate(self.nodes)}
        dist = np.full((n, n), np.inf)
        np.fill_diagonal(dist, 0.0)
        for a, b in self.edges:
            dist[index[a], index[b]] = dist[index[b], index[a]] = self.length(a, b)
        for k in range(n):  # Floyd-Warshall: a few dozen nodes at most
            dist = np.minimum(dist, dist[:, k:k + 1] + dist[k:k + 1, :])
        return dist

    def _crossings(self, pos: Mapping[str, Point]) -> list:
        return self.p._part_crossings(_Part(dict(pos), list(self.edges)))

    def _ring(self, radius: float):
        """Nodes on a circle in depth-first order (cycles stay together)."""
        import numpy as np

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

    def part(self) -> _Part:
        best, best_score = None, math.inf
        for base in self.candidates():
            part = self._spread(base)
            score = self.p.score(part) + 20.0 * len(self._crossings(part.pos))
            if score < best_score:
                best, best_score = part, score
        assert best is not None
        return best

    def _spread(self, base: dict[str, Point]) -> _Part:
        inherent = len(self._crossings(base))
        best, best_bad = None, math.inf
        scale = 1.0
        for _ in range(14):
            placed = {n: (x * scale, y * scale) for n, (x, y) in base.items()}
            pos = _hang_one_ports(self.p, placed, self.ones)
            part = _Part(pos, [(b.source, b.target) for b in self.p.g.bonds.values()
                               if b.source in pos and b.target in pos])
            lay = Layout(pos, self.p.sizes)
            bad = len(lay.overlaps(GAP / 2)) + len(self.p._part_through(part)) + \
                len(self.p._part_crossings(part)) - inherent
            if bad < best_bad:
                best, best_bad = part, bad
            if bad <= 0:
                break
            scale *= 1.12
        assert best is not None
        return best


def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def _classical_mds(dist):
    """Two-dimensional classical scaling of a distance matrix (a good first guess)."""
    import numpy as np

    n = len(dist)
    if n < 3:
        return np.array([[dist[0, i], 0.0] for i in range(n)])
    j = np.eye(n) - 1.0 / n
    b = -0.5 * j @ (dist ** 2) @ j
    values, vectors = np.linalg.eigh(b)
    top = np.argsort(values)[::-1][:2]
    return vectors[:, top] * np.sqrt(np.maximum(values[top], 1e-9))


def _stress(dist, x) -> float:
    import numpy as np

    d = np.linalg.norm(x[:, None, :] - x[None, :, :], axis=2)
    mask = ~np.eye(len(dist), dtype=bool)
    return float((((d - dist) / np.where(mask, dist, 1.0)) ** 2)[mask].sum() / 2)


def _stress_majorization(dist, start, iterations: int = 300):
    """Gansner, Koren and North's stress majorization (weights 1/d^2)."""
    import numpy as np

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


# ---------------------------------------------------------------------------------------------
# Partly given positions
# ---------------------------------------------------------------------------------------------


def _complete(graph: BondGraph, sizes: Mapping[str, Size], placed: dict[str, Point]) -> Layout:
    """Keep the given positions; place the others from the computed layout, or, when only
    one-ports are missing, in free directions around their junctions."""
    planner = _Planner(graph, sizes)
    missing = [e for e in graph.elements if e not in placed]
    if all(graph.elements[e].is_one_port for e in missing):
        return Layout(_hang_one_ports(planner, placed, missing), dict(sizes), "given+one-ports")
    auto = planner.layout().positions
    common = [e for e in placed if e in auto]
    ax = sum(auto[e][0] for e in common) / len(common)
    ay = sum(auto[e][1] for e in common) / len(common)
    px = sum(placed[e][0] for e in common) / len(common)
    py = sum(placed[e][1] for e in common) / len(common)
    pos = dict(placed)
    for e in missing:
        pos[e] = (auto[e][0] - ax + px, auto[e][1] - ay + py)
    return Layout(pos, dict(sizes), "given+computed")


def _hang_one_ports(planner: _Planner, placed: dict[str, Point], missing: list[str]):
    """Place each one-port in ``missing`` next to its (placed) node, in the free direction
    farthest from the node's other bonds, as close as it fits."""
    whole = _Part(dict(placed), [(b.source, b.target) for b in planner.g.bonds.values()
                                 if b.source in placed and b.target in placed])
    for one in missing:
        node = next((n for n in planner.adj[one] if n in whole.pos), None)
        if node is None:
            whole.pos[one] = (max(x for x, _ in whole.pos.values()) + 6.0, 0.0)
            continue
        here = whole.pos[node]
        used = [math.atan2(whole.pos[m][1] - here[1], whole.pos[m][0] - here[0])
                for m in planner.adj[node] if m in whole.pos]
        best, best_hits = None, math.inf
        old = _Scene(whole, planner.sizes)
        for direction in _free_directions(used)[:5]:
            t = _min_distance(planner.sizes[node], planner.sizes[one], direction)
            norm = math.hypot(*direction)
            for k in range(16):
                r = (t + k * STEP) / norm
                spot = _Part({one: (here[0] + direction[0] * r, here[1] + direction[1] * r)})
                extra = [(node, one, here, spot.pos[one])]
                hits = _collisions(_Scene(spot, planner.sizes, extra), old)
                if hits < best_hits:
                    best, best_hits = spot, hits
                if hits == 0:
                    break
            if best_hits == 0:
                break
        whole.merge(best, (node, one))
    return whole.pos


def _free_directions(used: list[float]) -> list[tuple[int, int]]:
    """The 8 compass directions, those farthest (in angle) from the ``used`` ones first;
    straight before diagonal among equals."""
    compass = [(0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (-1, 1), (1, -1), (-1, -1)]

    def clearance(v: tuple[int, int]) -> float:
        a = math.atan2(v[1], v[0])
        return min((abs(_wrap(a - u)) for u in used), default=math.pi)

    return sorted(compass, key=lambda v: (-round(clearance(v), 2), 0 not in v))
