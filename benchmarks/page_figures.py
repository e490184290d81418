"""Page-computed explorers: what a reader waits for, from the slider's input event to the
painted frame, in headless Chromium (``/usr/bin/chromium``), offline.

For the quarter car (4 states) and the full car (17 states, 14 moving modes) an explorer
with a frequency sweep of 200 points and a 3 s bump response at 200 Hz is put in a page;
the benchmark moves a slider 20 times and times each move from the ``input`` event to the
``requestAnimationFrame`` callback after the redraw (the next painted frame). It prints
the median and the worst move against the targets (quarter car 10 ms, full car 50 ms), the
time until the canvas is redrawn (before the browser's next frame: at 60 frames a second a
painted frame waits up to 16.7 ms more) and the page's own compute time (model, modes,
sweep, response).

    .venv/bin/python benchmarks/page_figures.py
"""

from __future__ import annotations

import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np
from playwright.sync_api import sync_playwright

import bondgraph_teach as bgt
from bondgraph_teach.inputs import roads
from bondgraph_teach.views.page_figure import Slider, page_explorer

MOVES = 20
TARGET_MS = {"quarter car 2 DOF": 10.0, "full car 7 DOF": 50.0}

MEASURE = """
async (moves) => {
  const el = document.querySelector('.bgt-page');
  const input = el.querySelector('input[type=range]');
  const frame = () => new Promise((r) => requestAnimationFrame(() => r()));
  await frame(); await frame();
  const waits = [], computes = [], drawn = [];
  for (let k = 0; k < moves; k++) {
    const before = el.bgtUpdates;
    const t0 = performance.now();
    input.value = String((Number(input.value) + 7) % Number(input.max));
    input.dispatchEvent(new Event('input'));
    await null; await null;  // uPlot commits its redraw in a microtask
    drawn.push(performance.now() - t0);
    while (el.bgtUpdates === before) await frame();
    await frame();
    waits.push(performance.now() - t0);
    computes.push(el.bgtLastComputeMs);
  }
  return {waits, computes, drawn};
}
"""


def explorers() -> dict[str, str]:
    t = np.linspace(0.0, 3.0, 601)
    bump = roads.bump(0.05, 2.0, 10.0, t0=0.2).velocity(t)
    quarter = bgt.vehicles.quarter_car_2dof()
    full = bgt.vehicles.full_car_7dof()
    lag = int(round((full.defaults["a"] + full.defaults["b"]) / 10.0 / (t[1] - t[0])))
    rear = np.concatenate([np.zeros(lag), bump[:-lag]])
    return {
        "quarter car 2 DOF": page_explorer(
            quarter, [Slider("cs", 200.0, 6000.0)], frequency_outputs=["a_body"],
            time_outputs=["susp", "tyre"], t=t, u=bump)._repr_html_(),
        "full car 7 DOF": page_explorer(
            full, [Slider("csf", 200.0, 6000.0)], frequency_outputs=["a_body", "a_pitch"],
            time_outputs=["susp_fl", "susp_rl"], t=t,
            u=np.column_stack([bump, bump, rear, rear]))._repr_html_(),
    }


def main() -> int:
    pages = explorers()
    print(f"{'model':20s} {'to frame, median':>17s} {'worst':>7s} {'to redrawn':>11s} "
          f"{'compute':>8s} {'target':>7s}  verdict (ms)")
    with tempfile.TemporaryDirectory() as folder, sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium")
        for name, body in pages.items():
            path = Path(folder) / "page.html"
            path.write_text(f"<!doctype html><html><body>{body}</body></html>")
            page = browser.new_page(viewport={"width": 1280, "height": 900})
            page.route("http*://**", lambda route: route.abort())  # offline
            page.goto(path.as_uri())
            result = page.evaluate(MEASURE, MOVES)
            waits, computes = result["waits"], result["computes"]
            median = statistics.median(waits)
            verdict = "ok" if median < TARGET_MS[name] else "over target"
            print(f"{name:20s} {median:17.1f} {max(waits):7.1f} "
                  f"{statistics.median(result['drawn']):11.1f} "
                  f"{statistics.median(computes):8.1f} {TARGET_MS[name]:7.0f}  {verdict}")
            page.close()
        browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
