"""Checkers for classroom exercises: compare a student's answer with what the package derives.

Each checker returns a :class:`Feedback`: one or two sentences saying that the answer is right,
or what is wrong and a hint. It is ``True`` when the answer is right, prints as text and renders
as a green or red box in a notebook. A checker never raises on a student's answer: a missing,
malformed or misspelt answer gets a message that says what to give instead.

* :func:`check_causality` -- causal strokes (any valid assignment is accepted);
* :func:`check_states` -- which energy variables are the states;
* :func:`check_state_equations` -- the right-hand sides d(states)/dt, row by row;
* :func:`check_expression` -- one symbolic expression;
* :func:`check_number` -- a number, with a relative tolerance;
* :func:`check_matrix` -- a symbolic or numeric matrix (A, B, ...).

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> g = mass_spring_damper()
>>> bool(check_state_equations(g, ["F - k*q_spring - c*p_mass/m", "p_mass/m"]))
True
>>> print(check_number(1.2, 1.0))
Not yet. Too high by 20 % (you gave 1.2; the tolerance is 1 %).
"""

from __future__ import annotations

import difflib
import html
import math
import numbers
import re
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from ..core.elements import symbol

__all__ = [
    "Feedback",
    "check_causality",
    "check_expression",
    "check_matrix",
    "check_number",
    "check_state_equations",
    "check_states",
]


# ---------------------------------------------------------------------------------------------
# Feedback
# ---------------------------------------------------------------------------------------------


@dataclass
class Feedback:
    """The answer of a checker: right or not, a message, a hint and optional details.

    ``bool(feedback)`` is True when the answer is right, so a test or a grading script can
    write ``assert check_number(x, 3.2)``.

    >>> fb = Feedback(False, "Row 2 is wrong.", "check its sign")
    >>> str(fb)
    'Not yet. Row 2 is wrong. Hint: check its sign.'
    >>> bool(fb)
    False
    """

    correct: bool
    message: str
    hint: str = ""
    details: list[str] = field(default_factory=list)
    pending: bool = False  # no answer given yet (None): shown in a neutral colour

    def __bool__(self) -> bool:
        return bool(self.correct)

    @property
    def headline(self) -> str:
        if self.correct:
            return "Right."
        return "Your turn." if self.pending else "Not yet."

    def __str__(self) -> str:
        text = f"{self.headline} {self.message}"
        if self.hint:
            text += f" Hint: {_sentence(self.hint)}"
        for d in self.details:
            text += f"\n  - {d}"
        return text

    def __repr__(self) -> str:
        return str(self)

    def _repr_html_(self) -> str:
        if self.correct:
            colour, background, mark = "#2e7d32", "#e8f5e9", "&#10004;"
        elif self.pending:
            colour, background, mark = "#5c6bc0", "#eef0fb", "&#9998;"
        else:
            colour, background, mark = "#c62828", "#ffebee", "&#10008;"
        body = f"<strong>{mark} {self.headline}</strong> {html.escape(self.message)}"
        if self.hint:
            body += f" <em>Hint:</em> {html.escape(_sentence(self.hint))}"
        if self.details:
            body += "<ul style='margin:.3em 0 0 0'>" + "".join(
                f"<li>{html.escape(d)}</li>" for d in self.details) + "</ul>"
        state = "right" if self.correct else ("pending" if self.pending else "wrong")
        return (
            f"<div class='bgt-feedback bgt-feedback-{state}' style='border-left:6px solid "
            f"{colour};background:{background};color:#1b1b1b;padding:.5em .9em;margin:.4em 0;"
            f"border-radius:4px'>{body}</div>"
        )


def _a(word: str) -> str:
    """'an int', 'a list'."""
    return ("an " if word[:1].lower() in "aeiou" else "a ") + word


def _sentence(text: str) -> str:
    text = text.strip()
    return text if not text or text[-1] in ".!?" else text + "."


def _right(message: str, details: list[str] | None = None) -> Feedback:
    return Feedback(True, _sentence(message), "", details or [])


def _wrong(message: str, hint: str = "", details: list[str] | None = None,
           pending: bool = False) -> Feedback:
    return Feedback(False, _sentence(message), hint, details or [], pending)


def _unread(m: _Malformed) -> Feedback:
    """The Feedback for an answer that could not be read (or was not given yet)."""
    return _wrong(m.message[0].upper() + m.message[1:], m.hint, pending=m.pending)


def _all_none(value: Any) -> bool:
    """None, or a list/tuple (of lists) holding only None: an exercise cell not filled in."""
    if value is None:
        return True
    if isinstance(value, (list, tuple)) and value:
        return all(_all_none(v) for v in value)
    return False


NO_ANSWER = "No answer yet"


def _never_raise(checker):
    """Turn any unexpected exception inside a checker into a red Feedback."""
    import functools

    @functools.wraps(checker)
    def wrapper(*args, **kwargs):
        try:
            return checker(*args, **kwargs)
        except Exception as exc:  # a checker must not show a student a traceback
            return _wrong(
                f"The checker could not read this answer ({type(exc).__name__}: {exc})",
                "compare the form of your answer with the example in the exercise",
            )

    return wrapper


class _Malformed(Exception):
    """An answer that cannot be read; the message says what to give instead."""

    def __init__(self, message: str, hint: str = "", pending: bool = False):
        super().__init__(message)
        self.message, self.hint, self.pending = message, hint, pending


# ---------------------------------------------------------------------------------------------
# Reading graphs, expressions and numbers
# ---------------------------------------------------------------------------------------------


