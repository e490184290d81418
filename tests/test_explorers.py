"""Explorers: the ride chapters' explorers are page-computed figures (the chapters' calls
show them), and the live Python explorers that remain render by blitting: one layout, the
changed artists drawn over a cached background, moves coalesced while one is pending."""

from __future__ import annotations

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from bondgraph_teach.views import ride_explorers as rx  # noqa: E402
from bondgraph_teach.views.page_figure import PageFigure  # noqa: E402
from bondgraph_teach.views.widgets import explore  # noqa: E402


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


@pytest.mark.parametrize("chapter", sorted(rx.EXPLORERS))
def test_the_chapters_calls_show_the_page_figure(chapter):
    figure = rx.show(rx.EXPLORERS[chapter]())
    assert isinstance(figure, PageFigure)
    html = figure._repr_html_()
    assert "bgt-fallback" in html and "BgtPageExplorer" in html and "<script>" in html


def _line_setup(t, ylim):
    """A setup function: one curve over ``t`` in axes of fixed ``ylim``."""
    def setup():
        fig, ax = plt.subplots(figsize=(7, 3.2), layout="constrained")
        (line,) = ax.plot(t, np.cos(t))
        ax.set(xlabel="t [s]", ylabel="x [m]", ylim=ylim)
        return fig, (ax, line)
    return setup


def _oscillator(title=True):
    t = np.linspace(0.0, 10.0, 500)
    setup = _line_setup(t, (-1.05, 1.05))

    def update(handles, zeta):
        ax, line = handles
        line.set_ydata(np.exp(-zeta * t) * np.cos(t))
        if title:
            ax.set_title(f"zeta = {zeta:.2f}")

    return setup, update


def test_a_live_move_blits_the_changed_artists_after_one_layout():
    setup, update = _oscillator()
    ex = explore(setup, update, {"zeta": (0.0, 1.0, 0.5)}, static=False)
    r = ex.renderer
    assert ex.fig.get_layout_engine() is None  # no layout, and no layout dry-run, per save
    frames = [ex.update_now(zeta=z) for z in (0.1, 0.2, 0.9)]
    assert r.full_draws == 1 and r.blits == 3
    assert len(set(frames)) == 3
    # the blitted picture is the picture a full draw makes
    for artist in r.animated:
        artist.set_animated(False)
    ex.fig.canvas.draw()
    full = np.asarray(ex.fig.canvas.buffer_rgba())[..., :3]
    import io

    from PIL import Image

    blitted = np.asarray(Image.open(io.BytesIO(frames[-1])).convert("RGB"))
    assert blitted.shape == full.shape
    assert np.mean(np.any(blitted != full, axis=-1)) < 0.002


def test_a_move_that_changes_the_limits_redraws_the_whole_figure():
    t = np.linspace(0.0, 1.0, 50)

    def setup():
        fig, ax = plt.subplots()
        (line,) = ax.plot(t, t)
        return fig, (ax, line)

    def update(handles, top):
        ax, line = handles
        line.set_ydata(top * t)
        ax.set_ylim(0, top)

    ex = explore(setup, update, {"top": (1.0, 5.0, 2.0)}, static=False)
    before = ex.renderer.full_draws
    ex.update_now(top=4.0)
    assert ex.renderer.full_draws == before + 1


def test_figures_show_at_least_900_px_wide_drawn_at_twice_that():
    setup, update = _oscillator()
    ex = explore(setup, update, {"zeta": (0.0, 1.0, 0.5)}, static=False)
    assert ex.renderer.width_px >= 900
    assert ex.image.layout.width == f"{ex.renderer.width_px}px"
    import io

    from PIL import Image

    assert Image.open(io.BytesIO(ex.image.value)).size[0] == 2 * ex.renderer.width_px


