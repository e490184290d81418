"""Ride analyses: mode labels, transmissibility, bump and step responses with exact wheelbase
delays, RMS on ISO 8608 roads (Lyapunov with Pade delays) and the sprung/unsprung table,
each checked against an independent computation (hand-assembled Newton matrices from
test_vehicles, closed forms, a separate ODE solver, a long simulation, a frequency integral
with the exact delay).
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import cumulative_trapezoid, solve_ivp
from test_vehicles import (
    full_newton,
    newton_transfer,
    pitch_newton,
    quarter2_newton,
)

from bondgraph_teach import roads
from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.vehicles import (
    analysis,
    full_car_7dof,
    half_car_roll_4dof,
    pitch_plane_4dof,
    quarter_car_1dof,
    quarter_car_2dof,
)


@pytest.fixture(scope="module")
def models():
    return {m.name: m for m in (quarter_car_1dof(), quarter_car_2dof(), pitch_plane_4dof(),
                                half_car_roll_4dof(), full_car_7dof())}


# ---------------------------------------------------------------------------------- modes


def undamped_hz(k, m):
    return np.sqrt(k / m) / (2 * np.pi)


def test_quarter_and_pitch_plane_modes_are_labelled_by_their_motion(models):
    assert [m.label for m in analysis.labelled_modes(models["quarter_car_2dof"])] == \
        ["bounce", "wheel hop"]
    bicycle = models["pitch_plane_4dof"]
    p = bicycle.defaults
    modes = {m.label: m for m in analysis.labelled_modes(bicycle)}
    assert set(modes) == {"bounce", "pitch", "front wheel hop", "rear wheel hop"}
    # wheel hop: the wheel on suspension and tyre springs, the body nearly still
    for axle in ("f", "r"):
        estimate = undamped_hz(p[f"ks{axle}"] + p[f"kt{axle}"], p[f"mu{axle}"])
        label = ("front" if axle == "f" else "rear") + " wheel hop"
        assert abs(modes[label].frequency_hz / estimate - 1) < 0.05


def test_half_car_modes_and_the_anti_roll_bar(models):
    half = models["half_car_roll_4dof"]
    rows = analysis.mode_table(half, karb=30000.0)
    labels = [r["label"] for r in rows]
    assert labels[0].startswith("static: anti-roll bar")
    assert {"bounce", "roll", "wheel hop", "wheel tramp"} <= set(labels)
    by = {r["label"]: r for r in rows}
    assert by["wheel tramp"]["frequency_hz"] > by["wheel hop"]["frequency_hz"]
    soft = {r["label"]: r for r in analysis.mode_table(half, karb=0.0)}
    assert soft["roll"]["frequency_hz"] < by["roll"]["frequency_hz"]
    assert by["roll"]["shares"]["roll"] > 0.5


def test_full_car_static_modes_and_warp(models):
    car = models["full_car_7dof"]
    labels = [m.label for m in analysis.labelled_modes(car)]
    assert labels[:3] == ["static: road warp held by the springs"] + \
        ["static: anti-roll bar twist (not excited by the road)"] * 2
    assert set(labels[3:6]) == {"bounce", "pitch", "roll"}
    # front and rear corners alike: the wheel modes are four-wheel patterns, warp among them
    same = dict(mur=car.defaults["muf"], ksr=car.defaults["ksf"], csr=car.defaults["csf"])
    patterns = {m.label for m in analysis.labelled_modes(car, **same)}
    assert {"warp", "wheel hop (all wheels)", "wheel pitch", "wheel roll"} <= patterns


# -------------------------------------------------------------------------- frequency


def test_transmissibility_is_one_at_zero_frequency(models):
    for model in models.values():
        speed = 20.0 if model.info["rear"] else None
        assert analysis.transmissibility(model, [0.0], speed=speed)[0] == \
            pytest.approx(1.0, abs=1e-12)


def test_quarter_car_transmissibility_is_newtons(models):
    model = models["quarter_car_2dof"]
    f = np.array([0.2, 1.1, 3.0, 9.0, 40.0])
    H = newton_transfer(*quarter2_newton(model.defaults), f)[:, 0, 0]
    assert np.allclose(analysis.transmissibility(model, f), np.abs(H), rtol=1e-9, atol=0)


def test_delayed_rear_input_in_frequency_domain_is_exact(models):
    model = models["pitch_plane_4dof"]
    speed, f = 15.0, np.linspace(0.1, 25.0, 60)
    tau = (model.defaults["a"] + model.defaults["b"]) / speed
    H = newton_transfer(*pitch_newton(model.defaults), f)
    for output, coordinate in (("v_body", 0), ("v_pitch", 1), ("v_wheel_r", 3)):
        expected = H[:, coordinate, 0] + np.exp(-2j * np.pi * f * tau) * H[:, coordinate, 1]
        found = analysis.road_frequency_response(model, f, output, speed=speed)
        assert np.allclose(found, expected, rtol=1e-9, atol=1e-12 * np.abs(expected).max())


def test_roll_excitation_moves_no_bounce(models):
    half = models["half_car_roll_4dof"]
    f = np.linspace(0.2, 15.0, 30)
    bounce = analysis.road_frequency_response(half, f, "v_body", excitation="roll")
    roll = analysis.road_frequency_response(half, f, "v_roll", excitation="roll")
    assert np.abs(bounce).max() < 1e-12 * np.abs(roll).max()
    with pytest.raises(ParameterError, match="velocity"):
        analysis.transmissibility(half, f, "a_body")
    with pytest.raises(ParameterError, match="roll"):
        analysis.transmissibility(models["quarter_car_2dof"], f, excitation="roll")


# ------------------------------------------------------------------------- time domain


def test_rear_wheels_get_the_front_road_exactly_a_wheelbase_later(models):
    model = models["pitch_plane_4dof"]
    speed = 10.0  # tau = 2.87 m / 10 m/s = 287 samples at 1 kHz
    r = analysis.bump_response(model, speed=speed, duration=2.0, fs=1000.0)
    lag, peak = 287, np.abs(r["v_rf"]).max()
    assert np.allclose(r["v_rr"][lag:], r["v_rf"][:-lag], rtol=0, atol=1e-12 * peak)
    assert np.allclose(r["z_road_r"][lag:], r["z_road_f"][:-lag], rtol=0, atol=1e-15)
    assert np.all(r["z_road_r"][:lag] == 0.0) and r["z_road_r"].max() > 0.049


def test_displacements_from_deflections_equal_integrated_velocities(models):
    # the response is exact for a road velocity linear between samples; a fine grid keeps
    # that (and the trapezoid rule here) well below the tolerance
    model = models["full_car_7dof"]
    r = analysis.bump_response(model, duration=1.5, fs=20000.0, sides="left")
    for z, v in (("z_body", "v_body"), ("theta", "v_pitch"), ("phi", "v_roll"),
                 ("z_body_fl", "v_body_fl"), ("z_wheel_rr", "v_wheel_rr")):
        integral = cumulative_trapezoid(r[v], r.t, initial=0.0)
        assert np.max(np.abs(r[z] - integral)) < 1e-4 * np.max(np.abs(r[z])), z


def test_step_response_settles_on_the_step(models):
    for model in models.values():
        r = analysis.step_response(model, height=0.02, speed=10.0, duration=8.0, fs=200.0)
        assert r["z_body"][-1] == pytest.approx(0.02, abs=2e-5)
        for name in ("theta", "phi"):
            if name in r.outputs:
                assert abs(r[name][-1]) < 1e-5


def test_bump_response_matches_an_independent_ode_solution(models):
    """Full car, random parameters and a bump under the left wheels only: the bond-graph
    model's exact discrete solution against solve_ivp on the hand-assembled M, C, K."""
    model = models["full_car_7dof"]
    rng = np.random.default_rng(11)
    p = {k: v * float(np.exp(rng.uniform(-0.3, 0.3))) for k, v in model.defaults.items()}
    p.update(karbf=12000.0, karbr=6000.0)
    speed, height, length, t0 = 8.0, 0.04, 0.6, 0.05
    tau = (p["a"] + p["b"]) / speed
    # exact discrete solution for a road velocity linear between samples: at 10 kHz the
    # bump's velocity is that to a few parts in 1e5
    r = analysis.bump_response(model, height, length, speed, duration=2.0, fs=10000.0, t0=t0,
                               sides="left", **p)
    M, C, K, Kr, Cr = full_newton(p)
    bump = roads.bump(height, length, speed, t0)
    rear = bump.delayed(tau)

    def road(t):
        z = np.array([bump.displacement(t), 0.0, rear.displacement(t), 0.0])
        v = np.array([bump.velocity(t), 0.0, rear.velocity(t), 0.0])
        return z, v

    def rhs(t, y):
        x, v = y[:7], y[7:]
        z, zdot = road(t)
        return np.concatenate([v, np.linalg.solve(M, Kr @ z + Cr @ zdot - K @ x - C @ v)])

    breaks = sorted({0.0, t0, t0 + length / speed, t0 + tau, t0 + tau + length / speed, 2.0})
    times, states = [], []
    for start, stop in zip(breaks, breaks[1:], strict=False):  # the input is smooth between
        y0 = states[-1][:, -1] if states else np.zeros(14)
        grid = r.t[(r.t >= start) & (r.t < stop)]
        sol = solve_ivp(rhs, (start, stop), y0, t_eval=grid, rtol=1e-10, atol=1e-13,
                        method="DOP853", dense_output=True)
        times.append(grid)
        states.append(np.column_stack([sol.y, sol.sol(stop)]))
    newton = np.concatenate([s[:, :-1] for s in states], axis=1)
    assert np.concatenate(times).size == r.t.size - 1
    for name, row in (("z_body", 0), ("theta", 1), ("phi", 2), ("z_wheel_fl", 3)):
        found = r[name][:-1]
        assert np.max(np.abs(found - newton[row])) < 1e-4 * np.max(np.abs(newton[row])), name