def _graph_of(obj: Any):
    """A BondGraph from a graph, a VehicleModel, StateEquations or a CausalityResult."""
    from ..core.graph import BondGraph

    if isinstance(obj, BondGraph):
        return obj
    graph = getattr(obj, "graph", None)
    if isinstance(graph, BondGraph):
        return graph
    raise _Malformed(f"Expected a bond graph as the first argument, got {_a(type(obj).__name__)}",
                     "pass the graph of the exercise, e.g. check_causality(g, strokes)")


def _equations_of(obj: Any):
    """Derived StateEquations from a graph, a VehicleModel or StateEquations."""
    from ..equations.derivation import StateEquations, state_equations

    if isinstance(obj, StateEquations):
        return obj
    if hasattr(obj, "equations") and callable(obj.equations):
        eq = obj.equations()
        if isinstance(eq, StateEquations):
            return eq
    return state_equations(_graph_of(obj))


def _realify(expr: sp.Expr) -> sp.Expr:
    """Replace every symbol by the package's real symbol of the same name."""
    subs = {s: symbol(s.name) for s in expr.free_symbols if isinstance(s, sp.Symbol)}
    return expr.xreplace(subs)


_FUNCTIONS = {name: getattr(sp, name) for name in
              "sin cos tan atan atan2 exp log sqrt Abs sign tanh sinh cosh Min Max".split()}
_FUNCTIONS["abs"] = sp.Abs
_FUNCTIONS["pi"] = sp.pi


def _parse_text(text: str, where: str) -> sp.Expr:
    """Parse a student's expression string; every name is a plain real symbol."""
    original = text
    text = text.strip()
    if "=" in text:  # "dp/dt = F - k*q": keep the right-hand side
        text = text.rsplit("=", 1)[1].strip()
    text = text.replace("^", "**").replace("\u2212", "-").replace("\u00b7", "*")
    if not text:
        raise _Malformed(f"{where} is an empty string", "write an expression such as 'p_mass/m'")
    if re.search(r"[^A-Za-z0-9_+\-*/()., ]", text) or "__" in text:
        bad = sorted(set(re.findall(r"[^A-Za-z0-9_+\-*/()., ]", text)))
        raise _Malformed(f"{where} ({original!r}) contains characters an expression cannot have "
                         f"({' '.join(bad) or '__'})",
                         "use + - * / ** and parentheses, and names like p_mass")
    names = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text))
    local = {n: symbol(n) for n in names if n not in _FUNCTIONS}
    local.update({n: f for n, f in _FUNCTIONS.items() if n in names})
    try:
        expr = sp.sympify(text, locals=local, rational=True)
    except Exception:
        raise _Malformed(f"{where} ({original!r}) is not a valid expression",
                         "check the parentheses and write products with * (k*q, not k q)") \
            from None
    if not isinstance(expr, sp.Expr):
        raise _Malformed(f"{where} ({original!r}) is not an algebraic expression")
    return expr


def _as_expr(value: Any, where: str) -> sp.Expr:
    """A student's expression (string, SymPy, number or Eq) as a SymPy expression."""
    if value is None:
        raise _Malformed(f"{where} is missing (None)", "replace None by your expression")
    if isinstance(value, sp.Equality):
        value = value.rhs
    if isinstance(value, bool):
        raise _Malformed(f"{where} is {value}, not an expression")
    if isinstance(value, str):
        return _parse_text(value, where)
    if isinstance(value, sp.Expr):
        return _realify(value)
    if isinstance(value, sp.MatrixBase) and value.shape == (1, 1):
        return _realify(value[0, 0])
    if isinstance(value, numbers.Number):
        if isinstance(value, numbers.Complex) and not isinstance(value, numbers.Real):
            return sp.sympify(value)
        return sp.nsimplify(value) if isinstance(value, numbers.Integral) else sp.Float(value)
    try:  # numpy scalars
        import numpy as np

        if isinstance(value, np.generic) or (isinstance(value, np.ndarray) and value.size == 1):
            return _as_expr(value.item(), where)
    except ImportError:  # pragma: no cover
        pass
    raise _Malformed(f"{where} is {_a(type(value).__name__)}, not an expression",
                     "give a string such as 'F - k*q_spring' or a SymPy expression")


def _suggest(name: str, known: Iterable[str]) -> str:
    close = difflib.get_close_matches(name, list(known), n=1, cutoff=0.5)
    return f" (did you mean {close[0]}?)" if close else ""


def _unknown_symbols(expr: sp.Expr, known: set[sp.Symbol], where: str,
                     listing: str) -> _Malformed | None:
    unknown = sorted((s for s in expr.free_symbols if s not in known), key=lambda s: s.name)
    if not unknown:
        return None
    names = {s.name for s in known}
    first = unknown[0].name
    what = ", ".join(s.name for s in unknown)
    return _Malformed(f"{where} uses {what}, which {'is' if len(unknown) == 1 else 'are'} not "
                      f"a symbol of this model{_suggest(first, names)}", listing)


def _is_zero(expr: sp.Expr) -> bool:
    try:
        expr = sp.expand(expr)
        if expr == 0:
            return True
        return sp.simplify(expr) == 0
    except Exception:  # pragma: no cover - SymPy gave up
        return False


def _short(expr: sp.Expr) -> bool:
    return sp.count_ops(expr) <= 3


# ---------------------------------------------------------------------------------------------
# Comparing one expression with a derived one
# ---------------------------------------------------------------------------------------------


def _linear_coefficients(expr: sp.Expr, variables: list[sp.Symbol]) -> dict | None:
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
    if not _is_zero(expr - sum((c * v for v, c in coeffs.items() if v != 1), sp.S.Zero)
                    - constant):
        return None
    return coeffs


