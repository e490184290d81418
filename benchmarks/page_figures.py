"""The chapters' page-computed explorers: what a reader waits for, from a slider's input event
to the painted frame, in headless Chromium (``/usr/bin/chromium``), offline.

Every page figure of the chapters (:data:`FIGURES`: the ride chapters' and the
active-suspension chapter's) is put in a page; the benchmark moves its sliders in turn with
real key presses (ArrowRight/ArrowLeft on the focused slider, as a reader does with the
keyboard; a drag delivers the same ``input`` events), 20 moves at random moments within the
display's frame, and times each from the event's own time stamp (``event.timeStamp``, when
the browser received the key) to the end of the next frame's rendering (a message posted from
the ``requestAnimationFrame`` callback runs after that frame's style, layout and paint).

It runs twice: at the display rate (60 frames a second, where a move also waits for the next
frame, 8 ms on average and up to 16.7 ms) and with the frame-rate limit off
(``--disable-frame-rate-limit --disable-gpu-vsync``: a frame is painted as soon as the page is
done, so the time is the page's own latency, what a faster display would show). The targets
(quarter cars 10 ms, the 4- and 7-DOF cars 50 ms) are judged on the second; both are printed,
with the page's own compute time (model, modes, sweeps, responses, Lyapunov, Riccati).

    .venv/bin/python benchmarks/page_figures.py [figure ...]
"""

from __future__ import annotations

import random
import statistics
import sys
import tempfile
import time
from pathlib import Path

from playwright.sync_api import sync_playwright

from bondgraph_teach.views import control_page_figures
from bondgraph_teach.views.ride_page_figures import PAGE_EXPLORERS

MOVES = 20
FIGURES = {**PAGE_EXPLORERS, "skyhook": control_page_figures.skyhook_page}
if hasattr(control_page_figures, "lqr_page"):
    FIGURES["lqr"] = control_page_figures.lqr_page
TARGET_MS = {"pitch_plane_4dof": 50.0, "half_car_roll_4dof": 50.0, "full_car_7dof": 50.0}
UNLIMITED = ["--disable-frame-rate-limit", "--disable-gpu-vsync"]

LISTEN = """() => {
  window.bgtLatency = []; window.bgtCompute = [];
  const el = document.querySelector('.bgt-page');
  for (const input of el.querySelectorAll('input[type=range]')) {
    input.addEventListener('input', (event) => {
      const received = event.timeStamp;
      requestAnimationFrame(() => {
        const channel = new MessageChannel();
        channel.port1.onmessage = () => {
          window.bgtLatency.push(performance.now() - received);
          window.bgtCompute.push(el.bgtLastComputeMs);
        };
        channel.port2.postMessage(0);
      });
    });
  }
}"""


def _page_file(folder: str, name: str) -> Path:
    path = Path(folder) / f"{name}.html"
    path.write_text("<!doctype html><html><head><meta charset='utf-8'></head><body>"
                    f"{FIGURES[name]()._repr_html_()}</body></html>")
    return path


def _moves(browser, path: Path, rng: random.Random) -> tuple[list[float], list[float]]:
    page = browser.new_page(viewport={"width": 1280, "height": 900})
    page.route("http*://**", lambda route: route.abort())  # offline
    page.goto(path.as_uri())
    page.evaluate(LISTEN)
    sliders = page.locator(".bgt-page input[type=range]")
    for k in range(MOVES):
        slider = sliders.nth(k % sliders.count())
        slider.focus()
        time.sleep(rng.uniform(0.0, 1 / 60))  # a random moment within the frame
        page.keyboard.press("ArrowRight" if (k // sliders.count()) % 2 == 0 else "ArrowLeft")
        time.sleep(0.04)
    page.wait_for_function(f"window.bgtLatency.length >= {MOVES}")
    result = page.evaluate("[window.bgtLatency, window.bgtCompute]")
    page.close()
    return result


def measure(names: list[str] | None = None) -> dict[str, dict[str, float]]:
    """name -> {display, unlimited, worst, compute, target} in ms, for each figure."""
    names = names or list(FIGURES)
    out: dict[str, dict[str, float]] = {name: {} for name in names}
    rng = random.Random(1)
    with tempfile.TemporaryDirectory() as folder, sync_playwright() as p:
        paths = {name: _page_file(folder, name) for name in names}
        for key, args in (("display", []), ("unlimited", UNLIMITED)):
            browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=args)
            for name in names:
                latency, compute = _moves(browser, paths[name], rng)
                out[name][key] = statistics.median(latency)
                if key == "unlimited":
                    out[name]["worst"] = max(latency)
                    out[name]["compute"] = statistics.median(compute)
                    out[name]["target"] = TARGET_MS.get(name, 10.0)
            browser.close()
    return out


def main() -> int:
    print(f"{'figure':20s} {'60 Hz':>7s} {'unlimited':>10s} {'worst':>7s} {'compute':>8s} "
          f"{'target':>7s} {'ratio':>6s}  verdict (ms, medians of {MOVES} moves)")
    for name, r in measure(sys.argv[1:] or None).items():
        ratio = r["unlimited"] / r["target"]
        print(f"{name:20s} {r['display']:7.1f} {r['unlimited']:10.1f} {r['worst']:7.1f} "
              f"{r['compute']:8.1f} {r['target']:7.0f} {ratio:6.2f}  "
              f"{'ok' if ratio < 1 else 'over target'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
