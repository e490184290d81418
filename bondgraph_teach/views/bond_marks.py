"""Where each bond is drawn and what sits on it: its ends clear of the labels, the
half-arrow, the causal stroke and the bond number (clear of labels, bonds and marks).

>>> from bondgraph_teach.views.draw import draw
>>> from bondgraph_teach.teaching.examples import series_rlc
>>> d = draw(series_rlc(), True)
>>> sorted(d.half_arrows) == sorted(d.bond_lines) == sorted(d.bond_labels)
True
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from ..core.graph import BondGraph
from .drawing import BOND_COLOR, NUMBER_COLOR, Drawing
from .geometry import (
    Box,
    Point,
    clip_to_boxes,
    left_normal,
    segment_distance,
    segment_hits_box,
    unit,
)
from .labels import measure

LABEL_PAD = 0.3
"""Gap between a label and the end of its bonds (em)."""
BARB = 0.85
"""Length of a half-arrow's barb (em)."""
STROKE = 0.6
"""Half length of a causal stroke (em)."""
NUMBER_SIZE = 0.8
"""Size of bond numbers relative to the labels."""


def bond_ends(graph: BondGraph, b: str, boxes: Mapping[str, Box],
               stroke_at: str | None) -> tuple[Point, Point]:
    """Ends of bond ``b`` clear of both labels, with room for its barb and stroke."""
    bond = graph.bonds[b]
    p, q = (boxes[bond.source].x, boxes[bond.source].y), (boxes[bond.target].x,
                                                          boxes[bond.target].y)
    a, z = boxes[bond.source].padded(LABEL_PAD), boxes[bond.target].padded(LABEL_PAD)
    clipped = clip_to_boxes(p, a, q, z)
    if clipped is None:  # labels overlap: draw between the centres
        return p, q
    start, end = clipped
    u = unit(start, end)
    n = left_normal(u)

    def clear(point: Point, box: Box, sign: float, barb: bool) -> Point:
        for _ in range(20):
            pieces = [(offset(point, n, STROKE), offset(point, n, -STROKE))]
            if barb:
                pieces.append((point, offset(offset(point, u, -BARB), n, 0.55 * BARB)))
            if not any(segment_hits_box(s, t, box) for s, t in pieces):
                return point
            point = offset(point, u, 0.15 * sign)
        return point

    start = clear(start, a, 1.0, False)
    end = clear(end, z, -1.0, True)
    return start, end


def _end_marks(graph: BondGraph, b: str, end: str, ends: Mapping[str, tuple[Point, Point]],
               strokes: Mapping[str, str]) -> list[tuple[Point, Point]]:
    """The stroke and barb segments drawn at the ``end`` element's end of bond ``b``."""
    p, q = ends[b]
    u, n = unit(p, q), left_normal(unit(p, q))
    at = q if graph.bonds[b].target == end else p
    marks = []
    if strokes.get(b, end) == end:  # without causality, keep room for a stroke anyway
        marks.append((offset(at, n, STROKE), offset(at, n, -STROKE)))
    if graph.bonds[b].target == end:
        marks.append((q, offset(offset(q, u, -BARB), n, 0.55 * BARB)))
    return marks


def separate_ends(graph: BondGraph, ends: dict[str, tuple[Point, Point]],
                   strokes: Mapping[str, str]) -> None:
    """Where two bonds meet an element at a small angle, their strokes and barbs could touch:
    pull those bond ends back from the element, a little at a time, until they are clear."""
    for el in graph.elements.values():
        if len(el.bonds) < 2:
            continue
        for _ in range(10):
            clash = set()
            for i, a in enumerate(el.bonds):
                for b in el.bonds[i + 1:]:
                    marks_a = _end_marks(graph, a, el.id, ends, strokes) + [ends[a]]
                    marks_b = _end_marks(graph, b, el.id, ends, strokes) + [ends[b]]
                    if any(segment_distance(*s, *t) < 0.3 for s in marks_a[:-1] for t in marks_b) \
                            or any(segment_distance(*s, *t) < 0.3
                                   for s in marks_b[:-1] for t in marks_a):
                        clash |= {a, b}
            if not clash:
                break
            for bond_id in clash:
                p, q = ends[bond_id]
                u = unit(p, q)
                if graph.bonds[bond_id].target == el.id:
                    ends[bond_id] = (p, offset(q, u, -0.2))
                else:
                    ends[bond_id] = (offset(p, u, 0.2), q)


def offset(p: Point, v: Point, k: float) -> Point:
    return (p[0] + k * v[0], p[1] + k * v[1])


def draw_bond(d: Drawing, b: str, p: Point, q: Point, stroke_at: str | None) -> None:
    ax = d.ax
    lw = d.linewidth
    d.bond_lines[b] = ax.plot([p[0], q[0]], [p[1], q[1]], color=BOND_COLOR, lw=lw,
                              solid_capstyle="round", zorder=2)[0]
    u = unit(p, q)
    n = left_normal(u)
    barb = offset(offset(q, u, -BARB), n, 0.55 * BARB)
    d.half_arrows[b] = ax.plot([q[0], barb[0]], [q[1], barb[1]], color=BOND_COLOR, lw=lw,
                               solid_capstyle="round", zorder=2)[0]
    if stroke_at is not None:
        end = q if stroke_at == d.graph.bonds[b].target else p
        s, t = offset(end, n, STROKE), offset(end, n, -STROKE)
        d.strokes[b] = ax.plot([s[0], t[0]], [s[1], t[1]], color=BOND_COLOR, lw=lw * 1.3,
                               solid_capstyle="butt", zorder=3)[0]


def draw_numbers(d: Drawing, ends: Mapping[str, tuple[Point, Point]],
                  boxes: Mapping[str, Box]) -> None:
    """Bond numbers beside their bonds, clear of labels, bonds, barbs and strokes."""
    segments = []
    for p, q in ends.values():
        segments.append((p, q))
        u, n = unit(p, q), left_normal(unit(p, q))
        segments.append((q, offset(offset(q, u, -BARB), n, 0.55 * BARB)))
        for end in (p, q):
            segments.append((offset(end, n, STROKE), offset(end, n, -STROKE)))
    taken: list[Box] = list(boxes.values())
    for b, (p, q) in ends.items():
        text = d.graph.bond_number(b)
        w, h = measure(text)
        w, h = w * NUMBER_SIZE + 0.15, h * NUMBER_SIZE
        spot = _number_spot(p, q, w, h, taken, segments)
        taken.append(Box(spot[0], spot[1], w, h))
        d.bond_labels[b] = d.ax.text(spot[0], spot[1], text, ha="center", va="center",
                                     fontsize=d.fontsize * NUMBER_SIZE, color=NUMBER_COLOR,
                                     zorder=4)


def _number_spot(p: Point, q: Point, w: float, h: float, taken: Sequence[Box],
                 segments: Sequence[tuple[Point, Point]]) -> Point:
    u = unit(p, q)
    right = (u[1], -u[0])
    reach = abs(right[0]) * w / 2 + abs(right[1]) * h / 2 + 0.3
    spots = []
    for side in (1.0, -1.0):
        for frac in (0.5, 0.4, 0.6, 0.3, 0.7, 0.2, 0.8):
            base = (p[0] + (q[0] - p[0]) * frac, p[1] + (q[1] - p[1]) * frac)
            spots.append(offset(base, right, side * reach))
    for spot in spots:
        box = Box(spot[0], spot[1], w, h)
        if any(box.overlaps(t, 0.05) for t in taken):
            continue
        if any(segment_hits_box(s, t, box) for s, t in segments):
            continue
        return spot
    return spots[0]

