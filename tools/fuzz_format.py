"""Long fuzz run of the file reader: ``python tools/fuzz_format.py --n 10000``.

Draws mutated example documents (``tests/hostile/mutations.py``), reads each as a Python
object and as a file, saves and reloads every graph read, and counts the outcomes: a graph, a
package error, a foreign exception, or a hang (more than ``--limit`` seconds on the clock, which
on a busy machine also counts other jobs' time). Exit status 1 when there is any foreign
exception or hang.
"""

from __future__ import annotations

import argparse
import resource
import signal
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path[:0] = [str(ROOT), str(ROOT / "tests")]

from hostile.mutations import mutated_documents, outcome  # noqa: E402
from hypothesis import HealthCheck, Phase, given, settings  # noqa: E402


class _Stuck(Exception):
    """A case still running at the watchdog's alarm."""


def _alarm(signum, frame):
    raise _Stuck


def run(n: int, limit: float, seed: int | None) -> tuple[Counter, list[str], list[float]]:
    """Run ``n`` cases; the counts, examples of failures and the slowest case in seconds (on
    the clock and of CPU time)."""
    counts: Counter = Counter()
    failures: list[str] = []
    slowest = [0.0, 0.0]  # on the clock, of CPU time
    folder = Path(tempfile.mkdtemp(prefix="fuzz-format-"))
    signal.signal(signal.SIGALRM, _alarm)

    @settings(max_examples=n, deadline=None, database=None, phases=[Phase.generate],
              suppress_health_check=list(HealthCheck), derandomize=seed is not None)
    @given(doc=mutated_documents())
    def case(doc):
        signal.setitimer(signal.ITIMER_REAL, 10 * limit)
        try:
            kind, seconds, cpu, why = outcome(doc, folder)
        except _Stuck:
            kind, seconds, cpu, why = "hang", 10 * limit, 10 * limit, "stopped by the watchdog"
        finally:
            signal.setitimer(signal.ITIMER_REAL, 0)
        if kind != "hang" and seconds > limit:
            kind, why = "hang", f"{seconds:.1f} s"
        counts[kind] += 1
        slowest[:] = max(slowest[0], seconds), max(slowest[1], cpu)
        if kind in ("foreign", "hang") and len(failures) < 20:
            failures.append(f"{kind}: {why}\n    {str(doc)[:300]}")

    case()
    return counts, failures, slowest


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--n", type=int, default=1000, help="number of fuzzed documents")
    parser.add_argument("--limit", type=float, default=2.0, help="seconds a case may take")
    parser.add_argument("--seed", type=int, default=None, help="derandomize (any value)")
    args = parser.parse_args()
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))  # a blow-up: MemoryError, counted
    start = time.perf_counter()
    counts, failures, slowest = run(args.n, args.limit, args.seed)
    total = sum(counts.values())
    print(f"{total} documents in {time.perf_counter() - start:.0f} s: "
          f"{counts['graph']} valid graphs, {counts['error']} package errors, "
          f"{counts['foreign']} foreign exceptions, {counts['hang']} hangs "
          f"(slowest case {slowest[0]:.2f} s on the clock, {slowest[1]:.2f} s of CPU time)")
    for failure in failures:
        print(failure)
    return 1 if counts["foreign"] or counts["hang"] else 0


if __name__ == "__main__":
    sys.exit(main())
