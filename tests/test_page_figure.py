"""A page-computed explorer in headless Chromium, offline: the live figure replaces the
default picture, every slider move redraws it, require.js on the page does not break the
inlined libraries, and without scripts the reader still sees the default picture."""

from __future__ import annotations

import shutil
from pathlib import Path

import numpy as np
import pytest

import bondgraph_teach as bgt
from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.inputs import roads
from bondgraph_teach.views.page_figure import Slider, page_explorer, panel

CHROMIUM = "/usr/bin/chromium"
needs_browser = pytest.mark.skipif(not Path(CHROMIUM).exists() or shutil.which("node") is None,
                                   reason="headless Chromium is not installed")

AMD = "<script>window.define = function () {}; window.define.amd = {};</script>"


def _explorer():
    t = np.linspace(0.0, 2.0, 401)
    u = roads.bump(0.05, 2.0, 10.0, t0=0.2).velocity(t)
    return page_explorer(bgt.vehicles.quarter_car_2dof(),
                         [Slider("cs", 200.0, 6000.0), Slider("ms", 150.0, 600.0, "linear")],
                         [panel("frequency", ["a_body"], ["body"], "|H|", "f",
                                freqs=np.logspace(-1, 1.5, 100)),
                          panel("time", ["susp"], ["travel"], "mm", "t", scale=1000.0)],
                         t=t, u=u)


@pytest.fixture(scope="module")
def page_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("page") / "explorer.html"
    path.write_text(f"<!doctype html><html><head>{AMD}</head><body>"
                    f"{_explorer()._repr_html_()}</body></html>")
    return path


def _open(browser, path, scripts=True):
    context = browser.new_context(java_script_enabled=scripts,
                                  viewport={"width": 1280, "height": 900})
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    requests: list[str] = []
    page.route("http*://**", lambda route: (requests.append(route.request.url), route.abort()))
    page.goto(path.as_uri())
    page.wait_for_timeout(300)
    return context, page, errors, requests


@needs_browser
def test_every_slider_move_redraws_the_figure_offline(browser, page_file):
    context, page, errors, requests = _open(browser, page_file)
    assert not errors and not requests
    assert page.is_hidden(".bgt-fallback") and page.is_visible(".bgt-page-live")
    sliders = page.query_selector_all("input[type=range]")
    assert len(sliders) == 2
    for slider in sliders:
        assert int(slider.get_attribute("max")) >= 24
        before = page.evaluate("document.querySelector('.bgt-page').bgtUpdates")
        canvas = page.eval_on_selector(".bgt-chart-time canvas", "c => c.toDataURL()")
        modes = page.inner_text(".bgt-modes")
        slider.fill("3")  # a far position: sets the value and fires the input event
        assert page.evaluate("document.querySelector('.bgt-page').bgtUpdates") == before + 1
        assert page.eval_on_selector(".bgt-chart-time canvas", "c => c.toDataURL()") != canvas
        assert page.inner_text(".bgt-modes") != modes
    readouts = page.eval_on_selector_all(".bgt-slider output", "os => os.map(o => o.value)")
    assert readouts[0].endswith("N\u00b7s/m") and readouts[1].endswith("kg"), readouts
    context.close()


LINE_POINTS = """() => {
  const xs = Array.from({length: 801}, (_, i) => i * 0.5);
  const ys = xs.map((x) => x < 40 ? 0 : 60 * Math.exp(-(x - 40) / 90) * Math.sin((x - 40) / 7));
  ys[500] = null;  // a gap: the line stops and starts again
  const u = {data: [xs, ys], series: [{}, {scale: "y"}],
             valToPos: (v, scale, canvas) => scale === "x" ? 10 + v : 150 - v};
  const kept = [], moveTo = Path2D.prototype.moveTo, lineTo = Path2D.prototype.lineTo;
  Path2D.prototype.moveTo = function (x, y) { kept.push([x, y, 1]); moveTo.call(this, x, y); };
  Path2D.prototype.lineTo = function (x, y) { kept.push([x, y, 0]); lineTo.call(this, x, y); };
  try { BgtVisibleLine(u, 1, 0, xs.length - 1); }
  finally { Path2D.prototype.moveTo = moveTo; Path2D.prototype.lineTo = lineTo; }
  return [kept, xs.map((x, i) => ys[i] === null ? null
                                                 : [Math.round(10 + x), Math.round(150 - ys[i])])];
}"""


