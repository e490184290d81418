"""Ride models against Newton/Lagrange derivations written here by hand.

Each model's mass, damping and stiffness matrices are assembled from the geometry: every
spring and damper has a deflection g . x - h . z_road (x the coordinates, z_road the road
heights), so it adds k g g^T to K and k g h^T to the road matrix Kr (c likewise). Then
M x'' + C x' + K x = Kr z_r + Cr z_r', and the road -> coordinate transfer function is
H(s) = (M s^2 + C s + K)^-1 (Kr + Cr s) for displacements, which is also the ratio of the
velocities, the models' inputs and outputs. Coordinates are positive up, pitch nose down,
roll left side up.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from bondgraph_teach.core.elements import parse_expr
from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.vehicles import (
    full_car_7dof,
    half_car_roll_4dof,
    pitch_plane_4dof,
    quarter_car_1dof,
    quarter_car_2dof,
)

FREQS = np.array([0.37, 1.3, 4.1, 9.7, 23.0])  # Hz, away from any pole
RTOL = 1e-9


# ------------------------------------------------------------------ hand derivations


def assemble(masses, springs, n_roads):
    """M, C, K, Kr, Cr from masses and (k, c, g, h) springs: deflection g.x - h.z_road."""
    n = len(masses)
    K, C = np.zeros((n, n)), np.zeros((n, n))
    Kr, Cr = np.zeros((n, n_roads)), np.zeros((n, n_roads))
    for k, c, g, h in springs:
        g, h = np.asarray(g, float), np.asarray(h, float)
        K += k * np.outer(g, g)
        C += c * np.outer(g, g)
        Kr += k * np.outer(g, h)
        Cr += c * np.outer(g, h)
    return np.diag(masses), C, K, Kr, Cr


def newton_eigenvalues(M, C, K):
    n = M.shape[0]
    Minv = np.linalg.inv(M)
    A = np.block([[np.zeros((n, n)), np.eye(n)], [-Minv @ K, -Minv @ C]])
    return np.linalg.eigvals(A)


def newton_transfer(M, C, K, Kr, Cr, f_hz):
    """H[f, coordinate, road]: displacement (= velocity) ratios."""
    s = 2j * np.pi * np.atleast_1d(np.asarray(f_hz, float))[:, None, None]
    return np.linalg.solve(M * s**2 + C * s + K, Kr + Cr * s)


def quarter1_newton(p):
    return assemble([p["m"]], [(p["k"], p["c"], [1], [1])], 1)


def quarter2_newton(p):
    return assemble([p["ms"], p["mu"]], [
        (p["ks"], p["cs"], [1, -1], [0]),
        (p["kt"], p["ct"], [0, 1], [1]),
    ], 1)


def pitch_newton(p):
    a, b = p["a"], p["b"]
    # coordinates z, theta, z_uf, z_ur; body points z - a theta (front), z + b theta (rear)
    return assemble([p["ms"], p["Iy"], p["muf"], p["mur"]], [
        (p["ksf"], p["csf"], [1, -a, -1, 0], [0, 0]),
        (p["ksr"], p["csr"], [1, b, 0, -1], [0, 0]),
        (p["ktf"], 0.0, [0, 0, 1, 0], [1, 0]),
        (p["ktr"], 0.0, [0, 0, 0, 1], [0, 1]),
    ], 2)


def half_newton(p, side=lambda name, s: name):
    t = p["t"]
    # coordinates z, phi, z_ul, z_ur; body points z + t/2 phi (left), z - t/2 phi (right)
    springs = [
        (p[side("ks", "l")], p[side("cs", "l")], [1, t / 2, -1, 0], [0, 0]),
        (p[side("ks", "r")], p[side("cs", "r")], [1, -t / 2, 0, -1], [0, 0]),
        (p[side("kt", "l")], p[side("ct", "l")], [0, 0, 1, 0], [1, 0]),
        (p[side("kt", "r")], p[side("ct", "r")], [0, 0, 0, 1], [0, 1]),
        # anti-roll bar: torque karb * (body roll - axle roll), axle roll (z_ul - z_ur)/t
        (p.get("karb", 0.0), 0.0, [0, 1, -1 / t, 1 / t], [0, 0]),
    ]
    masses = [p["ms"], p["Ix"], p[side("mu", "l")], p[side("mu", "r")]]
    return assemble(masses, springs, 2)


def full_newton(p):
    a, b, tf, tr = p["a"], p["b"], p["tf"], p["tr"]
    # coordinates z, theta, phi, z_fl, z_fr, z_rl, z_rr; body point z - x theta + y phi
    corners = [("f", a, tf / 2, 3), ("f", a, -tf / 2, 4), ("r", -b, tr / 2, 5),
               ("r", -b, -tr / 2, 6)]
    springs = []
    for i, (axle, x, y, wheel) in enumerate(corners):
        g = np.zeros(7)
        g[[0, 1, 2, wheel]] = [1, -x, y, -1]
        springs.append((p[f"ks{axle}"], p[f"cs{axle}"], g, np.zeros(4)))
        g, h = np.zeros(7), np.zeros(4)
        g[wheel], h[i] = 1, 1
        springs.append((p[f"kt{axle}"], 0.0, g, h))
    for axle, track, left, right in (("f", tf, 3, 4), ("r", tr, 5, 6)):
        g = np.zeros(7)
        g[[2, left, right]] = [1, -1 / track, 1 / track]
        springs.append((p.get(f"karb{axle}", 0.0), 0.0, g, np.zeros(4)))
    masses = [p["ms"], p["Iy"], p["Ix"], p["muf"], p["muf"], p["mur"], p["mur"]]
    return assemble(masses, springs, 4)


# --------------------------------------------------------------- model side, comparisons

CASES = {
    "quarter_car_1dof": (quarter_car_1dof, quarter1_newton, ["v_body"], ["v_r"]),
    "quarter_car_2dof": (quarter_car_2dof, quarter2_newton, ["v_body", "v_wheel"], ["v_r"]),
    "pitch_plane_4dof": (pitch_plane_4dof, pitch_newton,
                         ["v_body", "v_pitch", "v_wheel_f", "v_wheel_r"], ["v_rf", "v_rr"]),
    "half_car_roll_4dof": (half_car_roll_4dof, half_newton,
                           ["v_body", "v_roll", "v_wheel_l", "v_wheel_r"], ["v_rl", "v_rr"]),
    "full_car_7dof": (full_car_7dof, full_newton,
                      ["v_body", "v_pitch", "v_roll", "v_wheel_fl", "v_wheel_fr",
                       "v_wheel_rl", "v_wheel_rr"], ["v_rfl", "v_rfr", "v_rrl", "v_rrr"]),
}


@pytest.fixture(scope="module")
def models():
    return {name: case[0]() for name, case in CASES.items()}


def nonzero(eigenvalues):
    scale = np.abs(eigenvalues).max()
    return eigenvalues[np.abs(eigenvalues) > 1e-8 * scale]


def assert_same_eigenvalues(found, expected, rtol=RTOL):
    """Every expected eigenvalue matched one to one by a found one (nearest first)."""
    found = list(found)
    assert len(found) == len(expected)
    for lam in sorted(expected, key=abs):
        j = int(np.argmin([abs(lam - x) for x in found]))
        assert abs(found[j] - lam) <= rtol * abs(lam), (lam, found[j])
        found.pop(j)


def model_transfer(lm, outputs, inputs, f_hz):
    return np.array([[[lm.frequency_response([f], u, y)[0] for u in inputs] for y in outputs]
                     for f in f_hz])


def assert_same_transfer(found, expected, rtol=RTOL):
    """Normwise per input: |dH| <= rtol * max |H| over the coordinates, at each frequency."""
    scale = np.abs(expected).max(axis=1, keepdims=True)
    assert np.all(np.abs(found - expected) <= rtol * scale), np.abs(found - expected).max()


def draw(defaults, rng):
    """Defaults scaled by random factors in [0.6, 1.65]; bars and tyre damping switched on."""
    p = {k: v * float(np.exp(rng.uniform(-0.5, 0.5))) for k, v in defaults.items()}
    for k in p:
        if k.startswith("karb"):
            p[k] = float(rng.uniform(5e3, 3e4))
        if k == "ct":
            p[k] = float(rng.uniform(50.0, 300.0))
    return p


def check_against_newton(name, model, params):
    _, newton, outputs, inputs = CASES[name]
    M, C, K, Kr, Cr = newton(params)
    lm = model.linear(**params)
    assert_same_eigenvalues(nonzero(lm.eigenvalues()), newton_eigenvalues(M, C, K))
    assert_same_transfer(model_transfer(lm, outputs, inputs, FREQS),
                         newton_transfer(M, C, K, Kr, Cr, FREQS))


@pytest.mark.parametrize("name", list(CASES))
def test_defaults_match_newton(models, name):
    check_against_newton(name, models[name], models[name].defaults)


@pytest.mark.parametrize("name", list(CASES))
def test_random_parameters_match_newton(models, name):
    rng = np.random.default_rng(20240601)
    for _ in range(3):
        check_against_newton(name, models[name], draw(models[name].defaults, rng))


def test_asymmetric_half_car_matches_newton():
    model = half_car_roll_4dof(asymmetric=True)
    rng = np.random.default_rng(7)
    params = draw(model.defaults, rng)
    M, C, K, Kr, Cr = half_newton(params, side=lambda name, s: f"{name}_{s}")
    lm = model.linear(**params)
    assert_same_eigenvalues(nonzero(lm.eigenvalues()), newton_eigenvalues(M, C, K))
    outputs, inputs = CASES["half_car_roll_4dof"][2:]
    assert_same_transfer(model_transfer(lm, outputs, inputs, FREQS),
                         newton_transfer(M, C, K, Kr, Cr, FREQS))


def test_models_without_bars_have_only_the_warp_zero_mode():
    half = half_car_roll_4dof(anti_roll_bar=False).linear()
    assert half.n_states == 8 and np.abs(half.eigenvalues()).min() > 1.0
    full = full_car_7dof(anti_roll_bars=False).linear()
    small = np.sort(np.abs(full.eigenvalues()))
    assert full.n_states == 15 and small[0] < 1e-9 * small[-1] < small[1]


def test_state_and_input_names_follow_the_conventions(models):
    eq = models["full_car_7dof"].equations()
    names = {s.name for s in eq.states}
    assert {"p_z", "p_theta", "p_phi", "q_sfl", "q_trr", "p_url", "q_arbf"} <= names
    assert [u.name for u in eq.inputs] == ["v_rfl", "v_rfr", "v_rrl", "v_rrr"]
    # compression positive: wheel velocity minus body-point velocity z' - a theta' + tf/2 phi'
    rates = {s.name: r for s, r in zip(eq.states, eq.rhs, strict=True)}
    expected = parse_expr("p_ufl/muf - (p_z/ms - a*p_theta/Iy + tf/2*p_phi/Ix)")
    assert sp.simplify(rates["q_sfl"] - expected) == 0
    expected = parse_expr("p_urr/mur - (p_z/ms + b*p_theta/Iy - tr/2*p_phi/Ix)")
    assert sp.simplify(rates["q_srr"] - expected) == 0


# ------------------------------------------------------------------------- limit cases


def test_symmetric_full_car_with_identical_tracks_is_the_pitch_plane_model(models):
    car = dict(models["full_car_7dof"].defaults, karbf=15000.0, karbr=8000.0)
    full = models["full_car_7dof"].linear(**car)
    bicycle_params = {k: car[k] for k in ("ms", "Iy", "a", "b")}
    for axle in ("f", "r"):  # one axle of the bicycle carries both wheels of the car's axle
        for k in ("mu", "ks", "cs", "kt"):
            bicycle_params[f"{k}{axle}"] = 2 * car[f"{k}{axle}"]
    bicycle = models["pitch_plane_4dof"].linear(**bicycle_params)
    pairs = {"f": ("v_rfl", "v_rfr"), "r": ("v_rrl", "v_rrr")}
    for axle, (left, right) in pairs.items():
        for out_full, out_bicycle in (("v_body", "v_body"), ("v_pitch", "v_pitch"),
                                      (f"v_wheel_{axle}l", f"v_wheel_{axle}")):
            both = (full.frequency_response(FREQS, left, out_full)
                    + full.frequency_response(FREQS, right, out_full))
            one = bicycle.frequency_response(FREQS, f"v_r{axle}", out_bicycle)
            assert np.allclose(both, one, rtol=RTOL, atol=0)
        roll = (full.frequency_response(FREQS, left, "v_roll")
                + full.frequency_response(FREQS, right, "v_roll"))
        assert np.abs(roll).max() < 1e-12
    # the modes that identical tracks excite are the pitch-plane model's
    found = list(full.eigenvalues())
    for lam in bicycle.eigenvalues():
        assert min(abs(lam - x) for x in found) <= RTOL * abs(lam)


def test_symmetric_half_car_with_identical_inputs_is_a_quarter_car_with_half_the_body(models):
    half = models["half_car_roll_4dof"]
    p = dict(half.defaults, karb=20000.0)
    quarter = quarter_car_2dof(ms=p["ms"] / 2, mu=p["mu"], ks=p["ks"], cs=p["cs"],
                               kt=p["kt"], ct=0.0).linear()
    lm = half.linear(**p)
    for out_half, out_quarter in (("v_body", "v_body"), ("v_wheel_l", "v_wheel"),
                                  ("susp_l", "susp"), ("Ft_r", "Ft")):
        both = (lm.frequency_response(FREQS, "v_rl", out_half)
                + lm.frequency_response(FREQS, "v_rr", out_half))
        assert np.allclose(both, quarter.frequency_response(FREQS, "v_r", out_quarter),
                           rtol=RTOL, atol=0)
    found = list(lm.eigenvalues())
    for lam in quarter.eigenvalues():
        assert min(abs(lam - x) for x in found) <= RTOL * abs(lam)


def test_pitch_plane_with_dynamic_index_one_is_two_quarter_cars(models):
    bicycle = models["pitch_plane_4dof"]
    p = dict(bicycle.defaults)
    p["Iy"] = p["ms"] * p["a"] * p["b"]
    lm = bicycle.linear(**p)
    wheelbase = p["a"] + p["b"]
    front = quarter_car_2dof(ms=p["ms"] * p["b"] / wheelbase, mu=p["muf"], ks=p["ksf"],
                             cs=p["csf"], kt=p["ktf"]).linear()
    rear = quarter_car_2dof(ms=p["ms"] * p["a"] / wheelbase, mu=p["mur"], ks=p["ksr"],
                            cs=p["csr"], kt=p["ktr"]).linear()
    for axle, quarter in (("f", front), ("r", rear)):
        other = "r" if axle == "f" else "f"
        own = lm.frequency_response(FREQS, f"v_r{axle}", f"v_body_{axle}")
        assert np.allclose(own, quarter.frequency_response(FREQS, "v_r", "v_body"),
                           rtol=RTOL, atol=0)
        cross = lm.frequency_response(FREQS, f"v_r{other}", f"v_body_{axle}")
        assert np.abs(cross).max() < 1e-12 * np.abs(own).max()
    assert_same_eigenvalues(lm.eigenvalues(),
                            np.concatenate([front.eigenvalues(), rear.eigenvalues()]))


def test_very_stiff_tyres_turn_the_2dof_quarter_car_into_the_1dof_one(models):
    p = models["quarter_car_2dof"].defaults
    one = quarter_car_1dof(m=p["ms"], k=p["ks"], c=p["cs"]).linear()
    reference = one.frequency_response(FREQS, "v_r", "v_body")
    errors = []
    # the tyre then only adds its deflection under the wheel's inertia and the spring force:
    # a relative error of order (mu omega^2 + ks) / kt
    bound = [2 * (p["mu"] * (2 * np.pi * FREQS.max()) ** 2 + p["ks"]) / kt for kt in (1e8, 1e10)]
    for kt in (1e8, 1e10):
        two = models["quarter_car_2dof"].linear(kt=kt)
        H = two.frequency_response(FREQS, "v_r", "v_body")
        errors.append(np.max(np.abs(H - reference) / np.abs(reference)))
        body = min(two.eigenvalues(), key=lambda lam: abs(lam - one.eigenvalues()[0]))
        assert abs(body - one.eigenvalues()[0]) < 1e-3 * abs(body) * 1e8 / kt
    assert errors[0] < bound[0] and errors[1] < bound[1] and errors[1] < errors[0] / 50


# ------------------------------------------------------------------ energy, parameters


@pytest.mark.parametrize("name", list(CASES))
def test_energy_balance_holds(models, name):
    assert models[name].equations().energy_balance().holds


def test_asymmetric_half_car_energy_balance_holds():
    assert half_car_roll_4dof(asymmetric=True).equations().energy_balance().holds


@pytest.mark.parametrize("bad, word", [
    ({"ms": -300.0}, "ms"), ({"mu": 0.0}, "mu"), ({"ks": -1.0}, "ks"),
    ({"cs": -5.0}, "cs"), ({"kss": 1.0}, "kss"), ({"kt": float("nan")}, "kt"),
])
def test_bad_parameters_name_the_parameter(models, bad, word):
    with pytest.raises(ParameterError, match=word):
        models["quarter_car_2dof"].linear(**bad)
    with pytest.raises(ParameterError, match=word):
        quarter_car_2dof(**bad)


@pytest.mark.parametrize("name, bad", [
    ("full_car_7dof", {"Ix": 0.0}), ("full_car_7dof", {"tf": -1.45}),
    ("full_car_7dof", {"karbr": -1.0}), ("pitch_plane_4dof", {"a": 0.0}),
    ("half_car_roll_4dof", {"karb": -10.0}), ("quarter_car_1dof", {"m": 0.0}),
])
def test_bad_geometry_and_bars_are_refused(models, name, bad):
    with pytest.raises(ParameterError, match=next(iter(bad))):
        models[name].linear(**bad)


# ------------------------------------------------------------ caches invalidated by edits


def quarter1_rates(p, c_total):
    """Hand derivation of the 1-DOF quarter car with dampers ``c_total`` in parallel:
    q_s' = v_r - p_z/m, p_z' = k q_s - c_total (p_z/m - v_r)."""
    A = np.array([[0.0, -1.0 / p["m"]], [p["k"], -c_total / p["m"]]])
    B = np.array([[1.0], [c_total]])
    return A, B


def test_editing_a_vehicle_models_graph_after_deriving_gives_new_equations():
    model = quarter_car_1dof()
    p = model.defaults
    first, linear = model.equations(), model.linear()
    A, B = quarter1_rates(p, p["c"])
    assert np.allclose(linear.A, A, rtol=1e-12) and np.allclose(linear.B, B, rtol=1e-12)
    assert model.equations() is first and model.linear() is linear  # cached while unedited
    model.graph.add("R", "c2", id="damper2")
    model.graph.connect("J1_susp", "damper2")
    model.defaults["c2"] = 700.0
    edited = model.equations()
    assert edited is not first
    c, c2, m = (next(s for s in edited.parameters if s.name == n) for n in ("c", "c2", "m"))
    assert sp.simplify(edited.A[1, 1] + (c + c2) / m) == 0
    A, B = quarter1_rates(p, p["c"] + 700.0)
    assert np.allclose(model.linear().A, A, rtol=1e-12)
    assert np.allclose(model.linear().B, B, rtol=1e-12)


def test_changing_an_element_parameter_after_deriving_gives_new_equations():
    model = quarter_car_1dof()
    assert str(model.equations().A[1, 0]) == "k"
    assert model.linear().A[1, 0] == pytest.approx(model.defaults["k"], rel=1e-12)
    model.graph.elements["spring"].param = parse_expr("1/(2*k)")  # twice as stiff
    assert str(model.equations().A[1, 0]) == "2*k"
    assert model.linear().A[1, 0] == pytest.approx(2.0 * model.defaults["k"], rel=1e-12)


def test_changing_the_outputs_gives_new_equations():
    model = quarter_car_1dof()
    before = model.equations()
    model.outputs = {**model.outputs, "spring_force": ("effort", "spring")}
    after = model.equations()
    assert "spring_force" in after.outputs and "spring_force" not in before.outputs


def test_a_copy_shares_derivations_until_its_graph_is_edited():
    model = quarter_car_2dof()
    twin = model.copy()
    assert twin.equations() is model.equations()
    assert twin.graph is not model.graph and twin.defaults is not model.defaults
    twin.graph.add("R", "c2", id="damper2")
    twin.graph.connect("J1_susp", "damper2")
    assert twin.equations() is not model.equations()
    assert "damper2" not in model.graph.elements
    assert "c2" not in {s.name for s in model.equations().parameters}
