"""Activity against power integrals worked out by hand, and against an independent run.

The free decay of a mass-spring-damper from a deflection X (no force) has, with
sigma = c/2m, omega^2 = k/m, omega_d^2 = omega^2 - sigma^2 and r = exp(-2 pi sigma/omega_d):

* x = X e^(-sigma t) (cos omega_d t + sigma/omega_d sin omega_d t), v = -X omega^2/omega_d
  e^(-sigma t) sin omega_d t;
* the spring's energy k x^2/2 falls from k X^2/2 to 0 and rises to k x_k^2/2 at every
  turning point t_k = k pi/omega_d, where |x_k| = X e^(-sigma t_k): so over [0, inf)
  integral |P_C| = k X^2/2 (1 + 2 (r + r^2 + ...)) = k X^2/2 (1 + r)/(1 - r);
* the kinetic energy m v^2/2 rises from 0 to a peak and falls back to 0 in every half
  period; the peaks are at tan(omega_d t) = omega_d/sigma, each r times the one before:
  integral |P_I| = 2 KE_0/(1 - r) with KE_0 the first peak;
* the damper dissipates everything stored: integral P_R = k X^2/2.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from bondgraph_teach.analysis.activity import Scenario, activity, run
from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.equations import state_equations
from bondgraph_teach.teaching.examples import mass_spring_damper
from bondgraph_teach.vehicles import full_car_7dof, quarter_car_2dof, scenarios

M, K, C, X = 2.0, 50.0, 1.0, 0.1


def free_decay_closed_form() -> dict[str, float]:
    sigma, w = C / (2 * M), math.sqrt(K / M)
    wd = math.sqrt(w**2 - sigma**2)
    r = math.exp(-2 * math.pi * sigma / wd)
    t0 = math.atan(wd / sigma) / wd
    ke0 = 0.5 * M * (X * w**2 / wd) ** 2 * math.exp(-2 * sigma * t0) * math.sin(wd * t0) ** 2
    stored = 0.5 * K * X**2
    return {"spring": stored * (1 + r) / (1 - r), "mass": 2 * ke0 / (1 - r), "damper": stored}


def free_decay(graph) -> Scenario:
    # 60 s: e^(-2 sigma T) = e^(-30); 60001 samples, about 1200 a period
    return Scenario(np.linspace(0.0, 60.0, 60001), {"F": 0.0}, {"m": M, "k": K, "c": C},
                    x0={"q_spring": X}, name="free decay")


def test_free_decay_matches_the_closed_form():
    g = mass_spring_damper()
    act = activity(g, free_decay(g))
    expected = free_decay_closed_form()
    for element, value in expected.items():
        assert act.elements[element] == pytest.approx(value, rel=1e-5), element
    assert act.elements["force"] == 0.0
    assert sum(act.index.values()) == pytest.approx(1.0)
    assert act.ranked()[0][0] == "spring"


def test_nonlinear_path_gives_the_same_closed_form():
    g = mass_spring_damper()
    g["damper"].law = g["damper"].param * g["damper"].law_variable  # linear, written as a law
    act = activity(g, free_decay(g))
    assert not state_equations(g).is_linear
    for element, value in free_decay_closed_form().items():
        assert act.elements[element] == pytest.approx(value, rel=1e-4), element


def test_element_activities_are_the_integrals_of_their_bond_powers():
    """Independent path: efforts and flows as linear outputs of the package's model."""
    model = quarter_car_2dof(ct=200.0)
    s = scenarios.bump(model)
    act = activity(model, s)
    g = model.graph
    one_ports = [e for e in g.elements.values() if e.is_one_port]
    outputs = {}
    for el in one_ports:
        outputs[f"e_{el.id}"] = ("effort", el.bonds[0])
        outputs[f"f_{el.id}"] = ("flow", el.bonds[0])
    eq = state_equations(g, outputs=outputs, inputs=["v_r"])
    values = model.parameters()
    lm = eq.linear({p.name: values[p.name] for p in eq.parameters})
    r = lm.time_response(s.t, s.inputs["v_r"])
    total = 0.0
    for el in one_ports:
        power = np.abs(r[f"e_{el.id}"] * r[f"f_{el.id}"])
        a = float(np.sum((power[1:] + power[:-1]) / 2 * np.diff(s.t)))
        assert act.elements[el.id] == pytest.approx(a, rel=1e-9, abs=1e-9), el.id
        if el.type in ("I", "C", "R"):
            total += a
    assert act.total == pytest.approx(total, rel=1e-9)
    assert act.elements["tyre_damper"] > 0


def test_road_holding_elements_lead_on_a_bump():
    model = quarter_car_2dof()
    act = activity(model, scenarios.bump(model))
    top = [e for e, _, _ in act.ranked()[:2]]
    assert top == ["tyre", "wheel"]
    assert act.index["tyre_damper"] == 0.0  # ct = 0 in the default set


def test_full_car_left_and_right_alike_on_identical_tracks():
    model = full_car_7dof()
    act = activity(model, scenarios.iso_road(model, "C", 20.0, 2.0))
    assert act.elements["tyre_fl"] == pytest.approx(act.elements["tyre_fr"], rel=1e-9)
    assert act.index["roll"] < 1e-20
    one_side = activity(model, scenarios.bump(model, sides="left"))
    assert one_side.index["roll"] > 1e-3


def test_single_track_step_steer_runs_the_nonlinear_equations():
    from bondgraph_teach.vehicles import single_track

    car = single_track()
    act = activity(car, scenarios.step_steer(car, 2.0))
    assert act.ranked()[0][0] == "tyre_f"
    traj = act.trajectory
    # steady yaw rate of the linear bicycle: r/delta = u / (L + K u^2) with K in rad/(m/s^2)
    values = car.parameters()
    L = values["a"] + values["b"]
    K_us = values["m"] / L * (values["b"] / values["Cf"] - values["a"] / values["Cr"])
    r_ss = values["u"] / (L + K_us * values["u"] ** 2) * math.radians(2.0)
    assert traj["p_r"][-1] / values["Iz"] == pytest.approx(r_ss, rel=1e-3)


def test_table_and_errors():
    g = mass_spring_damper()
    act = activity(g, free_decay(g))
    text = str(act)
    assert "spring" in text and "index" in text
    assert "<table>" in act._repr_html_()
    with pytest.raises(ParameterError, match="not inputs"):
        run(g, Scenario([0.0, 1.0], {"G": 1.0}, {"m": 1, "k": 1, "c": 1}))
    with pytest.raises(ParameterError, match="increasing"):
        Scenario([1.0, 0.0])
    with pytest.raises(ParameterError, match="keep"):
        act.removable(keep=1.5)
