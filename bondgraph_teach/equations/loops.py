"""Algebraic loops and derivative causality: solving the torn unknowns ``z`` and ``w``.

An R element in arbitrary causality closes an algebraic loop: its output ``z_r`` is an
unknown until the loop equations ``z = law(given)`` are solved. A storage element in
derivative causality gives ``w_s = param * d(given)/dt``, with the states' rates known.
The linear path solves both in exact rational-function arithmetic, kept in
:class:`~bondgraph_teach.equations.lincomb.LinComb` form; the nonlinear path with SymPy.

>>> from bondgraph_teach.teaching.examples import resistor_ladder, rigid_masses
>>> eq = resistor_ladder(capacitor=True).state_equations()  # R1 closes a loop
>>> eq.causality.arbitrary, eq.B
(['R1'], Matrix([[R2/(R1*R2 + R1*R3 + R2*R3)]]))
>>> eq = rigid_masses().state_equations()  # mass2 follows mass1: one inertia m1 + m2
>>> eq.causality.derivative, eq.A[0, 0]
(['mass2'], -c/(m1 + m2))
"""

from __future__ import annotations

from typing import Any

import sympy as sp
from sympy.polys.matrices import DomainMatrix

from ..causality import CausalityResult, Variable
from ..core import BondGraph, DerivationError
from .laws import ElementLaws
from .lincomb import LinComb, lowest_terms
from .symbols import rate_symbol

_BREAK_LOOP = ("add a small storage element (a little mass or compliance) to break the "
               "algebraic loop")


def solve_auxiliaries(graph: BondGraph, c: CausalityResult, laws: ElementLaws,
                      values: dict[Variable, Any], rates: list, states: list[sp.Symbol],
                      inputs: list[sp.Symbol], linear: bool):
    """Rates and values with the loop unknowns ``z`` and derivative unknowns ``w`` solved.

    Returns ``(rates, values, input_rates)``; ``input_rates`` are the symbols ``du/dt`` of
    the inputs whose rates a storage element in derivative causality needs.
    """
    z_syms = {laws.torn[laws.output_of(r)]: r for r in c.arbitrary}
    w_syms = {laws.torn[laws.output_of(s)]: s for s in c.derivative}
    if not z_syms and not w_syms:
        return rates, values, []
    solve = _solve_linear if linear else _solve_nonlinear
    return solve(graph, laws, values, rates, states, inputs, z_syms, w_syms)


def _loop_laws(graph: BondGraph, laws: ElementLaws, values: dict, z_syms: dict) -> dict:
    """``{z: law of its R element applied to what it is given}``."""
    out = {}
    for z, rid in z_syms.items():
        var = laws.output_of(rid)
        out[z] = laws.resistor(graph.elements[rid], var, values[laws.input_of(rid)],
                               graph.port_sign(rid, var[1]))
    return out


def _chain_error(el, sid: str) -> DerivationError:
    return DerivationError(
        f"{el.type} {sid}: its input depends on another element in derivative causality; "
        "this chain of dependent storage elements is not supported"
    )


def _solve_nonlinear(graph, laws, values, rates, states, inputs, z_syms, w_syms):
    """The nonlinear case of :func:`solve_auxiliaries`, in SymPy expressions."""
    solution: dict[sp.Symbol, sp.Expr] = {}
    if z_syms:  # algebraic loops: z = R-law(input), solved as a system
        equations = [sp.Eq(z, law) for z, law in _loop_laws(graph, laws, values, z_syms).items()]
        solution.update(_solve(equations, list(z_syms), "algebraic loop through R element(s) "
                               + ", ".join(z_syms.values())))
    rate_of_input: dict[sp.Symbol, sp.Symbol] = {}
    if w_syms:  # derivative causality: w = param * d(input)/dt, with d(state)/dt = rates
        state_rates = {s: r.xreplace(solution) for s, r in zip(states, rates, strict=True)}
        equations = []
        for w, sid in w_syms.items():
            el = graph.elements[sid]
            if el.law is not None:  # its output would need the inverse law's derivative
                raise DerivationError(f"{el.type} {sid}: a nonlinear law in derivative causality "
                                      "is not supported; give the element integral causality "
                                      "(a small compliance or mass next to it) or a linear law")
            var = laws.output_of(sid)
            given = values[laws.input_of(sid)].xreplace(solution)
            if given.free_symbols & set(w_syms):
                raise _chain_error(el, sid)
            derivative = sum((sp.diff(given, s) * state_rates[s] for s in states), sp.S.Zero)
            for u in inputs:
                if given.has(u):
                    derivative += sp.diff(given, u) * rate_of_input.setdefault(u, rate_symbol(u))
            equations.append(sp.Eq(w, el.param * derivative * graph.port_sign(sid, var[1])))
        wsol = _solve_linear_system(equations, list(w_syms), "storage elements in derivative "
                                    "causality " + ", ".join(w_syms.values()))
        solution = {k: v.xreplace(wsol) for k, v in solution.items()}
        solution.update(wsol)
    new_rates = [r.xreplace(solution) for r in rates]
    new_values = {k: v.xreplace(solution) for k, v in values.items()}
    return new_rates, new_values, list(rate_of_input.values())


