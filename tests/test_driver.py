"""The driver and yaw-rate control on the single-track model: the ISO 3888-1 course, the
pure-pursuit driver through it, the linear design and the nonlinear car at the limit."""

from __future__ import annotations

import numpy as np
import pytest

from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.vehicles.driver import (
    double_lane_change,
    drive,
    iso3888_1_course,
    pure_pursuit,
)
from bondgraph_teach.vehicles.handling import Path, rearward_cg, step_steer, vehicle_path
from bondgraph_teach.vehicles.single_track import single_track
from bondgraph_teach.vehicles.yaw_control import (
    linear_closed_loop,
    reference_gain,
    yaw_rate_controller,
)

HALF_WIDTH, HALF_LENGTH = 0.9, 2.3


# The ISO 3888-1 layout (car width w), checked against two independent public
# implementations since the standard itself is not freely available:
# * Project Chrono, demo_VEH_HMMWV_DoubleLaneChange (ISO3888_Wrapper, variant ISO3888_1):
#   gate A 15 m long, 1.1 w + 0.25 wide; 30 m gap; gate B 25 m, 1.2 w + 0.25; 25 m gap;
#   gate C 15 m, 1.3 w + 0.25, its right edge on gate A's (ofsC = (wC - wA)/2);
# * MathWorks Simscape-Vehicle-Templates, sm_car_scenedata_double_lane_change_iso3888.m:
#   the same lengths 15, 30, 25, 25 (it draws a fixed 3.3 m lane width).
# The widths were once written from memory with gate B "w + 1": that is ISO 3888-2's
# (obstacle avoidance) offset lane, and Chrono's ISO3888_2 variant has it; fixed to
# 1.2 w + 0.25. The 3.5 m lateral offset is kept between the right cone lines of gates A
# and B; Chrono measures it from gate A's centre line instead (B's right edge wA/2 further
# left), the one point on which these sources differ.
def test_course_dimensions():
    course = iso3888_1_course(1.8)
    widths = [lane.width for lane in course.lanes]
    assert widths == pytest.approx([1.1 * 1.8 + 0.25, 1.2 * 1.8 + 0.25, 1.3 * 1.8 + 0.25])
    assert course.lanes[1].y_right - course.lanes[0].y_right == pytest.approx(3.5)
    assert [(lane.x_start, lane.x_end) for lane in course.lanes] == [(0, 15), (45, 70),
                                                                      (95, 110)]
    with pytest.raises(ParameterError, match="width"):
        iso3888_1_course(-1.0)


def test_violations_sees_a_car_that_goes_straight():
    course = iso3888_1_course(1.8)
    x = np.linspace(0.0, course.length, 400)
    straight = Path(x / 20.0, x, np.zeros_like(x), np.zeros_like(x))
    hits = course.violations(straight, HALF_WIDTH, HALF_LENGTH)
    assert hits and hits[0].startswith("gate 2")


def test_pure_pursuit_steers_towards_the_path():
    driver = pure_pursuit(lambda x: 1.0 + 0.0 * x, 10.0, 2.68)
    assert driver(0.0, 0.0, 0.0, 0.0) > 0          # path to the left: steer left
    assert driver(0.0, 0.0, 2.0, 0.0) < 0
    assert abs(driver(0.0, 0.0, -50.0, 0.0)) == pytest.approx(np.radians(15.0))


@pytest.mark.parametrize("speed", [15.0, 20.0])
def test_driver_completes_the_lane_change(speed):
    run, course = double_lane_change(speed=speed, preview_time=0.5)
    assert course.violations(run.path, HALF_WIDTH, HALF_LENGTH) == []
    assert run.path.X[-1] == pytest.approx(course.length, rel=0.01)


def test_drive_path_matches_the_handling_path_integration():
    car = single_track("magic")
    st = step_steer(np.radians(1.0), 0.2, 0.1)
    run = drive(car, lambda t, *_: float(st(t)), 3.0, dt=0.002)
    v, r = run["v"], run["r"]
    by_trapezoid = vehicle_path(run.path.t, car.defaults["u"], v, r)
    assert np.abs(by_trapezoid.Y - run.path.Y).max() < 1e-3
    reference = car.simulate((0.0, 3.0), lambda t: float(st(t)), t_eval=run.path.t[::50],
                             max_step=0.002)
    # the steer is held over each 2 ms sample: during the 0.1 s ramp it lags by about 1 ms
    np.testing.assert_allclose(run["r"][::50], reference["r"], atol=1e-2 * np.abs(r).max())


