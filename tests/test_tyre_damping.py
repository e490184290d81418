"""Tyre damping (``ctf``, ``ctr``; ``ct`` for the half car) on every ride model.

Each model is checked against M, C, K assembled here by hand with the tyre dampers in C and
Cr (a tyre damper of coefficient c_t between wheel and road adds c_t to the wheel's diagonal
of C and to Cr), and with c_t = 0 against the builder without tyre dampers, element by
element of A, B, C, D.
"""

from __future__ import annotations

import numpy as np
import pytest

from bondgraph_teach.vehicles import full_car_7dof, half_car_roll_4dof, pitch_plane_4dof

FREQS = np.array([0.5, 1.7, 6.3, 11.0, 31.0])


def assemble(masses, elements, n_roads):
    """M, C, K, Kr, Cr from (k, c, g, h): deflection g.x - h.z_road."""
    n = len(masses)
    K, C, Kr, Cr = (np.zeros((n, m)) for m in (n, n, n_roads, n_roads))
    for k, c, g, h in elements:
        g, h = np.asarray(g, float), np.asarray(h, float)
        K += k * np.outer(g, g)
        C += c * np.outer(g, g)
        Kr += k * np.outer(g, h)
        Cr += c * np.outer(g, h)
    return np.diag(masses), C, K, Kr, Cr


def pitch_by_hand(p):
    a, b = p["a"], p["b"]  # coordinates z, theta (nose down), z_uf, z_ur
    return assemble([p["ms"], p["Iy"], p["muf"], p["mur"]], [
        (p["ksf"], p["csf"], [1, -a, -1, 0], [0, 0]),
        (p["ksr"], p["csr"], [1, b, 0, -1], [0, 0]),
        (p["ktf"], p["ctf"], [0, 0, 1, 0], [1, 0]),
        (p["ktr"], p["ctr"], [0, 0, 0, 1], [0, 1]),
    ], 2)


def half_by_hand(p):
    t = p["t"]  # coordinates z, phi (left up), z_ul, z_ur
    return assemble([p["ms"], p["Ix"], p["mu"], p["mu"]], [
        (p["ks"], p["cs"], [1, t / 2, -1, 0], [0, 0]),
        (p["ks"], p["cs"], [1, -t / 2, 0, -1], [0, 0]),
        (p["kt"], p["ct"], [0, 0, 1, 0], [1, 0]),
        (p["kt"], p["ct"], [0, 0, 0, 1], [0, 1]),
        (p["karb"], 0.0, [0, 1, -1 / t, 1 / t], [0, 0]),
    ], 2)


def full_by_hand(p):
    a, b, tf, tr = p["a"], p["b"], p["tf"], p["tr"]
    corners = [("f", a, tf / 2), ("f", a, -tf / 2), ("r", -b, tr / 2), ("r", -b, -tr / 2)]
    elements = []
    for i, (axle, x, y) in enumerate(corners):
        body, wheel, road = np.zeros(7), np.zeros(7), np.zeros(4)
        body[[0, 1, 2, 3 + i]] = [1, -x, y, -1]
        wheel[3 + i], road[i] = 1, 1
        elements += [(p[f"ks{axle}"], p[f"cs{axle}"], body, np.zeros(4)),
                     (p[f"kt{axle}"], p[f"ct{axle}"], wheel, road)]
    for axle, track, left in (("f", tf, 3), ("r", tr, 5)):
        g = np.zeros(7)
        g[[2, left, left + 1]] = [1, -1 / track, 1 / track]
        elements.append((p[f"karb{axle}"], 0.0, g, np.zeros(4)))
    return assemble([p["ms"], p["Iy"], p["Ix"], p["muf"], p["muf"], p["mur"], p["mur"]],
                    elements, 4)


CASES = {
    "pitch": (pitch_plane_4dof, pitch_by_hand, {"ctf": 150.0, "ctr": 220.0},
              ["v_body", "v_pitch", "v_wheel_f", "v_wheel_r"], ["v_rf", "v_rr"]),
    "half": (half_car_roll_4dof, half_by_hand, {"ct": 180.0, "karb": 12000.0},
             ["v_body", "v_roll", "v_wheel_l", "v_wheel_r"], ["v_rl", "v_rr"]),
    "full": (full_car_7dof, full_by_hand, {"ctf": 150.0, "ctr": 220.0, "karbf": 15000.0,
                                           "karbr": 8000.0},
             ["v_body", "v_pitch", "v_roll", "v_wheel_fl", "v_wheel_fr", "v_wheel_rl",
              "v_wheel_rr"], ["v_rfl", "v_rfr", "v_rrl", "v_rrr"]),
}


def first_order_eigenvalues(M, C, K):
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    return np.linalg.eigvals(np.block([[np.zeros((n, n)), np.eye(n)],
                                       [-Minv @ K, -Minv @ C]]))


@pytest.mark.parametrize("name", list(CASES))
def test_tyre_damping_matches_hand_assembly(name):
    builder, by_hand, extra, outputs, inputs = CASES[name]
    model = builder()
    params = {**model.defaults, **extra}
    lm = model.linear(**extra)
    M, C, K, Kr, Cr = by_hand(params)
    expected = first_order_eigenvalues(M, C, K)
    found = lm.eigenvalues()
    found = list(found[np.abs(found) > 1e-8 * np.abs(found).max()])  # bar twists: 0 modes
    assert len(found) == len(expected)
    for lam in expected:
        j = int(np.argmin(np.abs(np.array(found) - lam)))
        assert abs(found[j] - lam) <= 1e-9 * abs(lam)
        found.pop(j)
    s = 2j * np.pi * FREQS[:, None, None]
    H = np.linalg.solve(M * s**2 + C * s + K, Kr + Cr * s)  # velocity / road velocity
    for i, y in enumerate(outputs):
        for k, u in enumerate(inputs):
            np.testing.assert_allclose(lm.frequency_response(FREQS, u, y), H[:, i, k],
                                       rtol=1e-9)


@pytest.mark.parametrize("name", list(CASES))
def test_tyre_damping_changes_the_wheel_hop_damping(name):
    builder, _, extra, *_ = CASES[name]
    model = builder()
    undamped = max(model.linear().damping_ratios())
    damped = max(model.linear(**extra).damping_ratios())
    assert damped > undamped


@pytest.mark.parametrize("name", list(CASES))
def test_zero_tyre_damping_is_the_model_without_tyre_dampers(name):
    builder = CASES[name][0]
    with_dampers, without = builder().linear(), builder(tyre_dampers=False).linear()
    assert with_dampers.states == without.states and with_dampers.outputs == without.outputs
    for matrix in "ABD":
        assert np.array_equal(getattr(with_dampers, matrix), getattr(without, matrix))
    # C: a_wheel = dp_u/mu is assembled from one more (zero) term, which can move the last
    # binary digit (seen: 1 ulp in two entries of the pitch-plane model)
    np.testing.assert_allclose(with_dampers.C, without.C, rtol=4e-16, atol=0.0)


def test_dynamic_tyre_force_includes_the_tyre_damper():
    model = pitch_plane_4dof()
    lm = model.linear(ctf=300.0)
    row = lm.C[lm.outputs.index("Ft_f")]
    wheel = lm.states.index("p_uf")
    assert row[wheel] == pytest.approx(-300.0 / model.defaults["muf"], rel=1e-12)
    assert lm.D[lm.outputs.index("Ft_f"), lm.inputs.index("v_rf")] == pytest.approx(300.0)
