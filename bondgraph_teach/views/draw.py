"""Bond-graph drawings with matplotlib: labels, half-arrows, causal strokes, bond numbers.

>>> import bondgraph_teach as bgt
>>> from bondgraph_teach.teaching.examples import series_rlc
>>> g = series_rlc()
>>> d = draw(g, g.assign_causality())
>>> len(d.half_arrows), len(d.strokes), d.labels["inductor"].get_text()
(4, 4, 'I : $L$')

Conventions (the book's figures follow them):

* every element is drawn as its textbook label (``Se : F``, ``I : m_s``, ``C : 1/k_s``, ``0``,
  ``1``, or the element's ``label``); bonds run from label edge to label edge;
* the **half-arrow** sits at the ``target`` end of a bond (power is positive from ``source`` to
  ``target``) with its barb on the **left** of the direction of power: above a bond that points
  right, left of a bond that points up;
* the **causal stroke** is a short bar across the bond at its stroke end, the end whose element
  receives the effort (:attr:`CausalityResult.strokes`);
* the **bond number** (``g.bond_number``, the one the causality trace uses) stands on the right
  of the bond, the side without the barb, or wherever it collides with nothing;
* storage elements in derivative causality, R elements with arbitrary causality (algebraic
  loops) and causal loops are coloured and named in a legend; ``highlight=`` bonds are drawn
  thicker, in blue.

Positions come from the elements' ``pos`` or are computed (:mod:`bondgraph_teach.views.layout`). The
drawing's data unit is the em of its font, so it scales from three bonds to a full car: the
font is made as large as fits a book page (at most 11 pt, at least 6.5 pt).
"""

from __future__ import annotations

import io
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

import sympy as sp
from sympy.printing.conventions import split_super_sub

from ..core.elements import Element
from ..core.errors import GraphError
from ..core.graph import BondGraph
from .geometry import (
    Box,
    Point,
    clip_to_boxes,
    left_normal,
    segment_distance,
    segment_hits_box,
    unit,
)
from .layout import Layout, compute_layout, scale_positions

BOND_COLOR = "#222222"
HIGHLIGHT_COLOR = "#1f6fd1"
DERIVATIVE_COLOR = "#c0392b"
ARBITRARY_COLOR = "#8e44ad"
LOOP_COLOR = "#f5b041"
NUMBER_COLOR = "#555555"

MAX_FONT, MIN_FONT = 11.0, 6.5
"""Font size range (points) of automatically sized drawings."""
PAGE_WIDTH, PAGE_HEIGHT = 9.5, 9.0
"""Largest automatic figure (inches): a book page's text width."""
MARGIN = 1.2
"""Free border around the labels (em)."""
LABEL_PAD = 0.3
"""Gap between a label and the end of its bonds (em)."""
BARB = 0.85
"""Length of a half-arrow's barb (em)."""
STROKE = 0.6
"""Half length of a causal stroke (em)."""
NUMBER_SIZE = 0.8
"""Size of bond numbers relative to the labels."""

_GREEK = set("alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi pi rho "
             "sigma tau upsilon phi chi psi omega Gamma Delta Theta Lambda Xi Pi Sigma Upsilon "
             "Phi Psi Omega".split())


# ---------------------------------------------------------------------------------------------
# Labels
# ---------------------------------------------------------------------------------------------


def symbol_math(name: str) -> str:
    """Mathtext for a symbol name: ``k_s`` -> ``k_{s}``, ``m_body`` -> upright subscript.

    >>> symbol_math("m_s"), symbol_math("omega_p"), symbol_math("m_body_front")
    ('m_{s}', '\\\\omega_{p}', 'm_{\\\\mathrm{body,front}}')
    """
    base, sup, sub = split_super_sub(name)
    text = "\\" + base if base in _GREEK else (base if len(base) == 1 else f"\\mathit{{{base}}}")
    for parts, mark in ((sub, "_"), (sup, "^")):
        if parts:
            inner = ",".join(("\\" + p if p in _GREEK else p) for p in parts)
            if any(len(p) > 1 and not p.isdigit() and p not in _GREEK for p in parts):
                inner = f"\\mathrm{{{inner}}}"
            text += f"{mark}{{{inner}}}"
    return text