def _solve_linear(graph, laws, values, rates, states, inputs, z_syms, w_syms):
    """The linear case of :func:`solve_auxiliaries`, kept in LinComb form throughout.

    First the algebraic loops (z in states, inputs and w), then the derivative-causality
    outputs w (their inputs' rates follow from the state rates), then back-substitution.
    """
    solution: dict[sp.Symbol, LinComb] = {}
    if z_syms:
        solution = _solve_lincomb(_loop_laws(graph, laws, values, z_syms),
                                  "algebraic loop through R element(s) "
                                  + ", ".join(z_syms.values()))
    input_rates: dict[sp.Symbol, sp.Symbol] = {}
    if w_syms:
        state_rates = dict(zip(states, (r.substitute(solution) for r in rates), strict=True))
        input_set = set(inputs)
        derivative_laws = {}
        for w, sid in w_syms.items():
            el = graph.elements[sid]
            var = laws.output_of(sid)
            given = values[laws.input_of(sid)].substitute(solution)
            if given.symbols() & set(w_syms):
                raise _chain_error(el, sid)
            rate = LinComb()
            for sym, coeff in given.terms.items():
                if sym in state_rates:
                    rate = rate + state_rates[sym] * coeff
                elif sym in input_set:
                    du = input_rates.setdefault(sym, rate_symbol(sym))
                    rate = rate + LinComb.of(du) * coeff
            derivative_laws[w] = rate * (el.param * graph.port_sign(sid, var[1]))
        wsol = _solve_lincomb(derivative_laws, "storage elements in derivative causality "
                              + ", ".join(w_syms.values()))
        solution = {k: v.substitute(wsol) for k, v in solution.items()}
        solution.update(wsol)
    keys = list(values)
    substituted = _substituted(rates + [values[k] for k in keys], solution)
    new_rates = [r.map_coefficients(sp.factor) for r in substituted[:len(rates)]]
    new_values = dict(zip(keys, substituted[len(rates):], strict=True))
    return new_rates, new_values, list(input_rates.values())


def _substituted(combinations: list[LinComb], solution: dict) -> list[LinComb]:
    """The combinations with the solved unknowns replaced, coefficients in lowest terms.

    Combinations without an unknown are returned as they are; the others' coefficients
    are brought to lowest terms together, in one field of rational functions.
    """
    unknowns = set(solution)
    out = list(combinations)
    touched = [i for i, lc in enumerate(out) if not unknowns.isdisjoint(lc.terms)]
    raw = [out[i].substitute(solution) for i in touched]
    coefficients = lowest_terms([c for lc in raw for c in lc.terms.values()])
    position = 0
    for i, lc in zip(touched, raw, strict=True):
        terms = dict(zip(lc.terms, coefficients[position:position + len(lc.terms)],
                         strict=True))
        position += len(lc.terms)
        out[i] = LinComb({x: c for x, c in terms.items() if c != 0})
    return out


def _solve_lincomb(equations: dict[sp.Symbol, LinComb], what: str) -> dict[sp.Symbol, LinComb]:
    """Solve ``u_i = equations[u_i]`` (linear in the unknowns ``u``) for the unknowns."""
    unknowns = list(equations)
    known = sorted(set().union(*(lc.symbols() for lc in equations.values())) - set(unknowns),
                   key=lambda s: s.name)
    n = len(unknowns)
    M = sp.eye(n) - sp.Matrix(n, n, lambda i, j: equations[unknowns[i]].coefficient(unknowns[j]))
    rhs = sp.Matrix(n, len(known), lambda i, k: equations[unknowns[i]].coefficient(known[k]))
    # Exact arithmetic in a field of rational functions of the parameters: canonical, and
    # much faster than SymPy expressions with a cancel() after every step.
    both = DomainMatrix.from_Matrix(M.row_join(rhs)).to_field()
    Md, rd = both[:, :n], both[:, n:]
    if Md.det() == Md.domain.zero:
        raise DerivationError(f"{what}: the loop equations are singular")
    if not known:
        return {u: LinComb() for u in unknowns}
    X = Md.lu_solve(rd).to_Matrix()
    return {u: LinComb({s: X[i, k] for k, s in enumerate(known) if X[i, k] != 0})
            for i, u in enumerate(unknowns)}


def _solve_linear_system(equations: list[sp.Eq], unknowns: list[sp.Symbol],
                         what: str) -> dict[sp.Symbol, sp.Expr]:
    """Solve equations linear in ``unknowns`` (the derivative-causality laws)."""
    try:
        M, rhs = sp.linear_eq_to_matrix([e.lhs - e.rhs for e in equations], unknowns)
    except (NotImplementedError, ValueError) as exc:
        raise DerivationError(f"{what}: cannot solve the equations ({exc})") from None
    if M.det() == 0:
        raise DerivationError(f"{what}: the loop equations are singular")
    sol = M.LUsolve(rhs)
    return {u: sp.cancel(v) for u, v in zip(unknowns, sol, strict=True)}


def _solve(equations: list[sp.Eq], unknowns: list[sp.Symbol],
           what: str) -> dict[sp.Symbol, sp.Expr]:
    """The one solution of nonlinear loop equations, or an error saying how to break it."""
    degree = _polynomial_degree(equations, unknowns)
    if degree is not None and degree > 1:  # several roots: no need to find them all
        raise DerivationError(f"{what}: the loop equations are polynomial of degree {degree} "
                              f"in the loop unknowns, with several solutions; {_BREAK_LOOP}")
    try:
        sols = sp.solve(equations, unknowns, dict=True)
    except (NotImplementedError, ValueError) as exc:
        raise DerivationError(f"{what}: cannot solve the loop equations ({exc}); "
                              f"{_BREAK_LOOP}") from None
    if len(sols) != 1:
        raise DerivationError(
            f"{what}: the nonlinear loop equations have {len(sols)} solutions; {_BREAK_LOOP}"
        )
    return sols[0]


def _polynomial_degree(equations: list[sp.Eq], unknowns: list[sp.Symbol]) -> int | None:
    """Total degree in the unknowns when every equation is a polynomial in them."""
    degree = 0
    for e in equations:
        try:
            degree = max(degree, sp.Poly(e.lhs - e.rhs, *unknowns).total_degree())
        except sp.PolynomialError:
            return None
    return degree
