"""The ride chapters' slider figures (bondgraph_teach.views.ride_explorers): every explorer
built live and static, every slider moved, the figure changes; numbers against hand formulas."""

from __future__ import annotations

import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from bondgraph_teach.views import ride_explorers as rx  # noqa: E402
from bondgraph_teach.views.widgets import STATIC_ENV, Explorer, as_params  # noqa: E402


def moved_value(p):
    """A slider value other than the default: the far end of the range, or another option."""
    if p.kind == "choice":
        return next(o for o in p.options if o != p.default)
    return p.max if p.max - p.default >= p.default - p.min else p.min


def errors_of(explorer: Explorer) -> list:
    return [o for o in explorer.message.outputs if o.get("text", "").strip()]


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


@pytest.mark.parametrize("chapter", sorted(rx.EXPLORERS))
def test_live_explorer_redraws_for_every_slider(chapter, monkeypatch):
    monkeypatch.setenv(STATIC_ENV, "0")
    spec = rx.EXPLORERS[chapter]()
    explorer = rx.show(spec)
    assert not explorer.static and explorer.image is not None
    assert set(explorer.sliders) == set(spec.params)
    for p in as_params(spec.params):
        before = explorer.image.value
        readout = explorer.handles["readout"].get_text()
        explorer.sliders[p.name].value = moved_value(p)  # what a reader's move does
        assert errors_of(explorer) == [], errors_of(explorer)
        assert explorer.values[p.name] == moved_value(p)
        assert explorer.image.value != before, f"{chapter}: moving {p.name} changed nothing"
        assert explorer.handles["readout"].get_text() != readout
    assert explorer.updates == 1 + len(spec.params)


@pytest.mark.parametrize("chapter", sorted(rx.EXPLORERS))
def test_static_explorer_renders_distinct_frames_behind_linked_sliders(chapter, monkeypatch):
    monkeypatch.setenv(STATIC_ENV, "1")
    spec = rx.EXPLORERS[chapter]()
    explorer = rx.show(spec, grid=2)
    counts = [len(values) for values in explorer.grid]
    assert explorer.static and len(explorer.frames) == math.prod(counts)
    assert len(explorer.links) == sum(math.prod(counts[:i]) for i in range(len(counts)))
    stride = 1
    for level in reversed(range(len(counts))):  # neighbours along each slider differ
        assert explorer.frames[0] != explorer.frames[stride], f"{chapter}: slider {level}"
        stride *= counts[level]
    assert explorer.values == spec.defaults()  # left at the defaults after rendering


def test_quarter_car_readout_is_the_hand_natural_frequency_and_damping_ratio():
    spec = rx.quarter_car_1dof_explorer()
    fig, handles = spec.setup()
    m, k, c = 300.0, 32000.0, 1000.0
    spec.update(handles, m=m, k=k, c=c)
    fn = math.sqrt(k / m) / (2 * math.pi)
    zeta = c / (2 * math.sqrt(k * m))
    assert handles["readout"].get_text().startswith(f"f_n = {fn:.2f} Hz, zeta = {zeta:.2f}")
    assert handles["fn"].get_xdata()[0] == pytest.approx(fn, rel=1e-9)
    # |z_b/z_r| at the lowest frequency of the plot: 1DOF base excitation by hand
    w = 2 * math.pi * rx.FREQS[0]
    hand = abs((k + 1j * w * c) / (k - m * w ** 2 + 1j * w * c))
    assert handles["tr"].get_ydata()[0] == pytest.approx(hand, rel=1e-9)


def test_pitch_plane_readout_is_the_wheelbase_delay():
    spec = rx.pitch_plane_explorer()
    fig, handles = spec.setup()
    model = rx.ride_model("pitch_plane_4dof")
    speed = 25.0
    spec.update(handles, speed=speed, ksf=20000.0, ksr=26000.0)
    tau = (model.defaults["a"] + model.defaults["b"]) / speed
    assert handles["readout"].get_text().startswith(f"delay {1000 * tau:.0f} ms")


def test_random_road_bars_are_relative_to_the_default_setting():
    spec = rx.random_road_explorer()
    fig, handles = spec.setup()
    spec.update(handles, **spec.defaults())
    assert [bar.get_height() for bar in handles["bars"]] == pytest.approx([1.0] * 3, rel=1e-9)
    spec.update(handles, **{**spec.defaults(), "road_class": "D"})
    # ISO 8608: one class up doubles the roughness amplitude (4x the PSD) at every frequency
    assert [bar.get_height() for bar in handles["bars"]] == pytest.approx([2.0] * 3, rel=1e-9)


def test_ride_model_returns_copies_a_caller_may_change():
    first = rx.ride_model("quarter_car_2dof")
    first.defaults["ms"] = 1.0
    first.info["body"] = "changed"
    first.graph.add("R", "c_extra", id="extra")
    first.graph.connect("J1_susp", "extra")
    second = rx.ride_model("quarter_car_2dof")
    assert second.defaults["ms"] == 300.0 and second.info["body"] == "body"
    assert "extra" not in second.graph.elements
    assert "c_extra" not in {s.name for s in second.equations().parameters}
    assert "c_extra" in {s.name for s in first.equations().parameters}


def test_spec_sample_values_stay_in_range():
    spec = rx.random_road_explorer()
    params = {p.name: p for p in as_params(spec.params)}
    for values in spec.sample_values(5, seed=3):
        assert values["road_class"] in params["road_class"].options
        for name in ("speed", "cs"):
            assert params[name].min <= values[name] <= params[name].max


def test_chapter_helpers_draw_from_the_model():
    model = rx.ride_model("quarter_car_2dof")
    fig = rx.mode_shape_figure(model)
    titles = [ax.get_title() for ax in fig.axes if ax.get_title()]
    modes = [m for m in model.linear().modes() if m.frequency_hz > 0]
    assert len(titles) == len(modes)
    assert all(f"{m.frequency_hz:.2f} Hz" in t for m, t in zip(modes, titles, strict=True))
    fig, causality = rx.model_figure(rx.ride_model("quarter_car_1dof"))
    assert len(fig.axes) == 2 and causality.strokes
    pose = rx.mode_displacements(model, modes[0])
    assert max(abs(v) for v in pose["all"].values()) == pytest.approx(1.0)
    assert np.isfinite(pose["z"]) and set(pose["wheels"]) == {""}
