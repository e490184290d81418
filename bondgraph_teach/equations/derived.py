"""What the readings, the outputs and the energy balance read of derived equations.

A :class:`typing.Protocol` that :class:`~bondgraph_teach.equations.result.StateEquations`
satisfies, so that those modules need not import the class whose methods call them.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> isinstance(mass_spring_damper().state_equations(), Derived)
True
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import sympy as sp

from ..causality import CausalityResult, Variable
from ..core import BondGraph


@runtime_checkable
class Derived(Protocol):
    """The derived equations of one graph: states, inputs, rates and bond variables."""

    graph: BondGraph
    causality: CausalityResult
    states: list[sp.Symbol]
    inputs: list[sp.Symbol]
    parameters: list[sp.Symbol]
    rhs: sp.Matrix
    values: dict[Variable, sp.Expr]
