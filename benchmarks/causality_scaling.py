"""How the causality procedure scales: chains of 100, 1,000 and 10,000 bonds.

The graphs are chains of mass-spring-damper cells (``bondgraph_teach.teaching.examples.msd_chain``,
six bonds a cell, a base-velocity flow source). For each size the script prints the best
of a few runs of ``assign_causality`` (trace included), the time per bond, and the ratio of
the time per bond to that of the smallest chain: a linear procedure keeps the ratio near 1
(cache effects of a large working set push it up a little, never by the factor of ten a
quadratic step would add from one size to the next).

Run: ``.venv/bin/python benchmarks/causality_scaling.py`` (add ``--profile`` for a cProfile
listing of the largest size).
"""

from __future__ import annotations

import argparse
import time

from bondgraph_teach.causality import assign_causality
from bondgraph_teach.teaching.examples import msd_chain

BONDS = (100, 1_000, 10_000)
TARGET_10K = 1.0  # seconds for 10,000 bonds: "well under a second"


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


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--profile", action="store_true")
    args = parser.parse_args()
    print(f"{'bonds':>7} {'cells':>6} {'wall s':>9} {'cpu s':>9} {'us/bond':>8} {'ratio':>6}")
    first = None
    rows = []
    for bonds in BONDS:
        cells = max(1, round(bonds / 6))
        graph = msd_chain(cells)
        wall, cpu = best_time(graph, args.repeats)
        per_bond = cpu / len(graph.bonds)
        first = first or per_bond
        rows.append((len(graph.bonds), wall, cpu))
        print(f"{len(graph.bonds):>7} {cells:>6} {wall:>9.4f} {cpu:>9.4f} {per_bond * 1e6:>8.1f} "
              f"{per_bond / first:>6.2f}")
    n_big, wall_big, cpu_big = rows[-1]
    verdict = "meets" if cpu_big < TARGET_10K else "MISSES"
    print(f"\n{n_big} bonds: {cpu_big:.3f} s CPU ({wall_big:.3f} s wall) -> {verdict} the target "
          f"of {TARGET_10K:.1f} s")
    growth = (rows[-1][2] / rows[0][2]) / (rows[-1][0] / rows[0][0])
    shape = "linear" if growth < 3 else "NOT linear"
    print(f"CPU time grows {rows[-1][2] / rows[0][2]:.0f}x for {rows[-1][0] / rows[0][0]:.0f}x "
          f"the bonds (time per bond x{growth:.2f}): {shape}")
    print("(wall time counts other processes on a shared machine; the CPU time is the measure)")
    if args.profile:
        import cProfile
        import pstats

        graph = msd_chain(round(BONDS[-1] / 6))
        profiler = cProfile.Profile()
        profiler.runcall(assign_causality, graph)
        pstats.Stats(profiler).sort_stats("tottime").print_stats(12)


if __name__ == "__main__":
    main()