def expr_math(expr: sp.Expr) -> str:
    """Inline mathtext (without ``$``) for a parameter: ``1/k_s`` -> ``1/k_{s}``.

    >>> from bondgraph_teach.core.elements import parse_expr
    >>> expr_math(parse_expr("1/k_s")), expr_math(parse_expr("a*b"))
    ('1/k_{s}', 'a b')
    """
    names = {s: symbol_math(s.name) for s in expr.free_symbols}
    text = sp.latex(expr, fold_short_frac=True, symbol_names=names)
    text = re.sub(r"\s*/\s*", "/", text)
    return text.replace("\\left(", "(").replace("\\right)", ")")


def element_label(el: Element) -> str:
    """The text drawn for an element: ``I : $m_{s}$``, ``0``, or its ``label``.

    Falls back to plain text when the mathtext would not parse.

    >>> from bondgraph_teach.core.elements import Element, parse_expr
    >>> element_label(Element("spring", "C", parse_expr("1/k_s")))
    'C : $1/k_{s}$'
    """
    if el.label:
        return el.label if _measurable(el.label) else _plain(el.label)
    if el.is_junction:
        return el.type
    text = f"{el.type} : ${expr_math(el.param)}$"
    return text if _measurable(text) else _plain(el.text())


def _plain(text: str) -> str:
    return text.replace("\\$", "$").replace("$", r"\$")


def _measurable(text: str) -> bool:
    """True when matplotlib can lay the text out (its mathtext parses)."""
    try:
        measure(text)
    except Exception:  # any mathtext error: the text is drawn plainly
        return False
    return True


@lru_cache(maxsize=4096)
def measure(text: str) -> tuple[float, float]:
    """Width and height of ``text`` in em (multiples of the font size).

    >>> w, h = measure("0"); 0.4 < w < 0.8 and 0.6 < h < 1.2
    True
    """
    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import TextToPath

    size = 100.0
    ismath = "$" in text.replace(r"\$", "")
    width, height, _ = TextToPath().get_text_width_height_descent(
        text, FontProperties(size=size), ismath=ismath)
    return (float(width) / size, float(height) / size)


def label_sizes(texts: Mapping[str, str]) -> dict[str, tuple[float, float]]:
    """The box of each label in em: the text's width plus a margin, and at least the font's
    line height (what matplotlib reports as the text's extent)."""
    return {e: (w + 0.3, max(h, 1.05) + 0.1)
            for e, (w, h) in ((e, measure(t)) for e, t in texts.items())}


# ---------------------------------------------------------------------------------------------
# The drawing
# ---------------------------------------------------------------------------------------------


@dataclass
class Drawing:
    """A drawn bond graph: the figure, the axes and every artist, by element or bond id.

    ``update(strokes, highlight)`` re-styles the same artists (used for step-by-step frames);
    ``png()`` renders the figure; ``fig.savefig(path)`` saves it as PNG, SVG or PDF.
    """

    fig: Any
    ax: Any
    graph: BondGraph
    layout: Layout
    fontsize: float
    labels: dict[str, Any] = field(default_factory=dict)
    bond_lines: dict[str, Any] = field(default_factory=dict)
    half_arrows: dict[str, Any] = field(default_factory=dict)
    strokes: dict[str, Any] = field(default_factory=dict)
    bond_labels: dict[str, Any] = field(default_factory=dict)
    loop_lines: dict[str, Any] = field(default_factory=dict)
    marks: dict[str, str] = field(default_factory=dict)  # element id -> colour
    legend: Any = None
    linewidth: float = 1.0

    def __repr__(self) -> str:
        return (f"Drawing({self.graph.title or self.graph.id!r}: {len(self.labels)} elements, "
                f"{len(self.bond_lines)} bonds, {len(self.strokes)} strokes, "
                f"font {self.fontsize:.1f} pt)")

    def update(self, strokes: Iterable[str] | None = None, highlight: Iterable[str] = (),
               loops: bool = True) -> None:
        """Show only the strokes of bonds in ``strokes`` (all when None), draw ``highlight``
        bonds thick and blue, and colour marked elements only once their bond has a stroke."""
        shown = set(self.strokes) if strokes is None else set(strokes)
        hot = set(highlight)
        for b, line in self.bond_lines.items():
            color = HIGHLIGHT_COLOR if b in hot else BOND_COLOR
            width = self.linewidth * (2.4 if b in hot else 1.0)
            for artist in (line, self.half_arrows[b], self.strokes.get(b)):
                if artist is not None:
                    artist.set_color(color)
                    artist.set_linewidth(width)
            if b in self.strokes:
                self.strokes[b].set_visible(b in shown)
            if b in self.bond_labels:
                self.bond_labels[b].set_color(HIGHLIGHT_COLOR if b in hot else NUMBER_COLOR)
                self.bond_labels[b].set_fontweight("bold" if b in hot else "normal")
        for e, text in self.labels.items():
            mark = self.marks.get(e)
            visible = mark and all(b in shown for b in self.graph.elements[e].bonds)
            text.set_color(mark if visible else "black")
        for line in self.loop_lines.values():
            line.set_visible(loops)

    def png(self, dpi: float = 110) -> bytes:
        """The figure as PNG bytes."""
        buffer = io.BytesIO()
        self.fig.savefig(buffer, format="png", dpi=dpi)
        return buffer.getvalue()


