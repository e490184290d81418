"""Symbolic checkers: one expression, or the right-hand sides of the state equations.

Answers are compared with the key by ``sympy.simplify`` of the difference; a wrong answer
gets a hint saying how it differs (a sign, a missing or extra term, a wrong factor) without
giving the key away.

>>> bool(check_expression("m_1 + m_2", "m_2 + m_1"))
True
"""

from __future__ import annotations

from collections.abc import Iterable
from typing import Any

import sympy as sp

from ..core import symbol
from .answers import (
    equations_of,
    names,
    read_expression,
    read_key,
    read_rates,
    unknown_symbols,
)
from .feedback import NO_ANSWER, Feedback, Unreadable, never_raise, right, wrong

__all__ = ["check_expression", "check_state_equations", "diagnose", "is_zero"]


def is_zero(expr: sp.Expr) -> bool:
    """True when ``expr`` simplifies to zero.

    A difference that is not zero at one exact point is not zero: that is decided at once,
    and ``sympy.simplify`` (seconds on a wrong answer) runs only for the others.
    """
    try:
        expr = sp.expand(expr)
        if expr == 0:
            return True
        if _nonzero_at_a_point(expr):
            return False
        return sp.simplify(expr) == 0
    except Exception:  # pragma: no cover - SymPy gave up
        return False


def _nonzero_at_a_point(expr: sp.Expr) -> bool:
    point = {s: sp.Rational(2 * i + 3, 7 + i) for i, s in
             enumerate(sorted(expr.free_symbols, key=lambda s: s.name))}
    value = expr.xreplace(point)
    if value.has(sp.zoo, sp.nan, sp.oo, -sp.oo):
        return False  # undefined there: no verdict
    if isinstance(value, sp.Rational):
        return value != 0
    number = complex(value.evalf(30))
    return abs(number) > 1e-20


def is_short(expr: sp.Expr) -> bool:
    """Short enough to show in a hint without giving the key away."""
    return sp.count_ops(expr) <= 3



def linear_coefficients(expr: sp.Expr, variables: list[sp.Symbol]) -> dict | None:
    """{variable: coefficient, 1: constant} when ``expr`` is linear in ``variables``."""
    expr = sp.expand(expr)
    coeffs: dict[Any, sp.Expr] = {}
    for v in variables:
        c = sp.diff(expr, v)
        if any(c.has(w) for w in variables):
            return None
        coeffs[v] = c
    constant = expr.xreplace({v: 0 for v in variables})
    coeffs[1] = constant
    if not is_zero(expr - sum((c * v for v, c in coeffs.items() if v != 1), sp.S.Zero)
                   - constant):
        return None
    return coeffs


def diagnose(answer: sp.Expr, expected: sp.Expr, variables: list[sp.Symbol],
              what: str = "expression") -> str:
    """A hint saying how ``answer`` differs from ``expected`` (without giving it away)."""
    if is_zero(expected):
        return f"this {what} should be zero"
    if is_zero(answer):
        if what == "rate":
            return "it is zero, but this rate is not: which elements act on this storage element?"
        return f"it is zero, but this {what} is not"
    if is_zero(answer + expected):
        return "its sign is reversed: every term has the opposite sign"
    if not answer.free_symbols and expected.free_symbols - set(variables):
        names = ", ".join(sorted(s.name for s in expected.free_symbols))
        return f"it is a number, but this {what} depends on {names}"
    ratio = sp.cancel(answer / expected)
    if ratio.is_number:
        return f"it is {sp.sstr(ratio)} times the right {what}: check the factors"
    a = linear_coefficients(answer, variables) if variables else None
    e = linear_coefficients(expected, variables) if variables else None
    if a is None or e is None:
        if not ratio.free_symbols & set(variables) and is_short(ratio):
            return (f"it is {sp.sstr(ratio)} times the right {what}: check the factors "
                    "(a mass or a stiffness too many or too few?)")
        return f"it differs from the right {what}: check each element's law and the signs"
    problems = []
    for v in list(e):
        cv, ca = e[v], a.get(v, sp.S.Zero)
        term = "the term without a state or input" if v == 1 else f"the term in {v}"
        if is_zero(cv - ca):
            continue
        if is_zero(ca):
            problems.append(f"{term} is missing")
        elif is_zero(cv):
            problems.append(f"{term} does not belong here")
        elif is_zero(ca + cv):
            problems.append(f"{term} has the wrong sign")
        else:
            r = sp.cancel(ca / cv)
            if is_short(r) and not r.free_symbols & set(variables):
                problems.append(f"{term} is {sp.sstr(r)} times what it should be")
            else:
                problems.append(f"{term} has the wrong coefficient")
    if not problems:  # pragma: no cover - equal coefficients mean equal expressions
        return "check each term"
    return "; ".join(problems[:3])


