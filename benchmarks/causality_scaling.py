"""How the causality procedure scales: chains of 100 to 100,000 bonds, and the growth exponent.

The graphs are chains of mass-spring-damper cells (``bondgraph_teach.teaching.examples.msd_chain``,
six bonds a cell, a base-velocity flow source), and the same chains closed into rings of
junctions every ten cells (extra bonds joining a cell's 0-junction to the one ten cells on), so
that the causal-loop search runs too. For each size the script prints the best of a few runs
of ``assign_causality`` (trace included) and the time per bond, then fits
``time = a * bonds**k`` by least squares on log-log axes and prints the exponent ``k``: 1 for a
linear procedure, 2 for a quadratic one.

Run: ``.venv/bin/python benchmarks/causality_scaling.py`` (``--quick`` stops at 10,000 bonds;
``--profile`` prints a cProfile listing of the largest chain).
"""

from __future__ import annotations

import argparse
import time

import numpy as np

from bondgraph_teach.causality import assign_causality
from bondgraph_teach.teaching.examples import msd_chain

BONDS = (100, 300, 1_000, 3_000, 10_000, 30_000, 100_000)
TARGET_10K = 1.0  # seconds of CPU for 10,000 bonds: "well under a second"


def ringed_chain(cells: int):
    """An msd chain whose 0-junctions are joined every ten cells: rings of junctions."""
    g = msd_chain(cells)
    nodes = [e.id for e in g.elements.values() if e.type == "0"]
    for i in range(0, len(nodes) - 10, 10):
        g.connect(nodes[i], nodes[i + 10])
    return g


def best_time(graph, repeats: int) -> tuple[float, float]:
    """Best wall-clock and CPU time of ``repeats`` runs."""
    wall, cpu = float("inf"), float("inf")
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        result = assign_causality(graph)
        wall = min(wall, time.perf_counter() - w0)
        cpu = min(cpu, time.process_time() - c0)
    assert len(result.trace) == len(graph.bonds) + 1
    return wall, cpu


def growth_exponent(bonds: list[int], seconds: list[float]) -> float:
    """The slope k of log(time) = log(a) + k log(bonds), fitted by least squares."""
    slope, _ = np.polyfit(np.log(bonds), np.log(seconds), 1)
    return float(slope)


def measure(build, sizes, repeats: int, label: str) -> tuple[list[int], list[float]]:
    print(f"\n{label}")
    print(f"{'bonds':>8} {'wall s':>9} {'cpu s':>9} {'us/bond':>8}")
    counts, cpus = [], []
    for bonds in sizes:
        graph = build(max(1, round(bonds / 6)))
        wall, cpu = best_time(graph, repeats if bonds <= 10_000 else 1)
        n = len(graph.bonds)
        counts.append(n)
        cpus.append(cpu)
        print(f"{n:>8} {wall:>9.4f} {cpu:>9.4f} {cpu / n * 1e6:>8.1f}")
    k = growth_exponent(counts, cpus)
    shape = "linear" if k < 1.2 else "NOT linear"
    print(f"fitted growth exponent of CPU time vs bonds: k = {k:.2f} ({shape}; 1 is linear, "
          "2 quadratic)")
    return counts, cpus


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--quick", action="store_true", help="stop at 10,000 bonds")
    parser.add_argument("--profile", action="store_true")
    args = parser.parse_args()
    sizes = [b for b in BONDS if b <= 10_000] if args.quick else list(BONDS)
    counts, cpus = measure(msd_chain, sizes, args.repeats, "chains (a tree of junctions)")
    i = min(range(len(counts)), key=lambda j: abs(counts[j] - 10_000))
    verdict = "meets" if cpus[i] < TARGET_10K else "MISSES"
    print(f"{counts[i]} bonds: {cpus[i]:.3f} s CPU -> {verdict} the target of {TARGET_10K:.1f} s")
    measure(ringed_chain, sizes, args.repeats, "chains closed into rings (loop search runs)")
    print("(wall time counts other processes on a shared machine; the CPU time is the measure)")
    if args.profile:
        import cProfile
        import pstats

        profiler = cProfile.Profile()
        profiler.runcall(assign_causality, msd_chain(round(sizes[-1] / 6)))
        pstats.Stats(profiler).sort_stats("tottime").print_stats(12)


if __name__ == "__main__":
    main()
