"""bondgraph_teach.views.draw: the arguments draw() takes (causality, layout, axes, size) and
the errors that name the bond or element at fault."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402

from bondgraph_teach.core.errors import GraphError  # noqa: E402
from bondgraph_teach.teaching.examples import mass_spring_damper  # noqa: E402
from bondgraph_teach.views.draw import MAX_FONT, draw  # noqa: E402
from bondgraph_teach.views.layout import Layout  # noqa: E402

HAND = {"force": (0, 0), "J": (1, 0), "mass": (2, 0), "spring": (1, 1), "damper": (1, -1)}


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def test_strokes_given_as_a_mapping_are_drawn_at_their_ends():
    g = mass_spring_damper()
    bond = next(b for b in g.bonds.values() if b.target == "mass")
    d = draw(g, {bond.id: "mass"})
    assert list(d.strokes) == [bond.id]
    assert d.marks == {} and d.legend is None  # no causality result, nothing to mark


@pytest.mark.parametrize("strokes, message", [
    ({"b99": "mass"}, "bond b99: a stroke is given for a bond that is not in the graph"),
    ({"b1": "spring"}, "bond b1: the stroke end 'spring' is not one of its elements"),
])
def test_bad_strokes_name_the_bond(strokes, message):
    with pytest.raises(GraphError, match=message):
        draw(mass_spring_damper(), strokes)


def test_a_mapping_layout_is_scaled_and_keeps_the_hand_order():
    g = mass_spring_damper()
    d = draw(g, layout=HAND)
    pos = d.layout.positions
    assert d.layout.method == "given"
    assert pos["force"][0] < pos["J"][0] < pos["mass"][0]
    assert pos["damper"][1] < pos["J"][1] < pos["spring"][1]
    assert d.layout.overlaps() == []


def test_a_layout_object_is_used_as_given():
    g = mass_spring_damper()
    first = draw(g, layout=HAND).layout
    again = draw(g, layout=first).layout
    assert again.positions == first.positions


@pytest.mark.parametrize("layout, message", [
    ({k: v for k, v in HAND.items() if k != "damper"}, "element damper: has no position"),
    (Layout({k: v for k, v in HAND.items() if k != "spring"}, {}), "element spring: not placed"),
])
def test_layouts_missing_an_element_name_it(layout, message):
    with pytest.raises(GraphError, match=message):
        draw(mass_spring_damper(), layout=layout)


def test_drawing_into_given_axes_fits_their_box():
    fig, (left, right) = plt.subplots(1, 2, figsize=(8, 3))
    d = draw(mass_spring_damper(), True, ax=right, title="in a panel")
    assert d.ax is right and d.fig is fig
    assert 0 < d.fontsize <= MAX_FONT
    assert right.get_title() == "in a panel"


def test_figsize_and_fontsize_are_kept():
    d = draw(mass_spring_damper(), figsize=(4.0, 3.0))
    assert tuple(d.fig.get_size_inches()) == (4.0, 3.0) and d.fontsize <= MAX_FONT
    d = draw(mass_spring_damper(), fontsize=7.0)
    assert d.fontsize == 7.0
    assert {t.get_fontsize() for t in d.labels.values()} == {7.0}
