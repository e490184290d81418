"""Numeric checkers: a number within a relative tolerance, and a matrix entry by entry.

>>> print(check_number(1.2, 1.0))
Not yet. Too high by 20 % (you gave 1.2; the tolerance is 1 %).
"""

from __future__ import annotations

import math
from collections.abc import Iterable
from typing import Any

import sympy as sp

from ..core import symbol
from .answers import (
    all_none,
    names,
    read_expression,
    read_key,
    read_matrix,
    read_number,
    unknown_symbols,
)
from .feedback import NO_ANSWER, Feedback, Unreadable, never_raise, right, wrong
from .symbolic import diagnose, is_zero

__all__ = ["check_matrix", "check_number"]


def ratio_hint(ratio: float) -> str:
    """A hint for a wrong number from its ratio to the key: 2 pi, degrees, powers of ten."""
    candidates = [
        (2 * math.pi, "it is about 2 pi times the right value: rad/s where Hz is asked?"),
        (1 / (2 * math.pi), "it is about 1/(2 pi) of the right value: Hz where rad/s is asked?"),
        (-1.0, "the magnitude is right but the sign is not"),
        (180 / math.pi, "it looks like degrees where radians are asked"),
        (math.pi / 180, "it looks like radians where degrees are asked"),
    ]
    for value, hint in candidates:
        if abs(ratio / value - 1) < 0.02:
            return hint
    if ratio > 0:
        decades = math.log10(ratio)
        k = round(decades)
        if k != 0 and abs(decades - k) < 0.01:
            return f"it is off by a factor 10^{k}: check the units"
        if abs(ratio - 2) < 0.02 or abs(ratio - 0.5) < 0.01:
            return f"it is {ratio:.3g} times the right value: a factor 2 too many or too few"
    return ""


@never_raise
def check_number(answer: Any, expected: Any, tol: float = 0.01, *, abs_tol: float = 0.0,
                 unit: str = "", hint: str = "") -> Feedback:
    """Compare a number with ``expected`` within a relative tolerance ``tol`` (1 % default).

    The feedback says 'too high' or 'too low' and by how many percent, without giving the
    expected value away. ``abs_tol`` is used when ``expected`` is zero (default 1e-9).

    >>> print(check_number(9.5, 10.0))
    Not yet. Too low by 5 % (you gave 9.5; the tolerance is 1 %).
    >>> bool(check_number("1.004", 1.0))
    True
    """
    x = read_number(answer)
    ref = read_key(read_number, expected)
    u = f" {unit}" if unit else ""
    shown = f"{x:.4g}{u}"
    if ref == 0:
        limit = abs_tol or 1e-9
        if abs(x) <= limit:
            return right(f"{shown} is right (within {limit:g}{u} of the expected value)")
        return wrong(f"Too {'high' if x > 0 else 'low'}: you gave {shown}, which should be "
                     f"zero within {limit:g}{u}", hint)
    error = (x - ref) / abs(ref)
    if abs(error) <= tol * (1 + 1e-9) or abs(x - ref) <= abs_tol:
        return right(f"{shown} is right (within {tol * 100:.3g} % of the expected value)")
    hint = hint or (ratio_hint(x / ref) if x != 0 else "")
    return wrong(f"{too_high_or_low(x, ref)} by {abs(error) * 100:.3g} % (you gave {shown}; "
                 f"the tolerance is {tol * 100:.3g} %)", hint)


def too_high_or_low(x: float, ref: float) -> str:
    """'Too high' / 'too low', or in magnitude when both are negative."""
    if ref < 0 and x < 0:
        return "Too large in magnitude" if x < ref else "Too small in magnitude"
    return "Too high" if x > ref else "Too low"