@needs_browser
def test_a_line_leaves_out_only_points_within_a_third_of_a_pixel_of_it(browser, page_file):
    context, page, _, _ = _open(browser, page_file)
    kept, pixels = page.evaluate(LINE_POINTS)
    context.close()
    runs: list[list[tuple[float, float]]] = []
    for x, y, starts in kept:
        if starts:
            runs.append([])
        runs[-1].append((x, y))
    assert len(runs) == 2  # the gap splits the line
    drawn = [p for p in pixels if p is not None]
    assert len(kept) < 0.5 * len(drawn), (len(kept), len(drawn))
    assert tuple(drawn[0]) == runs[0][0] and tuple(drawn[-1]) == runs[1][-1]

    def distance(x: float, y: float) -> float:
        """Vertical distance from (x, y) to the nearest kept segment over x."""
        best = np.inf
        for run in runs:
            for (x0, y0), (x1, y1) in zip(run, run[1:], strict=False):
                if x0 == x1 == x:
                    best = min(best, 0.0 if min(y0, y1) <= y <= max(y0, y1)
                               else min(abs(y - y0), abs(y - y1)))
                elif x0 <= x <= x1 and x0 < x1:
                    best = min(best, abs(y - (y0 + (y1 - y0) * (x - x0) / (x1 - x0))))
        return best

    worst = max(distance(x, y) for x, y in drawn)
    assert worst <= 0.35 + 1e-9, worst


@needs_browser
def test_the_readout_and_the_modes_table_match_the_package(browser, page_file):
    context, page, _, _ = _open(browser, page_file)
    table = page.inner_text(".bgt-modes")
    model = bgt.vehicles.quarter_car_2dof()
    for f, zeta in zip(model.linear().natural_frequencies(), model.linear().damping_ratios(),
                       strict=True):
        assert f"{f:.2f} Hz" in table and f"{zeta:.3f}" in table
    readouts = page.eval_on_selector_all(".bgt-slider output", "os => os.map(o => o.value)")
    assert readouts == ["1 kN\u00b7s/m", "300 kg"]
    context.close()


def _lqr_page():
    from bondgraph_teach.views.control_page_figures import lqr_page

    return lqr_page()


@needs_browser
@pytest.mark.parametrize("figure", [_explorer, _lqr_page], ids=["quarter car", "LQR"])
def test_an_untrusted_notebook_shows_only_the_default_picture(browser, tmp_path, figure):
    # JupyterLab's sanitizer removes scripts and the `hidden` attribute: nothing of the live
    # part may show then
    html = figure()._repr_html_()
    body = html.split("<script>")[0].replace(" hidden", "")
    path = tmp_path / "untrusted.html"
    path.write_text(f"<!doctype html><html><body>{body}</body></html>")
    context, page, _, _ = _open(browser, path)
    assert page.is_visible(".bgt-fallback")
    assert page.eval_on_selector(".bgt-fallback", "i => i.naturalWidth") > 400
    assert page.inner_text(".bgt-page-live").strip() == ""
    assert not page.query_selector_all("input[type=range]")
    context.close()


@needs_browser
def test_without_scripts_the_default_picture_shows(browser, page_file):
    context, page, _, _ = _open(browser, page_file, scripts=False)
    assert page.is_visible(".bgt-fallback") and page.is_hidden(".bgt-page-live")
    size = page.eval_on_selector(".bgt-fallback", "i => [i.naturalWidth, i.width]")
    assert size[0] > 400 and size[1] <= size[0]  # never stretched beyond its pixels
    context.close()


