"""Time of the state-equation derivation on chains of N mass-spring-damper cells, against a peer.

The chain (``bondgraph_teach.teaching.examples.msd_chain(N)``: 2N states, a base-velocity flow
source) is derived for N = 7, 50 and 200, each size in fresh interpreters:

* **cold**: the first derivation in a fresh interpreter, after the imports (it includes
  SymPy's one-time lazy imports and empty caches);
* **warm**: the best of three further derivations of freshly built graphs in that process;
* **cached**: ``state_equations(g)`` once more on the unchanged graph (the graph's cache).

Ours is ``state_equations(g)`` + ``A`` + ``B``. In the same run the PyPI package ``bondgraph``
0.2.0 derives the same chain (its ``BondGraph.get_state_equations()``, which returns the
right-hand sides only), timed the same way: cold is its first derivation in a fresh
interpreter, warm a further derivation of a freshly built chain (best of three at N = 7, one
at N = 50, where it needs about a minute). Ratios compare cold with cold and warm with warm.
The peer is installed into ``benchmarks/.peer-venv`` on first use and run in a subprocess
with a timeout; its right-hand sides are checked against ours at N = 7. N = 200 is skipped
for the peer (it grows much faster than quadratically).

Run: ``.venv/bin/python benchmarks/derivation.py`` (``--no-peer`` to skip the peer).
"""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
import textwrap
from pathlib import Path

HERE = Path(__file__).resolve().parent
PEER_VENV = HERE / ".peer-venv"
PEER = "bondgraph==0.2.0"
SIZES = (7, 50, 200)
TARGETS = {7: 0.05, 50: 0.5, 200: 10.0}  # seconds, warm, on a 2-core machine
PEER_SIZES = (7, 50)
PEER_TIMEOUT = 1800.0  # seconds per size (wall clock; a loaded machine stretches it)

OURS = textwrap.dedent("""
    import json, sys, time
    t0 = time.perf_counter()
    if sys.argv[2:] == ["preload"]:
        import sympy.tensor.tensor  # what SymPy imports lazily in the first Add
    from bondgraph_teach.equations import state_equations
    from bondgraph_teach.teaching.examples import msd_chain
    imported = time.perf_counter() - t0

    def derive(n):
        g = msd_chain(n)
        w0, c0 = time.perf_counter(), time.process_time()
        eq = state_equations(g)
        eq.A, eq.B
        return time.perf_counter() - w0, time.process_time() - c0, eq

    n = int(sys.argv[1])
    cold_wall, cold_cpu, eq = derive(n)
    warm = [derive(n)[:2] for _ in range(3)]
    c0 = time.process_time()
    again = state_equations(eq.graph)  # unchanged graph: the cached result
    cached = time.process_time() - c0
    assert again is eq
    rhs = {s.name: str(r) for s, r in zip(eq.states, eq.rhs)} if n <= 7 else {}
    print(json.dumps({"import": imported, "cold_wall": cold_wall, "cold_cpu": cold_cpu,
                      "warm_wall": min(w for w, _ in warm), "warm_cpu": min(c for _, c in warm),
                      "cached_cpu": cached, "rhs": rhs}))
""")

# The same chain in bondgraph 0.2.0 (API read from its installed source: core.BondGraph,
# core.Bond(node_from, node_to), elements.Element_C(name, compliance, displacement),
# Element_I(name, inertia, momentum), Element_R, Source_flow, junctions.JunctionEqualEffort
# (a 0-junction) and JunctionEqualFlow (a 1-junction)). Bond directions as in msd_chain.
PEER_SCRIPT = textwrap.dedent("""
    import json, sys, time
    from sympy import Symbol
    from bondgraph.core import Bond, BondGraph
    from bondgraph.elements import Element_C, Element_I, Element_R, Source_flow
    from bondgraph.junctions import JunctionEqualEffort, JunctionEqualFlow

    def chain(n):
        g = BondGraph()
        below = Source_flow("base", Symbol("v_0"))
        for i in range(1, n + 1):
            node, rel, mass_j = (JunctionEqualEffort(f"N{i}"), JunctionEqualFlow(f"R{i}"),
                                 JunctionEqualFlow(f"M{i}"))
            spring = Element_C(f"spring{i}", 1 / Symbol(f"k_{i}"), Symbol(f"q_{i}"))
            damper = Element_R(f"damper{i}", Symbol(f"c_{i}"))
            mass = Element_I(f"mass{i}", Symbol(f"m_{i}"), Symbol(f"p_{i}"))
            for a, b in ((below, node), (node, rel), (rel, spring), (rel, damper),
                         (node, mass_j), (mass_j, mass)):
                g.add(Bond(a, b))
            below = mass_j
        return g

    def derive(n):
        g = chain(n)
        w0, c0 = time.perf_counter(), time.process_time()
        rhs = g.get_state_equations()
        return time.perf_counter() - w0, time.process_time() - c0, rhs

    n = int(sys.argv[1])
    cold_wall, cold_cpu, rhs = derive(n)  # the first derivation in this interpreter
    warm = [derive(n)[:2] for _ in range(3 if n <= 7 else 1)]
    out = {str(k): str(v) for k, v in rhs.items()} if n <= 7 else {}
    print(json.dumps({"cold_wall": cold_wall, "cold_cpu": cold_cpu,
                      "warm_wall": min(w for w, _ in warm), "warm_cpu": min(c for _, c in warm),
                      "rhs": out}))
""")


