"""The constitutive laws of the elements: what each element computes from what it is given.

The laws are written once for both representations of a bond variable: SymPy expressions
(nonlinear graphs, and the readings of the derivation) and
:class:`~bondgraph_teach.equations.lincomb.LinComb` (the linear fast path).

>>> import sympy as sp
>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> from bondgraph_teach.causality import assign_causality
>>> g = mass_spring_damper()
>>> laws = ElementLaws(g, assign_causality(g), lambda s: s, nonlinear=True, inputs=g.inputs())
>>> laws.compute(("f", "b2"), None)  # the mass gives its velocity from its momentum
p_mass/m
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import sympy as sp

from ..causality import CausalityResult, Variable, computed_variables
from ..core import BondGraph, DerivationError, Element
from .lincomb import LinComb

Value = Any  # a LinComb on the linear path, a SymPy expression otherwise
Getter = Callable[[Variable], Value]


class ElementLaws:
    """The laws of one causal graph.

    ``compute(var, get)`` is the value of ``var`` from the element that computes it, where
    ``get(v)`` gives the value of each variable it uses; ``leaf(symbol)`` wraps a symbol in
    the representation. The outputs of R elements in arbitrary causality (``z_r``) and of
    storage elements in derivative causality (``w_s``) are *torn*: new unknowns, solved
    later (:mod:`~bondgraph_teach.equations.loops`).
    """

    def __init__(self, graph: BondGraph, causality: CausalityResult,
                 leaf: Callable[[sp.Symbol], Value], nonlinear: bool,
                 inputs: list[sp.Symbol]):
        self.g, self.c, self.leaf, self.nonlinear = graph, causality, leaf, nonlinear
        self.input_set = set(inputs)
        self.zero = sp.S.Zero if nonlinear else LinComb()
        self.deps = computed_variables(graph, causality.strokes)
        self.torn: dict[Variable, sp.Symbol] = {}
        for rid in causality.arbitrary:
            self.torn[self.output_of(rid)] = sp.Symbol(f"z_{rid}", real=True)
        for sid in causality.derivative:
            self.torn[self.output_of(sid)] = sp.Symbol(f"w_{sid}", real=True)

    def output_of(self, eid: str) -> Variable:
        """The variable a one-port computes on its bond."""
        bond = self.g.elements[eid].bonds[0]
        kind = "f" if self.c.strokes[bond] == eid else "e"
        return (kind, bond)

    def input_of(self, eid: str) -> Variable:
        """The variable a one-port is given on its bond."""
        kind, bond = self.output_of(eid)
        return ("e" if kind == "f" else "f", bond)

    def compute(self, var: Variable, get: Getter) -> Value:
        """The value of ``var`` from the element that computes it."""
        eid, uses = self.deps[var]
        el = self.g.elements[eid]
        kind, bond = var
        if el.is_junction:
            return self._junction(el, var, uses, get)
        if el.is_two_port:
            return self._two_port(el, var, get)
        if var in self.torn:  # an unknown of a loop or of derivative causality
            return self.leaf(self.torn[var])
        if el.type in ("Se", "Sf"):
            return self._source_value(el)
        rho = self.g.port_sign(eid, bond)
        if el.type == "I":  # integral: the flow from the momentum
            return self._law(el, self.leaf(el.energy_symbol), lambda x: x * (1 / el.param)) * rho
        if el.type == "C":  # integral: the effort from the displacement
            return self._law(el, self.leaf(el.energy_symbol), lambda x: x * (1 / el.param))
        return self.resistor(el, var, get(uses[0]), rho)

    def _junction(self, el: Element, var: Variable, uses: list[Variable], get: Getter) -> Value:
        kind, bond = var
        if (el.type == "0") == (kind == "e"):  # a copy of the junction's common variable
            return get(uses[0])
        sign = self.g.port_sign
        total = self.zero  # the strong bond's other variable balances the junction
        for _, b in uses:
            total = total + get((kind, b)) * (-sign(el.id, b) * sign(el.id, bond))
        return total

    def _source_value(self, el: Element) -> Value:
        p = el.param
        if self.nonlinear:
            return p
        if p in self.input_set:
            return self.leaf(p)
        out = self.zero
        for term in sp.Add.make_args(sp.expand(p)):
            # One input per term: a graph whose sources are not linear in the inputs takes
            # the nonlinear path (derivation._is_linear_graph).
            syms = [s for s in term.free_symbols if s in self.input_set]
            if not syms:
                raise DerivationError(
                    f"{el.type} {el.id}: the term {term} of its parameter {p} holds no input (a "
                    "constant source); name one of its symbols an input (inputs=[...]) or "
                    "measure the variables from the equilibrium it sets"
                )
            out = out + self.leaf(syms[0]) * (term / syms[0])
        return out

    @staticmethod
    def _law(el: Element, value: Value, linear: Callable[[Value], Value]) -> Value:
        if el.law is None:
            return linear(value)
        return el.law.xreplace({el.law_variable: value})

    def resistor(self, el: Element, var: Variable, given: Value, rho: int) -> Value:
        """An R element's output ``var`` from the variable it is given (``rho``: port sign)."""
        if var[0] == "e":  # resistive: effort from the port flow
            return self._law(el, given * rho, lambda f: f * el.param)
        if el.law is None:  # conductive: port flow from the effort
            return given * (1 / el.param) * rho
        e = sp.Symbol("e_", real=True)
        solutions = sp.solve(sp.Eq(el.law, e), el.law_variable)
        if len(solutions) != 1:
            raise DerivationError(
                f"R {el.id}: its law {el.law} cannot be inverted uniquely for the conductive "
                "causality it was given; write the law as flow = g(effort) or change the graph"
            )
        return solutions[0].xreplace({e: given}) * rho

    def _two_port(self, el: Element, var: Variable, get: Getter) -> Value:
        kind, bond = var
        r1, r2 = self.g.port_sign(el.id, el.port1), self.g.port_sign(el.id, el.port2)
        m = el.param
        other = el.port2 if bond == el.port1 else el.port1
        at_port1 = bond == el.port1
        if el.type in ("TF", "MTF"):  # e1 = m e2, f2 = m f1 (port variables)
            if kind == "e":
                return get(("e", other)) * (m if at_port1 else 1 / m)
            return get(("f", other)) * ((1 / m if at_port1 else m) * r1 * r2)
        # GY, MGY: e1 = r f2, e2 = r f1
        if kind == "e":
            return get(("f", other)) * (m * (r2 if at_port1 else r1))
        return get(("e", other)) * ((r1 if at_port1 else r2) / m)