def _diagnose(answer: sp.Expr, expected: sp.Expr, variables: list[sp.Symbol],
              what: str = "expression") -> str:
    """A hint saying how ``answer`` differs from ``expected`` (without giving it away)."""
    if _is_zero(expected):
        return f"this {what} should be zero"
    if _is_zero(answer):
        if what == "rate":
            return "it is zero, but this rate is not: which elements act on this storage element?"
        return f"it is zero, but this {what} is not"
    if _is_zero(answer + expected):
        return "its sign is reversed: every term has the opposite sign"
    if not answer.free_symbols and expected.free_symbols - set(variables):
        names = ", ".join(sorted(s.name for s in expected.free_symbols))
        return f"it is a number, but this {what} depends on {names}"
    ratio = sp.simplify(answer / expected)
    if ratio.is_number:
        return f"it is {sp.sstr(ratio)} times the right {what}: check the factors"
    a = _linear_coefficients(answer, variables) if variables else None
    e = _linear_coefficients(expected, variables) if variables else None
    if a is None or e is None:
        if not ratio.free_symbols & set(variables) and _short(ratio):
            return (f"it is {sp.sstr(ratio)} times the right {what}: check the factors "
                    "(a mass or a stiffness too many or too few?)")
        return f"it differs from the right {what}: check each element's law and the signs"
    problems = []
    for v in list(e):
        cv, ca = e[v], a.get(v, sp.S.Zero)
        term = "the term without a state or input" if v == 1 else f"the term in {v}"
        if _is_zero(cv - ca):
            continue
        if _is_zero(ca):
            problems.append(f"{term} is missing")
        elif _is_zero(cv):
            problems.append(f"{term} does not belong here")
        elif _is_zero(ca + cv):
            problems.append(f"{term} has the wrong sign")
        else:
            r = sp.simplify(ca / cv)
            if _short(r) and not r.free_symbols & set(variables):
                problems.append(f"{term} is {sp.sstr(r)} times what it should be")
            else:
                problems.append(f"{term} has the wrong coefficient")
    if not problems:  # pragma: no cover - equal coefficients mean equal expressions
        return "check each term"
    return "; ".join(problems[:3])


# ---------------------------------------------------------------------------------------------
# check_number
# ---------------------------------------------------------------------------------------------


def _as_number(value: Any) -> float:
    if value is None:
        raise _Malformed(NO_ANSWER, "replace None by your number and run the cell",
                         pending=True)
    if isinstance(value, bool):
        raise _Malformed(f"{value} is not a number")
    if isinstance(value, str):
        text = value.strip()
        try:
            return float(text)
        except ValueError:
            pass
        expr = _parse_text(text, f"the answer {value!r}")
        if expr.free_symbols:
            raise _Malformed(f"the answer {value!r} still contains symbols "
                             f"({', '.join(sorted(s.name for s in expr.free_symbols))})",
                             "put in the numbers and give one value")
        value = expr
    if isinstance(value, sp.Basic):
        if isinstance(value, sp.Expr) and value.free_symbols:
            raise _Malformed(f"the answer {value} still contains symbols",
                             "put in the numbers and give one value")
        try:
            value = complex(value)
        except (TypeError, ValueError):
            raise _Malformed(f"the answer {value} is not a number") from None
    try:
        import numpy as np

        if isinstance(value, np.ndarray):
            if value.size != 1:
                raise _Malformed(f"the answer is an array of {value.size} numbers",
                                 "give one number")
            value = value.item()
        elif isinstance(value, np.generic):
            value = value.item()
    except ImportError:  # pragma: no cover
        pass
    if isinstance(value, (list, tuple, set, dict)):
        raise _Malformed(f"the answer is {_a(type(value).__name__)} of {len(value)} items",
                         "give one number")
    if isinstance(value, complex) or (isinstance(value, numbers.Complex)
                                      and not isinstance(value, numbers.Real)):
        z = complex(value)
        if abs(z.imag) > 1e-12 * max(1.0, abs(z.real)):
            raise _Malformed(f"the answer {z} is complex", "this quantity is a real number")
        value = z.real
    if not isinstance(value, numbers.Real):
        raise _Malformed(f"the answer is {_a(type(value).__name__)}, not a number")
    x = float(value)
    if math.isnan(x):
        raise _Malformed("the answer is NaN (not a number)",
                         "a division 0/0 or a missing value upstream gives NaN")
    if math.isinf(x):
        raise _Malformed("the answer is infinite", "check for a division by zero")
    return x


def _ratio_hint(ratio: float) -> str:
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


@_never_raise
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
    try:
        x = _as_number(answer)
    except _Malformed as m:
        return _unread(m)
    ref = float(_as_number(expected))
    u = f" {unit}" if unit else ""
    shown = f"{x:.4g}{u}"
    if ref == 0:
        limit = abs_tol or 1e-9
        if abs(x) <= limit:
            return _right(f"{shown} is right (within {limit:g}{u} of the expected value)")
        return _wrong(f"Too {'high' if x > 0 else 'low'}: you gave {shown}, which should be "
                      f"zero within {limit:g}{u}", hint)
    error = (x - ref) / abs(ref)
    if abs(error) <= tol * (1 + 1e-9) or abs(x - ref) <= abs_tol:
        return _right(f"{shown} is right (within {tol * 100:.3g} % of the expected value)")
    hint = hint or (_ratio_hint(x / ref) if x != 0 else "")
    return _wrong(f"{_too(x, ref)} by {abs(error) * 100:.3g} % (you gave {shown}; the tolerance "
                  f"is {tol * 100:.3g} %)", hint)


