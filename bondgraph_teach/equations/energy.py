"""The energy balance of derived equations: dH/dt = P_sources - P_dissipated, checked.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> balance = energy_balance(mass_spring_damper().state_equations())
>>> balance.H, balance.holds
(k*q_spring**2/2 + p_mass**2/(2*m), True)
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..core import Element
from .derived import DerivedEquations
from .lincomb import lowest_terms
from .symbols import rate_symbol


@dataclass
class EnergyBalance:
    """Stored energy, powers, and the check dH/dt = P_sources - P_dissipated."""

    H: sp.Expr
    dHdt: sp.Expr
    source_power: dict[str, sp.Expr]
    dissipated_power: dict[str, sp.Expr]
    residual: sp.Expr

    @property
    def holds(self) -> bool:
        return self.residual == 0

    def __repr__(self) -> str:
        return (f"EnergyBalance(holds={self.holds}, H={self.H}, sources={list(self.source_power)},"
                f" dissipators={list(self.dissipated_power)})")


def stored_energy(eq: DerivedEquations, el: Element) -> sp.Expr:
    """The energy in one storage element, in the states and inputs of ``eq``."""
    x = el.energy_symbol
    if x in eq.states:
        if el.law is None:
            return x**2 / (2 * el.param)
        s = sp.Dummy("s")
        return sp.integrate(el.law.xreplace({x: s}), (s, 0, x))
    # derivative causality (linear laws only, see loops): the co-energy variable it is given
    bond = el.bonds[0]
    given = eq.values[("f", bond)] if el.type == "I" else eq.values[("e", bond)]
    return el.param * given**2 / 2


def energy_balance(eq: DerivedEquations) -> EnergyBalance:
    """dH/dt along the derived equations against the powers of sources and R elements."""
    g = eq.graph
    H = sum((stored_energy(eq, el) for el in g.elements.values() if el.is_storage), sp.S.Zero)
    dHdt = sum((sp.diff(H, s) * r for s, r in zip(eq.states, eq.rhs, strict=True)), sp.S.Zero)
    for u in eq.inputs:
        if H.has(u):
            dHdt += sp.diff(H, u) * rate_symbol(u)
    sources, dissipated = {}, {}
    for el in g.elements.values():
        if el.is_source or el.type == "R":
            bond = el.bonds[0]
            power = eq.values[("e", bond)] * eq.values[("f", bond)] * g.port_sign(el.id, bond)
            (sources if el.is_source else dissipated)[el.id] = power
    residual = dHdt - sum(sources.values(), sp.S.Zero) + sum(dissipated.values(), sp.S.Zero)
    residual = lowest_terms([residual])[0]  # exact for rational expressions, and fast
    if residual != 0:  # trigonometric or other identities: let simplify try
        residual = sp.simplify(residual)
    return EnergyBalance(H, dHdt, sources, dissipated, residual)