def test_moves_while_one_is_pending_are_one_render_and_the_busy_sign_shows():
    import asyncio

    setup, update = _oscillator()
    ex = explore(setup, update, {"zeta": (0.0, 1.0, 0.5)}, static=False)
    signs = []

    async def drag():
        for z in np.linspace(0.1, 0.9, 10):
            ex.sliders["zeta"].value = float(z)  # ten input events in one burst
            signs.append(ex.busy.value)
        await asyncio.sleep(0.2)

    before = ex.updates
    asyncio.run(drag())
    assert ex.updates == before + 1 and ex.values["zeta"] == pytest.approx(0.9)
    assert all("updating" in s for s in signs) and ex.busy.value == ""
    assert ex.sliders["zeta"].continuous_update


# -- static frames: seven values per slider, one slider at a time from three sliders on ----------

CHROMIUM = "/usr/bin/chromium"


def _three_sliders():
    t = np.linspace(0.0, 10.0, 300)
    setup = _line_setup(t, (-3, 3))

    def update(handles, a, b, c):
        ax, line = handles
        line.set_ydata(a * np.exp(-b * t) * np.cos(c * t))
        ax.set_title(f"a = {a:.2f}, b = {b:.2f}, c = {c:.2f}")

    params = {"a": (0.5, 2.5, 1.5), "b": (0.0, 0.4, 0.2), "c": (1.0, 3.0, 2.0)}
    return explore(setup, update, params, static=True, title="three sliders")


def test_two_sliders_give_the_seven_by_seven_frames_defaults_in_the_middle():
    setup, update = _oscillator()

    def update2(handles, zeta, omega):
        update(handles, zeta * omega)

    ex = explore(setup, update2, {"zeta": (0.0, 1.0, 0.5), "omega": (1.0, 3.0, 2.0)},
                 static=True)
    assert [len(v) for v in ex.grid] == [7, 7] and len(ex.frames) == 49
    assert ex.grid[0][3] == 0.5 and ex.grid[1][3] == 2.0
    assert [s.index for s in ex.sliders.values()] == [3, 3]


def test_three_sliders_render_one_slider_at_a_time():
    ex = _three_sliders()
    assert [len(v) for v in ex.grid] == [7, 7, 7] and len(ex.frames) == 1 + 3 * 6
    assert [v[3] for v in ex.grid] == [1.5, 0.2, 2.0]  # the defaults in the middle
    assert len(set(ex.frames)) == 19  # every frame a different picture
    widget = ex.widget
    assert widget.frames[1][3] is None and widget.frames[1][0] == ex.frames[7]
    assert all(png[:4] == b"\x89PNG" and len(png) < 60_000 for png in ex.frames)
    import io

    from PIL import Image

    picture = Image.open(io.BytesIO(ex.frames[0]))
    assert picture.mode == "P"  # a palette PNG
    assert picture.size[0] == round(1.5 * ex.renderer.width_px)  # 1.5x the CSS width
    html = widget._repr_html_()
    assert html.count("data:image/png;base64,") == 1 + 18  # the default picture, the frames


def _open(browser, path, scripts=True):
    context = browser.new_context(java_script_enabled=scripts,
                                  viewport={"width": 1280, "height": 900})
    page = context.new_page()
    errors, requests = [], []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.route("http*://**", lambda route: (requests.append(route.request.url), route.abort()))
    page.goto(path.as_uri())
    page.wait_for_timeout(200)
    return context, page, errors, requests


@pytest.fixture(scope="module")
def three_slider_html():
    return _three_sliders().widget._repr_html_()


