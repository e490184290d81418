"""The symbols of a derivation: time, bond variables ``e_3``/``f_3``, rates ``dp_body``.

>>> import sympy as sp
>>> rate_symbol(sp.Symbol("p_body"))
dp_body
"""

from __future__ import annotations

import sympy as sp

from ..causality import Variable
from ..core import BondGraph

# Time. Its assumptions differ from a parameter's (real only), so that a parameter named
# ``t`` (a track width, say) is a different symbol and is never differentiated against.
t = sp.Symbol("t", real=True, nonnegative=True)


def dot_latex(state: sp.Symbol) -> str:
    """LaTeX of a state's rate with the dot over the letter.

    >>> dot_latex(sp.Symbol("p_body"))
    '\\\\dot{p}_{body}'
    """
    head, _, tail = state.name.partition("_")
    dotted = r"\dot{" + sp.latex(sp.Symbol(head)) + "}"
    return dotted + (sp.latex(sp.Symbol("x_" + tail))[1:] if tail else "")


def bond_symbol(graph: BondGraph, var: Variable) -> sp.Symbol:
    """The symbol ``e_3`` / ``f_3`` of a bond variable (numbered as in the drawing).

    >>> g = BondGraph(); _ = g.add("Se", "F", id="F"); _ = g.add("I", "m", id="m")
    >>> bond_symbol(g, ("f", g.connect("F", "m")))
    f_1
    """
    kind, bond = var
    return sp.Symbol(f"{kind}_{graph.bond_number(bond)}", real=True)


def rate_symbol(state: sp.Symbol) -> sp.Symbol:
    """Symbol for the time derivative of a state or input (``dp_body``)."""
    return sp.Symbol(f"d{state.name}", real=True)
