"""Speed of the controller designs: a full-car LQR design with four actuators and its
closed-loop RMS on an ISO road (target < 50 ms), a 20 x 20 carpet of quarter-car LQR
designs with comfort, travel and road holding (target < 2 s), and a 10 s nonlinear double
lane change with the path-following driver (target < 1 s).

Each figure is the best of ``--repeats`` runs, wall clock and CPU. BLAS runs on one thread
(set before NumPy is imported): on the shared 2-core machine, OpenBLAS's threads made an
8 x 8 triangular solve 2.8 ms instead of 0.013 ms (load average 8.6).

Run: ``.venv/bin/python benchmarks/control_design.py`` (not ``control.py``: a script of that
name in the script's folder would be imported as python-control)
"""

from __future__ import annotations

import os

os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
import argparse  # noqa: E402
import time  # noqa: E402

import numpy as np  # noqa: E402

from bondgraph_teach.vehicles import full_car_7dof, quarter_car_2dof  # noqa: E402
from bondgraph_teach.vehicles.control import carpet, closed_loop, lqr, ride_summary  # noqa: E402
from bondgraph_teach.vehicles.ride_random import ride_rms  # noqa: E402

TARGETS = {"full-car LQR + RMS": 0.050, "20 x 20 LQR carpet": 2.0, "10 s lane change": 1.0}


def best(fn, repeats: int) -> tuple[float, float]:
    wall = cpu = float("inf")
    for _ in range(repeats):
        w0, c0 = time.perf_counter(), time.process_time()
        fn()
        wall, cpu = min(wall, time.perf_counter() - w0), min(cpu, time.process_time() - c0)
    return wall, cpu


def full_car_design(plant) -> float:
    weights = {"a_body": 1.0, "a_pitch": 1.0, "a_roll": 1.0}
    weights.update({f"susp_{c}": 1e3 for c in ("fl", "fr", "rl", "rr")})
    car = closed_loop(plant, lqr(weights, force_weight=1e-8))
    return ride_rms(car, "C", 20.0).rms["a_body"]


def quarter_carpet(plant):
    def evaluate(travel_weight: float, tyre_weight: float) -> dict[str, float]:
        law = lqr({"a_body": 1.0, "susp": travel_weight, "tyre": tyre_weight}, 1e-8)
        return ride_summary(closed_loop(plant, law), "C", 20.0)
    return carpet(evaluate, np.logspace(2, 6, 20), np.logspace(2, 7, 20))


def lane_change():
    from bondgraph_teach.vehicles.driver import double_lane_change

    return double_lane_change(speed=20.0, duration=10.0)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    full, quarter = full_car_7dof(active=True), quarter_car_2dof(active=True)
    full_car_design(full)      # derive the equations once (not part of a design)
    quarter_carpet(quarter)
    jobs = {"full-car LQR + RMS": lambda: full_car_design(full),
            "20 x 20 LQR carpet": lambda: quarter_carpet(quarter)}
    try:
        lane_change()
        jobs["10 s lane change"] = lane_change
    except ImportError as error:
        print(f"lane change skipped: {error}")
    print(f"{'job':24s} {'wall s':>9} {'cpu s':>9} {'target s':>9}")
    for name, job in jobs.items():
        wall, cpu = best(job, args.repeats)
        verdict = "ok" if cpu < TARGETS[name] else "SLOW"
        print(f"{name:24s} {wall:9.4f} {cpu:9.4f} {TARGETS[name]:9.3f}  {verdict}")


if __name__ == "__main__":
    main()