def _too(x: float, ref: float) -> str:
    """'Too high' / 'too low', or in magnitude when both are negative."""
    if ref < 0 and x < 0:
        return "Too large in magnitude" if x < ref else "Too small in magnitude"
    return "Too high" if x > ref else "Too low"


# ---------------------------------------------------------------------------------------------
# check_expression
# ---------------------------------------------------------------------------------------------


@_never_raise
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
    ref = _as_expr(expected, "the expected expression")
    known = set(ref.free_symbols)
    if symbols is not None:
        known |= {symbol(str(s)) for s in symbols}
    try:
        if answer is None:
            raise _Malformed(NO_ANSWER, "replace None by your expression and run the cell",
                             pending=True)
        ans = _as_expr(answer, name[0].upper() + name[1:])
        bad = _unknown_symbols(ans, known, name[0].upper() + name[1:],
                               "the symbols you may use are " + _names(known))
        if bad:
            raise bad
    except _Malformed as m:
        return _unread(m)
    if _is_zero(ans - ref):
        return _right(f"{name[0].upper() + name[1:]} is right")
    var = [symbol(str(v)) for v in variables]
    return _wrong(f"{name[0].upper() + name[1:]} is not right", _diagnose(ans, ref, var))


def _names(syms: Iterable[sp.Symbol]) -> str:
    names = sorted(s.name for s in syms)
    return ", ".join(names) if names else "(none: give a number)"


# ---------------------------------------------------------------------------------------------
# check_state_equations
# ---------------------------------------------------------------------------------------------


def _rows(rhs: Any, states: list[sp.Symbol]) -> list[Any]:
    """A student's right-hand sides as a list, one per state, in the model's order."""
    n = len(states)
    order = ", ".join(s.name for s in states)
    if _all_none(rhs):
        raise _Malformed(f"{NO_ANSWER}: give {n} expression{'s' * (n != 1)}, one per "
                         f"state ({order})", "replace None by your answer and run the cell",
                         pending=True)
    if isinstance(rhs, Mapping):
        names = {s.name: s for s in states}
        keyed = {}
        for key, value in rhs.items():
            k = key.name if isinstance(key, sp.Symbol) else str(key)
            k = k[1:] if k.startswith("d") and k[1:] in names and k not in names else k
            if k not in names:
                raise _Malformed(f"{key!r} is not a state of this model{_suggest(k, names)}",
                                 f"the states are {order}")
            keyed[k] = value
        missing = [s for s in names if s not in keyed]
        if missing:
            raise _Malformed(f"the rate of {', '.join(missing)} is missing",
                             f"give one expression per state ({order})")
        return [keyed[s.name] for s in states]
    if isinstance(rhs, sp.MatrixBase):
        if 1 not in rhs.shape and rhs.shape != (0, 0):
            raise _Malformed(f"you gave a {rhs.rows}x{rhs.cols} matrix",
                             f"give a column of {n} expressions, one per state ({order})")
        return list(rhs)
    if isinstance(rhs, (str, sp.Expr, numbers.Number, sp.Equality)):
        if n == 1:
            return [rhs]
        raise _Malformed(f"you gave one expression, but the model has {n} states ({order})",
                         "give a list with one expression per state, in this order")
    try:
        import numpy as np

        if isinstance(rhs, np.ndarray):
            rhs = rhs.ravel().tolist()
    except ImportError:  # pragma: no cover
        pass
    if isinstance(rhs, (list, tuple)):
        return list(rhs)
    raise _Malformed(f"the answer is {_a(type(rhs).__name__)}",
                     f"give a list of {n} expressions, one per state ({order})")


@_never_raise
def check_state_equations(graph: Any, rhs: Any) -> Feedback:
    """Compare a student's right-hand sides of d(states)/dt with the derived ones.

    ``rhs`` holds one expression (string or SymPy) per state, in the order of
    ``state_equations(graph).states``: a list, a SymPy Matrix, or a dict {state: rate}.
    Each row is compared with ``sympy.simplify``; the feedback names the first wrong rows
    and says how each differs (a sign, a missing or extra term, a wrong factor).

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> g = mass_spring_damper()
    >>> print(check_state_equations(g, ["F + k*q_spring - c*p_mass/m", "p_mass/m"]))
    Not yet. The rate of p_mass (row 1) is not right. Hint: the term in q_spring has the wrong sign.
    """
    try:
        eq = _equations_of(graph)
    except _Malformed as m:
        return _unread(m)
    states = list(eq.states)
    variables = states + list(eq.inputs) + list(getattr(eq, "input_rates", []))
    known = set(variables) | set(eq.parameters) | {sp.Symbol("t", real=True)}
    listing = (f"the states are {', '.join(s.name for s in states)}; the inputs "
               f"{_names(eq.inputs)}; the parameters {_names(eq.parameters)}")
    try:
        rows = _rows(rhs, states)
        if len(rows) != len(states):
            raise _Malformed(
                f"The model has {len(states)} state{'s' * (len(states) != 1)} "
                f"({', '.join(s.name for s in states)}) but you gave {len(rows)} "
                f"expression{'s' * (len(rows) != 1)}",
                "give one rate per state, in this order")
        answers = []
        for i, (s, r) in enumerate(zip(states, rows, strict=True)):
            where = f"The rate of {s.name} (row {i + 1})"
            expr = _as_expr(r, where)
            bad = _unknown_symbols(expr, known, where, listing)
            if bad:
                raise bad
            answers.append(expr)
    except _Malformed as m:
        return _unread(m)
    wrong = [i for i, (a, e) in enumerate(zip(answers, eq.rhs, strict=True)) if not _is_zero(a - e)]
    n = len(states)
    if not wrong:
        return _right(f"All {n} state equation{'s' * (n != 1)} match the ones derived from "
                      "the bond graph" if n != 1 else
                      "The state equation matches the one derived from the bond graph")
    # the right rates in another order?
    if len(wrong) > 1:
        used: set[int] = set()
        perm = []
        for a in answers:
            j = next((j for j, e in enumerate(eq.rhs) if j not in used and _is_zero(a - e)), None)
            if j is None:
                break
            used.add(j)
            perm.append(j)
        if len(perm) == n:
            return _wrong("The rates are right but in another order",
                          f"give them in the order of the states: "
                          f"{', '.join(s.name for s in states)}")
    details = []
    for i in wrong:
        details.append(f"rate of {states[i].name} (row {i + 1}): "
                       f"{_diagnose(answers[i], eq.rhs[i], variables, 'rate')}")
    first = wrong[0]
    if len(wrong) == 1:
        return _wrong(f"The rate of {states[first].name} (row {first + 1}) is not right",
                      _diagnose(answers[first], eq.rhs[first], variables, "rate"))
    rows_text = ", ".join(str(i + 1) for i in wrong)
    return _wrong(f"Rows {rows_text} of {n} are not right",
                  "follow each storage element's bond back to the junction it sits on",
                  details)


