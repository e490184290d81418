"""Outputs of a derived model: bond variables, powers, states, rates, or expressions of them.

An output is ``(kind, id)`` with ``kind`` one of ``effort``, ``flow``, ``power``, ``state``,
``rate`` and ``id`` a bond or an element, or an expression string of states, inputs,
parameters, bond variables ``e_3``/``f_3`` and rates ``dp_mass``.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> eq = mass_spring_damper().state_equations(outputs={"v": ("flow", "mass"),
...                                                    "spring force": "k*q_spring"})
>>> eq.outputs
{'v': p_mass/m, 'spring force': k*q_spring}
"""

from __future__ import annotations

from typing import Any

import sympy as sp

from ..core import ParameterError, parse_expr, symbol
from .derived import DerivedEquations
from .symbols import bond_symbol, rate_symbol

KINDS = ("effort", "flow", "power", "state", "rate")


def output_expr(eq: DerivedEquations, name: str, spec: Any) -> sp.Expr:
    """The expression of the output ``name`` given by ``spec`` (see the module docstring)."""
    if isinstance(spec, (str, sp.Expr)):
        return _output_from_expression(eq, name, spec)
    try:
        kind, target = spec
    except (TypeError, ValueError):
        raise ParameterError(f"output {name}: give (kind, id) or an expression, not {spec!r}") \
            from None
    if kind not in KINDS:
        raise ParameterError(f"output {name}: kind must be {', '.join(KINDS[:-1])} or "
                             f"{KINDS[-1]}, not {kind!r}")
    g = eq.graph
    if target in g.bonds:
        bond, rho = target, 1
    elif target in g.elements:
        el = g.elements[target]
        if kind in ("state", "rate"):
            if el.energy_symbol not in eq.states:
                raise ParameterError(f"output {name}: {target} has no state in integral causality")
            i = eq.states.index(el.energy_symbol)
            return el.energy_symbol if kind == "state" else eq.rhs[i]
        if el.is_junction:
            bond, rho = el.bonds[0], 1
        elif el.is_one_port:
            bond, rho = el.bonds[0], g.port_sign(target, el.bonds[0])
        else:
            raise ParameterError(f"output {name}: name a bond of two-port {target}")
    else:
        raise ParameterError(f"output {name}: no bond or element {target!r}")
    if kind in ("state", "rate"):
        raise ParameterError(f"output {name}: a {kind} belongs to a storage element, not to "
                             f"bond {target}")
    e, f = eq.values[("e", bond)], eq.values[("f", bond)]
    if kind == "effort":
        return e
    if kind == "flow":
        return f * rho
    return sp.expand(e * f * rho)


def _output_from_expression(eq: DerivedEquations, name: str, text: str | sp.Expr) -> sp.Expr:
    expr = parse_expr(text, f"output {name}")
    subs = {bond_symbol(eq.graph, var): v for var, v in eq.values.items()}
    subs.update({rate_symbol(s): r for s, r in zip(eq.states, eq.rhs, strict=True)})
    subs = {symbol(k.name): v for k, v in subs.items()}
    known = set(subs) | set(eq.states) | set(eq.inputs) | set(eq.parameters)
    unknown = expr.free_symbols - known
    if unknown:
        raise ParameterError(f"output {name}: unknown symbol(s) "
                             f"{', '.join(sorted(s.name for s in unknown))}")
    return expr.xreplace(subs)
