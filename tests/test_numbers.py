"""The one number validator (``core.values``): what it accepts, what it refuses, and how it
names the parameter at fault."""

from __future__ import annotations

import math

import numpy as np
import pytest
import sympy as sp

from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.core.values import as_finite_array, as_number, parameter_values


@pytest.mark.parametrize(
    "value, expected",
    [(300, 300.0), (2.5, 2.5), (np.float32(0.5), 0.5), (np.int64(7), 7.0),
     (np.array(2.0), 2.0), (sp.Rational(1, 4), 0.25), (sp.pi, math.pi), (0.0, 0.0),
     (2.3e-308, 2.3e-308)],
)
def test_reals_of_every_kind_become_floats(value, expected):
    number = as_number(value, "ms")
    assert type(number) is float and number == expected


@pytest.mark.parametrize(
    "value, words",
    [(True, "boolean"), (np.bool_(False), "boolean"), ("300", "text"), (b"3", "text"),
     (1j, "complex"), (sp.I, "real number"), (sp.zoo, "real number"), (None, "real number"),
     ([1.0], "real number"), (sp.Symbol("x"), "real number"), (float("nan"), "finite"),
     (float("inf"), "finite"), (-np.inf, "finite"), (sp.oo, "finite"), (10**400, "too large"),
     (1e-320, "reciprocal overflows"), (-5e-324, "smallest normal float")],
)
def test_non_numbers_and_non_finite_values_are_refused_naming_the_parameter(value, words):
    with pytest.raises(ParameterError, match=words) as caught:
        as_number(value, "ms", where="quarter car")
    assert str(caught.value).startswith("quarter car: ms ")
    assert caught.value.parameter == "ms"


def test_signs_are_checked_only_when_asked():
    assert as_number(-300, "ms") == -300.0
    assert as_number(0, "c", nonnegative=True) == 0.0
    with pytest.raises(ParameterError, match="ms must be positive, got -300.0 kg"):
        as_number(-300, "ms", positive=True, unit=" kg")
    with pytest.raises(ParameterError, match="ms must be positive"):
        as_number(0.0, "ms", positive=True)
    with pytest.raises(ParameterError, match="c must not be negative"):
        as_number(-1e-300, "c", nonnegative=True)


def test_arrays_must_be_finite_reals():
    assert as_finite_array([[1, 2], [3, 4]], "A").shape == (2, 2)
    assert as_finite_array([sp.pi, 1], "x").tolist() == [math.pi, 1.0]
    for bad, words in (([np.inf], "entry 0 is inf"), ([1.0, np.nan], "entry 1 is nan"),
                       (["1"], "text"), ([True], "booleans"), ([1j], "complex"),
                       ([sp.Symbol("k")], "not real numbers"), ([[1], [2, 3]], "real numbers")):
        with pytest.raises(ParameterError, match=words):
            as_finite_array(bad, "freqs")


def test_parameter_values_in_declared_order_by_symbol_or_name():
    ms, kt = sp.symbols("ms kt")
    assert parameter_values([ms, kt], {kt: 2, "ms": 1}) == [1.0, 2.0]
    assert parameter_values(["a"], {sp.Symbol("a"): 3}) == [3.0]
    assert parameter_values([], None) == []


def test_parameter_values_reports_missing_unknown_and_repeated_together():
    ms, kt = sp.symbols("ms kt")
    with pytest.raises(ParameterError) as caught:
        parameter_values([ms, kt], {"ms": 1, ms: 1, "v_r": 0}, "simulate",
                         hints={"v_r": "an input, give it in inputs="})
    text = str(caught.value)
    assert text.startswith("simulate: missing value for parameter(s) kt")
    assert "unknown parameter(s) v_r (an input, give it in inputs=)" in text
    assert "ms given twice" in text
    with pytest.raises(ParameterError, match="parameter ms must be a number, got the boolean"):
        parameter_values([ms], {"ms": True})
    with pytest.raises(ParameterError, match="parameter ms must be finite") as caught:
        parameter_values([ms], {ms: float("inf")}, "linear")
    assert caught.value.parameter == "ms"