def draw(
    graph: BondGraph,
    causality: Any = None,
    ax: Any = None,
    *,
    bond_numbers: bool = True,
    layout: str | Layout | Mapping[str, Point] = "auto",
    highlight: Iterable[str] = (),
    title: str | None = None,
    figsize: tuple[float, float] | None = None,
    fontsize: float | None = None,
) -> Drawing:
    """Draw ``graph``; with ``causality`` (a :class:`CausalityResult`, a dict bond id ->
    stroke-end element id, or ``True`` to run the assignment) draw the causal strokes too.

    ``layout``: ``"auto"`` (the elements' ``pos``, completed by a computed layout where some
    are missing), ``"pos"``, ``"computed"``, a :class:`Layout`, or a dict id -> (x, y).
    ``highlight``: bond ids drawn thick and blue. Without ``ax`` a new pyplot figure is made,
    sized so that the font is as large as fits a book page.

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> d = draw(mass_spring_damper(), True, title="mass, spring, damper")
    >>> sorted(d.strokes) == sorted(d.bond_lines)
    True
    """
    result, strokes = _strokes_of(graph, causality)
    texts = {e.id: element_label(e) for e in graph.elements.values()}
    lay = _layout_of(graph, texts, layout)
    marks, legend_items = _marks(result)
    own = ax is None
    fig, ax, size, columns = _canvas(lay, ax, figsize, fontsize, title, legend_items)
    d = Drawing(fig, ax, graph, lay, size, marks=marks, linewidth=max(0.6, size * 0.09))
    for e, text in texts.items():
        x, y = lay.positions[e]
        d.labels[e] = ax.text(x, y, text, ha="center", va="center", fontsize=size, zorder=4)
    boxes = _label_boxes(d)
    ends = {b: _bond_ends(graph, b, boxes, strokes.get(b)) for b in graph.bonds}
    _separate_ends(graph, ends, strokes)
    for b, (p, q) in ends.items():
        _draw_bond(d, b, p, q, strokes.get(b))
    if bond_numbers:
        _draw_numbers(d, ends, boxes)
    if result is not None:
        _draw_loops(d, result, ends)
    if title:
        ax.set_title(title, fontsize=size * 1.15)
    if legend_items:
        _draw_legend(d, legend_items, below=own, columns=columns)
    d.update(strokes=None, highlight=highlight)
    return d


def _strokes_of(graph: BondGraph, causality: Any) -> tuple[Any, dict[str, str]]:
    if causality is None or causality is False:
        return None, {}
    if causality is True:
        from ..causality.procedure import assign_causality

        causality = assign_causality(graph)
    if isinstance(causality, Mapping):
        strokes = dict(causality)
        result = None
    else:
        strokes, result = dict(causality.strokes), causality
    for b, e in strokes.items():
        if b not in graph.bonds:
            raise GraphError(f"bond {b}: a stroke is given for a bond that is not in the graph")
        if e not in (graph.bonds[b].source, graph.bonds[b].target):
            raise GraphError(f"bond {b}: the stroke end {e!r} is not one of its elements "
                             f"({graph.bonds[b].source}, {graph.bonds[b].target})")
    return result, strokes