# ------------------------------------------------------------------------- random road


def test_one_dof_rms_closed_forms(models):
    model = models["quarter_car_1dof"]
    p, W = model.defaults, roads.white_velocity_intensity("C", 20.0)
    ms = analysis.ride_rms(model, "C", 20.0)
    # spring deflection / road velocity = m s / (m s^2 + c s + k): variance W m / (2 c)
    assert ms.values["susp"] == pytest.approx(W * p["m"] / (2 * p["c"]), rel=1e-9)
    assert ms.values["a_body"] == np.inf and "D" in ms.reasons["a_body"]
    with pytest.raises(ParameterError, match="n_min"):
        analysis.ride_rms(model, "C", 20.0, outputs=["z_body"])
    wc = 2 * np.pi * 0.011 * 20.0
    filtered = analysis.ride_rms(model, "C", 20.0, outputs=["z_road", "z_body"], n_min=0.011)
    assert filtered.values["z_road"] == pytest.approx(W / (2 * wc), rel=1e-9)
    assert np.isfinite(filtered.values["z_body"])


def test_lyapunov_rms_matches_a_long_simulation_on_an_iso_road(models):
    model = models["quarter_car_2dof"]
    names = ["a_body", "susp", "tyre"]
    expected = analysis.ride_rms(model, "C", 20.0, outputs=names).rms
    road = roads.iso8608_road("C", 20.0, 100.0, seed=3)  # repeats every 100 s
    t = np.arange(0.0, 200.0, 1 / 200.0)
    r = analysis.road_response(model, road, t)
    steady = t >= 100.0  # one whole period of the periodic steady state
    found = {name: np.sqrt(np.mean(r[name][steady] ** 2)) for name in names}
    # the synthetic road has no waves shorter than 1/2.83 m (56.6 Hz at 20 m/s): the tyre
    # deflection, which sees them most, comes out some 3 % low
    assert found["a_body"] == pytest.approx(expected["a_body"], rel=0.02)
    assert found["susp"] == pytest.approx(expected["susp"], rel=0.02)
    assert found["tyre"] == pytest.approx(expected["tyre"], rel=0.04)


