"""What a drawing colours and names in its legend: storage elements in derivative
causality, R elements with arbitrary causality (algebraic loops) and causal loops.

>>> from bondgraph_teach.teaching.examples import rigid_masses
>>> from bondgraph_teach.causality import assign_causality
>>> marks, items = marks_of(assign_causality(rigid_masses()))
>>> set(marks.values()) == {DERIVATIVE_COLOR}, items[0][1]
(True, 'storage in derivative causality')
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

from .drawing import Drawing
from .geometry import Point

DERIVATIVE_COLOR = "#c0392b"
ARBITRARY_COLOR = "#8e44ad"
LOOP_COLOR = "#f5b041"


def marks_of(result: Any) -> tuple[dict[str, str], list[tuple[str, str]]]:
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


def draw_loops(d: Drawing, result: Any, ends: Mapping[str, tuple[Point, Point]]) -> None:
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


def draw_legend(d: Drawing, items: Sequence[tuple[str, str]], below: bool,
                 columns: int) -> None:
    from matplotlib.patches import Patch

    handles = [Patch(facecolor=color, edgecolor="none", label=text) for color, text in items]
    if below:  # our own figure keeps a strip under the axes for the legend
        d.legend = d.fig.legend(handles=handles, loc="lower center", ncol=columns,
                                frameon=False, fontsize=d.fontsize * 0.9)
    else:
        d.legend = d.ax.legend(handles=handles, loc="best", fontsize=d.fontsize * 0.9)