def _layout_of(graph: BondGraph, texts: Mapping[str, str], layout: Any) -> Layout:
    sizes = label_sizes(texts)
    if isinstance(layout, Layout):
        missing = [e for e in graph.elements if e not in layout.positions]
        if missing:
            raise GraphError(f"element {missing[0]}: not placed by the given layout")
        return Layout(dict(layout.positions), sizes, layout.method)
    if isinstance(layout, Mapping):
        missing = [e for e in graph.elements if e not in layout]
        if missing:
            raise GraphError(f"element {missing[0]}: has no position in the layout given")
        pos = scale_positions({e: tuple(layout[e]) for e in graph.elements}, sizes, graph)
        return Layout(pos, sizes, "given")
    return compute_layout(graph, sizes, layout)


def _marks(result: Any) -> tuple[dict[str, str], list[tuple[str, str]]]:
    """Element colours and legend entries for derivative storage, arbitrary R, causal loops."""
    if result is None:
        return {}, []
    marks: dict[str, str] = {}
    items = []
    if result.derivative:
        marks.update({e: DERIVATIVE_COLOR for e in result.derivative})
        items.append((DERIVATIVE_COLOR, "storage in derivative causality"))
    if result.arbitrary:
        marks.update({e: ARBITRARY_COLOR for e in result.arbitrary})
        items.append((ARBITRARY_COLOR, "R with arbitrary causality (algebraic loop)"))
    if result.causal_loops:
        items.append((LOOP_COLOR, "causal loop"))
    return marks, items


