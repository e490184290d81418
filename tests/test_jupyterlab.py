"""The chapters in JupyterLab as a student sees them (acceptance test of issue 13).

A private JupyterLab server (free port, token, every cell rendered: `windowingMode` none, no
network needed) serves copies of four chapters. Each is opened in headless Chromium and run
(Run All); then the page must show no raw MyST directive text, no glue role, no "model not
found", no error output, and every solution closed. The notebook is saved, reopened with no
kernel running and must show its figures (widget state saved: binder/overrides.json).
Screenshots go to `_build/jupyterlab/`.

It takes minutes and starts a server and a browser, so it runs only when asked:
`make jupyterlab` (part of `make test`) sets BONDGRAPH_TEACH_JUPYTERLAB=1.
"""

from __future__ import annotations

import os
import re
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import jupyterlab_session as lab  # noqa: E402

SHOTS = ROOT / "_build" / "jupyterlab"
CHAPTERS = ["causality", "quarter-car-2dof", "full-car", "handling"]
RAW_MYST = re.compile(r"[`:]{3,}\s*\{|^:(class|label|name):|\{glue(:\w+)?\}"
                      r"|\{(ref|eq|numref|term|cite)\}`", re.M)

if os.environ.get("BONDGRAPH_TEACH_JUPYTERLAB") != "1":
    pytest.skip("JupyterLab test: run it with `make jupyterlab` (BONDGRAPH_TEACH_JUPYTERLAB=1)",
                allow_module_level=True)
if not Path(lab.CHROMIUM).exists():
    pytest.skip(f"no Chromium at {lab.CHROMIUM}", allow_module_level=True)
sync_api = pytest.importorskip("playwright.sync_api", reason="playwright is not installed")
pytest.importorskip("jupyterlab_myst", reason="jupyterlab-myst is not installed")


@pytest.fixture(scope="module")
def served() -> Iterator[tuple[str, Path]]:
    SHOTS.mkdir(parents=True, exist_ok=True)
    names = CHAPTERS + [n for n in PAGE_FIGURES if n not in CHAPTERS]
    with lab.jupyterlab([ROOT / "book" / f"{name}.ipynb" for name in names]) as session:
        yield session


@pytest.fixture(scope="module")
def server(served) -> str:
    return served[0]


@pytest.fixture(scope="module")
def page(server: str) -> Iterator[object]:
    with sync_api.sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=lab.CHROMIUM,
                                     args=["--no-sandbox", "--disable-gpu"])
        yield lab.new_page(browser)
        browser.close()


def notebook_text(page) -> str:
    return page.inner_text(lab.current_notebook(page))


def shown_images(page) -> int:
    return page.evaluate(f"""() => [...document.querySelectorAll(
        '{lab.current_notebook(page)} .jp-OutputArea img')]
        .filter(i => i.complete && i.naturalWidth > 0 && i.getBoundingClientRect().width > 0)
        .length""")


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_chapter_reads_runs_and_reopens(server: str, page, chapter: str) -> None:
    url = server.format(name=f"{chapter}.ipynb")
    lab.open_notebook(page, url)
    assert not page.query_selector(".jp-Dialog"), "a dialog opened with the notebook"
    state = lab.run_all(page)
    assert not state["errors"], state["errors"]
    assert state["pending"] == 0 and state["cells"] > 5
    page.screenshot(path=str(SHOTS / f"{chapter}-run.png"))
    text = notebook_text(page)
    raw = [m.group(0) for m in RAW_MYST.finditer(text)]
    assert not raw, f"raw MyST in the page: {raw[:5]}"
    assert "model not found" not in text
    solutions = page.evaluate(f"""() => [...document.querySelectorAll(
        '{lab.current_notebook(page)} details')]
        .filter(d => /Solution/.test(d.querySelector('summary')?.textContent || ''))
        .map(d => d.open)""")
    assert solutions and not any(solutions), solutions
    figures = shown_images(page)
    assert figures > 0

    lab.save_and_close(page)
    lab.open_notebook(page, url)
    page.wait_for_timeout(2000)
    first_figure = page.locator(f"{lab.current_notebook(page)} .jp-OutputArea img").first
    first_figure.scroll_into_view_if_needed()
    page.screenshot(path=str(SHOTS / f"{chapter}-reopened.png"))
    assert "model not found" not in notebook_text(page)
    assert shown_images(page) >= figures


# a ride chapter, whose explorer is computed in the page, and the active suspension, whose LQR
# page figure solves a Riccati equation in the page at every move
PAGE_FIGURES = ["quarter-car-2dof", "active-suspension"]


def _page_figure_state(page) -> dict:
    return page.evaluate(f"""() => {{
        const el = document.querySelector('{lab.current_notebook(page)} .bgt-page');
        if (!el) return null;
        const fallback = el.querySelector('.bgt-fallback');
        const canvas = el.querySelector('.bgt-charts canvas');
        return {{updates: el.bgtUpdates || 0,
                 live: !el.querySelector('.bgt-page-live').hidden,
                 liveText: el.querySelector('.bgt-page-live').innerText.trim(),
                 sliders: el.querySelectorAll('input[type=range]').length,
                 fallbackShown: !fallback.hidden && fallback.complete && fallback.naturalWidth > 0,
                 picture: canvas ? canvas.toDataURL() : null}};
    }}""")


@pytest.mark.parametrize("chapter", PAGE_FIGURES)
def test_a_page_figure_is_live_after_run_all_and_a_picture_when_untrusted(
        served, page, chapter: str) -> None:
    url, folder = served
    lab.open_notebook(page, url.format(name=f"{chapter}.ipynb"))
    state = lab.run_all(page)
    assert not state["errors"], state["errors"]
    page.locator(f"{lab.current_notebook(page)} .bgt-page").first.scroll_into_view_if_needed()
    before = _page_figure_state(page)
    assert before and before["live"] and not before["fallbackShown"], before
    slider = page.locator(f"{lab.current_notebook(page)} .bgt-page input[type=range]").first
    slider.fill("5")  # a move: the page recomputes the model and redraws
    after = _page_figure_state(page)
    assert after["updates"] == before["updates"] + 1 and after["picture"] != before["picture"]
    page.screenshot(path=str(SHOTS / f"{chapter}-page-figure.png"))
    lab.save_and_close(page)
    # a copy whose content differs from what this server signed: an untrusted notebook, as
    # one downloaded or reopened elsewhere; its scripts do not run, the picture shows
    import json

    saved = json.loads((folder / f"{chapter}.ipynb").read_text())
    saved["metadata"]["bgt_copy"] = True
    (folder / f"untrusted-{chapter}.ipynb").write_text(json.dumps(saved))
    lab.open_notebook(page, url.format(name=f"untrusted-{chapter}.ipynb"))
    page.wait_for_timeout(2000)
    page.locator(f"{lab.current_notebook(page)} .bgt-page").first.scroll_into_view_if_needed()
    reopened = _page_figure_state(page)
    page.screenshot(path=str(SHOTS / f"{chapter}-untrusted.png"))
    # the sanitizer of an untrusted notebook drops `hidden`: the live part must be empty
    assert reopened and reopened["fallbackShown"] and reopened["updates"] == 0, reopened
    assert reopened["sliders"] == 0 and reopened["liveText"] == "", reopened
