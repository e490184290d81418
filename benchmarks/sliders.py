"""The whole slider move of every explorer of the book, against the budgets.

* **Page-computed figures** (the ride chapters): input event to painted frame in headless
  Chromium, median of 20 moves (:mod:`page_figures`); budget: quarter cars 10 ms, full car
  50 ms.
* **Live Python explorers** (every ``explore(...)`` call of the chapters, how-sliders-work
  included): each chapter is run headless up to its explorers, which are captured; each
  slider is then moved over its range (7 values) and the whole move is timed (``update`` +
  drawing + PNG encoding, what :meth:`Explorer.update_now` does for the widget), side by side
  with one full ``savefig`` of the same figure. Budget, for each slider: the median move at
  most a third of the savefig.

BLAS runs on one thread (set before numpy loads), as in the kernels that run sliders.

    MPLBACKEND=Agg .venv/bin/python benchmarks/sliders.py [--no-page] [chapter ...]
"""

from __future__ import annotations

import argparse
import contextlib
import io
import json
import os
import statistics
import sys
import time
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")
os.environ["BONDGRAPH_TEACH_STATIC"] = "0"
HERE = Path(__file__).resolve().parent
# the chapters' code runs here: none of the benchmark scripts may stand in for a module it
# imports (a benchmarks/control.py once shadowed python-control), so the folder is not on the
# import path
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != HERE]

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import numpy as np  # noqa: E402

from bondgraph_teach.views import explorers, widgets  # noqa: E402

BOOK = Path(__file__).resolve().parent.parent / "book"
MOVES_PER_SLIDER = 7


def chapter_explorers(chapter: str) -> list:
    """Run the chapter's code cells (magics skipped) and return the explorers it makes."""
    made = []
    real = explorers.explore

    def capture(*args, **kwargs):
        kwargs["static"] = False
        ex = real(*args, **kwargs)
        made.append(ex)
        return ex

    widgets.explore = explorers.explore = capture
    cwd = os.getcwd()
    try:
        os.chdir(BOOK)
        namespace: dict = {"__name__": "__main__"}
        cells = json.loads((BOOK / f"{chapter}.ipynb").read_text())["cells"]
        for cell in cells:
            source = "".join(cell["source"])
            if cell["cell_type"] != "code" or source.lstrip().startswith(("%", "!")):
                continue
            try:
                code = compile(source, f"{chapter}.ipynb", "exec")
            except SyntaxError:  # a cell that shows notebook JSON, say
                continue
            try:
                with contextlib.redirect_stdout(io.StringIO()):  # the chapter's own output
                    exec(code, namespace)
            except Exception as error:  # report and go on: later explorers may not need it
                print(f"{chapter}: a cell raised {type(error).__name__}: {error}")
    finally:
        os.chdir(cwd)
        widgets.explore = explorers.explore = real
    return made


def measure(ex) -> dict[str, dict[str, float]]:
    """Per slider: the median whole move, its update alone (the model: the chapter's code)
    and its drawing + PNG, in ms, and one full savefig of the same figure (median of 3,
    right after that slider's moves, so that both see the same machine load)."""
    user_update = ex._update
    updates: list[float] = []

    def timed(*args, **kwargs):
        t = time.perf_counter()
        user_update(*args, **kwargs)
        updates.append(time.perf_counter() - t)

    ex._update = timed
    per_slider = {}
    for p in ex.params:
        values = (list(p.options) if p.kind == "choice" else
                  list(np.linspace(p.min, p.max, MOVES_PER_SLIDER)))
        moves = []
        del updates[:]
        for v in values:
            v = int(round(v)) if p.kind == "int" else v
            t = time.perf_counter()
            ex.update_now(**{p.name: v})
            moves.append(time.perf_counter() - t)
        drawing = [m - u for m, u in zip(moves, updates, strict=True)]
        per_slider[p.name] = {"move": 1e3 * statistics.median(moves),
                              "worst": 1e3 * max(moves),
                              "update": 1e3 * statistics.median(updates),
                              "draw": 1e3 * statistics.median(drawing)}
        # side by side: full saves of the same figure right after this slider's moves
        per_slider[p.name]["savefig"] = 1e3 * statistics.median(_savefig_times(ex))
        ex.update_now(**{p.name: p.default})
    ex._update = user_update
    return per_slider


def _savefig_times(ex, count: int = 3) -> list[float]:
    saves = []
    for _ in range(count):
        t = time.perf_counter()
        ex.fig.savefig(io.BytesIO(), format="png", dpi=ex.fig.dpi)
        saves.append(time.perf_counter() - t)
    return saves


def live_chapters() -> list[str]:
    return sorted(p.stem for p in BOOK.glob("*.ipynb") if "explore(" in p.read_text())


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("chapters", nargs="*")
    parser.add_argument("--no-page", action="store_true")
    args = parser.parse_args(argv)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    if not args.no_page:
        sys.path.insert(0, str(HERE))
        try:
            from page_figures import measure as page_measure
        finally:
            sys.path.remove(str(HERE))

        print(f"\npage-computed figures, key press to painted frame: {'figure':20s} "
              f"{'60 Hz':>8s} {'unlimited':>10s} {'compute':>8s} {'budget':>7s} {'ratio':>6s}")
        for name, r in page_measure().items():
            print(f"{'':51s}{name:20s} {r['display']:6.1f}ms {r['unlimited']:8.1f}ms "
                  f"{r['compute']:6.1f}ms {r['target']:5.0f}ms "
                  f"{r['unlimited'] / r['target']:6.2f}")
    print(f"\nlive Python explorers, each slider: {'chapter / explorer / slider':36s} "
          f"{'move':>8s} {'worst':>8s} {'update':>8s} {'draw+png':>8s} {'savefig':>8s} "
          f"{'ratio':>6s} (budget 0.33) {'draw/savefig':>12s}  blits/full draws")
    over = []
    for chapter in args.chapters or live_chapters():
        for k, ex in enumerate(chapter_explorers(chapter)):
            for name, r in measure(ex).items():
                ratio = r["move"] / r["savefig"]
                label = f"{chapter} #{k + 1} {name}"
                verdict = "ok" if ratio <= 1 / 3 else "OVER"
                if verdict != "ok":
                    over.append(label)
                print(f"{'':23s}{label[:36]:36s} {r['move']:6.1f}ms {r['worst']:6.1f}ms "
                      f"{r['update']:6.1f}ms {r['draw']:6.1f}ms {r['savefig']:6.1f}ms "
                      f"{ratio:6.2f}  {verdict:4s} {r['draw'] / r['savefig']:12.2f}  "
                      f"{ex.renderer.blits}/{ex.renderer.full_draws}")
    if over:
        print("over budget:", "; ".join(over))
    return 0


if __name__ == "__main__":
    sys.exit(main())