def _canvas(lay: Layout, ax: Any, figsize: Any, fontsize: float | None, title: str | None,
            legend: Sequence[tuple[str, str]]) -> tuple[Any, Any, float, int]:
    """The figure and axes (limits in em) and the font size at which 1 em fits; also the
    number of legend columns. Our own figure has strips for the title and the legend and is
    at least as wide as they are."""
    x0, y0, x1, y1 = lay.bounds()
    x0, y0, x1, y1 = x0 - MARGIN, y0 - MARGIN, x1 + MARGIN, y1 + MARGIN
    title_w = measure(title)[0] * 1.15 + 1.0 if title else 0.0
    entries = [measure(text)[0] * 0.9 + 3.0 for _, text in legend]
    columns = len(entries) if sum(entries) + 1.0 <= max(x1 - x0, title_w) else 1
    legend_w = (sum(entries) if columns > 1 else max(entries, default=0.0)) + 1.0
    widest = max(x1 - x0, title_w, legend_w if legend else 0.0)
    x0, x1 = (x0 + x1 - widest) / 2, (x0 + x1 + widest) / 2
    w_em, h_em = x1 - x0, y1 - y0
    title_h = 2.2 if title else 0.0
    legend_h = (len(entries) // columns * 1.3 * 0.9 + 1.2) if legend else 0.0
    extra_em = title_h + legend_h
    if ax is not None:
        fig = ax.figure
        box = ax.get_position()
        fw, fh = fig.get_size_inches()
        size = fontsize or min(MAX_FONT, 72 * box.width * fw / w_em,
                               72 * box.height * fh / (h_em + extra_em))
    else:
        if figsize is not None:
            fw, fh = figsize
            size = fontsize or min(MAX_FONT, 72 * fw / w_em, 72 * fh / (h_em + extra_em))
        else:
            size = fontsize or max(MIN_FONT, min(MAX_FONT, 72 * PAGE_WIDTH / w_em,
                                                 72 * PAGE_HEIGHT / (h_em + extra_em)))
            fw, fh = w_em * size / 72, (h_em + extra_em) * size / 72
        fig = _new_figure((fw, fh))
        bottom = legend_h * size / 72 / fh
        top = title_h * size / 72 / fh
        ax = fig.add_axes((0.0, bottom, 1.0, max(1.0 - bottom - top, 0.05)))
    ax.set_xlim(x0, x1)
    ax.set_ylim(y0, y1)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_axis_off()
    return fig, ax, float(size), columns


def _new_figure(figsize: tuple[float, float]) -> Any:
    import matplotlib.pyplot as plt

    return plt.figure(figsize=figsize)


def _label_boxes(d: Drawing) -> dict[str, Box]:
    """Each label's box in data units (em), as measured for the layout."""
    return {e: d.layout.box(e) for e in d.labels}


def _bond_ends(graph: BondGraph, b: str, boxes: Mapping[str, Box],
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
            pieces = [(_add(point, n, STROKE), _add(point, n, -STROKE))]
            if barb:
                pieces.append((point, _add(_add(point, u, -BARB), n, 0.55 * BARB)))
            if not any(segment_hits_box(s, t, box) for s, t in pieces):
                return point
            point = _add(point, u, 0.15 * sign)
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
        marks.append((_add(at, n, STROKE), _add(at, n, -STROKE)))
    if graph.bonds[b].target == end:
        marks.append((q, _add(_add(q, u, -BARB), n, 0.55 * BARB)))
    return marks


def _separate_ends(graph: BondGraph, ends: dict[str, tuple[Point, Point]],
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
                    ends[bond_id] = (p, _add(q, u, -0.2))
                else:
                    ends[bond_id] = (_add(p, u, 0.2), q)


def _add(p: Point, v: Point, k: float) -> Point:
    return (p[0] + k * v[0], p[1] + k * v[1])


def _draw_bond(d: Drawing, b: str, p: Point, q: Point, stroke_at: str | None) -> None:
    ax = d.ax
    lw = d.linewidth
    d.bond_lines[b] = ax.plot([p[0], q[0]], [p[1], q[1]], color=BOND_COLOR, lw=lw,
                              solid_capstyle="round", zorder=2)[0]
    u = unit(p, q)
    n = left_normal(u)
    barb = _add(_add(q, u, -BARB), n, 0.55 * BARB)
    d.half_arrows[b] = ax.plot([q[0], barb[0]], [q[1], barb[1]], color=BOND_COLOR, lw=lw,
                               solid_capstyle="round", zorder=2)[0]
    if stroke_at is not None:
        end = q if stroke_at == d.graph.bonds[b].target else p
        s, t = _add(end, n, STROKE), _add(end, n, -STROKE)
        d.strokes[b] = ax.plot([s[0], t[0]], [s[1], t[1]], color=BOND_COLOR, lw=lw * 1.3,
                               solid_capstyle="butt", zorder=3)[0]


def _draw_numbers(d: Drawing, ends: Mapping[str, tuple[Point, Point]],
                  boxes: Mapping[str, Box]) -> None:
    """Bond numbers beside their bonds, clear of labels, bonds, barbs and strokes."""
    segments = []
    for p, q in ends.values():
        segments.append((p, q))
        u, n = unit(p, q), left_normal(unit(p, q))
        segments.append((q, _add(_add(q, u, -BARB), n, 0.55 * BARB)))
        for end in (p, q):
            segments.append((_add(end, n, STROKE), _add(end, n, -STROKE)))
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
            spots.append(_add(base, right, side * reach))
    for spot in spots:
        box = Box(spot[0], spot[1], w, h)
        if any(box.overlaps(t, 0.05) for t in taken):
            continue
        if any(segment_hits_box(s, t, box) for s, t in segments):
            continue
        return spot
    return spots[0]


def _draw_loops(d: Drawing, result: Any, ends: Mapping[str, tuple[Point, Point]]) -> None:
    """A wide translucent band under the bonds and labels of each causal loop."""
    for loop in result.causal_loops:
        members = set(loop)
        for b, bond in d.graph.bonds.items():
            if bond.source in members and bond.target in members and b not in d.loop_lines:
                (p, q) = ends[b]
                d.loop_lines[b] = d.ax.plot([p[0], q[0]], [p[1], q[1]], color=LOOP_COLOR,
                                            lw=d.fontsize * 0.9, alpha=0.55,
                                            solid_capstyle="round", zorder=1)[0]
        for e in loop:
            d.labels[e].set_bbox(dict(boxstyle="round,pad=0.25", facecolor=LOOP_COLOR,
                                      edgecolor="none", alpha=0.55))


def _draw_legend(d: Drawing, items: Sequence[tuple[str, str]], below: bool,
                 columns: int) -> None:
    from matplotlib.patches import Patch

    handles = [Patch(facecolor=color, edgecolor="none", label=text) for color, text in items]
    if below:  # our own figure keeps a strip under the axes for the legend
        d.legend = d.fig.legend(handles=handles, loc="lower center", ncol=columns,
                                frameon=False, fontsize=d.fontsize * 0.9)
    else:
        d.legend = d.ax.legend(handles=handles, loc="best", fontsize=d.fontsize * 0.9)


# ---------------------------------------------------------------------------------------------
# Step by step
# ---------------------------------------------------------------------------------------------


@dataclass
class Frame:
    """One picture of the causality procedure: PNG bytes, the caption, the trace step."""

    png: bytes
    caption: str
    step: Any = None

    def _repr_png_(self) -> bytes:
        return self.png


def draw_steps(graph: BondGraph, causality: Any = None, *, layout: Any = "auto",
               dpi: float = 100, bond_numbers: bool = True,
               figsize: tuple[float, float] | None = None) -> list[Frame]:
    """One frame per step of the causality trace: the strokes assigned so far, the newest
    bond highlighted, the step's text as the caption. One figure is drawn and re-styled.

    >>> from bondgraph_teach.teaching.examples import series_rlc
    >>> frames = draw_steps(series_rlc())
    >>> len(frames), frames[0].png[:4] == b"\\x89PNG"
    (5, True)
    """
    stepper = StepPictures(graph, causality, layout=layout, dpi=dpi, bond_numbers=bond_numbers,
                           figsize=figsize)
    try:
        return [stepper.frame(k) for k in range(1, len(stepper.trace) + 1)]
    finally:
        stepper.close()


class StepPictures:
    """A drawing of a graph with all its strokes, re-styled to show trace step ``k``.

    >>> from bondgraph_teach.teaching.examples import series_rlc
    >>> pictures = StepPictures(series_rlc())
    >>> pictures.frame(2).caption.startswith("Step 2/5")
    True
    >>> pictures.close()
    """

    def __init__(self, graph: BondGraph, causality: Any = None, *, layout: Any = "auto",
                 dpi: float = 100, bond_numbers: bool = True,
                 figsize: tuple[float, float] | None = None):
        if causality is None:
            from ..causality.procedure import assign_causality

            causality = assign_causality(graph)
        self.graph, self.result, self.dpi = graph, causality, dpi
        self.trace = list(causality.trace)
        self.drawing = draw(graph, causality, layout=layout, bond_numbers=bond_numbers,
                            figsize=figsize)
        self._detach()

    def _detach(self) -> None:
        """Keep pyplot from showing the frame figure again at the end of a notebook cell,
        and give it its own Agg canvas, whose renderer (and text cache) every frame reuses."""
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        try:
            import matplotlib.pyplot as plt

            plt.close(self.drawing.fig)
        except Exception:  # pragma: no cover - pyplot unavailable
            pass
        if not isinstance(self.drawing.fig.canvas, FigureCanvasAgg):
            FigureCanvasAgg(self.drawing.fig)

    def show(self, k: int) -> None:
        """Re-style the drawing for step ``k`` (1-based)."""
        if not 1 <= k <= len(self.trace):
            raise GraphError(f"graph {self.graph.id}: step {k} is not between 1 and "
                             f"{len(self.trace)}")
        step = self.trace[k - 1]
        done = self.result.strokes_after(k)
        last = k == len(self.trace)
        self.drawing.update(strokes=done, highlight=[step.bond] if step.bond else (),
                            loops=last)

    def caption(self, k: int) -> str:
        step = self.trace[k - 1]
        where = ", ".join(x for x in (step.rule, step.element or "",
                                      f"bond {self.graph.bond_number(step.bond)}"
                                      if step.bond else "") if x)
        return f"Step {k}/{len(self.trace)} ({where}): {step.why}"

    def frame(self, k: int) -> Frame:
        self.show(k)
        return Frame(self.drawing.png(self.dpi), self.caption(k), self.trace[k - 1])

    def close(self) -> None:
        self._detach()


__all__ = ["Drawing", "Frame", "StepPictures", "draw", "draw_steps", "element_label",
           "expr_math", "label_sizes", "measure", "symbol_math"]
