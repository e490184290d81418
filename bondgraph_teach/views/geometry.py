"""Plane geometry for drawing bond graphs: label boxes, segments, crossings.

Everything is in the drawing's units (em: 1 = the font size). A label is a :class:`Box`
around its centre; a bond is a segment between two centres.

>>> Box(0, 0, 2, 1).overlaps(Box(1.5, 0, 2, 1))
True
>>> segments_cross((0, 0), (2, 2), (0, 2), (2, 0))
True
>>> round(clear_length((0, 0), Box(0, 0, 2, 2), (10, 0), Box(10, 0, 2, 2)), 6)
8.0
"""

from __future__ import annotations

import math
from dataclasses import dataclass

Point = tuple[float, float]


@dataclass(frozen=True)
class Box:
    """An axis-aligned rectangle given by its centre ``(x, y)`` and its size ``w`` x ``h``;
    ``left``, ``right``, ``bottom`` and ``top`` are its edges.

    >>> Box(1.0, 0.0, 2.0, 4.0).left, Box(1.0, 0.0, 2.0, 4.0).top
    (0.0, 2.0)
    """

    x: float
    y: float
    w: float
    h: float
    # edges as properties (cheaper than storing them: boxes are made in the layout's inner loops)
    left = property(lambda self: self.x - self.w / 2)
    right = property(lambda self: self.x + self.w / 2)
    bottom = property(lambda self: self.y - self.h / 2)
    top = property(lambda self: self.y + self.h / 2)

    def padded(self, pad: float) -> Box:
        """The same box grown by ``pad`` on every side."""
        return Box(self.x, self.y, self.w + 2 * pad, self.h + 2 * pad)

    def overlaps(self, other: Box, gap: float = 0.0) -> bool:
        """True when the boxes are closer than ``gap`` in both directions (they overlap)."""
        return (abs(self.x - other.x) < (self.w + other.w) / 2 + gap
                and abs(self.y - other.y) < (self.h + other.h) / 2 + gap)

    def contains(self, p: Point) -> bool:
        return abs(p[0] - self.x) <= self.w / 2 and abs(p[1] - self.y) <= self.h / 2


def _orient(a: Point, b: Point, c: Point) -> float:
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


def segments_cross(p: Point, q: Point, r: Point, s: Point) -> bool:
    """True when segments ``pq`` and ``rs`` intersect (touching or overlapping counts).

    >>> segments_cross((0, 0), (1, 0), (2, 0), (3, 0))
    False
    """
    d1, d2 = _orient(r, s, p), _orient(r, s, q)
    d3, d4 = _orient(p, q, r), _orient(p, q, s)
    eps = 1e-12
    if ((d1 > eps and d2 < -eps) or (d1 < -eps and d2 > eps)) and (
        (d3 > eps and d4 < -eps) or (d3 < -eps and d4 > eps)
    ):
        return True

    def on(a: Point, b: Point, c: Point, d: float) -> bool:
        return abs(d) <= eps and min(a[0], b[0]) - eps <= c[0] <= max(a[0], b[0]) + eps and \
            min(a[1], b[1]) - eps <= c[1] <= max(a[1], b[1]) + eps

    return on(r, s, p, d1) or on(r, s, q, d2) or on(p, q, r, d3) or on(p, q, s, d4)


def point_segment_distance(p: Point, a: Point, b: Point) -> float:
    """Distance from point ``p`` to segment ``ab``."""
    dx, dy = b[0] - a[0], b[1] - a[1]
    length2 = dx * dx + dy * dy
    t = 0.0 if length2 < 1e-24 else max(0.0, min(1.0, ((p[0] - a[0]) * dx
                                                       + (p[1] - a[1]) * dy) / length2))
    return math.hypot(p[0] - a[0] - t * dx, p[1] - a[1] - t * dy)


def segment_distance(p: Point, q: Point, r: Point, s: Point) -> float:
    """Least distance between segments ``pq`` and ``rs`` (0 when they cross).

    >>> segment_distance((0, 0), (1, 0), (0, 1), (1, 1))
    1.0
    """
    if segments_cross(p, q, r, s):
        return 0.0
    return min(point_segment_distance(p, r, s), point_segment_distance(q, r, s),
               point_segment_distance(r, p, q), point_segment_distance(s, p, q))


def segment_span_in_box(p: Point, q: Point, box: Box) -> tuple[float, float] | None:
    """The parameters ``(t0, t1)`` in [0, 1] of the part of ``pq`` inside ``box`` (or None).

    Liang-Barsky clipping.

    >>> segment_span_in_box((0, 0), (4, 0), Box(0, 0, 2, 2))
    (0.0, 0.25)
    """
    if (max(p[0], q[0]) < box.left or min(p[0], q[0]) > box.right
            or max(p[1], q[1]) < box.bottom or min(p[1], q[1]) > box.top):
        return None
    t0, t1 = 0.0, 1.0
    dx, dy = q[0] - p[0], q[1] - p[1]
    for delta, low, high, start in ((dx, box.left, box.right, p[0]),
                                    (dy, box.bottom, box.top, p[1])):
        if abs(delta) < 1e-12:
            if start < low or start > high:
                return None
            continue
        a, b = (low - start) / delta, (high - start) / delta
        if a > b:
            a, b = b, a
        t0, t1 = max(t0, a), min(t1, b)
        if t0 > t1:
            return None
    return (t0, t1)


def segment_hits_box(p: Point, q: Point, box: Box) -> bool:
    """True when segment ``pq`` passes through ``box``."""
    return segment_span_in_box(p, q, box) is not None


def clip_to_boxes(p: Point, a: Box, q: Point, b: Box) -> tuple[Point, Point] | None:
    """The part of segment ``pq`` outside both boxes (``p`` inside ``a``, ``q`` inside ``b``).

    >>> clip_to_boxes((0, 0), Box(0, 0, 2, 2), (10, 0), Box(10, 0, 2, 2))
    ((1.0, 0.0), (9.0, 0.0))
    """
    span_a = segment_span_in_box(p, q, a)
    span_b = segment_span_in_box(p, q, b)
    t0 = span_a[1] if span_a else 0.0
    t1 = span_b[0] if span_b else 1.0
    if t1 <= t0:
        return None
    return (lerp(p, q, t0), lerp(p, q, t1))


def clear_length(p: Point, a: Box, q: Point, b: Box) -> float:
    """Length of segment ``pq`` outside the boxes of its two ends (0 when they overlap)."""
    clipped = clip_to_boxes(p, a, q, b)
    return distance(*clipped) if clipped else 0.0


def lerp(p: Point, q: Point, t: float) -> Point:
    return (p[0] + (q[0] - p[0]) * t, p[1] + (q[1] - p[1]) * t)


def distance(p: Point, q: Point) -> float:
    return math.hypot(q[0] - p[0], q[1] - p[1])


def unit(p: Point, q: Point) -> Point:
    """The unit vector from ``p`` towards ``q``."""
    n = distance(p, q) or 1.0
    return ((q[0] - p[0]) / n, (q[1] - p[1]) / n)


def left_normal(u: Point) -> Point:
    """``u`` turned a quarter turn counter-clockwise (to the left of the direction ``u``)."""
    return (-u[1], u[0])