# ---------------------------------------------------------------------------------------------
# check_matrix
# ---------------------------------------------------------------------------------------------


def _as_matrix(value: Any, where: str) -> list[list[Any]]:
    if value is None:
        raise _Malformed(f"{where} is missing (None)", "give a SymPy Matrix or a list of rows")
    if isinstance(value, sp.MatrixBase):
        return value.tolist()
    try:
        import numpy as np

        if isinstance(value, np.ndarray):
            if value.ndim == 0:
                return [[value.item()]]
            return np.atleast_2d(value).tolist() if value.ndim <= 2 else \
                _raise(_Malformed(f"{where} has {value.ndim} dimensions"))
    except ImportError:  # pragma: no cover
        pass
    if isinstance(value, (list, tuple)):
        if not value:
            return []
        if all(isinstance(r, (list, tuple)) or _is_row(r) for r in value):
            rows = [list(r) if isinstance(r, (list, tuple)) else list(r) for r in value]
            return rows
        return [[v] for v in value]  # a flat list is a column
    if isinstance(value, (str, numbers.Number, sp.Expr)):
        return [[value]]
    raise _Malformed(f"{where} is {_a(type(value).__name__)}",
                     "give a SymPy Matrix, a NumPy array or a list of rows")


def _is_row(r: Any) -> bool:
    try:
        import numpy as np

        return isinstance(r, np.ndarray)
    except ImportError:  # pragma: no cover
        return False


def _raise(exc: Exception):
    raise exc


@_never_raise
def check_matrix(answer: Any, expected: Any, tol: float = 1e-6, *, name: str = "the matrix",
                 rows: Iterable[str] | None = None, cols: Iterable[str] | None = None,
                 symbols: Iterable[Any] | None = None) -> Feedback:
    """Compare a matrix entry by entry: symbolically when ``expected`` has symbols, else
    numerically within the relative tolerance ``tol``. ``rows``/``cols`` name the rows and
    columns (states, inputs) in the feedback.

    >>> import sympy as sp
    >>> m, k, c = sp.symbols("m k c")
    >>> A = sp.Matrix([[-c/m, -k], [1/m, 0]])
    >>> fb = check_matrix([["-c/m", "k"], ["1/m", 0]], A, rows=["p", "q"], cols=["p", "q"])
    >>> fb.message
    'Entry (1, 2) of the matrix (row p, column q) is not right.'
    >>> fb.hint
    'its sign is reversed: every term has the opposite sign'
    """
    where = name[0].upper() + name[1:]
    ref_rows = _as_matrix(expected, "the expected matrix")
    ref = [[_as_expr(v, "an expected entry") for v in r] for r in ref_rows]
    shape = (len(ref), len(ref[0]) if ref else 0)
    row_names = list(rows) if rows is not None else None
    col_names = list(cols) if cols is not None else None
    try:
        if _all_none(answer):
            raise _Malformed(NO_ANSWER, "replace None by your matrix (a list of rows) and run "
                             "the cell", pending=True)
        ans_rows = _as_matrix(answer, where)
        if any(len(r) != len(ans_rows[0]) for r in ans_rows):
            raise _Malformed(f"{where} has rows of different lengths",
                             "every row needs the same number of entries")
        got = (len(ans_rows), len(ans_rows[0]) if ans_rows else 0)
        if got != shape:
            hint = ("it looks transposed" if got == shape[::-1] else
                    f"it has one row per {'state' if row_names else 'row'} and one column per "
                    f"{'column name' if col_names is None else 'entry of ' + ', '.join(col_names)}")
            raise _Malformed(f"{where} is {got[0]}x{got[1]}, but it should be "
                             f"{shape[0]}x{shape[1]}", hint)
        known = set().union(*[e.free_symbols for r in ref for e in r]) if ref else set()
        if symbols is not None:
            known |= {symbol(str(s)) for s in symbols}
        ans = []
        for i, r in enumerate(ans_rows):
            out = []
            for j, v in enumerate(r):
                e = _as_expr(v, f"Entry ({i + 1}, {j + 1})")
                bad = _unknown_symbols(e, known, f"Entry ({i + 1}, {j + 1})",
                                       "the symbols you may use are " + _names(known))
                if bad:
                    raise bad
                out.append(e)
            ans.append(out)
    except _Malformed as m:
        return _unread(m)
    symbolic = any(e.free_symbols for r in ref for e in r)
    scale = max((abs(complex(e)) for r in ref for e in r), default=0.0) if not symbolic else 0.0

    def equal(a: sp.Expr, e: sp.Expr) -> bool:
        if symbolic or a.free_symbols:
            return _is_zero(a - e)
        av, ev = complex(a), complex(e)
        return abs(av - ev) <= tol * abs(ev) + 1e-12 * max(scale, 1.0) + tol * 1e-6 * scale

    wrong = [(i, j) for i in range(shape[0]) for j in range(shape[1])
             if not equal(ans[i][j], ref[i][j])]
    if not wrong:
        return _right(f"{where} is right ({shape[0]}x{shape[1]})")
    if shape[0] == shape[1] and shape[0] > 1 and all(
            equal(ans[j][i], ref[i][j]) for i in range(shape[0]) for j in range(shape[1])):
        return _wrong(f"{where} is the transpose of the right one",
                      "row i holds the coefficients of the rate of state i")

    def label(i: int, j: int) -> str:
        parts = []
        if row_names:
            parts.append(f"row {row_names[i]}")
        if col_names:
            parts.append(f"column {col_names[j]}")
        return f" ({', '.join(parts)})" if parts else ""

    def why(i: int, j: int) -> str:
        a, e = ans[i][j], ref[i][j]
        if symbolic or a.free_symbols:
            return _diagnose(a, e, [], "entry")
        av, ev = float(sp.re(a)), float(sp.re(e))
        if ev == 0:
            return "it should be zero"
        if av == 0:
            return "it should not be zero"
        return f"it is {_too(av, ev).lower()} by {abs(av - ev) / abs(ev) * 100:.3g} %"

    i, j = wrong[0]
    if len(wrong) == 1:
        return _wrong(f"Entry ({i + 1}, {j + 1}) of {name}{label(i, j)} is not right", why(i, j))
    entries = ", ".join(f"({a + 1}, {b + 1})" for a, b in wrong[:6])
    more = "" if len(wrong) <= 6 else f" and {len(wrong) - 6} more"
    return _wrong(f"{len(wrong)} entries of {name} are not right: {entries}{more}",
                  f"entry ({i + 1}, {j + 1}){label(i, j)}: {why(i, j)}",
                  [f"entry ({a + 1}, {b + 1}){label(a, b)}: {why(a, b)}" for a, b in wrong[1:6]])