def test_bad_sliders_and_outputs_are_named():
    model = bgt.vehicles.quarter_car_2dof()
    with pytest.raises(ParameterError, match="no parameter 'cz'"):
        page_explorer(model, [Slider("cz", 1.0, 2.0)], [])
    with pytest.raises(ParameterError, match="default 1000 is outside"):
        page_explorer(model, [Slider("cs", 2000.0, 6000.0)], [])
    with pytest.raises(ParameterError, match="at least 24 steps"):
        page_explorer(model, [Slider("cs", 200.0, 6000.0, steps=4)], [])
    with pytest.raises(ParameterError, match="no output 'a_seat'"):
        page_explorer(model, [], [panel("frequency", ["a_seat"], ["seat"], "", "",
                                        freqs=[1.0])])
    with pytest.raises(ParameterError, match="need the samples"):
        page_explorer(model, [], [panel("time", ["susp"], ["travel"], "", "")])


def test_every_ride_chapter_has_a_page_explorer_starting_in_the_middle():
    from bondgraph_teach.views.ride_page_figures import PAGE_EXPLORERS

    for name, build in PAGE_EXPLORERS.items():
        figure = build()
        start = {**figure.config["defaults"], **figure.config["referenceScenario"],
                 **figure.config["start"]}
        assert len(figure.config["sliders"]) >= 3, name
        for s in figure.config["sliders"]:
            if "options" in s:
                assert s["options"].index(start[s["name"]]) == len(s["options"]) // 2
                continue
            assert s["steps"] >= 25
            middle = np.sqrt(s["lo"] * s["hi"]) if s["scale"] == "log" else (s["lo"] + s["hi"]) / 2
            assert abs(middle / start[s["name"]] - 1.0) < 1e-12, (name, s["name"])
        assert len(figure._repr_html_()) < 600_000, name  # pages stay light


CHAPTER_TRIES = {  # what the chapters' text asks the reader to try: (parameter, value)
    "quarter_car_1dof": [("m", 600.0), ("c", 200.0), ("k", 32000.0)],
    "quarter_car_2dof": [("cs", 300.0), ("cs", 4000.0), ("mu", 120.0)],
    "half_car_roll_4dof": [("karb", 0.0), ("karb", 40000.0)],
    "full_car_7dof": [("speed", 5.0), ("karbf", 0.0), ("karbr", 40000.0)],
    "random_road": [("road_class", "A"), ("road_class", "E"), ("speed", 40.0)],
}


def test_the_ranges_cover_what_the_chapters_ask_the_reader_to_try():
    from bondgraph_teach.views.ride_page_figures import PAGE_EXPLORERS

    for name, tries in CHAPTER_TRIES.items():
        sliders = {s["name"]: s for s in PAGE_EXPLORERS[name]().config["sliders"]}
        for parameter, value in tries:
            s = sliders[parameter]
            if "options" in s:
                assert value in s["options"]
            else:
                assert s["lo"] <= value <= s["hi"], (name, parameter, value)


def _compare(page_result, python_result):
    for curves, expected in zip(page_result["panels"], python_result["panels"], strict=True):
        if expected is None:
            continue
        for got, want in zip(curves, expected, strict=True):
            got = np.array(got, float)
            assert np.abs(got - want).max() <= 1e-8 * np.abs(want).max(), "curve"
    if python_result["rms"] is not None:
        np.testing.assert_allclose(page_result["rms"], python_result["rms"], rtol=1e-9)


@needs_browser
@pytest.mark.parametrize("name", ["quarter_car_1dof", "quarter_car_2dof", "pitch_plane_4dof",
                                  "half_car_roll_4dof", "full_car_7dof", "random_road",
                                  "skyhook", "lqr"])
