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
from bondgraph_teach.views.page_figure import Slider, page_explorer

CHROMIUM = "/usr/bin/chromium"
needs_browser = pytest.mark.skipif(not Path(CHROMIUM).exists() or shutil.which("node") is None,
                                   reason="headless Chromium is not installed")

AMD = "<script>window.define = function () {}; window.define.amd = {};</script>"


def _explorer():
    t = np.linspace(0.0, 2.0, 401)
    u = roads.bump(0.05, 2.0, 10.0, t0=0.2).velocity(t)
    return page_explorer(bgt.vehicles.quarter_car_2dof(),
                         [Slider("cs", 200.0, 6000.0), Slider("ms", 150.0, 600.0, "linear")],
                         frequency_outputs=["a_body"], time_outputs=["susp"], t=t, u=u,
                         time_scale=1000.0, time_label="mm")


@pytest.fixture(scope="module")
def page_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("page") / "explorer.html"
    path.write_text(f"<!doctype html><html><head>{AMD}</head><body>"
                    f"{_explorer()._repr_html_()}</body></html>")
    return path


@pytest.fixture(scope="module")
def browser():
    playwright = pytest.importorskip("playwright.sync_api")
    with playwright.sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=CHROMIUM)
        yield chromium
        chromium.close()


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
    assert page.is_hidden(".bgt-fallback") and page.is_visible(".bgt-live")
    sliders = page.query_selector_all("input[type=range]")
    assert len(sliders) == 2
    for slider in sliders:
        assert int(slider.get_attribute("max")) >= 24
        before = page.evaluate("document.querySelector('.bgt-page').bgtUpdates")
        canvas = page.eval_on_selector(".bgt-chart-t canvas", "c => c.toDataURL()")
        modes = page.inner_text(".bgt-modes")
        slider.fill("3")  # a far position: sets the value and fires the input event
        assert page.evaluate("document.querySelector('.bgt-page').bgtUpdates") == before + 1
        assert page.eval_on_selector(".bgt-chart-t canvas", "c => c.toDataURL()") != canvas
        assert page.inner_text(".bgt-modes") != modes
    readouts = page.eval_on_selector_all(".bgt-slider output", "os => os.map(o => o.value)")
    assert readouts[0].endswith("N\u00b7s/m") and readouts[1].endswith("kg"), readouts
    context.close()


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


@needs_browser
def test_without_scripts_the_default_picture_shows(browser, page_file):
    context, page, _, _ = _open(browser, page_file, scripts=False)
    assert page.is_visible(".bgt-fallback") and page.is_hidden(".bgt-live")
    size = page.eval_on_selector(".bgt-fallback", "i => [i.naturalWidth, i.width]")
    assert size[0] > 400 and size[1] <= size[0]  # never stretched beyond its pixels
    context.close()


def test_bad_sliders_and_outputs_are_named():
    model = bgt.vehicles.quarter_car_2dof()
    with pytest.raises(ParameterError, match="no parameter 'cz'"):
        page_explorer(model, [Slider("cz", 1.0, 2.0)])
    with pytest.raises(ParameterError, match="default 1000 is outside"):
        page_explorer(model, [Slider("cs", 2000.0, 6000.0)])
    with pytest.raises(ParameterError, match="at least 24 steps"):
        page_explorer(model, [Slider("cs", 200.0, 6000.0, steps=4)])
    with pytest.raises(ParameterError, match="no output 'a_seat'"):
        page_explorer(model, [], frequency_outputs=["a_seat"])
    with pytest.raises(ParameterError, match="need the samples"):
        page_explorer(model, [], time_outputs=["susp"])


def test_every_ride_chapter_has_a_page_explorer_with_defaults_in_the_middle():
    from bondgraph_teach.views.ride_page_figures import PAGE_EXPLORERS

    for name, build in PAGE_EXPLORERS.items():
        figure = build()
        model = getattr(bgt.vehicles, name)()
        assert len(figure.config["sliders"]) >= 3, name
        for s in figure.config["sliders"]:
            assert s["steps"] >= 25
            middle = np.sqrt(s["lo"] * s["hi"])
            assert abs(middle / model.defaults[s["name"]] - 1.0) < 1e-12, (name, s["name"])
        assert len(figure._repr_html_()) < 400_000, name  # pages stay light
