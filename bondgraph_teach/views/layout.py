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
  majorization (bond lengths from the labels and the one-ports to fit), the one-ports go
  into the widest free directions, and the picture is spread until nothing collides that
  spreading can separate (crossings the structure forces, as in a full car whose corners
  all meet bounce, pitch and roll, remain: few, not none);
* partly given ``pos`` are kept; the other elements are placed around them.

The tree planner is :mod:`.tree_layout`, the stress layout :mod:`.stress_layout`; what they
share (the junction structure, placed parts and their collisions) is in
:mod:`.junction_structure` and :mod:`.layout_parts`.

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph(); _ = [g.add("Se", "F", id="F"), g.add("1", id="J"), g.add("I", "m", id="m")]
>>> _ = g.chain("F", "J", "m")
>>> lay = compute_layout(g, {e: (1.5, 1.0) for e in g.elements})
>>> lay.positions["F"][0] < lay.positions["J"][0], lay.overlaps(), lay.crossings(g)
(True, [], [])
"""

from __future__ import annotations

import math
from collections.abc import Mapping

from ..core.errors import GraphError
from ..core.graph import BondGraph
from .geometry import Box, Point, clear_length
from .junction_structure import JunctionStructure
from .layout_parts import (
    BOND,
    BOOK_HEIGHT,
    BOOK_WIDTH,
    GAP,
    MAX_EXTENT,
    PAD,
    STEP,
    Layout,
    Size,
)
from .stress_layout import StressLayout
from .tree_layout import TreePlanner

__all__ = ["BOND", "BOOK_HEIGHT", "BOOK_WIDTH", "GAP", "MAX_EXTENT", "PAD", "STEP", "Layout",
           "Size", "compute_layout", "scale_positions"]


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
        return _structure_layout(graph, sizes)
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



def _structure_layout(graph: BondGraph, sizes: Mapping[str, Size]) -> Layout:
    """The computed layout: each component by the tree planner or the stress layout, the
    components side by side, mirrored so that power flows mostly left to right."""
    planner = TreePlanner(graph, sizes)
    pos: dict[str, Point] = {}
    x = 0.0
    for comp in planner.components:  # components side by side, left to right
        nodes = planner.nodes_of(comp)
        part = planner.best_tree(nodes) if planner.is_tree(comp) else \
            StressLayout(planner, nodes).part()
        lay = Layout(part.pos, planner.sizes)
        x0, y0, x1, y1 = lay.bounds()
        dy = -(y0 + y1) / 2
        pos.update(lay.shifted(x - x0, dy).positions)
        x += x1 - x0 + 3 * GAP
    pos = _power_left_to_right(planner, pos)
    method = "tree" if all(planner.is_tree(c) for c in planner.components) else "stress"
    return Layout(pos, planner.sizes, method)


def _power_left_to_right(structure: JunctionStructure,
                         pos: dict[str, Point]) -> dict[str, Point]:
    """Mirror the picture when more bonds point left than right (sources on the left)."""
    flow = sum(math.copysign(1.0, pos[b.target][0] - pos[b.source][0])
               for b in structure.g.bonds.values()
               if abs(pos[b.target][0] - pos[b.source][0]) > 1e-6)
    if flow >= 0:
        return pos
    return {e: (-x, y) for e, (x, y) in pos.items()}


def _complete(graph: BondGraph, sizes: Mapping[str, Size], placed: dict[str, Point]) -> Layout:
    """Keep the given positions; place the others from the computed layout, or, when only
    one-ports are missing, in free directions around their junctions."""
    missing = [e for e in graph.elements if e not in placed]
    if all(graph.elements[e].is_one_port for e in missing):
        hung = JunctionStructure(graph, sizes).hang_one_ports(placed, missing)
        return Layout(hung, dict(sizes), "given+one-ports")
    auto = _structure_layout(graph, sizes).positions
    common = [e for e in placed if e in auto]
    ax = sum(auto[e][0] for e in common) / len(common)
    ay = sum(auto[e][1] for e in common) / len(common)
    px = sum(placed[e][0] for e in common) / len(common)
    py = sum(placed[e][1] for e in common) / len(common)
    pos = dict(placed)
    for e in missing:
        pos[e] = (auto[e][0] - ax + px, auto[e][1] - ay + py)
    return Layout(pos, dict(sizes), "given+computed")

