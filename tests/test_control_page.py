"""Skyhook and groundhook closed in the equations with symbolic gains equal Newton's
equations written by hand (the actuator's reaction on the wheel included) and the package's
numeric feedback laws."""

import numpy as np
import pytest

from bondgraph_teach.vehicles import control, quarter_car_2dof
from bondgraph_teach.vehicles.control import hooked_quarter_car

VALUES = {"c_sky": 2500.0, "c_gnd": 800.0, "cs": 600.0, "ct": 150.0}


def newton_eigenvalues(ms, mu, ks, cs, kt, ct, c_sky, c_gnd):
    # x = [z_s, z_u], actuator force F = -c_sky z_s' + c_gnd z_u' on the body, -F on the wheel:
    # m_s z_s'' = -ks (z_s - z_u) - cs (z_s' - z_u') + F
    # m_u z_u'' = ks (z_s - z_u) + cs (z_s' - z_u') - kt z_u - ct z_u' - F
    M = np.diag([ms, mu])
    C = np.array([[cs + c_sky, -cs - c_gnd], [-cs - c_sky, cs + ct + c_gnd]])
    K = np.array([[ks, -ks], [-ks, ks + kt]])
    Mi = np.linalg.inv(M)
    A = np.block([[np.zeros((2, 2)), np.eye(2)], [-Mi @ K, -Mi @ C]])
    return np.sort_complex(np.linalg.eigvals(A))


def test_the_hooked_car_has_newtons_eigenvalues() -> None:
    model = hooked_quarter_car()
    p = {**model.defaults, **VALUES}
    lam = np.sort_complex(model.linear(**VALUES).eigenvalues())
    expected = newton_eigenvalues(p["ms"], p["mu"], p["ks"], p["cs"], p["kt"], p["ct"],
                                  p["c_sky"], p["c_gnd"])
    np.testing.assert_allclose(lam, expected, rtol=1e-10)


def test_zero_gains_give_the_passive_car_exactly() -> None:
    hooked = hooked_quarter_car().linear()
    passive = quarter_car_2dof().linear()
    np.testing.assert_array_equal(np.sort_complex(hooked.eigenvalues()),
                                  np.sort_complex(passive.eigenvalues()))


@pytest.mark.parametrize("law, gains", [("skyhook", {"c_sky": 2500.0}),
                                        ("groundhook", {"c_gnd": 800.0})])
def test_the_graph_equals_the_feedback_law_on_an_actuator(law, gains) -> None:
    plant = quarter_car_2dof(active=True)
    closed = control.closed_loop(plant, getattr(control, law)(*gains.values()))
    lam_law = np.sort_complex(closed.linear().eigenvalues())
    lam_graph = np.sort_complex(hooked_quarter_car().linear(**gains).eigenvalues())
    np.testing.assert_allclose(lam_graph, lam_law, rtol=1e-9)


def _cost(lm, K, weights, r, W):
    """Stationary mean of sum w_y y^2 + r F_a^2 under the road noise, for u = -K x, by
    Lyapunov written out here: the closed loop (A - B_a K, C - D_a K) and its covariance."""
    import scipy.linalg as sla

    a = lm.inputs.index("F_a")
    road = [i for i in range(lm.n_inputs) if i != a]
    A = lm.A - lm.B[:, [a]] @ K
    G = lm.B[:, road] * np.sqrt(W)
    X = sla.solve_continuous_lyapunov(A, -G @ G.T)
    total = r * (K @ X @ K.T).item()
    for name, w in weights.items():
        c = lm.C[lm.outputs.index(name)] - lm.D[lm.outputs.index(name), a] * K[0]
        total += w * float(c @ X @ c)
    return total


def test_the_lqr_page_car_is_the_packages_lqr_design_and_optimal() -> None:
    from bondgraph_teach.views.control_page_figures import FORCE_WEIGHT, lqr_weights_car

    car = lqr_weights_car()
    plant = quarter_car_2dof(active=True)
    values = {"w_susp": 3e4, "w_tyre": 200.0, "cs": 500.0}
    weights = {"a_body": 1.0, "susp": 3e4, "tyre": 200.0}
    expected = control.closed_loop(plant, control.lqr(weights, FORCE_WEIGHT)).linear(cs=500.0)
    got = car.linear(**values)
    np.testing.assert_allclose(got.A, expected.A, rtol=1e-12, atol=1e-12 * np.abs(got.A).max())
    # optimal: every other gain near it costs more (the LQR cost by a Lyapunov equation)
    lm = plant.linear(cs=500.0)
    K = car.gain(**values)
    best = _cost(lm, K, weights, FORCE_WEIGHT, 1.0)
    rng = np.random.default_rng(17)
    for _ in range(20):
        other = K * (1 + 0.05 * rng.standard_normal(K.shape))
        assert _cost(lm, other, weights, FORCE_WEIGHT, 1.0) > best
    # and switched off it is the passive car
    np.testing.assert_array_equal(car.gain(lqr_on=0.0), np.zeros((1, 4)))
    np.testing.assert_allclose(np.sort_complex(car.linear(lqr_on=0.0).eigenvalues()),
                               np.sort_complex(quarter_car_2dof().linear().eigenvalues()),
                               rtol=1e-12)


def test_the_lqr_page_sliders_start_in_the_middle_and_cover_the_chapter() -> None:
    from bondgraph_teach.views.control_page_figures import lqr_page

    figure = lqr_page()
    start = {**figure.config["defaults"], **figure.config["start"]}
    assert figure.config["defaults"]["lqr_on"] == 0.0 and start["lqr_on"] == 1.0
    for s in figure.config["sliders"]:
        assert s["scale"] == "log" and s["steps"] >= 25
        assert abs(np.sqrt(s["lo"] * s["hi"]) / start[s["name"]] - 1) < 1e-12, s["name"]
    sliders = {s["name"]: s for s in figure.config["sliders"]}
    # the chapter's design (1e3, 1e4) in the middle; its carpet's weights 1e2..1e6 on travel
    # and 1e2..1e6 of its 1e2..1e7 on the tyre inside the ranges
    assert sliders["w_susp"]["lo"] <= 1e2 and sliders["w_susp"]["hi"] >= 1e5
    assert sliders["w_tyre"]["lo"] <= 1e2 and sliders["w_tyre"]["hi"] >= 1e6
    assert len(figure._repr_html_()) < 600_000