def test_pade_delay_rms_converges_to_the_exact_delay(models):
    """Pitch plane: Lyapunov with a Pade rear delay against 2 W int |H_f + e^-jwt H_r|^2 df
    with the exact delay and Newton's transfer functions."""
    model = models["pitch_plane_4dof"]
    speed, p = 20.0, model.defaults
    W, tau = roads.white_velocity_intensity("C", speed), (p["a"] + p["b"]) / speed
    f = np.concatenate([np.linspace(0.0, 60.0, 60001), np.geomspace(60.0, 3e4, 20000)[1:]])
    H = newton_transfer(*pitch_newton(p), f)
    s = 2j * np.pi * f
    delayed = H[:, :, 0] + np.exp(-s * tau)[:, None] * H[:, :, 1]
    exact = {
        "a_body": 2 * W * np.trapezoid(np.abs(s * delayed[:, 0]) ** 2, f),
        "a_pitch": 2 * W * np.trapezoid(np.abs(s * delayed[:, 1]) ** 2, f),
    }
    errors = {}
    for order in (2, 10):
        ms = analysis.ride_rms(model, "C", speed, outputs=list(exact), pade_order=order)
        errors[order] = max(abs(ms.values[k] / exact[k] - 1) for k in exact)
    assert errors[10] < 0.005 and errors[10] < errors[2]


