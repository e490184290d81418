"""The page-computed figures compute what the package computes.

For every ride model and random parameter draws, the JavaScript generated from the derived
state equations (``views/page_code.py``) and the browser kernel (``views/js/linear_kernel.js``)
are run in Node; eigenvalues, frequency responses, time responses and mean squares must
agree with :class:`~bondgraph_teach.analysis.LinearModel` to 1e-9 relative.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

import bondgraph_teach as bgt
from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.views.page_code import model_javascript, model_spec

RUNNER = Path(__file__).parent / "js" / "run_kernel.js"
NODE = shutil.which("node")
pytestmark = pytest.mark.skipif(NODE is None, reason="node is not installed")

BUILDERS = {
    "quarter car 1 DOF": bgt.vehicles.quarter_car_1dof,
    "quarter car 2 DOF": bgt.vehicles.quarter_car_2dof,
    "pitch plane": bgt.vehicles.pitch_plane_4dof,
    "half car": bgt.vehicles.half_car_roll_4dof,
    "full car": bgt.vehicles.full_car_7dof,
}
RTOL = 1e-9


def _draws(model, count: int, rng: np.random.Generator) -> list[dict[str, float]]:
    """The defaults, then parameters scaled by 0.5 to 2 (damping may become zero-free)."""
    draws = [dict(model.defaults)]
    for _ in range(count - 1):
        values = {}
        for name, value in model.defaults.items():
            if value == 0.0 and name in model.nonnegative:
                value = float(rng.uniform(0, 50.0))  # a little tyre damping or a soft bar
            values[name] = value * float(np.exp(rng.uniform(np.log(0.5), np.log(2.0))))
        draws.append(values)
    return draws


def _run_node(cases: list[dict]) -> list[dict]:
    done = subprocess.run([NODE, str(RUNNER)], input=json.dumps(cases), capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def _relative(a: np.ndarray, b: np.ndarray) -> float:
    scale = max(np.abs(b).max(), 1e-300)
    return float(np.abs(a - b).max() / scale)


@pytest.fixture(scope="module")
def results():
    rng = np.random.default_rng(20261216)
    freqs = np.concatenate([[0.0], np.logspace(-1, np.log10(40.0), 60)])
    t = np.linspace(0.0, 3.0, 301)
    out = {}
    for name, build in BUILDERS.items():
        model = build()
        eq = model.equations()
        code = model_javascript(eq)
        used = {p.name for p in eq.parameters}
        cases, models = [], []
        for draw in _draws(model, 4, rng):
            params = {k: v for k, v in draw.items() if k in used}
            lm = eq.linear(params)
            U = np.column_stack([np.sin(2 * np.pi * (1 + j) * t) * (t < 1.0)
                                 for j in range(lm.n_inputs)])
            cases.append({"code": code, "params": params, "freqs": freqs.tolist(),
                          "t": t.tolist(), "U": U.tolist(), "W": [1.0] * lm.n_inputs,
                          "rows": list(range(lm.n_outputs)), "input": 0, "output": 0})
            models.append((lm, U))
        out[name] = (models, _run_node(cases), freqs, t)
    return out


@pytest.mark.parametrize("name", BUILDERS)
def test_eigenvalues_agree(results, name):
    models, answers, _, _ = results[name]
    for (lm, _), got in zip(models, answers, strict=True):
        expected = lm.eigenvalues()
        js = np.array(got["eig_re"]) + 1j * np.array(got["eig_im"])
        # match each package eigenvalue to the nearest page eigenvalue
        error = max(np.abs(js - lam).min() / max(abs(lam), 1.0) for lam in expected)
        assert len(js) == len(expected) and error < RTOL, (name, error)


@pytest.mark.parametrize("name", BUILDERS)
def test_natural_frequencies_and_damping_agree(results, name):
    models, answers, _, _ = results[name]
    for (lm, _), got in zip(models, answers, strict=True):
        page = sorted((m["frequencyHz"], m["dampingRatio"]) for m in got["modes"]
                      if m["kind"] == "oscillatory")
        assert len(page) == len(lm.natural_frequencies()), name
        np.testing.assert_allclose([f for f, _ in page], lm.natural_frequencies(), rtol=RTOL)
        np.testing.assert_allclose([z for _, z in page], lm.damping_ratios(), rtol=1e-8)


@pytest.mark.parametrize("name", BUILDERS)
def test_frequency_responses_agree(results, name):
    models, answers, freqs, _ = results[name]
    for (lm, _), got in zip(models, answers, strict=True):
        H = lm.frequency_response(freqs, 0, 0)
        js = np.array(got["H_re"], float) + 1j * np.array(got["H_im"], float)
        assert _relative(js, H) < RTOL, name


@pytest.mark.parametrize("name", BUILDERS)
def test_time_responses_agree(results, name):
    models, answers, _, t = results[name]
    for (lm, U), got in zip(models, answers, strict=True):
        expected = lm.time_response(t, U).y
        js = np.array(got["Y"])
        for k in range(expected.shape[1]):  # each output relative to its own size
            assert _relative(js[:, k], expected[:, k]) < RTOL, (name, lm.outputs[k])


@pytest.mark.parametrize("name", BUILDERS)
def test_mean_squares_under_white_noise_agree(results, name):
    models, answers, _, _ = results[name]
    for (lm, _), got in zip(models, answers, strict=True):
        expected = lm.mean_square_response(1.0)
        for k, output in enumerate(lm.outputs):
            value, js = expected[output], got["ms"][k]
            if np.isinf(value):
                assert js == "Infinity", (name, output)
            else:
                assert not isinstance(js, str), (name, output, js)
                assert abs(js - value) <= RTOL * value + 1e-300, (name, output, js, value)


def test_the_generated_code_reads_parameters_by_name_and_names_bad_outputs():
    eq = bgt.vehicles.quarter_car_1dof().equations()
    code = model_javascript(eq, outputs=["a_body"])
    assert 'p["m"]' in code and "q: 1" in code
    assert model_spec(eq, outputs=["a_body"])["outputs"] == ["a_body"]
    with pytest.raises(ParameterError, match="unknown output 'a_wheel'"):
        model_javascript(eq, outputs=["a_wheel"])


def test_integrated_outputs_are_displacements_computed_exactly_in_the_page():
    from scipy.integrate import cumulative_trapezoid

    from bondgraph_teach.views.page_figure import _numeric_model

    model = bgt.vehicles.quarter_car_2dof()
    eq = model.equations()
    integrals = {"z_body": "v_body", "z_road": "v_r"}
    values = {p.name: model.defaults[p.name] for p in eq.parameters}
    lm = _numeric_model(eq, integrals, values)
    t = np.linspace(0.0, 2.0, 2001)
    u = bgt.roads.bump(0.05, 2.0, 10.0, t0=0.1).velocity(t)
    expected = lm.time_response(t, u)
    # the integrals are the integrals: trapezoid of the velocities, to the grid's accuracy
    for name, rate in integrals.items():
        rate_samples = u if rate == "v_r" else expected[rate]
        np.testing.assert_allclose(expected[name], cumulative_trapezoid(rate_samples, t,
                                                                      initial=0.0),
                                   atol=1e-4 * np.abs(expected[name]).max())
    assert abs(expected["z_road"][-1] - 0.0) < 1e-9 and expected["z_road"].max() > 0.049
    case = {"code": model_javascript(eq, integrals=integrals), "params": values,
            "freqs": [1.0], "t": t[::10].tolist(), "U": [[x] for x in u[::10]],
            "W": [1.0], "rows": [], "input": 0, "output": 0}
    got = np.array(_run_node([case])[0]["Y"])
    coarse = lm.time_response(t[::10], u[::10])
    for k, name in enumerate(lm.outputs):
        assert _relative(got[:, k], coarse[name]) < RTOL, name


ROAD_RUNNER = Path(__file__).parent / "js" / "run_road.js"


def _road_cases(rng: np.random.Generator):
    """Every ride model, random parameters and speeds, both track correlations and both
    roads (white road velocity; first-order cut-off n_min): the page's mean squares of the
    default RMS outputs next to :func:`~bondgraph_teach.vehicles.ride_random.ride_rms`."""
    from bondgraph_teach.vehicles.ride_random import _default_rms_outputs, ride_rms, road_layout

    cases, expected = [], []
    for name, build in BUILDERS.items():
        model = build()
        eq = model.equations()
        code = model_javascript(eq)
        used = {p.name for p in eq.parameters}
        outputs = list(eq.outputs)
        names = [o for o in _default_rms_outputs(model) if o in outputs]
        sided = any(c["side"] for c in model.info["corners"].values())
        draws = _draws(model, 2, rng)
        settings = [("identical", None), ("independent" if sided else "identical", 0.011)]
        for draw, (correlation, n_min) in zip(draws, settings, strict=True):
            speed = float(rng.uniform(5.0, 40.0))
            params = {k: v for k, v in draw.items() if k in used}
            layout = road_layout(model, correlation=correlation, pade_order=6, n_min=n_min)
            W = bgt.roads.white_velocity_intensity("C", speed)
            cases.append({"code": code, "params": params, "layout": layout, "speed": speed,
                          "W": W, "rows": [outputs.index(o) for o in names]})
            ms = ride_rms(model, "C", speed, outputs=names, correlation=correlation,
                          pade_order=6, n_min=n_min, **params)
            expected.append((name, correlation, n_min, names, ms.values))
    return cases, expected


def test_mean_squares_on_an_iso_road_agree_with_ride_rms():
    cases, expected = _road_cases(np.random.default_rng(8608))
    done = subprocess.run([NODE, str(ROAD_RUNNER)], input=json.dumps(cases),
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    for got, (name, correlation, n_min, names, values) in zip(json.loads(done.stdout), expected,
                                                              strict=True):
        largest = max(v for v in values.values() if np.isfinite(v))
        for output, js in zip(names, got, strict=True):
            value = values[output]
            if not isinstance(js, str) and max(value, js) < 1e-18 * largest:
                continue  # zero but for rounding (roll on identical tracks): both say so
            if np.isinf(value):
                assert js == "Infinity", (name, output, js)
                continue
            assert not isinstance(js, str), (name, correlation, n_min, output, js)
            assert abs(js - value) <= RTOL * value, (name, correlation, n_min, output, js, value)


RICCATI_RUNNER = Path(__file__).parent / "js" / "run_riccati.js"


def _lqr_cases(count: int, rng: np.random.Generator):
    """The LQR page's problem: weights log-uniform over its slider ranges, plant parameters
    scaled by 0.5 to 2, and what the package designs for them (python-control)."""
    from bondgraph_teach.vehicles.control import closed_loop, lqr, lqr_gain, lqr_problem
    from bondgraph_teach.views.control_page_figures import FORCE_WEIGHT, lqr_page

    figure = lqr_page()
    ranges = {s["name"]: (s["lo"], s["hi"]) for s in figure.config["sliders"]}
    plant = bgt.vehicles.quarter_car_2dof(active=True)
    eq = plant.equations()
    code = model_javascript(eq)
    used = {p.name for p in eq.parameters}
    cases, expected = [], []
    for draw in _draws(plant, count, rng):
        params = {k: v for k, v in draw.items() if k in used}
        w = {k: float(np.exp(rng.uniform(*np.log(ranges[k])))) for k in ("w_susp", "w_tyre")}
        params.update(w, lqr_on=1.0)
        weights = {"a_body": 1.0, "susp": w["w_susp"], "tyre": w["w_tyre"]}
        lm = plant.linear(**{k: params[k] for k in used})
        problem = lqr_problem(lm, weights, FORCE_WEIGHT)
        closed = closed_loop(plant, lqr(weights, FORCE_WEIGHT)).linear(
            **{k: params[k] for k in used})
        speed = float(rng.uniform(5.0, 40.0))
        intensity = bgt.roads.white_velocity_intensity("C", speed)
        rows = [closed.outputs.index(o) for o in ("a_body", "susp", "tyre")]
        cases.append({"code": code, "params": params, "design": figure.config["design"],
                      "W": [intensity], "rows": rows})
        expected.append((problem, lqr_gain(problem), closed, intensity))
    return cases, expected


@pytest.fixture(scope="module")
def lqr_results():
    cases, expected = _lqr_cases(12, np.random.default_rng(2631))
    done = subprocess.run([NODE, str(RICCATI_RUNNER)], input=json.dumps(cases),
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout), expected


def test_the_page_lqr_gain_is_the_packages(lqr_results):
    answers, expected = lqr_results
    for got, (_, K, _, _) in zip(answers, expected, strict=True):
        assert _relative(np.array(got["K"]), K.ravel()) < RTOL, (got["K"], K)


def test_the_page_riccati_solution_solves_the_riccati_equation(lqr_results):
    import scipy.linalg as sla

    answers, expected = lqr_results
    for got, (pb, _, _, _) in zip(answers, expected, strict=True):
        P = np.array(got["P"])
        # the residual, computed here independently of the page
        L = P @ pb.B + pb.N
        residual = pb.A.T @ P + P @ pb.A - L @ np.linalg.solve(pb.R, L.T) + pb.Q
        scale = 2 * np.linalg.norm(pb.A.T @ P) + np.linalg.norm(pb.Q)
        assert np.linalg.norm(residual) < 1e-12 * scale and got["residual"] < 1e-13
        assert np.all(np.linalg.eigvalsh(0.5 * (P + P.T)) > 0)  # the stabilising solution
        S = sla.solve_continuous_are(pb.A, pb.B, pb.Q, pb.R, s=pb.N)
        assert _relative(P, S) < 1e-8
        assert got["start"] == "hamiltonian" and got["steps"] <= 4


def test_the_page_closed_loop_has_the_packages_eigenvalues_and_rms(lqr_results):
    answers, expected = lqr_results
    for got, (_, _, closed, intensity) in zip(answers, expected, strict=True):
        js = np.array(got["eig_re"]) + 1j * np.array(got["eig_im"])
        lam = closed.eigenvalues()
        assert np.all(lam.real < 0)
        error = max(np.abs(js - x).min() / abs(x) for x in lam)
        assert len(js) == len(lam) and error < RTOL, error
        ms = closed.mean_square_response(intensity, outputs=["a_body", "susp", "tyre"])
        np.testing.assert_allclose(got["ms"], [ms.values[k] for k in ("a_body", "susp", "tyre")],
                                   rtol=RTOL)


def test_the_page_lqr_switched_off_is_the_passive_car():
    from bondgraph_teach.views.control_page_figures import lqr_page

    figure = lqr_page()
    plant = bgt.vehicles.quarter_car_2dof(active=True)
    eq = plant.equations()
    params = {p.name: plant.defaults[p.name] for p in eq.parameters}
    params.update(w_susp=1e3, w_tyre=1e4, lqr_on=0.0)
    case = {"code": model_javascript(eq), "params": params, "design": figure.config["design"],
            "W": [1.0], "rows": [0]}
    done = subprocess.run([NODE, str(RICCATI_RUNNER)], input=json.dumps([case]),
                          capture_output=True, text=True, timeout=60)
    got = json.loads(done.stdout)[0]
    assert got["K"] == [0.0, 0.0, 0.0, 0.0]
    passive = bgt.vehicles.quarter_car_2dof().linear().eigenvalues()
    js = np.array(got["eig_re"]) + 1j * np.array(got["eig_im"])
    assert max(np.abs(js - x).min() / abs(x) for x in passive) < RTOL


def test_the_page_lqr_design_holds_over_the_whole_slider_box():
    """Corners and inside of the LQR page's sliders (weights and damper, 4 x 4 x 4): the
    Hamiltonian start always works, and Newton lands on python-control's gain."""
    import itertools

    from bondgraph_teach.vehicles.control import lqr_gain, lqr_problem
    from bondgraph_teach.views.control_page_figures import FORCE_WEIGHT, lqr_page

    figure = lqr_page()
    sliders = {s["name"]: s for s in figure.config["sliders"]}
    plant = bgt.vehicles.quarter_car_2dof(active=True)
    eq = plant.equations()
    code = model_javascript(eq)
    cases, expected = [], []
    grids = [np.geomspace(sliders[n]["lo"], sliders[n]["hi"], 4)
             for n in ("w_susp", "w_tyre", "cs")]
    for w_s, w_t, cs in itertools.product(*grids):
        params = {p.name: plant.defaults[p.name] for p in eq.parameters}
        params.update(cs=cs, w_susp=w_s, w_tyre=w_t, lqr_on=1.0)
        cases.append({"code": code, "params": params, "design": figure.config["design"],
                      "W": [1.0], "rows": [0]})
        problem = lqr_problem(plant.linear(cs=cs), {"a_body": 1.0, "susp": w_s, "tyre": w_t},
                              FORCE_WEIGHT)
        expected.append(lqr_gain(problem).ravel())
    done = subprocess.run([NODE, str(RICCATI_RUNNER)], input=json.dumps(cases),
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    for got, K in zip(json.loads(done.stdout), expected, strict=True):
        assert got["start"] == "hamiltonian" and got["residual"] < 1e-13
        assert _relative(np.array(got["K"]), K) < RTOL