def test_each_chapter_figure_moves_and_computes_what_the_package_computes(browser, name,
                                                                         tmp_path):
    from bondgraph_teach.vehicles.control import hooked_quarter_car
    from bondgraph_teach.views.control_page_figures import lqr_page, lqr_weights_car, skyhook_page
    from bondgraph_teach.views.page_figure import _numeric_model
    from bondgraph_teach.views.ride_figures import evaluate
    from bondgraph_teach.views.ride_page_figures import PAGE_EXPLORERS

    figure = {"skyhook": skyhook_page, "lqr": lqr_page}.get(name, PAGE_EXPLORERS.get(name))()
    path = tmp_path / "page.html"
    path.write_text(f"<!doctype html><html><head><meta charset='utf-8'>{AMD}</head><body>"
                    f"{figure._repr_html_()}</body></html>")
    context, page, errors, requests = _open(browser, path)
    assert not errors and not requests
    model = (bgt.vehicles.quarter_car_2dof() if name == "random_road"
             else hooked_quarter_car() if name == "skyhook"
             else lqr_weights_car(lqr_on=0.0) if name == "lqr" else getattr(bgt.vehicles, name)())
    sliders = page.query_selector_all("input[type=range]")
    assert len(sliders) == len(figure.config["sliders"])
    for slider in sliders:
        before = page.evaluate("document.querySelector('.bgt-page').bgtUpdates")
        pictures = page.eval_on_selector_all(".bgt-charts canvas, .bgt-rms-table",
                                             "cs => cs.map(c => c.toDataURL ? c.toDataURL()"
                                             " : c.innerHTML)")
        slider.fill("1")
        assert page.evaluate("document.querySelector('.bgt-page').bgtUpdates") == before + 1
        after = page.eval_on_selector_all(".bgt-charts canvas, .bgt-rms-table",
                                          "cs => cs.map(c => c.toDataURL ? c.toDataURL()"
                                          " : c.innerHTML)")
        assert after != pictures, slider.get_attribute("data-parameter")
    state = page.evaluate("(() => { const el = document.querySelector('.bgt-page');"
                          " return el.bgtLastResult; })()")
    values = {}
    for s in figure.config["sliders"]:
        values[s["name"]] = (s["options"][1] if "options" in s else
                             s["lo"] * (s["hi"] / s["lo"]) ** (1 / s["steps"])
                             if s["scale"] == "log" else s["lo"] + (s["hi"] - s["lo"]) / s["steps"])
    scenario = {k: values.pop(k) for k in ("speed", "road_class") if k in values}
    params = {**figure.config["defaults"], **figure.config["start"], **values}
    if name == "lqr":  # the package designs with python-control, the page by itself
        lm = model.linear(**params)
        np.testing.assert_allclose(state["gain"], model.gain(**params).ravel(), rtol=1e-9)
        assert state["riccati"]["residual"] < 1e-13
        modes = page.inner_text(".bgt-modes")
        for f, zeta in zip(lm.natural_frequencies(), lm.damping_ratios(), strict=True):
            assert f"{f:.2f} Hz" in modes and f"{zeta:.3f}" in modes, modes
        assert "LQR gain" in page.inner_text(".bgt-readout")
    else:
        lm = _numeric_model(model.equations(), figure.config["integrals"], params)
    _compare(state, evaluate(figure.config, lm, model, params,
                             {**figure.config["referenceScenario"], **scenario}))
    context.close()


@needs_browser
def test_an_overdamped_setting_reports_its_natural_frequency_and_damping_ratio(browser,
                                                                               tmp_path):
    from bondgraph_teach.views.ride_page_figures import quarter_car_1dof_page

    path = tmp_path / "page.html"
    path.write_text(f"<!doctype html><html><body>{quarter_car_1dof_page()._repr_html_()}"
                    "</body></html>")
    context, page, _, _ = _open(browser, path)
    page.fill("input[data-parameter=c]", "60")  # the largest damper, 6 kN s/m
    table = page.inner_text(".bgt-modes")
    m, k, c = 300.0, 16000.0, 6000.0
    f_n, zeta = np.sqrt(k / m) / (2 * np.pi), c / (2 * np.sqrt(k * m))
    assert zeta > 1 and "overdamped" in table, table
    assert f"{f_n:.2f} Hz" in table and f"{zeta:.3f}" in table, table
    context.close()
