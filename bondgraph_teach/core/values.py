"""The one place numbers given to the package are validated: finite reals (never ``bool``,
text or complex), positive or non-negative where asked, with errors naming the parameter.

>>> as_number(300, "ms", positive=True)
300.0
>>> as_number("300", "ms", where="linear model")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
bondgraph_teach.core.errors.ParameterError: linear model: ms must be a number, got '300' ...
"""

from __future__ import annotations

import math
import numbers
import sys
from collections.abc import Iterable, Mapping
from typing import Any

import numpy as np
import sympy as sp

from .errors import ParameterError

__all__ = ["as_finite_array", "as_number", "name_of", "parameter_values"]


def _refuse(message: str, name: str, where: str) -> ParameterError:
    error = ParameterError(f"{where}: {message}" if where else message)
    error.parameter = name  # type: ignore[attr-defined]  # the parameter at fault, for tools
    return error


def name_of(key: Any) -> str:
    """The name of a parameter given as a SymPy symbol or as a string.

    >>> name_of(sp.Symbol("ms")), name_of("kt")
    ('ms', 'kt')
    """
    return key.name if isinstance(key, sp.Symbol) else str(key)


def _real(value: Any, name: str, where: str) -> float:
    """``value`` as a float if it is a real number of some kind; refuse everything else."""
    if isinstance(value, (bool, np.bool_)):
        raise _refuse(f"{name} must be a number, got the boolean {value!r}", name, where)
    if isinstance(value, (str, bytes)):
        raise _refuse(
            f"{name} must be a number, got {value!r} (text is never read as a number)",
            name, where,
        )
    if isinstance(value, np.ndarray) and value.ndim == 0 and value.dtype.kind in "iuf":
        value = value[()]
    real_sympy = isinstance(value, sp.Basic) and value.is_number and value.is_extended_real
    if not real_sympy and not isinstance(value, numbers.Real):
        kind = "complex number" if isinstance(value, numbers.Complex) else type(value).__name__
        raise _refuse(f"{name} must be a real number, got the {kind} {value!r}", name, where)
    try:
        return float(value)
    except (OverflowError, TypeError, ValueError):
        raise _refuse(f"{name} is too large for a float: {value!r}", name, where) from None


def as_number(
    value: Any,
    name: str,
    *,
    positive: bool = False,
    nonnegative: bool = False,
    where: str = "",
    unit: str = "",
    label: str = "",
) -> float:
    """``value`` as a finite float, or a :class:`ParameterError` naming ``name`` (and ``where``).

    Accepts Python and NumPy reals and real SymPy numbers; refuses ``bool``, strings, complex
    numbers, NaN and +-inf, and nonzero numbers below the smallest normal float (their
    reciprocal overflows). ``positive`` / ``nonnegative`` add the sign the physics needs;
    ``unit`` is shown after the value in the message, ``label`` (default ``name``) before it.

    >>> as_number(np.float32(0.5), "c")
    0.5
    >>> as_number(-300, "ms", positive=True, unit=" kg")
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ParameterError: ms must be positive, got -300.0 kg
    >>> as_number(float("inf"), "ms", label="parameter ms")
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ParameterError: parameter ms must be finite, got inf
    """
    label = label or name
    number = _real(value, label, where)
    if not math.isfinite(number):
        raise _refuse(f"{label} must be finite, got {number!r}{unit}", name, where)
    if positive and number <= 0.0:
        raise _refuse(f"{label} must be positive, got {number!r}{unit}", name, where)
    if nonnegative and number < 0.0:
        raise _refuse(f"{label} must not be negative, got {number!r}{unit}", name, where)
    if 0.0 < abs(number) < sys.float_info.min:
        raise _refuse(
            f"{label} = {number!r}{unit} is below the smallest normal float "
            f"({sys.float_info.min:.3g}): its reciprocal overflows; use 0 or a larger value",
            name, where,
        )
    return number


def as_finite_array(value: Any, name: str, *, where: str = "") -> np.ndarray:
    """``value`` as a float array whose entries are all finite (no bools, text or complex).

    >>> as_finite_array([0, 1.5], "freqs")
    array([0. , 1.5])
    >>> as_finite_array([1.0, float("inf")], "freqs")
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ParameterError: freqs must be finite everywhere (entry 1 is inf)
    """
    try:
        raw = np.asarray(value, dtype=object if isinstance(value, sp.Basic) else None)
    except ValueError:  # ragged nesting such as [[1], [2, 3]]
        raise _refuse(f"{name} must be a rectangular array of real numbers", name, where) from None
    kind = raw.dtype.kind
    if kind in "bUSc" or (kind == "O" and raw.size and not _all_real(raw)):
        what = {"b": "booleans", "U": "text", "S": "text", "c": "complex numbers"}.get(
            kind, "entries that are not real numbers"
        )
        raise _refuse(f"{name} must hold real numbers, got {what}", name, where)
    try:
        array = np.array(raw, dtype=float)
    except (TypeError, ValueError, OverflowError):
        raise _refuse(f"{name} must hold real numbers, got {value!r}", name, where) from None
    bad = np.flatnonzero(~np.isfinite(array.ravel()))
    if bad.size:
        raise _refuse(
            f"{name} must be finite everywhere (entry {bad[0]} is {float(array.flat[bad[0]])!r})",
            name, where,
        )
    return array


def _all_real(raw: np.ndarray) -> bool:
    try:
        for item in raw.ravel():
            _real(item, "", "")
    except ParameterError:
        return False
    return True


def parameter_values(
    parameters: Iterable[Any],
    values: Mapping[Any, Any] | None,
    where: str = "",
    *,
    hints: Mapping[str, str] | None = None,
) -> list[float]:
    """One finite float per parameter, in the order of ``parameters`` (symbols or names).

    ``values`` is keyed by symbol or name. Missing, unknown or repeated (a symbol and its
    name both given) parameters are refused in one message; ``hints[name]`` is added after an
    unknown name (e.g. "an input, give it in inputs=").

    >>> ms, kt = sp.symbols("ms kt")
    >>> parameter_values([ms, kt], {"ms": 300, kt: 2e5})
    [300.0, 200000.0]
    >>> parameter_values([ms, kt], {"ms": 300, "kx": 1}, "simulate")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ParameterError: simulate: missing value for parameter(s) kt; ...
    """
    names = [name_of(p) for p in parameters]
    given: dict[str, Any] = {}
    repeated = []
    for key, value in (values or {}).items():
        name = name_of(key)
        if name in given:
            repeated.append(name)
        given[name] = value
    missing = [n for n in names if n not in given]
    unknown = [n for n in given if n not in names]
    parts = []
    if missing:
        parts.append(f"missing value for parameter(s) {', '.join(missing)}")
    if unknown:
        shown = [n + (f" ({hints[n]})" if hints and n in hints else "") for n in unknown]
        parts.append(f"unknown parameter(s) {', '.join(shown)}")
    if repeated:
        parts.append(f"parameter(s) {', '.join(repeated)} given twice (as symbol and name)")
    if parts:
        first = (missing or unknown or repeated)[0]
        raise _refuse(
            "; ".join(parts) + f" (parameters: {', '.join(names) or 'none'})", first, where
        )
    return [as_number(given[n], n, where=where, label=f"parameter {n}") for n in names]