def test_one_at_a_time_moves_every_slider_and_resets_the_others_offline(
        browser, three_slider_html, tmp_path):
    path = tmp_path / "frames.html"
    amd = "<script>window.define = function () {}; window.define.amd = {};</script>"
    path.write_text(f"<!doctype html><html><head>{amd}</head><body>{three_slider_html}"
                    "</body></html>")
    context, page, errors, requests = _open(browser, path)
    assert not errors and not requests
    sliders = page.query_selector_all(".bgt-frames input[type=range]")
    assert len(sliders) == 3
    assert [s.get_attribute("max") for s in sliders] == ["6", "6", "6"]
    assert [s.evaluate("s => s.value") for s in sliders] == ["3", "3", "3"]
    assert "one slider moves at a time" in page.inner_text(".bgt-frames-note")
    default = page.eval_on_selector("img.bgt-frame", "i => i.src")
    seen = {default}
    for i, slider in enumerate(sliders):
        for position in ("0", "6"):
            slider.fill(position)
            src = page.eval_on_selector("img.bgt-frame", "i => i.src")
            assert src not in seen, f"slider {i} at {position}: the picture did not change"
            seen.add(src)
            values = [s.evaluate("s => s.value") for s in sliders]
            assert values == ["3"] * i + [position] + ["3"] * (2 - i), values
            readouts = page.eval_on_selector_all(".bgt-frames output",
                                                 "os => os.map(o => o.value)")
            assert readouts[(i + 1) % 3] in ("1.5", "0.2", "2")  # the others at defaults
        slider.fill("3")
        assert page.eval_on_selector("img.bgt-frame", "i => i.src") == default
    assert page.evaluate("document.querySelector('.bgt-frames').bgtMoves") == 9
    assert page.eval_on_selector("img.bgt-frame", "i => i.naturalWidth") >= 1350
    context.close()


def test_one_at_a_time_without_scripts_or_untrusted_shows_the_default_picture(
        browser, three_slider_html, tmp_path):
    sanitized = three_slider_html.split("<script>")[0]  # JupyterLab drops the script
    for name, body, scripts in (("noscript", three_slider_html, False),
                                ("untrusted", sanitized, True)):
        path = tmp_path / f"{name}.html"
        path.write_text(f"<!doctype html><html><body>{body}</body></html>")
        context, page, _, _ = _open(browser, path, scripts=scripts)
        assert page.is_visible("img.bgt-frame")
        assert page.eval_on_selector("img.bgt-frame", "i => i.naturalWidth") > 400
        assert not page.query_selector_all("input[type=range]")
        assert "c = 2.00" not in page.inner_text("body")  # no stray text, only the picture
        context.close()


def test_the_state_equations_explorer_is_page_computed_from_the_middle(browser, tmp_path):
    import bondgraph_teach as bgt
    from bondgraph_teach.views.part1_page_figures import state_equations_page

    figure = state_equations_page()
    defaults = figure.config["defaults"]
    for s in figure.config["sliders"]:
        assert s["steps"] >= 25 and s["scale"] == "log"
        assert abs(np.sqrt(s["lo"] * s["hi"]) / defaults[s["name"]] - 1) < 1e-12
    path = tmp_path / "state-equations.html"
    path.write_text(f"<!doctype html><html><head><meta charset='utf-8'></head><body>"
                    f"{figure._repr_html_()}</body></html>")
    context, page, errors, requests = _open(browser, path)
    assert not errors and not requests
    lm = bgt.vehicles.quarter_car_2dof().linear()
    table = page.inner_text(".bgt-modes")
    for f, zeta in zip(lm.natural_frequencies(), lm.damping_ratios(), strict=True):
        assert f"{f:.2f} Hz" in table and f"{zeta:.3f}" in table
    for slider in page.query_selector_all("input[type=range]"):
        canvas = page.eval_on_selector(".bgt-charts canvas", "c => c.toDataURL()")
        slider.fill("5")
        assert page.eval_on_selector(".bgt-charts canvas", "c => c.toDataURL()") != canvas
        assert page.inner_text(".bgt-modes") != table
    context.close()


def test_a_changed_legend_text_shows_in_the_next_frame():
    # a legend's texts have no stale callback: the renderer must still see them change
    def setup():
        fig, ax = plt.subplots(figsize=(7, 3.2), layout="constrained")
        ax.plot([0, 1], [0, 1], label="start")
        return fig, ax.legend(loc="upper left")

    def update(legend, n):
        legend.get_texts()[0].set_text(f"n = {n:.0f} " + "W" * int(n))

    ex = explore(setup, update, {"n": (0.0, 10.0, 5.0)}, static=False)
    first = ex.update_now(n=5.0)
    assert ex.update_now(n=10.0) != first
    assert ex.update_now(n=5.0) == first  # back to the same picture


