"""The result of the causality procedure: the strokes and what they imply for each element.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> from bondgraph_teach.causality import assign_causality
>>> assign_causality(mass_spring_damper())
CausalityResult(2 storage elements in integral causality)
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..core.graph import BondGraph
from .trace import Trace


@dataclass
class CausalityResult:
    """The causal strokes and what they imply.

    ``strokes[bond_id]`` is the element at the stroke end of the bond (it receives the
    effort and gives the flow).
    """

    graph: BondGraph
    strokes: dict[str, str]
    integral: list[str]
    derivative: list[str]
    arbitrary: list[str]
    r_causality: dict[str, str]
    causal_loops: list[list[str]]
    trace: Trace
    order: list[str] = field(default_factory=list)  # bonds in the order they were assigned

    def effort_receiver(self, bond_id: str) -> str:
        """The element that is given the effort of a bond (the stroke end)."""
        return self.strokes[bond_id]

    def effort_giver(self, bond_id: str) -> str:
        """The element that sets the effort of a bond (the end without the stroke)."""
        return self.graph.bonds[bond_id].other(self.strokes[bond_id])

    def strokes_after(self, step: int) -> dict[str, str]:
        """The strokes assigned by trace steps 1..step (for drawing the procedure)."""
        done = {s.bond for s in self.trace[:step] if s.bond}
        return {b: e for b, e in self.strokes.items() if b in done}

    @property
    def is_integral(self) -> bool:
        """True when every storage element is in integral causality."""
        return not self.derivative

    def summary(self) -> str:
        n = len(self.integral)
        parts = [f"{n} storage element{'' if n == 1 else 's'} in integral causality"]
        if self.derivative:
            parts.append(f"in derivative causality: {', '.join(self.derivative)}")
        if self.arbitrary:
            parts.append("R with arbitrary causality (algebraic loops): "
                         + ", ".join(self.arbitrary))
        if self.causal_loops:
            parts.append(f"causal loops: {'; '.join(' -> '.join(c) for c in self.causal_loops)}")
        return "; ".join(parts)

    def __repr__(self) -> str:
        return f"CausalityResult({self.summary()})"