@never_raise
def check_matrix(answer: Any, expected: Any, tol: float = 1e-6, *, name: str = "the matrix",
                 rows: Iterable[str] | None = None, cols: Iterable[str] | None = None,
                 symbols: Iterable[Any] | None = None, abs_tol: float | None = None) -> Feedback:
    """Compare a matrix entry by entry: symbolically when ``expected`` has symbols, else
    numerically, each entry within the relative tolerance ``tol`` of its key. An entry that
    is zero in the key must be zero within ``abs_tol`` (default: 1e-12 times the largest
    entry, round-off). ``rows``/``cols`` name the rows and columns (states, inputs).

    >>> import sympy as sp
    >>> m, k, c = sp.symbols("m k c")
    >>> A = sp.Matrix([[-c/m, -k], [1/m, 0]])
    >>> fb = check_matrix([["-c/m", "k"], ["1/m", 0]], A, rows=["p", "q"], cols=["p", "q"])
    >>> fb.message
    'Entry (1, 2) of the matrix (row p, column q) is not right.'
    >>> fb.hint
    'its sign is reversed: every term has the opposite sign'
    >>> bool(check_matrix([[1.5, 1e9]], [[1.0, 1e9]]))  # 50 % off next to 1e9: wrong
    False
    """
    ref = [[read_key(read_expression, v, "an expected entry") for v in r]
           for r in read_key(read_matrix, expected, "the expected matrix")]
    shape = (len(ref), len(ref[0]) if ref else 0)
    row_names = list(rows) if rows is not None else None
    col_names = list(cols) if cols is not None else None
    known = set().union(*[e.free_symbols for r in ref for e in r]) if ref else set()
    if symbols is not None:
        known |= {symbol(str(s)) for s in symbols}
    ans = _read_answer_matrix(answer, name, shape, known, row_names, col_names)
    symbolic = any(e.free_symbols for r in ref for e in r)
    scale = 0.0 if symbolic else max((abs(complex(e)) for r in ref for e in r), default=0.0)
    floor = abs_tol if abs_tol is not None else 1e-12 * max(scale, 1.0)

    def equal(a: sp.Expr, e: sp.Expr) -> bool:
        if symbolic or a.free_symbols:
            return is_zero(a - e)
        av, ev = complex(a), complex(e)
        return abs(av - ev) <= (tol * abs(ev) if ev != 0 else floor)

    bad = [(i, j) for i in range(shape[0]) for j in range(shape[1])
           if not equal(ans[i][j], ref[i][j])]
    where = name[0].upper() + name[1:]
    if not bad:
        return right(f"{where} is right ({shape[0]}x{shape[1]})")
    if shape[0] == shape[1] > 1 and all(equal(ans[j][i], ref[i][j]) for i in range(shape[0])
                                         for j in range(shape[1])):
        return wrong(f"{where} is the transpose of the right one",
                     "row i holds the coefficients of the rate of state i")

    def label(i: int, j: int) -> str:
        parts = ([f"row {row_names[i]}"] if row_names else []) + \
            ([f"column {col_names[j]}"] if col_names else [])
        return f" ({', '.join(parts)})" if parts else ""

    def why(i: int, j: int) -> str:
        return _entry_hint(ans[i][j], ref[i][j], symbolic)

    i, j = bad[0]
    if len(bad) == 1:
        return wrong(f"Entry ({i + 1}, {j + 1}) of {name}{label(i, j)} is not right", why(i, j))
    entries = ", ".join(f"({a + 1}, {b + 1})" for a, b in bad[:6])
    more = "" if len(bad) <= 6 else f" and {len(bad) - 6} more"
    return wrong(f"{len(bad)} entries of {name} are not right: {entries}{more}",
                 f"entry ({i + 1}, {j + 1}){label(i, j)}: {why(i, j)}",
                 [f"entry ({a + 1}, {b + 1}){label(a, b)}: {why(a, b)}" for a, b in bad[1:6]])


def _read_answer_matrix(answer: Any, name: str, shape: tuple[int, int], known: set,
                        row_names: list | None, col_names: list | None) -> list[list[sp.Expr]]:
    where = name[0].upper() + name[1:]
    if all_none(answer):
        raise Unreadable(NO_ANSWER, "replace None by your matrix (a list of rows) and run the "
                         "cell", pending=True)
    rows = read_matrix(answer, where)
    if any(len(r) != len(rows[0]) for r in rows):
        raise Unreadable(f"{where} has rows of different lengths",
                         "every row needs the same number of entries")
    got = (len(rows), len(rows[0]) if rows else 0)
    if got != shape:
        hint = ("it looks transposed" if got == shape[::-1] else
                f"it has one row per {'state' if row_names else 'row'} and one column per "
                f"{'column name' if col_names is None else 'entry of ' + ', '.join(col_names)}")
        raise Unreadable(f"{where} is {got[0]}x{got[1]}, but it should be "
                         f"{shape[0]}x{shape[1]}", hint)
    listing = "the symbols you may use are " + names(known)
    out = []
    for i, r in enumerate(rows):
        out.append([])
        for j, v in enumerate(r):
            entry = read_expression(v, f"Entry ({i + 1}, {j + 1})",
                                    keep_pi=symbol("pi") in known)
            unknown = unknown_symbols(entry, known, f"Entry ({i + 1}, {j + 1})", listing)
            if unknown:
                raise unknown
            out[-1].append(entry)
    return out


def _entry_hint(a: sp.Expr, e: sp.Expr, symbolic: bool) -> str:
    if symbolic or a.free_symbols:
        return diagnose(a, e, [], "entry")
    av, ev = float(sp.re(a)), float(sp.re(e))
    if ev == 0:
        return "it should be zero"
    if av == 0:
        return "it should not be zero"
    return f"it is {too_high_or_low(av, ev).lower()} by {abs(av - ev) / abs(ev) * 100:.3g} %"
