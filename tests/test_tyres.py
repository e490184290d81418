"""Tyre characteristics against closed forms: slope, peak, asymptote, symmetry, load."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp
from scipy import optimize

from bondgraph_teach import ParameterError
from bondgraph_teach import tyres as T

ALPHA = sp.Symbol("alpha", real=True)

SHAPES = [
    T.MagicFormula(B=10.0, C=1.3, D=4000.0, E=0.97),
    T.MagicFormula(B=12.0, C=1.9, D=3000.0, E=-1.5),
    T.MagicFormula(B=8.0, C=1.5, D=5000.0, E=0.0),
    T.MagicFormula(B=6.0, C=1.9, D=2000.0, E=1.0),
    T.MagicFormula(B=9.0, C=0.8, D=1000.0, E=0.3),
    T.magic_formula_for_load(4000.0),
]
PEAKED = [mf for mf in SHAPES if mf.C > 1.0]


def derivative(mf: T.MagicFormula, alpha: float, h: float = 1e-7) -> float:
    return float(mf.force(alpha + h) - mf.force(alpha - h)) / (2 * h)


@pytest.mark.parametrize("mf", SHAPES, ids=repr)
def test_slope_at_zero_is_bcd(mf):
    bcd = mf.B * mf.C * mf.D
    assert mf.cornering_stiffness == pytest.approx(bcd, rel=1e-15)
    assert derivative(mf, 0.0) == pytest.approx(bcd, rel=1e-7)
    symbolic = sp.diff(mf.law(ALPHA), ALPHA).subs(ALPHA, 0)
    assert float(symbolic) == pytest.approx(bcd, rel=1e-12)


@pytest.mark.parametrize("mf", PEAKED, ids=repr)
def test_peak_slip_angle_gives_zero_slope_and_force_d(mf):
    alpha_peak = mf.peak_slip_angle()
    assert math.isfinite(alpha_peak) and alpha_peak > 0
    assert float(mf.force(alpha_peak)) == pytest.approx(mf.D, rel=1e-12)
    assert mf.peak_force == mf.D
    assert abs(derivative(mf, alpha_peak, h=1e-6)) < 1e-6 * mf.cornering_stiffness
    # An independent numerical maximisation finds the same place.
    best = optimize.minimize_scalar(
        lambda a: -float(mf.force(a)), bounds=(0.0, 4 * alpha_peak), method="bounded",
        options={"xatol": 1e-10},
    )
    assert best.x == pytest.approx(alpha_peak, rel=1e-4)


def test_peak_closed_form_for_zero_curvature():
    mf = T.MagicFormula(B=7.0, C=1.6, D=1.0, E=0.0)
    assert mf.peak_slip_angle() == pytest.approx(math.tan(math.pi / 3.2) / 7.0, rel=1e-15)
    # The general root finder agrees as E -> 0.
    nearly = T.MagicFormula(B=7.0, C=1.6, D=1.0, E=1e-12)
    assert nearly.peak_slip_angle() == pytest.approx(mf.peak_slip_angle(), rel=1e-9)


def test_no_finite_peak_when_e_is_one_and_the_atan_argument_cannot_get_there():
    mf = T.MagicFormula(B=6.0, C=1.2, D=2000.0, E=1.0)  # tan(pi/2.4) = 3.7 > pi/2
    assert mf.peak_slip_angle() == math.inf
    assert np.all(np.diff(mf.force(np.linspace(0, 100, 2001))) > 0)


def test_no_finite_peak_when_c_is_at_most_one():
    for c in (0.5, 1.0):
        mf = T.MagicFormula(B=10.0, C=c, D=1000.0, E=0.2)
        assert mf.peak_slip_angle() == math.inf
        forces = mf.force(np.linspace(0, 50, 5001))
        assert np.all(np.diff(forces) > 0)
        assert mf.peak_force == pytest.approx(mf.saturation_force())
        assert forces[-1] < mf.peak_force


@pytest.mark.parametrize("mf", SHAPES, ids=repr)
def test_force_tends_to_the_saturation_force(mf):
    expected = mf.D * math.sin(mf.C * math.pi / 2) if mf.E < 1 else (
        mf.D * math.sin(mf.C * math.atan(math.pi / 2))
    )
    assert mf.saturation_force() == pytest.approx(expected, rel=1e-15)
    assert float(mf.force(1e10)) == pytest.approx(expected, rel=1e-6)


@pytest.mark.parametrize("mf", SHAPES, ids=repr)
def test_force_is_odd_and_positive_for_positive_slip(mf):
    alpha = np.linspace(0, 0.6, 301)
    np.testing.assert_array_equal(mf.force(-alpha), -mf.force(alpha))
    assert np.all(mf.force(alpha[1:]) > 0)  # C < 2: the force never turns over


@pytest.mark.parametrize("mf", SHAPES, ids=repr)
def test_sympy_law_equals_numpy_force(mf):
    alpha = np.random.default_rng(7).uniform(-0.5, 0.5, 25)
    # Evaluated through mpmath, a path independent of NumPy's functions.
    law = sp.lambdify(ALPHA, mf.law(ALPHA), modules="mpmath")
    np.testing.assert_allclose(
        [float(law(a)) for a in alpha], mf.force(alpha), rtol=1e-12, atol=1e-9
    )
    assert mf.law(ALPHA).atoms(sp.Symbol) == {ALPHA}


def test_linear_tyre_is_the_small_slip_limit():
    mf = T.magic_formula_for_load(3500.0)
    linear = T.LinearTyre(mf.cornering_stiffness)
    alpha = np.array([-1e-5, 2e-5, 3e-5])
    np.testing.assert_allclose(linear.force(alpha), mf.cornering_stiffness * alpha)
    np.testing.assert_allclose(mf.force(alpha), linear.force(alpha), rtol=1e-6)
    assert linear.law(ALPHA) == sp.Float(mf.cornering_stiffness) * ALPHA


def test_bakker_set_in_its_own_units():
    """The radian tyre reproduces the original degree formula at every slip angle."""
    c = T.BAKKER_1987_LATERAL
    fz_kn = 4.5
    d = c.a1 * fz_kn**2 + c.a2 * fz_kn
    b_deg = c.a3 * math.sin(c.a4 * math.atan(c.a5 * fz_kn)) / (c.a0 * d)
    e = c.a6 * fz_kn**2 + c.a7 * fz_kn + c.a8
    mf = T.magic_formula_for_load(fz_kn * 1000.0)
    for degrees in (0.5, 2.0, 5.0, 12.0):
        x = b_deg * degrees
        original = d * math.sin(c.a0 * math.atan(x - e * (x - math.atan(x))))
        assert float(mf.force(math.radians(degrees))) == pytest.approx(original, rel=1e-12)
    # Plausible passenger-car values: mu ~ 0.9, C_alpha/Fz ~ 15 per rad, peak near 10 degrees.
    assert 0.85 < mf.D / (fz_kn * 1000) < 0.95
    assert 12 < mf.cornering_stiffness / (fz_kn * 1000) < 16
    assert 5.0 < math.degrees(mf.peak_slip_angle()) < 12.0


def test_cornering_stiffness_grows_then_saturates_with_load():
    loads = np.linspace(500.0, 12000.0, 2301)
    stiffness = np.array([T.magic_formula_for_load(f).cornering_stiffness for f in loads])
    top = int(np.argmax(stiffness))
    assert np.all(np.diff(stiffness[: top + 1]) > 0) and np.all(np.diff(stiffness[top:]) < 0)
    expected = math.tan(math.pi / (2 * 1.82)) / 0.208 * 1000.0  # a4 atan(a5 Fz) = pi/2
    assert T.BAKKER_1987_LATERAL.load_of_peak_stiffness() == pytest.approx(expected)
    assert loads[top] == pytest.approx(expected, abs=loads[1] - loads[0])
    assert expected == pytest.approx(5620.0, abs=10.0)
    # Degressive: the stiffness per unit load falls as the load rises.
    assert np.all(np.diff(stiffness / loads) < 0)


def test_axle_is_the_sum_of_its_tyres():
    axle = T.axle_tyre(9000.0)
    single = T.magic_formula_for_load(4500.0)
    alpha = np.linspace(-0.3, 0.3, 61)
    np.testing.assert_allclose(axle.force(alpha), 2 * single.force(alpha), rtol=1e-14)
    teaching_axle = T.axle_tyre(9000.0, coefficients=None)
    np.testing.assert_allclose(
        teaching_axle.force(alpha), 2 * T.teaching_tyre(4500.0).force(alpha), rtol=1e-14
    )


def test_teaching_tyre_is_load_proportional():
    light, heavy = T.teaching_tyre(2000.0), T.teaching_tyre(6000.0)
    assert light.D == pytest.approx(0.9 * 2000.0)
    assert light.cornering_stiffness == pytest.approx(15.0 * 2000.0)
    np.testing.assert_allclose(heavy.force(np.r_[0.05, 0.2]), 3 * light.force(np.r_[0.05, 0.2]))


def test_friction_scaling():
    mf = T.MagicFormula(10.0, 1.3, 4000.0, 0.5)
    wet = mf.scaled(0.6)
    assert wet.D == pytest.approx(2400.0) and wet.peak_force == pytest.approx(2400.0)
    assert wet.cornering_stiffness == pytest.approx(mf.cornering_stiffness)
    plain = mf.scaled(0.6, keep_cornering_stiffness=False)
    np.testing.assert_allclose(plain.force(np.r_[0.1, 0.3]), 0.6 * mf.force(np.r_[0.1, 0.3]))


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: T.MagicFormula(10.0, 1.3, 0.0, 0.5), "D"),
        (lambda: T.MagicFormula(10.0, 1.3, -5.0, 0.5), "D"),
        (lambda: T.MagicFormula(10.0, 0.0, 4000.0, 0.5), "C"),
        (lambda: T.MagicFormula(-1.0, 1.3, 4000.0, 0.5), "B"),
        (lambda: T.MagicFormula(10.0, 1.3, 4000.0, 1.2), "E"),
        (lambda: T.MagicFormula(10.0, 1.3, float("nan"), 0.5), "D"),
        (lambda: T.LinearTyre(-80e3), "cornering_stiffness"),
        (lambda: T.magic_formula_for_load(-3000.0), "Fz"),
        (lambda: T.magic_formula_for_load(0.0), "Fz"),
        (lambda: T.magic_formula_for_load(50e3), "Fz"),
        (lambda: T.teaching_tyre(4000.0, mu=0.0), "mu"),
        (lambda: T.axle_tyre(8000.0, tyres=0), "tyres"),
        (lambda: T.axle_tyre(-8000.0), "axle_load"),
        (lambda: T.MagicFormula(10.0, 1.3, 4000.0).scaled(0.0), "friction_factor"),
        # numbers are finite reals: no text, booleans or infinities (core.values)
        (lambda: T.LinearTyre("80000"), "cornering_stiffness"),
        (lambda: T.MagicFormula(10.0, True, 4000.0, 0.5), "C"),
        (lambda: T.MagicFormula(10.0, 1.3, float("inf"), 0.5), "D"),
        (lambda: T.magic_formula_for_load("4000"), "Fz"),
        (lambda: T.teaching_tyre(4000.0, mu=1j), "mu"),
        (lambda: T.axle_tyre(8000.0, tyres=True), "tyres"),
    ],
)
def test_nonsense_raises_parameter_error_naming_it(call, name):
    with pytest.raises(ParameterError, match=name):
        call()