# ---------------------------------------------------------------------------------------------
# Causality: the rules, and a small solver for "is there a valid assignment with ...?"
# ---------------------------------------------------------------------------------------------


def _integral_end(graph, eid: str) -> str:
    """The stroke end of an I or C bond in integral causality."""
    el = graph.elements[eid]
    bond = graph.bonds[el.bonds[0]]
    return eid if el.type == "I" else bond.other(eid)


def _source_end(graph, eid: str) -> str:
    el = graph.elements[eid]
    bond = graph.bonds[el.bonds[0]]
    return bond.other(eid) if el.type == "Se" else eid


def _rule_violations(graph, strokes: dict[str, str]) -> list[tuple[str, str]]:
    """(message, hint) for every source, junction and two-port rule the strokes break."""
    n = graph.bond_number
    out: list[tuple[str, str]] = []
    for el in graph.elements.values():
        if el.is_source:
            b = el.bonds[0]
            if strokes[b] != _source_end(graph, el.id):
                if el.type == "Se":
                    out.append((f"Bond {n(b)}: the effort source {el.id} must give the effort, so "
                                f"the stroke goes at the far end ({graph.bonds[b].other(el.id)})",
                                "a source's causality is fixed: Se gives effort, Sf gives flow"))
                else:
                    out.append((f"Bond {n(b)}: the flow source {el.id} gives the flow, so it "
                                f"receives the effort and the stroke is at {el.id}",
                                "a source's causality is fixed: Se gives effort, Sf gives flow"))
    for el in graph.elements.values():
        if el.is_junction:
            if el.type == "0":
                strong = [b for b in el.bonds if strokes[b] == el.id]
                var, place = "effort", "strokes at the junction"
            else:
                strong = [b for b in el.bonds if strokes[b] != el.id]
                var, place = "flow", "bonds with the stroke away from the junction"
            if len(strong) != 1:
                which = ", ".join(n(b) for b in strong)
                count = (f"{len(strong)} bonds ({which}) bring" if strong else "no bond brings")
                out.append((
                    f"{el.type}-junction {el.id}: {count} its {var} in",
                    f"a {el.type}-junction has one common {var}, so exactly one bond sets it "
                    f"(exactly one of its {place})"))
    for el in graph.elements.values():
        if el.is_two_port:
            at1, at2 = strokes[el.port1] == el.id, strokes[el.port2] == el.id
            if el.type in ("TF", "MTF") and at1 == at2:
                out.append((f"Transformer {el.id}: bonds {n(el.port1)} and {n(el.port2)} "
                            f"{'both bring' if at1 else 'both take'} the effort "
                            f"{'in' if at1 else 'out'}",
                            "a TF passes effort through: the stroke is at the TF on exactly one "
                            "of its two bonds"))
            if el.type in ("GY", "MGY") and at1 != at2:
                out.append((f"Gyrator {el.id}: only one of bonds {n(el.port1)} and "
                            f"{n(el.port2)} has its stroke at the GY",
                            "a GY turns flow into effort: the strokes are at the GY on both "
                            "bonds or on neither"))
    return out


