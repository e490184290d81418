"""The ride models drawn from their own hand positions (``pos``): clean pictures that look like
the vehicle.

Each model is drawn as a reader would draw it, ``draw(graph, causality)`` with every element's
``pos`` given: no label may overlap another, no bond may pass through a label, and crossings
are kept to what the structure forces. The quarter cars, the pitch plane and the half car are
planar and drawn without crossings. In the full car every corner meets bounce, pitch and roll
(K(3,4)); with the roads at the page's edge and no bond across a wheel's column, each pair of
the three body junctions needs 2 crossings between its bonds, so 6 is the least such a
drawing can have, and the full car has those 6.
"""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")

import matplotlib.pyplot as plt  # noqa: E402
import pytest  # noqa: E402
from test_draw import crossing_bonds, overlapping_labels  # noqa: E402

import bondgraph_teach.vehicles as vehicles  # noqa: E402
from bondgraph_teach.views.draw import draw  # noqa: E402

#: name -> (builder, most crossings allowed)
RIDE_MODELS = {
    "quarter_car_1dof": (vehicles.quarter_car_1dof, 0),
    "quarter_car_2dof": (vehicles.quarter_car_2dof, 0),
    "pitch_plane_4dof": (vehicles.pitch_plane_4dof, 0),
    "half_car_roll_4dof": (vehicles.half_car_roll_4dof, 0),
    "half_car_roll_4dof_asymmetric": (lambda: vehicles.half_car_roll_4dof(asymmetric=True), 0),
    "half_car_roll_4dof_no_bar": (lambda: vehicles.half_car_roll_4dof(anti_roll_bar=False), 0),
    "full_car_7dof": (vehicles.full_car_7dof, 6),
    "full_car_7dof_no_bars": (lambda: vehicles.full_car_7dof(anti_roll_bars=False), 6),
}


@pytest.fixture(autouse=True)
def _close_figures():
    yield
    plt.close("all")


@pytest.fixture(params=sorted(RIDE_MODELS), scope="module")
def ride(request):
    build, crossings = RIDE_MODELS[request.param]
    return request.param, build().graph, crossings


@pytest.mark.parametrize("title", [False, True])
def test_drawn_from_their_positions_without_overlaps_or_bonds_through_labels(ride, title):
    name, g, most = ride
    assert all(e.pos is not None for e in g.elements.values()), name
    d = draw(g, causality=g.assign_causality(), title=g.title if title else None)
    assert d.layout.method == "given"
    assert overlapping_labels(d) == [], name
    assert d.layout.bonds_through_labels(g) == [], name
    assert len(crossing_bonds(d)) <= most, name
    width, height = d.fig.get_size_inches()
    assert width <= 9.6 and height <= 9.6 and d.fontsize >= 8.0, name


def test_hand_positions_are_drawn_to_scale(ride):
    """No element had to be pushed apart: the picture is the hand layout, uniformly scaled."""
    name, g, _ = ride
    d = draw(g)
    scales = set()
    for e in g.elements.values():
        (x, y), (px, py) = d.layout.positions[e.id], e.pos
        for drawn, given in ((x, px), (y, py)):
            if abs(given) > 1e-9:
                scales.add(round(drawn / given, 6))
            else:
                assert abs(drawn) < 1e-6, (name, e.id)
    assert len(scales) == 1, (name, scales)


def _pos(g, element_id):
    return g[element_id].pos


def _rotation(g) -> str:
    return "J1_pitch" if "J1_pitch" in g.elements else "J1_roll"


def test_full_car_is_a_plan_view():
    """Front on the right, rear on the left, left wheels up, right wheels down; the body's
    junctions in the middle, wheels outside them, roads at the top and bottom edges; each
    anti-roll bar between the two corners of its axle."""
    g = vehicles.full_car_7dof().graph
    xs = [p[0] for p in (e.pos for e in g.elements.values())]
    ys = [p[1] for p in (e.pos for e in g.elements.values())]
    for c in ("fl", "fr", "rl", "rr"):
        front, left = c[0] == "f", c[1] == "l"
        road, susp, wheel = _pos(g, f"road_{c}"), _pos(g, f"J0_susp_{c}"), _pos(g, f"wheel_{c}")
        assert road[1] == (max(ys) if left else min(ys)), c
        for body in ("J1_body", "J1_pitch", "J1_roll"):
            bx, by = _pos(g, body)
            assert (susp[0] > bx) == front, (c, body)
            assert (wheel[1] > by) == left and abs(wheel[1]) > abs(by), (c, body)
        assert (susp[1] > 0) == left
    for axle in ("f", "r"):
        bar = _pos(g, f"J0_arb{axle}")
        left, right = _pos(g, f"J0_susp_{axle}l"), _pos(g, f"J0_susp_{axle}r")
        assert right[1] < bar[1] < left[1]
        assert math.copysign(1.0, bar[0]) == math.copysign(1.0, left[0]) == (
            1.0 if axle == "f" else -1.0)
    assert min(xs) < _pos(g, "J0_susp_rl")[0] and max(xs) > _pos(g, "J0_susp_fl")[0]


@pytest.mark.parametrize("name", ["pitch_plane_4dof", "half_car_roll_4dof"])
def test_plane_models_stand_on_their_roads(name):
    """Roads at the bottom, body above the wheels, rotation above the bounce junction; rear
    (or left) corner on the left of the page, wheels outside."""
    g = getattr(vehicles, name)().graph
    first, second = ("r", "f") if name.startswith("pitch") else ("l", "r")
    ys = [e.pos[1] for e in g.elements.values()]
    for c in (first, second):
        assert _pos(g, f"road_{c}")[1] == min(ys)
        assert _pos(g, f"J0_susp_{c}")[1] < _pos(g, "J1_body")[1] < _pos(g, _rotation(g))[1]
    body = _pos(g, "J1_body")[0]
    assert _pos(g, f"J0_susp_{first}")[0] < body < _pos(g, f"J0_susp_{second}")[0]
    assert _pos(g, f"wheel_{first}")[0] < _pos(g, f"J0_susp_{first}")[0]
    assert _pos(g, f"wheel_{second}")[0] > _pos(g, f"J0_susp_{second}")[0]
