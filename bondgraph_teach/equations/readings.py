"""The two readings of a causal graph, as a student would write them out.

Reading 1, *what each element gives the system*: one local law per bond variable, in the
order the graph computes them (:func:`element_equations`). Reading 2, *what the system gives
each storage element*: those laws substituted into each state's rate, stage by stage
(:func:`derivation`, :func:`derivation_latex`).

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> eq = mass_spring_damper().state_equations()
>>> element_equations(eq)[0]
('force', Eq(e_1, F))
>>> derivation(eq)[1].stages
[f_3, f_2, p_mass/m]
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from ..causality import Variable
from .derived import DerivedEquations
from .laws import ElementLaws
from .lincomb import as_expr
from .symbols import bond_symbol, dot_latex, t


@dataclass
class DerivationStep:
    """One substitution in the derivation of a storage element's rate."""

    storage: str
    lhs: sp.Expr
    stages: list[sp.Expr]
    reason: str = ""


def element_equations(eq: DerivedEquations) -> list[tuple[str, sp.Eq]]:
    """Reading 1: ``(element id, law)`` for each bond variable, in the causal order."""
    g = eq.graph
    laws = ElementLaws(g, eq.causality, lambda s: s, nonlinear=True, inputs=eq.inputs)

    def named(v: Variable) -> sp.Symbol:
        return bond_symbol(g, v)

    out = []
    for var in eq.values:  # the values were computed in the causal order
        eid = laws.deps[var][0]
        el = g.elements[eid]
        if var not in laws.torn:
            rhs = laws.compute(var, named)
        elif el.is_storage:  # derivative causality: e = m d(f)/dt, f = C d(e)/dt
            rhs = el.param * sp.Derivative(named(laws.input_of(eid)), t) * g.port_sign(eid, var[1])
        else:
            rhs = laws.resistor(el, var, named(laws.input_of(eid)), g.port_sign(eid, var[1]))
        out.append((eid, sp.Eq(named(var), as_expr(rhs))))
    return out


def derivation(eq: DerivedEquations) -> list[DerivationStep]:
    """Reading 2: each state's rate, substitution by substitution."""
    g = eq.graph
    local = {law.lhs: law.rhs for _, law in element_equations(eq)}
    steps = []
    for el in g.elements.values():
        if el.id not in eq.causality.integral:
            continue
        bond = el.bonds[0]
        first = bond_symbol(g, ("e" if el.type == "I" else "f", bond))
        if el.type == "C":
            first = first * g.port_sign(el.id, bond)
        stages, looped = _substitution_stages(first, local)
        final = eq.rhs[eq.states.index(el.energy_symbol)]
        if stages[-1] != final:
            stages.append(final)
        reason = (f"{el.type} {el.id} receives the {'effort' if el.type == 'I' else 'flow'} "
                  f"of bond {g.bond_number(bond)}")
        if looped:
            reason += ("; the substitutions come back to a variable already replaced (an "
                       "algebraic loop), so the last line solves the loop equations")
        steps.append(DerivationStep(el.id, el.energy_symbol, stages, reason))
    return steps


def derivation_latex(eq: DerivedEquations) -> str:
    """Reading 2 as LaTeX ``aligned`` blocks, one per storage element."""
    blocks = []
    for step in derivation(eq):
        lhs = dot_latex(step.lhs)
        body = " \\\\\n".join(
            ("" if i else lhs) + " &= " + sp.latex(s) for i, s in enumerate(step.stages)
        )
        blocks.append("\\begin{aligned}\n" + body + "\n\\end{aligned}")
    return "\n\n".join(blocks)


def _substitution_stages(first: sp.Expr, local: dict) -> tuple[list[sp.Expr], bool]:
    """Replace bond variables by their local laws until none is left or one comes back.

    Returns the stages and whether a variable came back (an algebraic loop).
    """
    stages, replaced = [first], set()
    for _ in range(len(local) + 1):
        current = stages[-1]
        here = {x for x in current.free_symbols if x in local}
        nxt = current.xreplace(local)
        if nxt == current:
            return stages, False
        replaced |= here
        if nxt.free_symbols & replaced:
            return stages, True
        stages.append(nxt)
    return stages, True
