"""Time per slider move of every ride chapter, without a display.

For each chapter's slider figure (:mod:`bondgraph_teach.views.ride_explorers`) this calls
``update(handles, **values)`` for slider settings spread over the ranges and prints the time
per update: the recomputation of the model and the moving of the artists, which is what the
chapter's code does when a slider moves. It also prints the time to render the figure to the
PNG that the widget shows (matplotlib's share, the same for any model), and the sum.

Targets: update < 50 ms (< 100 ms for the full car). Rendering is reported, not targeted: it
depends on the machine's load and on matplotlib more than on this package (the layout is
computed once at setup and then frozen, so a render is one plain Agg draw). BLAS runs on one
thread (set before numpy loads; export the variables yourself to test other settings).

    MPLBACKEND=Agg .venv/bin/python benchmarks/sliders.py [--repeat 7] [chapter ...]
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time

os.environ.setdefault("MPLBACKEND", "Agg")
# The models' matrices are small (at most 17 x 17): BLAS threads only contend for the CPUs
# (on a loaded 2-CPU machine the full car's update took 140 ms with them, 18 ms without).
for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_var, "1")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from bondgraph_teach.views.ride_explorers import EXPLORERS  # noqa: E402
from bondgraph_teach.views.widgets import figure_png  # noqa: E402


def measure(name: str, repeat: int) -> dict:
    t0 = time.perf_counter()
    spec = EXPLORERS[name]()
    fig, handles = spec.setup()
    spec.update(handles, **spec.defaults())  # warm: caches, first lambdify
    figure_png(fig, spec.dpi)
    ready = time.perf_counter() - t0
    updates, renders = [], []
    for values in spec.sample_values(repeat):
        t = time.perf_counter()
        spec.update(handles, **values)
        updates.append(time.perf_counter() - t)
        t = time.perf_counter()
        figure_png(fig, spec.dpi)
        renders.append(time.perf_counter() - t)
    plt.close(fig)
    return {"name": name, "budget": spec.budget_ms, "ready": ready,
            "update": statistics.median(updates) * 1e3, "worst": max(updates) * 1e3,
            "render": statistics.median(renders) * 1e3}


def reference_render_ms(repeat: int = 5) -> float:
    """Render time of a plain two-axes line plot at the same size and dpi: the machine's
    speed at the moment, to read the render column against."""
    import numpy as np

    fig, axes = plt.subplots(1, 2, figsize=(8.6, 3.3))
    for ax in axes:
        ax.plot(np.sin(np.linspace(0, 10, 600)))
    figure_png(fig, 80)
    t = time.perf_counter()
    for _ in range(repeat):
        figure_png(fig, 80)
    plt.close(fig)
    return (time.perf_counter() - t) / repeat * 1e3


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("chapters", nargs="*", default=list(EXPLORERS))
    parser.add_argument("--repeat", type=int, default=7)
    args = parser.parse_args(argv)
    try:
        load = os.getloadavg()[0]
    except OSError:
        load = float("nan")
    print(f"slider updates, median of {args.repeat} settings (load average {load:.1f} "
          f"on {os.cpu_count()} CPUs)")
    print(f"{'chapter':18s} {'update':>9s} {'worst':>9s} {'budget':>8s} {'ratio':>6s} "
          f"{'render':>9s} {'total':>9s}  first call")
    failed = []
    for name in args.chapters:
        r = measure(name, args.repeat)
        ratio = r["update"] / r["budget"]
        ok = "ok" if ratio < 1 else "OVER"
        if ratio >= 1:
            failed.append(name)
        print(f"{name:18s} {r['update']:7.1f}ms {r['worst']:7.1f}ms {r['budget']:6.0f}ms "
              f"{ratio:6.2f} {r['render']:7.1f}ms {r['update'] + r['render']:7.1f}ms  "
              f"{r['ready']:.2f} s  {ok}")
    print(f"reference: a plain two-axes line plot renders in {reference_render_ms():.1f} ms "
          "on this machine now")
    if failed:
        print("over budget:", ", ".join(failed))
    return 0


if __name__ == "__main__":
    sys.exit(main())
