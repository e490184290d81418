"""The data of derived state equations, apart from what is computed from them.

:class:`~bondgraph_teach.equations.result.StateEquations` adds the matrices, the numbers and
the readings; the readings, outputs and energy balance take this base class, so that they
need not import the class whose methods call them.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> eq = mass_spring_damper().state_equations()
>>> isinstance(eq, DerivedEquations), [s.name for s in eq.states]
(True, ['p_mass', 'q_spring'])
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp

from ..causality import CausalityResult, Variable
from ..core import BondGraph
from .lincomb import LinComb


@dataclass
class DerivedEquations:
    """``d(states)/dt = rhs(states, inputs)`` with the bond variables' values.

    ``values`` maps each bond variable ``(kind, bond)`` to its expression in the states and
    inputs, in the order the causal graph computes them. ``input_rates`` are the symbols
    ``du/dt`` of inputs whose rates storage elements in derivative causality need;
    ``linear_rates`` the rates as linear combinations (linear graphs only).
    """

    graph: BondGraph
    causality: CausalityResult
    states: list[sp.Symbol]
    inputs: list[sp.Symbol]
    parameters: list[sp.Symbol]
    rhs: sp.Matrix
    outputs: dict[str, sp.Expr]
    values: dict[Variable, sp.Expr]
    is_linear: bool
    input_rates: list[sp.Symbol] = field(default_factory=list)
    linear_rates: list[LinComb] | None = field(default=None, repr=False)