def _storage_split(graph, strokes: dict[str, str]) -> tuple[list[str], list[str]]:
    integral, derivative = [], []
    for el in graph.elements.values():
        if el.is_storage:
            ok = strokes[el.bonds[0]] == _integral_end(graph, el.id)
            (integral if ok else derivative).append(el.id)
    return integral, derivative


def _solve_strokes(graph, fixed: dict[str, str]) -> dict[str, str] | None:
    """A complete assignment obeying all rules and the ``fixed`` strokes, or None.

    Backtracking with the propagation of the junction and two-port rules; fast for the
    graphs of a course (tens of bonds).
    """
    junctions = [e for e in graph.elements.values() if e.is_junction]
    two_ports = [e for e in graph.elements.values() if e.is_two_port]

    def strong(j, b, s):
        return (s[b] == j.id) if j.type == "0" else (s[b] != j.id)

    def strong_end(j, b, want):
        at_j = want if j.type == "0" else not want
        return j.id if at_j else graph.bonds[b].other(j.id)

    def propagate(s: dict[str, str]) -> bool:
        changed = True
        while changed:
            changed = False
            for j in junctions:
                st = [b for b in j.bonds if b in s and strong(j, b, s)]
                free = [b for b in j.bonds if b not in s]
                if len(st) > 1:
                    return False
                if st:
                    for b in free:
                        s[b] = strong_end(j, b, False)
                        changed = True
                elif len(free) == 1:
                    s[free[0]] = strong_end(j, free[0], True)
                    changed = True
                elif not free:
                    return False
            for t in two_ports:
                p1, p2 = t.port1, t.port2
                gy = t.type in ("GY", "MGY")
                for a, b in ((p1, p2), (p2, p1)):
                    if a in s:
                        at_a = s[a] == t.id
                        at_b = at_a if gy else not at_a
                        want = t.id if at_b else graph.bonds[b].other(t.id)
                        if b in s and s[b] != want:
                            return False
                        if b not in s:
                            s[b] = want
                            changed = True
        return True

    def search(s: dict[str, str]) -> dict[str, str] | None:
        if not propagate(s):
            return None
        free = [b for b in graph.bonds if b not in s]
        if not free:
            return s
        b = free[0]
        bond = graph.bonds[b]
        for end in (bond.target, bond.source):
            trial = dict(s)
            trial[b] = end
            found = search(trial)
            if found is not None:
                return found
        return None

    start = dict(fixed)
    for el in graph.elements.values():
        if el.is_source:
            b, end = el.bonds[0], _source_end(graph, el.id)
            if start.get(b, end) != end:
                return None
            start[b] = end
    return search(start)


def _reference_causality(graph):
    from ..causality.procedure import assign_causality

    return assign_causality(graph)


def _read_strokes(graph, strokes: Any) -> dict[str, str]:
    from ..causality.procedure import CausalityResult

    bonds = list(graph.bonds)
    listing = ", ".join(bonds)
    span = f"{bonds[0]} ... {bonds[-1]}" if len(bonds) > 1 else ", ".join(bonds)
    example = f"one entry per bond ({span}), each naming one of the bond's two elements"
    if strokes is None:
        raise _Malformed(NO_ANSWER,
                         f"give a dict {{bond id: element at the stroke end}}, {example}",
                         pending=True)
    if isinstance(strokes, CausalityResult):
        strokes = strokes.strokes
    if isinstance(strokes, (list, tuple)) and all(
            isinstance(p, (list, tuple)) and len(p) == 2 for p in strokes):
        strokes = dict(strokes)
    if not isinstance(strokes, Mapping):
        raise _Malformed(f"the strokes are {_a(type(strokes).__name__)}, not a dict",
                         f"give a dict {{bond id: element at the stroke end}}, {example}")
    by_number = {graph.bond_number(b): b for b in bonds}
    read: dict[str, str] = {}
    for key, value in strokes.items():
        k = str(key).strip() if isinstance(key, (str, int)) and not isinstance(key, bool) \
            else None
        if k is None:
            raise _Malformed(f"{key!r} is not a bond id", f"the bonds are {listing}")
        bid = k if k in graph.bonds else by_number.get(k)
        if bid is None:
            raise _Malformed(f"there is no bond {key!r} in this graph{_suggest(k, bonds)}",
                             f"the bonds are {listing}")
        if bid in read:
            raise _Malformed(f"bond {bid} is given twice")
        if not isinstance(value, str):
            raise _Malformed(f"the stroke of bond {bid} is {value!r}, not an element id",
                             "name the element at the stroke end, e.g. 'J' or 'mass'")
        b = graph.bonds[bid]
        v = value.strip()
        if v not in (b.source, b.target):
            raise _Malformed(f"bond {bid} joins {b.source} and {b.target}, so its stroke is at "
                             f"one of them, not at {value!r}",
                             "name the element at the end of the bond where the stroke sits")
        read[bid] = v
    missing = [b for b in bonds if b not in read]
    if missing:
        raise _Malformed(f"bond{'s' * (len(missing) > 1)} {', '.join(missing)} "
                         f"{'have' if len(missing) > 1 else 'has'} no stroke yet",
                         "every bond carries exactly one causal stroke")
    return read