def test_yaw_control_stabilises_the_linear_oversteering_car():
    car = single_track()
    over = {**rearward_cg(car, car.defaults["b"] - car.defaults["a"]), "u": 45.0}
    assert car.critical_speed(**over) < 45.0
    assert linear_closed_loop(car, 0.0, **over).eigenvalues().real.max() > 0
    closed = linear_closed_loop(car, 0.3, reference_gain(car, u=45.0), **over)
    assert closed.eigenvalues().real.max() < 0


def test_yaw_control_gives_the_nonlinear_car_a_steady_turn_at_the_limit():
    car = single_track("magic")
    over = {**rearward_cg(car, car.defaults["b"] - car.defaults["a"]), "u": 20.0}
    st = step_steer(np.radians(3.0), 0.5, 0.1)        # ISO 7401-style step, 0.1 s ramp
    open_loop = drive(car, lambda t, *_: float(st(t)), 8.0, **over)
    controller = yaw_rate_controller(car, 0.3, u=20.0)
    closed = drive(car, lambda t, *_: float(st(t)), 8.0, controller=controller, **over)
    late = open_loop.path.t > 4.0
    # open loop: no steady turn (the one it would need is unstable); the sideslip swings
    assert np.degrees(np.abs(open_loop["beta"]).max()) > 10.0
    assert np.degrees(np.std(open_loop["beta"][late])) > 1.0
    # closed loop: a steady turn below the 0.81 g where the steady turns turn unstable
    assert np.degrees(np.abs(closed["beta"]).max()) < 3.0
    assert np.degrees(np.std(closed["beta"][late])) < 0.05
    assert np.abs(closed["a_y"]).max() < 0.81 * 9.81


def _drive_by_hand(car, steer, duration, dt, controller=None, **over):
    """The closed loop written out with NumPy arrays: the equations' NumPy functions, the
    driver's steer held over each step, classical Runge-Kutta on the momenta and the
    ground-plane position (the loop drive() ran before it used plain floats)."""
    c = car.compiled()
    values = car.parameters(**over)
    p = [values[k] for k in c.parameter_names]
    m, iz, u = values["m"], values["Iz"], values["u"]

    def f(x, d):
        dp = c.rhs(0.0, x[:2], [d], p)
        v, r = x[0] / m, x[1] / iz
        return np.array([dp[0], dp[1], u * np.cos(x[4]) - v * np.sin(x[4]),
                         u * np.sin(x[4]) + v * np.cos(x[4]), r])

    n = int(round(duration / dt))
    X, deltas = np.zeros((n + 1, 5)), []
    for k in range(n):
        x, d = X[k], steer(k * dt)
        if controller is not None:
            d = controller(d, dict(zip(c.output_names, c.outputs(0.0, x[:2], [d], p),
                                       strict=True)))
        deltas.append(d)
        k1 = f(x, d)
        k2 = f(x + dt / 2 * k1, d)
        k3 = f(x + dt / 2 * k2, d)
        k4 = f(x + dt * k3, d)
        X[k + 1] = x + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return X, np.array(deltas + deltas[-1:])


@pytest.mark.parametrize("gain", [None, 0.3])
def test_drive_equals_the_closed_loop_written_by_hand_at_the_limit(gain):
    car = single_track("magic")
    over = {**rearward_cg(car, car.defaults["b"] - car.defaults["a"]), "u": 20.0}
    st = step_steer(np.radians(4.5), 0.5, 0.1)
    controller = None if gain is None else yaw_rate_controller(car, gain, u=20.0)
    run = drive(car, lambda t, *_: float(st(t)), 3.0, dt=0.01, controller=controller,
                **over)
    X, deltas = _drive_by_hand(car, lambda t: float(st(t)), 3.0, 0.01, controller, **over)
    got = np.column_stack([run["p_v"], run["p_r"], run.path.X, run.path.Y, run.path.psi])
    assert np.degrees(np.abs(run["beta"]).max()) > (10.0 if gain is None else 1.0)
    np.testing.assert_allclose(got, X, rtol=1e-12, atol=1e-12 * np.abs(X).max())
    np.testing.assert_allclose(run.delta, deltas, rtol=1e-12, atol=1e-15)
    # the outputs, computed for all samples at once, are those of each sample alone
    c, values = car.compiled(), car.parameters(**over)
    p = [values[k] for k in c.parameter_names]
    for k in (0, 57, 300):
        one = c.outputs(0.0, X[k, :2], [deltas[k]], p)
        assert [run[n][k] for n in c.output_names] == pytest.approx(one, rel=1e-12, abs=1e-15)
