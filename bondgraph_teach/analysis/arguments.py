"""Checks of what callers hand an analysis: matrices and their shapes, names, time grids,
input samples and initial states (shared by the linear model and the simulation).

>>> time_grid([0.0, 0.5, 1.0])
array([0. , 0.5, 1. ])
>>> initial_state(("p", "q"), {"q": 1.0})
array([0., 1.])
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import numpy as np

from ..core.errors import ParameterError
from ..core.values import as_finite_array, as_number, name_of

__all__ = [
    "as_keys", "as_matrix", "index_of", "initial_state", "names", "readonly", "rows_of",
    "sample_callable", "shaped", "time_grid",
]


def as_matrix(value: Any, label: str) -> np.ndarray:
    """``value`` as a float array with finite real entries; symbols are refused with a hint.

    >>> as_matrix([[1, 2]], "B").shape
    (1, 2)
    """
    try:
        return as_finite_array(value, f"matrix {label}")
    except ParameterError as error:
        raise ParameterError(f"{error} (substitute parameter values first)") from None


def shaped(value: Any, label: str, rows: int, cols: int | None, meaning: str) -> np.ndarray:
    """``value`` as a (rows x cols) matrix; vectors and scalars are accepted where unambiguous.

    >>> shaped([1.0, 2.0], "B", 2, None, "states x inputs").shape
    (2, 1)
    """
    array = as_matrix(value, label)
    if array.ndim == 0 and rows == 1 and cols in (None, 1):
        array = array.reshape(1, 1)
    elif array.ndim == 1 and cols is not None and array.size == rows * cols:
        array = array.reshape(rows, cols)
    elif array.ndim == 1 and cols is None and array.size == rows:
        array = array.reshape(rows, 1)
    if array.ndim == 2 and array.shape[0] == 0 and rows == 0:
        cols = array.shape[1] if cols is None else cols
        array = array.reshape(0, cols)
    expected = f"{rows} x {'m' if cols is None else cols}"
    if array.ndim != 2 or array.shape[0] != rows or (cols is not None and array.shape[1] != cols):
        raise ParameterError(
            f"matrix {label} must be {expected} ({meaning}), got shape {array.shape}"
        )
    return array


def rows_of(C: Any) -> int:
    """How many outputs a C given as a matrix (its rows) or a single row describes.

    >>> rows_of([[1, 0], [0, 1]]), rows_of([1, 0])
    (2, 1)
    """
    shape = np.shape(C)
    return shape[0] if len(shape) == 2 else 1


def names(given: Sequence[Any], count: int, prefix: str, kind: str) -> tuple[str, ...]:
    """``count`` distinct names: the given ones, or ``prefix0, prefix1, ...``.

    >>> names((), 2, "x", "state")
    ('x0', 'x1')
    """
    if given is None or len(given) == 0:
        return tuple(f"{prefix}{i}" for i in range(count))
    found = tuple(str(name) for name in given)
    if len(found) != count:
        raise ParameterError(f"{count} {kind} names expected, got {len(found)}: {list(found)}")
    repeated = sorted({name for name in found if found.count(name) > 1})
    if repeated:
        raise ParameterError(f"repeated {kind} names: {repeated}")
    return found


def readonly(array: np.ndarray) -> np.ndarray:
    """A contiguous float copy that cannot be written to (shared safely between callers)."""
    array = np.ascontiguousarray(array, dtype=float)
    array.setflags(write=False)
    return array


def index_of(known: tuple[str, ...], key: int | str, kind: str) -> int:
    """The position of ``key`` (a name or an index, negative allowed) among ``known``.

    >>> index_of(("a", "b"), "b", "input"), index_of(("a", "b"), -1, "input")
    (1, 1)
    """
    if isinstance(key, str):
        if key in known:
            return known.index(key)
        raise ParameterError(f"no {kind} named {key!r}; {kind}s: {list(known)}")
    is_integer = isinstance(key, (int, np.integer)) and not isinstance(key, bool)
    if is_integer and -len(known) <= key < len(known):
        return int(key) % len(known)
    raise ParameterError(f"{kind} index {key!r} out of range: {len(known)} {kind}s {list(known)}")


def as_keys(outputs: Any) -> list:
    """One key or several, as a list."""
    if isinstance(outputs, (str, int, np.integer)):
        return [outputs]
    return list(outputs)


def time_grid(t: Any) -> np.ndarray:
    """A non-empty, strictly increasing, finite time grid (s)."""
    grid = as_finite_array(t, "time grid t").ravel()
    if grid.size == 0:
        raise ParameterError("time grid t is empty")
    if np.any(np.diff(grid) <= 0):
        raise ParameterError("time grid t must be strictly increasing")
    return grid


def sample_callable(u: Callable, t: np.ndarray, m: int) -> np.ndarray:
    """Samples of u(t): one vectorised call if u accepts arrays, else one call per sample.

    >>> sample_callable(lambda t: 2 * t, np.array([0.0, 1.0]), 1).ravel()
    array([0., 2.])
    """
    try:
        values = np.asarray(u(t), dtype=float)
        if values.shape in ((t.size, m),) or (m == 1 and values.shape == (t.size,)):
            return values.reshape(t.size, m)
    except Exception:  # noqa: BLE001 - a scalar-only callable; sample it point by point
        pass
    try:
        return np.array([np.asarray(u(tk), dtype=float).reshape(m) for tk in t])
    except Exception as exc:
        raise ParameterError(f"input callable u(t) must return {m} value(s): {exc}") from exc


def initial_state(states: Sequence[str], x0: Any) -> np.ndarray:
    """The initial state: zeros, a dict by state name (missing states 0) or an array.

    >>> initial_state(("p",), {"z": 1.0})
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ParameterError: x0: unknown state(s) z (states: p)
    """
    n = len(states)
    if x0 is None:
        return np.zeros(n)
    if isinstance(x0, dict):
        given = {name_of(key): value for key, value in x0.items()}
        unknown = [name for name in given if name not in states]
        if unknown:
            raise ParameterError(
                f"x0: unknown state(s) {', '.join(unknown)} (states: {', '.join(states)})"
            )
        return np.array([as_number(given.get(s, 0.0), f"x0[{s}]") for s in states])
    values = as_finite_array(x0, "x0").ravel()
    if values.size != n:
        raise ParameterError(
            f"x0 must have {n} values (one per state: {', '.join(states)}), got {values.size}"
        )
    return values