@_never_raise
def check_causality(graph: Any, strokes: Any) -> Feedback:
    """Check causal strokes: ``strokes`` maps each bond id to the element at its stroke end.

    Any valid assignment is accepted, not only the one the procedure finds: every source,
    junction and two-port rule must hold, as many storage elements as possible must be in
    integral causality (which of two rigidly joined masses is integral is a free choice), and
    the junction structure must not form a causal loop. R elements may take either causality.
    Bond ids may be written ``'b3'`` or ``3``.

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> g = mass_spring_damper()
    >>> fb = check_causality(g, {"b1": "J", "b2": "mass", "b3": "J", "b4": "J"})
    >>> bool(fb)
    True
    >>> print(check_causality(g, {"b1": "J", "b2": "J", "b3": "J", "b4": "J"}).message)
    1-junction J: no bond brings its flow in.
    """
    try:
        g = _graph_of(graph)
        g.validate()
        s = _read_strokes(g, strokes)
    except _Malformed as m:
        return _unread(m)
    violations = _rule_violations(g, s)
    if violations:
        (message, hint), *rest = violations
        details = [m for m, _ in rest[:4]]
        if len(rest) > 4:
            details.append(f"... and {len(rest) - 4} more")
        return _wrong(message, hint, details)
    integral, derivative = _storage_split(g, s)
    ref = _reference_causality(g)
    best = max(len(ref.integral), len(integral))
    total = len(integral) + len(derivative)
    if len(integral) < best:
        return _wrong(
            f"The rules hold, but only {len(integral)} of {total} storage elements "
            f"{'is' if len(integral) == 1 else 'are'} in "
            f"integral causality ({', '.join(derivative)} in derivative causality); a valid "
            f"assignment with {best} exists",
            "give a storage element integral causality before you give an R or an internal "
            "bond an arbitrary one, and propagate after each choice")
    from ..causality.procedure import find_causal_loops

    loops = find_causal_loops(g, s)
    if loops and not ref.causal_loops:
        ring = " -> ".join(loops[0])
        return _wrong(f"The junctions {ring} set each other's variables in a ring (a causal "
                      "loop)", "reverse an R element or an internal bond on that ring")
    differs = [b for b in g.bonds if s[b] != ref.strokes.get(b)]
    extra = ""
    if differs:
        extra = (f". It differs from the procedure's choice at bond{'s' * (len(differs) > 1)} "
                 f"{', '.join(g.bond_number(b) for b in differs)}; both are valid")
    word = "the most possible" if total else "no storage elements"
    verb = "is" if len(integral) == 1 else "are"
    return _right(f"Every source, junction and two-port rule holds and {len(integral)} of "
                  f"{total} storage elements {verb} in integral causality, {word}{extra}")


@_never_raise
def check_states(graph: Any, states: Any) -> Feedback:
    """Check which energy variables are the states (the storage elements in integral causality).

    ``states`` lists state names (``'p_mass'``) or storage element ids (``'mass'``) in any
    order. When the choice is free (two rigidly joined masses) any valid choice is accepted.

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> print(check_states(mass_spring_damper(), ["q_spring"]))
    Not yet. The graph has 2 states and you gave 1. Hint: mass can be in integral causality too.
    """
    try:
        g = _graph_of(graph)
        g.validate()
        if _all_none(states):
            raise _Malformed(NO_ANSWER,
                             "give a list of state names such as ['p_mass', 'q_spring']",
                             pending=True)
        if isinstance(states, (str, sp.Symbol)):
            states = [states]
        if not isinstance(states, (list, tuple, set, sp.MatrixBase)):
            raise _Malformed(f"the answer is {_a(type(states).__name__)}",
                             "give a list of state names such as ['p_mass', 'q_spring']")
        storage = {e.id: e for e in g.elements.values() if e.is_storage}
        by_state = {e.state: e.id for e in storage.values()}
        names = sorted(by_state) + sorted(storage)
        chosen: list[str] = []
        for item in states:
            text = item.name if isinstance(item, sp.Symbol) else item
            if not isinstance(text, str):
                raise _Malformed(f"{item!r} is not a state name", "write names like 'p_mass'")
            text = text.strip()
            eid = by_state.get(text) or (text if text in storage else None)
            if eid is None:
                other = g.elements.get(text)
                if other is not None:
                    kind = f"{other.type}-junction" if other.is_junction else \
                        f"{other.type} element"
                    raise _Malformed(f"{text} is a {kind}, which stores no energy and has no "
                                     "state", "only I and C elements have states")
                raise _Malformed(f"{text!r} is not an energy variable of this graph"
                                 f"{_suggest(text, names)}",
                                 f"the energy variables are {', '.join(sorted(by_state))}")
            if eid in chosen:
                raise _Malformed(f"{text} is given twice")
            chosen.append(eid)
    except _Malformed as m:
        return _unread(m)
    ref = _reference_causality(g)
    n = len(ref.integral)
    if len(chosen) < n:
        left = [e for e in ref.integral if e not in chosen]
        return _wrong(f"The graph has {n} states and you gave {len(chosen)}",
                      f"{left[0]} can be in integral causality too" if len(left) == 1 else
                      "more storage elements can be in integral causality")
    if len(chosen) > n:
        return _wrong(f"The graph has only {n} independent state{'s' * (n != 1)} and you gave "
                      f"{len(chosen)}",
                      "look for storage elements whose variable is fixed by another one "
                      "(rigidly joined masses, a capacitor straight across a voltage source): "
                      "they are in derivative causality")
    fixed = {}
    for eid in storage:
        b = g.elements[eid].bonds[0]
        end = _integral_end(g, eid)
        fixed[b] = end if eid in chosen else g.bonds[b].other(end)
    if _solve_strokes(g, fixed) is None:
        return _wrong(f"{', '.join(chosen)} cannot all be in integral causality together",
                      "two storage elements tied by the junction structure (their flows or "
                      "efforts fixed by each other) cannot both be states")
    states_text = ", ".join(g.elements[e].state for e in chosen)
    if n == 1:
        return _right(f"{states_text} is a valid choice of state")
    return _right(f"The {n} states {states_text} are a valid choice")