def run_json(cmd: list[str], timeout: float | None = None) -> dict | None:
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, check=True)
    except subprocess.TimeoutExpired:
        return None
    return json.loads(done.stdout.strip().splitlines()[-1])


def ensure_peer() -> Path | None:
    """The peer's interpreter, installing it into its own virtual environment if needed."""
    python = PEER_VENV / "bin" / "python"
    check = [str(python), "-c", "import bondgraph, importlib.metadata as m; "
             "print(m.version('bondgraph'))"]
    if python.exists() and subprocess.run(check, capture_output=True, text=True
                                          ).stdout.strip() == PEER.split("==")[1]:
        return python
    print(f"installing {PEER} into {PEER_VENV} ...", flush=True)
    try:
        subprocess.run(["python3", "-m", "venv",
                        str(PEER_VENV)], check=True)
        subprocess.run([str(python), "-m", "pip", "install", "--quiet", PEER], check=True)
    except (subprocess.CalledProcessError, FileNotFoundError) as exc:
        print(f"could not install the peer ({exc}); skipping it")
        return None
    return python


def same_equations(ours: dict, theirs: dict) -> bool:
    """Both right-hand sides, parsed with plain symbols, agree state by state."""
    import sympy as sp

    from bondgraph_teach.core.elements import parse_expr

    def plain(e):
        return e.xreplace({s: sp.Symbol(s.name) for s in e.free_symbols})

    if set(ours) != set(theirs):
        return False
    return all(sp.simplify(plain(parse_expr(ours[k])) - plain(parse_expr(theirs[k]))) == 0
               for k in ours)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--no-peer", action="store_true")
    parser.add_argument("--peer-timeout", type=float, default=PEER_TIMEOUT)
    args = parser.parse_args()
    results = {}
    print(f"{'N':>4} {'states':>6} {'import s':>9} {'cold s':>8} {'cold* s':>8} {'warm s':>8} "
          f"{'cached s':>9} {'target':>7}")
    for n in SIZES:
        r = run_json([sys.executable, "-c", OURS, str(n)])
        preloaded = run_json([sys.executable, "-c", OURS, str(n), "preload"])
        results[n] = r
        ok = "ok" if r["warm_cpu"] < TARGETS[n] else "MISSED"
        print(f"{n:>4} {2 * n:>6} {r['import']:>9.2f} {r['cold_cpu']:>8.3f} "
              f"{preloaded['cold_cpu']:>8.3f} {r['warm_cpu']:>8.3f} {r['cached_cpu']:>9.6f} "
              f"{TARGETS[n]:>6.2f} {ok}")
    print("cold*: cold, but with sympy.tensor imported beforehand (SymPy imports it lazily in "
          "the first Add, ~0.05 s once per process)")
    t50, t200 = results[50]["warm_cpu"], results[200]["warm_cpu"]
    exponent = math.log(t200 / t50) / math.log(200 / 50)
    print(f"growth from N = 50 to 200: time ~ N^{exponent:.2f} "
          f"({'no worse than quadratic' if exponent <= 2.05 else 'WORSE than quadratic'})")
    print("(CPU seconds of state_equations() + A + B; wall times differ on a loaded machine)")
    if not args.no_peer:
        compare_with_peer(results, args.peer_timeout)


def compare_with_peer(results: dict, timeout: float) -> None:
    """The peer's cold and warm times at the peer's sizes, as ratios to ours."""
    python = ensure_peer()
    if python is None:
        return
    print(f"\npeer: {PEER} (get_state_equations(), right-hand sides only); CPU seconds")
    print(f"{'N':>4} {'peer cold':>10} {'ours cold':>10} {'cold ratio':>11} "
          f"{'peer warm':>10} {'ours warm':>10} {'warm ratio':>11}")
    for n in SIZES:
        if n not in PEER_SIZES:
            print(f"{n:>4}  skipped: the peer grows much faster than quadratically")
            continue
        peer = run_json([str(python), "-c", PEER_SCRIPT, str(n)], timeout=timeout)
        if peer is None:
            print(f"{n:>4}  peer timed out after {timeout:.0f} s")
            continue
        ours = results[n]
        print(f"{n:>4} {peer['cold_cpu']:>10.3f} {ours['cold_cpu']:>10.3f} "
              f"{peer['cold_cpu'] / ours['cold_cpu']:>10.1f}x {peer['warm_cpu']:>10.3f} "
              f"{ours['warm_cpu']:>10.3f} {peer['warm_cpu'] / ours['warm_cpu']:>10.1f}x")
        if peer["rhs"]:
            agree = same_equations(ours["rhs"], peer["rhs"])
            print(f"      same equations as ours at N = {n}: {agree}")

if __name__ == "__main__":
    main()
