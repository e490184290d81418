"""H2 and H-infinity synthesis (python-control with slycot, an optional extra): skipped
with a message when slycot is missing."""

from __future__ import annotations

import numpy as np
import pytest

from bondgraph_teach.inputs import roads
from bondgraph_teach.vehicles import quarter_car_2dof
from bondgraph_teach.vehicles.control import closed_loop, have_slycot, lqr, synthesise

pytestmark = pytest.mark.skipif(not have_slycot(), reason="slycot not installed: H2/H-infinity "
                                "synthesis needs it (pip install slycot)")
WEIGHTS = {"a_body": 1.0, "susp": 1e3, "tyre": 1e4}
OUTPUTS = ["a_body", "susp", "tyre"]


def test_h2_with_clean_state_measurements_is_the_lqr_design():
    # white road velocity through B_r, states measured with (almost) no noise: the H2
    # optimum is the LQR state feedback on the same weights
    plant = quarter_car_2dof(active=True)
    W = roads.white_velocity_intensity("C", 20.0)
    _, h2 = synthesise(plant, WEIGHTS, 1e-8, method="h2", noise=1e-4)
    lq = closed_loop(plant, lqr(WEIGHTS, 1e-8)).linear()
    found = h2.mean_square_response(W, outputs=OUTPUTS).rms
    expected = lq.mean_square_response(W, outputs=OUTPUTS).rms
    for name in OUTPUTS:
        assert found[name] == pytest.approx(expected[name], rel=1e-3)


def test_hinf_closed_loop_is_stable_and_limits_travel():
    plant = quarter_car_2dof(active=True)
    controller, closed = synthesise(plant, WEIGHTS, 1e-8, method="hinf")
    assert controller.nstates == closed.n_states - plant.linear().n_states
    assert np.all(closed.eigenvalues().real < 0)
    W = roads.white_velocity_intensity("C", 20.0)
    passive = quarter_car_2dof().linear().mean_square_response(W, outputs=["susp"]).rms
    assert closed.mean_square_response(W, outputs=["susp"]).rms["susp"] < passive["susp"]
