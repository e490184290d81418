"""The trace of the causality procedure: its steps, named as in the chapter, printed as a table.

>>> trace = Trace([Step(1, "source", "F", "b1", "stroke at J", "Se F imposes the effort")])
>>> print(trace)
#  step    element  bond  assigned     why
--------------------------------------------------------------
1  source  F        b1    stroke at J  Se F imposes the effort
"""

from __future__ import annotations

import html
import textwrap
from dataclasses import dataclass

RULES = {
    "source": "fix the causality of a source",
    "open junction": "a junction with a single bond takes its variable from that bond",
    "junction": "a junction's strong bond decides its other bonds",
    "junction-last": "the last open bond of a junction must be its strong bond",
    "two-port": "a TF passes effort through; a GY turns flow into effort",
    "storage": "give a storage element integral causality",
    "R arbitrary": "give an R element an arbitrary causality (algebraic loop)",
    "R reversal": "reverse an R element whose causality led to a contradiction",
    "internal bond": "give a bond between junctions an arbitrary causality",
    "causal loop check": "look for junctions that set each other's variables in a ring",
}


@dataclass
class Step:
    """One decision or propagation of the procedure."""

    index: int
    rule: str
    element: str | None
    bond: str | None
    assigned: str
    why: str

    def as_row(self) -> tuple[str, ...]:
        return (str(self.index), self.rule, self.element or "", self.bond or "", self.assigned,
                self.why)


class Trace(list):
    """The list of steps; prints as a table and renders as HTML in a notebook."""

    columns = ("#", "step", "element", "bond", "assigned", "why")

    width = 120  # characters per printed line; the "why" column wraps to fit

    def __str__(self) -> str:
        rows = [self.columns] + [s.as_row() for s in self]
        widths = [max(len(r[i]) for r in rows) for i in range(5)]
        indent = sum(widths) + 2 * 5
        wrap = max(30, self.width - indent)
        lines = []
        for r in rows:
            head = "  ".join(c.ljust(w) for c, w in zip(r[:5], widths, strict=True)) + "  "
            why = textwrap.wrap(r[5], wrap) or [""]
            lines.append(head + why[0])
            lines.extend(" " * indent + more for more in why[1:])
        lines.insert(1, "-" * max(len(line) for line in lines))
        return "\n".join(lines)

    def _repr_html_(self) -> str:
        head = "".join(f"<th>{c}</th>" for c in self.columns)
        body = "".join(
            "<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in s.as_row()) + "</tr>"
            for s in self
        )
        return (f"<table class='bg-trace'><thead><tr>{head}</tr></thead>"
                f"<tbody>{body}</tbody></table>")
