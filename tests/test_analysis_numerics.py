"""Scale-aware numerics (issue 12): a quarter car with a 1e-6 kg wheel keeps its body bounce
and a finite frequency response at 0 Hz; frequencies and matrices must be finite reals;
Hz in ``frequency_response`` against rad/s in python-control.

The reference is an independent Newton model of the quarter car, solved with mpmath at 50
digits: ms zs'' = -ks (zs - zu) - cs (zs' - zu'),
mu zu'' = ks (zs - zu) + cs (zs' - zu') - kt (zu - zr) - ct (zu' - zr').
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest

from bondgraph_teach.analysis import LinearModel
from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.vehicles import quarter_car_2dof

mpmath.mp.dps = 50
TINY_WHEEL = {"ms": 300.0, "mu": 1e-6, "ks": 16000.0, "cs": 1000.0, "kt": 190000.0, "ct": 0.0}


def newton_poles(p: dict) -> list[complex]:
    """Roots of det(s^2 M + s C + K) = (ms s^2 + cs s + ks)(mu s^2 + (cs + ct) s + ks + kt)
    - (cs s + ks)^2, a quartic in s."""
    ms, mu, ks, cs, kt, ct = (mpmath.mpf(p[k]) for k in ("ms", "mu", "ks", "cs", "kt", "ct"))
    body = [ms, cs, ks]
    wheel = [mu, cs + ct, ks + kt]
    product = [sum(body[i] * wheel[k - i] for i in range(3) if 0 <= k - i < 3) for k in range(5)]
    coupling = [0, 0, cs**2, 2 * cs * ks, ks**2]
    roots = mpmath.polyroots([a - b for a, b in zip(product, coupling, strict=True)],
                             maxsteps=200, extraprec=200)
    return [complex(r) for r in roots]


def newton_transfer(p: dict, f_hz: float, output: str) -> complex:
    """a_body, v_body or v_wheel per road velocity v_r = s zr, at s = j 2 pi f."""
    ms, mu, ks, cs, kt, ct = (mpmath.mpf(p[k]) for k in ("ms", "mu", "ks", "cs", "kt", "ct"))
    s = 2j * mpmath.pi * mpmath.mpf(f_hz)
    M = mpmath.matrix([[ms * s**2 + cs * s + ks, -(cs * s + ks)],
                       [-(cs * s + ks), mu * s**2 + (cs + ct) * s + ks + kt]])
    zs, zu = mpmath.lu_solve(M, mpmath.matrix([0, kt + ct * s]))  # per unit zr
    return complex({"a_body": s * zs, "v_body": zs, "v_wheel": zu}[output])


@pytest.fixture(scope="module")
def tiny_wheel():
    return quarter_car_2dof().linear(mu=TINY_WHEEL["mu"])


def test_a_one_microgram_wheel_still_reports_the_body_bounce(tiny_wheel):
    poles = newton_poles(TINY_WHEEL)
    bounce = next(lam for lam in poles if lam.imag > 0)
    real = sorted((lam.real for lam in poles if abs(lam.imag) < 1e-6 * abs(lam)), reverse=True)
    modes = tiny_wheel.modes()
    oscillatory = [m for m in modes if m.oscillatory]
    assert len(oscillatory) == 1 and len(modes) == 3
    assert oscillatory[0].eigenvalue == pytest.approx(bounce, rel=1e-9)
    assert tiny_wheel.natural_frequencies() == pytest.approx([abs(bounce) / (2 * math.pi)])
    assert tiny_wheel.damping_ratios() == pytest.approx([-bounce.real / abs(bounce)])
    # the wheel's two real poles (overdamped: cs^2 >> 4 mu (ks + kt)), none of them at 0 Hz
    wheel = sorted((m.eigenvalue.real for m in modes if not m.oscillatory), reverse=True)
    assert wheel == pytest.approx(real, rel=1e-9)
    assert all(m.frequency_hz > 30.0 for m in modes if not m.oscillatory)


@pytest.mark.parametrize("output", ["a_body", "v_body", "v_wheel"])
def test_the_tiny_wheel_frequency_response_is_finite_at_0_hz_and_matches_newton(
        tiny_wheel, output):
    freqs = [0.0, 0.3, 1.124, 5.0, 32.0, 1000.0]
    H = tiny_wheel.frequency_response(freqs, "v_r", output)
    assert np.all(np.isfinite(H))
    expected = np.array([newton_transfer(TINY_WHEEL, f, output) for f in freqs])
    peak = np.abs(expected).max()
    np.testing.assert_allclose(H, expected, rtol=1e-7, atol=1e-9 * peak)


def test_every_output_of_the_tiny_wheel_is_finite_at_0_hz(tiny_wheel):
    for output in tiny_wheel.outputs:
        assert np.isfinite(tiny_wheel.frequency_response([0.0], "v_r", output)[0]), output
    assert np.all(np.isfinite(tiny_wheel.dc_gain()))


def test_an_integrator_next_to_a_stiff_mode_is_still_an_integrator():
    # x1' = u (a true zero pole), x2' = -1e9 x2 + u: the zero pole must stay at 0 Hz
    model = LinearModel(np.diag([0.0, -1e9]), [[1.0], [1.0]], states=("x1", "x2"))
    kinds = [(m.frequency_hz, m.oscillatory) for m in model.modes()]
    assert kinds[0] == (0.0, False)
    assert model.frequency_response([0.0], 0, "x1")[0] == np.inf
    assert model.frequency_response([0.0], 0, "x2")[0] == pytest.approx(1e-9)


@pytest.mark.parametrize("freqs, words", [([np.inf], "entry 0 is inf"),
                                          ([0.0, np.nan], "entry 1 is nan"),
                                          (["1.0"], "text"), ([True], "booleans"),
                                          ([1j], "complex")])
def test_frequencies_must_be_finite_reals(tiny_wheel, freqs, words):
    with pytest.raises(ParameterError, match=words) as caught:
        tiny_wheel.frequency_response(freqs, "v_r", "a_body")
    assert "frequency_response: freqs_hz" in str(caught.value)


@pytest.mark.parametrize("A, words", [([[np.inf]], "finite"), ([["300"]], "text"),
                                      ([[True]], "booleans"), ([[1j]], "complex"),
                                      ([[None]], "real numbers")])
def test_a_linear_model_refuses_matrices_that_are_not_finite_reals(A, words):
    with pytest.raises(ParameterError, match=words) as caught:
        LinearModel(A, [[1.0]])
    assert "matrix A" in str(caught.value)


def test_frequency_response_in_hz_equals_python_control_in_rad_per_s():
    control = pytest.importorskip("control")
    model = quarter_car_2dof().linear()
    f_hz = np.array([0.5, 1.124, 9.26])
    system = model.to_control()
    i, j = model.outputs.index("a_body"), model.inputs.index("v_r")
    in_rad_per_s = np.array([system(1j * 2 * np.pi * f)[i, j] for f in f_hz])
    np.testing.assert_allclose(model.frequency_response(f_hz, "v_r", "a_body"), in_rad_per_s,
                               rtol=1e-10)
    mag, _, omega = control.frequency_response(system[i, j], 2 * np.pi * f_hz)
    np.testing.assert_allclose(omega / (2 * np.pi), f_hz)
    np.testing.assert_allclose(np.abs(model.frequency_response(f_hz, "v_r", "a_body")),
                               np.ravel(mag), rtol=1e-10)


# The equations layer and the vehicle models validate parameter values through
# bondgraph_teach.core.values, as the analysis does.


@pytest.mark.parametrize("value", [float("inf"), "300", True])
def test_the_equations_refuse_a_parameter_that_is_not_a_finite_number(value):
    eq = quarter_car_2dof().equations()
    values = {k: v for k, v in TINY_WHEEL.items() if k in {p.name for p in eq.parameters}}
    with pytest.raises(ParameterError, match="ms"):
        eq.linear({**values, "ms": value})


@pytest.mark.parametrize("value", [1e-320, "300", True, -300.0])
def test_the_vehicle_model_refuses_subnormal_text_and_boolean_masses(value):
    with pytest.raises(ParameterError, match="ms"):
        quarter_car_2dof().linear(ms=value)
