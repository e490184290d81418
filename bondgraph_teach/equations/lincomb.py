"""Linear combinations of symbols with SymPy coefficients: the fast path of the derivation.

A bond variable of a linear graph is a linear combination of states, inputs and a few
auxiliary unknowns. Keeping it as ``{symbol: coefficient}`` avoids building and
re-simplifying large SymPy expressions, so that a 400-state chain derives in seconds.

>>> import sympy as sp
>>> x, u, k = sp.symbols("x u k")
>>> v = LinComb({x: k}) + LinComb({u: 1})
>>> (2 * v).as_expr()
2*k*x + 2*u
"""

from __future__ import annotations

from collections.abc import Callable

import sympy as sp
from sympy.polys.constructor import construct_domain


class LinComb:
    """``sum(coefficient * symbol)``; supports ``+`` and scaling by a SymPy expression."""

    __slots__ = ("terms",)

    def __init__(self, terms: dict | None = None):
        self.terms: dict[sp.Symbol, sp.Expr] = terms or {}

    @classmethod
    def of(cls, symbol: sp.Symbol) -> LinComb:
        """The combination ``1 * symbol``."""
        return cls({symbol: sp.S.One})

    def __add__(self, other: LinComb) -> LinComb:
        terms = dict(self.terms)
        for s, c in other.terms.items():
            new = terms.get(s, 0) + c
            if new == 0:
                terms.pop(s, None)
            else:
                terms[s] = new
        return LinComb(terms)

    def __mul__(self, factor: sp.Expr) -> LinComb:
        if factor == 1:
            return self
        if factor == 0:
            return LinComb()
        return LinComb({s: c * factor for s, c in self.terms.items()})

    __rmul__ = __mul__

    def coefficient(self, symbol: sp.Symbol) -> sp.Expr:
        return self.terms.get(symbol, sp.S.Zero)

    def symbols(self) -> set[sp.Symbol]:
        return set(self.terms)

    def substitute(self, values: dict[sp.Symbol, LinComb]) -> LinComb:
        """Replace some symbols by linear combinations.

        >>> x, y, k = sp.symbols("x y k")
        >>> LinComb({x: k, y: 1}).substitute({y: LinComb({x: 2})})
        LinComb(x*(k + 2))
        """
        out = LinComb({s: c for s, c in self.terms.items() if s not in values})
        for s, c in self.terms.items():
            if s in values:
                out = out + values[s] * c
        return out

    def map_coefficients(self, f: Callable[[sp.Expr], sp.Expr]) -> LinComb:
        terms = {s: f(c) for s, c in self.terms.items()}
        return LinComb({s: c for s, c in terms.items() if c != 0})

    def as_expr(self) -> sp.Expr:
        return sp.Add(*[c * s for s, c in self.terms.items()])

    def __repr__(self) -> str:
        return f"LinComb({self.as_expr()})"


def as_expr(value: LinComb | sp.Expr) -> sp.Expr:
    """A SymPy expression from either representation."""
    return value.as_expr() if isinstance(value, LinComb) else value


def lowest_terms(exprs: list[sp.Expr]) -> list[sp.Expr]:
    """Each expression as one fraction in lowest terms (like ``cancel``, but in one batch).

    >>> k, m = sp.symbols("k m")
    >>> lowest_terms([k / m + 1, (k**2 - m**2) / (k - m)])
    [(k + m)/m, k + m]
    """
    if not exprs:
        return []
    try:
        domain, elements = construct_domain(exprs, field=True)
    except (sp.PolynomialError, sp.CoercionFailed, NotImplementedError):
        return [sp.cancel(e) for e in exprs]
    if domain.is_EX or domain.is_EXRAW:
        return [sp.cancel(e) for e in exprs]
    return [domain.to_sympy(x) for x in elements]
