"""Activity of the full car over a 10 s ISO-road scenario (limit: 1 s), and the speed-up of
simulating the full car's partition against the full model.

The scenario is the full car (17 states, 71 bonds) on an ISO 8608 class C road at 20 m/s,
identical tracks, 10 s sampled at 500 Hz. The model's equations are derived first (timed
apart: the model keeps them); "first" then includes generating the bond-variable code,
"warm" is a later call (what a slider or a threshold study pays). The limit applies to
"first". The partition at junction-share threshold 0.01 separates the roll (not excited
by identical tracks, driven one way by the four suspension forces); its subsystems run one
after the other, each the best of three runs, against the best of three full runs, with
the exact linear response and with LSODA (``solver="ode"``, a 3 s bump).

Run: ``.venv/bin/python benchmarks/activity.py``
"""

from __future__ import annotations

import time

from bondgraph_teach.analysis.activity import activity
from bondgraph_teach.analysis.partition import partition
from bondgraph_teach.vehicles import full_car_7dof, scenarios

LIMIT = 1.0  # seconds for the activity of the full car over 10 s of ISO road


def main() -> None:
    model = full_car_7dof()
    road = scenarios.iso_road(model, "C", 20.0, 10.0)
    derive = _timed(model.equations)
    first = _timed(lambda: activity(model, road))
    warm = min(_timed(lambda: activity(model, road)) for _ in range(3))
    print(f"derivation of the full car's equations: {derive:.3f} s (once per model)")
    print(f"activity, full car, 10 s ISO C at 20 m/s ({road.t.size} samples): first "
          f"{first:.3f} s, warm {warm:.3f} s; limit {LIMIT:g} s: "
          f"{'PASS' if first < LIMIT else 'FAIL'}")
    p = partition(model, road, 0.01)
    print(f"partition (exact linear response): {len(p.subsystems)} subsystems, full "
          f"{1e3 * p.full_seconds:.1f} ms, partitioned {1e3 * p.partitioned_seconds:.1f} ms, "
          f"speed-up {p.speedup:.2f}, worst output error {p.validation.worst:.1e}")
    bump = scenarios.bump(model, duration=3.0)
    q = partition(model, bump, 0.01, solver="ode")
    print(f"partition (LSODA, 3 s bump): full {1e3 * q.full_seconds:.0f} ms, partitioned "
          f"{1e3 * q.partitioned_seconds:.0f} ms, speed-up {q.speedup:.2f}, worst output error "
          f"{q.validation.worst:.1e}")


def _timed(fn) -> float:
    start = time.perf_counter()
    fn()
    return time.perf_counter() - start


if __name__ == "__main__":
    main()
