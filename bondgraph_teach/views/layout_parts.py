"""What the layout modules share: the :class:`Layout` they return, its spacing constants (em),
and :class:`Part`, a placed piece of a drawing, with the collision count used to slide parts
apart until they do not collide.

>>> a, b = Part({"a": (0.0, 0.0)}), Part({"b": (0.5, 0.0)})
>>> collisions(Scene(b, {"b": (1.0, 1.0)}), Scene(a, {"a": (1.0, 1.0)}))
1
>>> free_directions([0.0])[0]
(-1, 0)
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import lru_cache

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



@dataclass
class Part:
    """Element positions and the bonds (pairs of element ids) drawn between them."""

    pos: dict[str, Point] = field(default_factory=dict)
    edges: list[tuple[str, str]] = field(default_factory=list)

    def moved(self, dx: float, dy: float) -> Part:
        return Part({e: (x + dx, y + dy) for e, (x, y) in self.pos.items()}, list(self.edges))

    def merge(self, other: Part, *edges: tuple[str, str]) -> None:
        self.pos.update(other.pos)
        self.edges.extend(other.edges)
        self.edges.extend(edges)


class Scene:
    """The boxes and segments of a part, for fast collision counts."""

    def __init__(self, part: Part, sizes: Mapping[str, Size], extra: Iterable = ()):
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


def collisions(new: Scene, old: Scene) -> int:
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
def min_distance(size_a: Size, size_b: Size, direction: tuple[int, int]) -> float:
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



def _wrap(angle: float) -> float:
    return (angle + math.pi) % (2 * math.pi) - math.pi


def free_directions(used: list[float]) -> list[tuple[int, int]]:
    """The 8 compass directions, those farthest (in angle) from the ``used`` ones first;
    straight before diagonal among equals."""
    compass = [(0, 1), (0, -1), (1, 0), (-1, 0), (1, 1), (-1, 1), (1, -1), (-1, -1)]

    def clearance(v: tuple[int, int]) -> float:
        a = math.atan2(v[1], v[0])
        return min((abs(_wrap(a - u)) for u in used), default=math.pi)

    return sorted(compass, key=lambda v: (-round(clearance(v), 2), 0 not in v))