@never_raise
def check_expression(answer: Any, expected: Any, *, symbols: Iterable[Any] | None = None,
                     name: str = "your expression", variables: Iterable[Any] = ()) -> Feedback:
    """Compare one symbolic expression with ``expected`` (``sympy.simplify`` of the difference).

    ``symbols`` lists the names a student may use (default: the symbols of ``expected``);
    ``variables`` are the ones whose terms the hint names (states, inputs).

    >>> bool(check_expression("m_1 + m_2", "m_2 + m_1"))
    True
    >>> fb = check_expression("k*x", "-k*x", variables=["x"])
    >>> fb.message, fb.hint
    ('Your expression is not right.', 'its sign is reversed: every term has the opposite sign')
    """
    ref = read_key(read_expression, expected, "the expected expression")
    known = set(ref.free_symbols)
    if symbols is not None:
        known |= {symbol(str(s)) for s in symbols}
    title = name[0].upper() + name[1:]
    if answer is None:
        raise Unreadable(NO_ANSWER, "replace None by your expression and run the cell",
                         pending=True)
    ans = read_expression(answer, title, keep_pi=symbol("pi") in known)
    unknown = unknown_symbols(ans, known, title, "the symbols you may use are " + names(known))
    if unknown:
        raise unknown
    if is_zero(ans - ref):
        return right(f"{title} is right")
    return wrong(f"{title} is not right", diagnose(ans, ref, [symbol(str(v)) for v in variables]))


@never_raise
def check_state_equations(graph: Any, rhs: Any) -> Feedback:
    """Compare a student's right-hand sides of d(states)/dt with the derived ones.

    ``rhs`` holds one expression (string or SymPy) per state, in the order of
    ``state_equations(graph).states``: a list, a SymPy Matrix, or a dict {state: rate} (each
    state once). Each row is compared with ``sympy.simplify``; the feedback names the first
    wrong rows and says how each differs (a sign, a missing or extra term, a wrong factor).

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> g = mass_spring_damper()
    >>> print(check_state_equations(g, ["F + k*q_spring - c*p_mass/m", "p_mass/m"]))
    Not yet. The rate of p_mass (row 1) is not right. Hint: the term in q_spring has the wrong sign.
    """
    eq = equations_of(graph)
    states = list(eq.states)
    variables = states + list(eq.inputs) + list(getattr(eq, "input_rates", []))
    answers = _read_rates(eq, rhs, variables)
    n = len(states)
    bad = [i for i, (a, e) in enumerate(zip(answers, eq.rhs, strict=True)) if not is_zero(a - e)]
    if not bad:
        return right(f"All {n} state equations match the ones derived from the bond graph"
                     if n != 1 else "The state equation matches the one derived from the bond "
                     "graph")
    if len(bad) > 1 and _is_permutation(answers, list(eq.rhs)):
        return wrong("The rates are right but in another order",
                     f"give them in the order of the states: {', '.join(s.name for s in states)}")
    hints = {i: diagnose(answers[i], eq.rhs[i], variables, "rate") for i in bad}
    if len(bad) == 1:
        i = bad[0]
        return wrong(f"The rate of {states[i].name} (row {i + 1}) is not right", hints[i])
    return wrong(f"Rows {', '.join(str(i + 1) for i in bad)} of {n} are not right",
                 "follow each storage element's bond back to the junction it sits on",
                 [f"rate of {states[i].name} (row {i + 1}): {hints[i]}" for i in bad])


def _read_rates(eq, rhs: Any, variables: list[sp.Symbol]) -> list[sp.Expr]:
    states = list(eq.states)
    known = set(variables) | set(eq.parameters) | {sp.Symbol("t", real=True)}
    listing = (f"the states are {', '.join(s.name for s in states)}; the inputs "
               f"{names(eq.inputs)}; the parameters {names(eq.parameters)}")
    rows = read_rates(rhs, states)
    if len(rows) != len(states):
        raise Unreadable(f"The model has {len(states)} state{'s' * (len(states) != 1)} "
                         f"({', '.join(s.name for s in states)}) but you gave {len(rows)} "
                         f"expression{'s' * (len(rows) != 1)}",
                         "give one rate per state, in this order")
    answers = []
    for i, (s, r) in enumerate(zip(states, rows, strict=True)):
        where = f"The rate of {s.name} (row {i + 1})"
        expr = read_expression(r, where, keep_pi=symbol("pi") in known)
        unknown = unknown_symbols(expr, known, where, listing)
        if unknown:
            raise unknown
        answers.append(expr)
    return answers


def _is_permutation(answers: list[sp.Expr], expected: list[sp.Expr]) -> bool:
    """True when the answers are the expected rates in another order."""
    left = list(range(len(expected)))
    for a in answers:
        j = next((j for j in left if is_zero(a - expected[j])), None)
        if j is None:
            return False
        left.remove(j)
    return True