def test_symmetric_full_car_on_identical_tracks_has_the_pitch_plane_rms(models):
    car = models["full_car_7dof"]
    bicycle_params = {k: car.defaults[k] for k in ("ms", "Iy", "a", "b")}
    for axle in ("f", "r"):
        for k in ("mu", "ks", "cs", "kt"):
            bicycle_params[f"{k}{axle}"] = 2 * car.defaults[f"{k}{axle}"]
    full = analysis.ride_rms(car, "C", 20.0, outputs=["a_body", "a_pitch", "a_roll", "susp_fl"])
    bicycle = analysis.ride_rms(models["pitch_plane_4dof"], "C", 20.0,
                                outputs=["a_body", "a_pitch", "susp_f"], **bicycle_params)
    assert full.values["a_body"] == pytest.approx(bicycle.values["a_body"], rel=1e-8)
    assert full.values["a_pitch"] == pytest.approx(bicycle.values["a_pitch"], rel=1e-8)
    assert full.values["susp_fl"] == pytest.approx(bicycle.values["susp_f"], rel=1e-8)
    assert full.values["a_roll"] < 1e-20
    independent = analysis.ride_rms(car, "C", 20.0, outputs=["a_roll", "susp_fl"],
                                    correlation="independent")
    assert independent.values["a_roll"] > 0.1 and np.isfinite(independent.values["susp_fl"])


# ------------------------------------------------------------------ sprung against unsprung


@pytest.mark.parametrize("quantity", ["displacement", "velocity", "acceleration"])
def test_sprung_unsprung_table_is_complete_and_nan_free(models, quantity):
    table = analysis.compare_sprung_unsprung("C", 20.0, quantity, models=models)
    assert [row["model"] for row in table.rows] == list(models)
    for row in table.rows:
        for value in row.values():
            assert not (isinstance(value, float) and np.isnan(value))
    one = table.rows[0]
    assert one["unsprung"] == "not applicable" and one["holds"] == "not applicable"
    quarter = table.rows[1]
    names = {"displacement": ("z_body", "z_wheel"), "velocity": ("v_body", "v_wheel"),
             "acceleration": ("a_body", "a_wheel")}[quantity]
    ms = analysis.ride_rms(models["quarter_car_2dof"], "C", 20.0, outputs=list(names),
                           n_min=0.011).values
    assert quarter["sprung_cg"] == pytest.approx(ms[names[0]], rel=1e-12)
    assert quarter["unsprung"] == pytest.approx(ms[names[1]], rel=1e-12)
    assert quarter["holds"] == (ms[names[0]] < ms[names[1]])
    assert f"{quantity}" in str(table)


def test_ride_models_share_derivations_but_not_defaults():
    first, second = analysis.ride_models(), analysis.ride_models()
    first["quarter_car_2dof"].defaults["ms"] = 1.0
    assert second["quarter_car_2dof"].defaults["ms"] == 300.0
    assert first["full_car_7dof"].equations() is second["full_car_7dof"].equations()
    table = analysis.compare_sprung_unsprung(quantity="velocity",
                                             models=[second["quarter_car_2dof"]])
    assert [row["model"] for row in table.rows] == ["quarter_car_2dof"]


def test_full_car_on_independent_tracks_against_the_exact_delay_integral(models):
    """The warp mode (a zero eigenvalue) is excited by independent tracks, but the front road
    minus the same road a wheelbase later has no DC part, so the deflections stay finite:
    Lyapunov with Pade delays against 2 W int (|H_left|^2 + |H_right|^2) df, exact delay."""
    model = models["full_car_7dof"]
    p = dict(model.defaults, karbf=15000.0, karbr=5000.0)
    speed = 20.0
    W, tau = roads.white_velocity_intensity("C", speed), (p["a"] + p["b"]) / speed
    f = np.concatenate([np.linspace(1e-4, 60.0, 60000), np.geomspace(60.0, 3e4, 20000)[1:]])
    H = newton_transfer(*full_newton(p), f)
    s = 2j * np.pi * f
    travel = np.einsum("i,fij->fj", [-1.0, p["a"], -p["tf"] / 2, 1.0, 0, 0, 0], H) / s[:, None]
    left = travel[:, 0] + np.exp(-s * tau) * travel[:, 2]    # fl and rl on the left track
    right = travel[:, 1] + np.exp(-s * tau) * travel[:, 3]
    exact = 2 * W * np.trapezoid(np.abs(left) ** 2 + np.abs(right) ** 2, f)
    ms = analysis.ride_rms(model, "C", speed, outputs=["susp_fl"], correlation="independent",
                           **p)
    assert ms.values["susp_fl"] == pytest.approx(exact, rel=1e-5)