def test_the_banded_png_is_the_canvas_pixel_for_pixel_and_re_encodes_only_changed_bands():
    import io
    import zlib

    from PIL import Image

    from bondgraph_teach.views.frames import BandedPNG, _adler32_combine

    rng = np.random.default_rng(3)
    for _ in range(20):  # the checksum of the bands is the checksum of the whole
        a, b = rng.integers(0, 256, rng.integers(0, 900)), rng.integers(0, 256, 70_000)
        a, b = bytes(a.astype(np.uint8)), bytes(b.astype(np.uint8))
        assert _adler32_combine(zlib.adler32(a), zlib.adler32(b), len(b)) == zlib.adler32(a + b)
    setup, update = _oscillator()
    ex = explore(setup, update, {"zeta": (0.0, 1.0, 0.5)}, static=False)
    encoder = ex.renderer.encoder
    height = ex.fig.canvas.get_width_height()[1]
    bands = -(-height // encoder.rows)
    for zeta in (0.1, 0.2, 0.9, 0.9):
        before = encoder.encoded_bands
        png = ex.update_now(zeta=zeta)
        decoded = np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))
        assert np.array_equal(decoded, np.asarray(ex.fig.canvas.buffer_rgba())[..., :3])
        changed = encoder.encoded_bands - before
        assert changed < bands  # the rows above and below the axes are kept
    assert changed == 0  # the same picture again: nothing re-encoded
    # a picture of random pixels (nothing repeats): every band new, still exact
    noise = rng.integers(0, 256, (70, 33, 4)).astype(np.uint8)
    fresh = BandedPNG(rows=16)
    assert np.array_equal(np.asarray(Image.open(io.BytesIO(fresh.encode(noise)))),
                          noise[..., :3])
    assert fresh.encoded_bands == 5


@pytest.mark.parametrize("crosses", [True, False], ids=["line crosses legend", "clear of it"])
def test_a_blitted_frame_keeps_the_legend_over_the_curves(crosses):
    """After a blit the legend looks as in a full draw of the same state: a legend a curve
    crosses is drawn over the curve again (a curve drawn over its legend once showed
    through); a legend no curve reaches is left in place. Inside the legend's frame the
    pixels are the full draw's; its anti-aliased edge, drawn twice, may differ by a shade."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg

    from bondgraph_teach.views.explorers import BlitRenderer

    x = np.linspace(0.0, 1.0, 200)
    fig, ax = plt.subplots(figsize=(4, 3), layout="constrained")
    (line,) = ax.plot(x, 0 * x, lw=3, label="a curve")
    ax.set(ylim=(-1, 1))
    legend = ax.legend(loc="upper left", framealpha=1)
    renderer = BlitRenderer(fig, scale=1.0)
    line.set_ydata(0.1 * x)
    renderer.render()
    line.set_ydata(0.9 - 0 * x if crosses else -0.5 + 0 * x)  # through the legend, or not
    renderer.render()
    assert renderer.blits >= 1
    assert (legend in renderer._covering_legends()) == crosses
    blitted = np.asarray(fig.canvas.buffer_rgba()).astype(int)
    for artist in renderer.animated:  # a full draw leaves animated artists out
        artist.set_animated(False)
    FigureCanvasAgg(fig).draw()
    full = np.asarray(fig.canvas.buffer_rgba()).astype(int)
    box, height = legend.get_window_extent(), full.shape[0]
    rows = slice(int(height - box.y1) + 4, int(height - box.y0) - 4)
    columns = slice(int(box.x0) + 4, int(box.x1) - 4)
    assert np.array_equal(blitted[rows, columns], full[rows, columns])
    assert np.abs(blitted - full).max() <= 96 and np.mean(blitted != full) < 0.002
    plt.close(fig)
