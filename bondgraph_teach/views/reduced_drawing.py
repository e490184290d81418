"""Drawings for activity studies: the full bond graph with a reduction's removed parts greyed
or a partition's subsystems coloured and its cut bonds dashed, and activity bar charts.

>>> import numpy as np
>>> from bondgraph_teach.analysis.activity import Scenario
>>> from bondgraph_teach.analysis.reduction import reduce
>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> push = Scenario(np.linspace(0, 10, 2001), {"F": 1.0}, {"m": 1.0, "k": 1.0, "c": 1e-4})
>>> d = draw_reduced(reduce(mass_spring_damper(), push, keep=0.99))
>>> d.labels["damper"].get_color()
'0.72'
"""

from __future__ import annotations

from typing import Any

import numpy as np

from .draw import Drawing, draw

GONE = "0.72"  # grey of removed elements and bonds
GROUNDED = "#b35806"  # an element replaced by a zero source
SUBSYSTEM_COLOURS = ("#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#8c564b", "#e377c2")


def _grey_bond(d: Drawing, bond: str, colour: str = GONE, style: str = "--") -> None:
    for artist in (d.bond_lines.get(bond), d.half_arrows.get(bond), d.strokes.get(bond)):
        if artist is not None:
            artist.set_color(colour)
            artist.set_linestyle(style)
    if bond in d.bond_labels:
        d.bond_labels[bond].set_color(colour)


def draw_reduced(reduction: Any, ax: Any = None, **options: Any) -> Drawing:
    """The full graph of a :class:`~bondgraph_teach.analysis.reduction.Reduction` with the
    cut elements and their bonds in grey (dashed) and the grounded ones in brown, marked
    "= 0". ``options`` go to :func:`~.draw.draw`."""
    graph = reduction.activity.graph
    options.setdefault("title", f"{graph.title}: removed parts greyed")
    d = draw(graph, None, ax, **options)
    for r in reduction.removed:
        label = d.labels[r.element]
        bond = graph[r.element].bonds[0]
        if r.how == "cut":
            label.set_color(GONE)
            _grey_bond(d, bond)
        else:
            label.set_color(GROUNDED)
            label.set_text(label.get_text() + " = 0")
    return d


def draw_partition(part: Any, ax: Any = None, **options: Any) -> Drawing:
    """The full graph of a :class:`~bondgraph_teach.analysis.partition.Partition`: each
    subsystem's elements in its colour, idle parts grey, and the bonds of one-way couplings
    dashed (dropped couplings grey)."""
    graph = part.activity.graph
    options.setdefault("title", f"{graph.title}: subsystems")
    d = draw(graph, None, ax, **options)
    colour_of = {}
    for k, name in enumerate(part.order or list(part.subsystems)):
        for e in part.subsystems[name].graph.elements:
            colour_of[e] = SUBSYSTEM_COLOURS[k % len(SUBSYSTEM_COLOURS)]
    for e, label in d.labels.items():
        label.set_color(colour_of.get(e, GONE))
    for link in part.links:
        if link.fate == "dropped":
            for b in link.bonds:
                _grey_bond(d, b)
        elif link.fate != "kept":
            driver = link.a if link.fate == "a drives b" else link.b
            bond = link.bonds[0] if driver == link.a else link.bonds[-1]
            _grey_bond(d, bond, colour_of.get(driver, GONE), ":")
    return d


def activity_bars(result: Any, ax: Any = None, top: int | None = 12, log: bool = True,
                  colour: str = "#1f77b4", label: str | None = None) -> Any:
    """Horizontal bars of the activity index of the I, C and R elements, most active at the
    top (``top`` of them; log scale by default: indices span many decades). Returns ``ax``."""
    import matplotlib.pyplot as plt

    if ax is None:
        _, ax = plt.subplots(figsize=(6.0, 0.32 * (top or len(result.index)) + 1.0))
    rows = result.ranked()[:top]
    names = [f"{e} ({result.types[e]})" for e, _, _ in rows]
    values = np.array([i for _, _, i in rows])
    floor = 1e-6
    ax.barh(np.arange(len(rows)), np.maximum(values, floor), color=colour, label=label)
    ax.set_yticks(np.arange(len(rows)), names)
    ax.invert_yaxis()
    if log:
        ax.set_xscale("log")
        ax.set_xlim(floor, 1.0)
    ax.set_xlabel("activity index (share of the total)")
    ax.set_title(result.scenario.name or "activity")
    return ax
