"""Causality: the Karnopp–Rosenberg sequential causality assignment procedure (SCAP).

Every bond carries one causal stroke. The stroke sits at the end of the element that
*receives* the effort; the element at the other end receives the flow. The procedure:

1. **source**: give each source its fixed causality and propagate; a junction with a
   single bond (**open junction**) fixes that bond in the same way;
2. **storage**: when nothing more propagates, give the next I or C integral causality
   and propagate; a storage element reached by propagation may end in *derivative*
   causality, which is recorded, not an error;
3. **R arbitrary**: when no storage element is left, give the next unassigned R an
   arbitrary causality and propagate (an algebraic loop); if that contradicts what is
   already fixed, the R is reversed (**R reversal**);
4. **internal bond**: when only bonds between junctions (or two-ports) are left, give one
   an arbitrary stroke and propagate;
5. **causal loop check**: look for junctions that set each other's variables in a ring.

Propagation (steps *junction*, *junction-last* and *two-port*) uses the junction rules: a
0-junction takes its effort from exactly one bond, a 1-junction its flow from exactly one;
a TF takes effort in at exactly one port, a GY at both or neither.

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph("RC")
>>> _ = g.add("Se", "V", id="battery"), g.add("0", id="J"), g.add("C", "Cap", id="cap")
>>> _ = g.chain("battery", "J", "cap")
>>> result = assign_causality(g)
>>> result.derivative
['cap']
"""

from __future__ import annotations

import html
import textwrap
from collections import deque
from dataclasses import dataclass, field

from ..core.errors import CausalityConflict, GraphError
from ..core.graph import BondGraph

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


_VARIABLE = {"0": "effort", "1": "flow"}  # what a junction takes in from one bond


def _kind(el) -> str:
    if el.is_junction:
        return "junction"
    return "two-port" if el.is_two_port else "one-port"


class _Contradiction(Exception):
    """Raised inside the procedure when a constraint cannot be met."""

    def __init__(self, place: str, bonds: tuple[str, ...], message: str):
        super().__init__(message)
        self.place, self.bonds = place, bonds
        self.wave: tuple[str, ...] = ()  # the bonds the failed decision had assigned


class _Procedure:
    """State of one run of the procedure; one method per step of the book's description."""

    def __init__(self, graph: BondGraph):
        graph.validate()
        self.g = graph
        self.strokes: dict[str, str] = {}
        self.origin: dict[str, str] = {}  # bond -> the decision (element id) that caused it
        self.trace = Trace()
        self.order: list[str] = []
        self.queue: deque[str] = deque()
        self.wave_origin = ""
        # Bookkeeping that spares propagation a rescan of every bond of a junction:
        # how many bonds of each junction are still open, and which bring its variable in.
        self.kind = {eid: _kind(el) for eid, el in graph.elements.items()}
        self.open_count = {eid: len(el.bonds) for eid, el in graph.elements.items()
                           if el.is_junction}
        self.strong: dict[str, list[str]] = {eid: [] for eid in self.open_count}
        self.fixed = {eid: self._source_stroke(eid) for eid, el in graph.elements.items()
                      if el.is_source}
        self.numbers = {bid: graph.bond_number(bid) for bid in graph.bonds}

    # -- the elementary move -----------------------------------------------------------
    def assign(self, bond: str, stroke_at: str, rule: str, element: str, why: str) -> None:
        current = self.strokes.get(bond)
        if current is not None:
            if current != stroke_at:
                raise _Contradiction(element, (bond,), f"bond {self._n(bond)} already has its "
                                     f"stroke at {current}")
            return
        b = self.g.bonds[bond]
        ends = (b.source, b.target)
        for end in ends:
            if end in self.fixed and stroke_at != self.fixed[end]:
                src = self.g.elements[end]
                var = "effort" if src.type == "Se" else "flow"
                raise _Contradiction(element, (bond,), f"{src.type} {end} would have to receive "
                                     f"the {var} of bond {self._n(bond)} instead of imposing it")
        self.strokes[bond] = stroke_at
        self.origin[bond] = self.wave_origin
        self.order.append(bond)
        note = "" if rule in ("storage", "R arbitrary", "R reversal") else \
            self._one_port_note(ends, stroke_at)
        self.trace.append(Step(len(self.trace) + 1, rule, element, bond,
                               "stroke at " + stroke_at, why + note))
        for end in ends:
            kind = self.kind[end]
            if kind == "junction":
                self.open_count[end] -= 1
                if self._is_strong(end, bond):
                    self.strong[end].append(bond)
                self.queue.append(end)
            elif kind == "two-port":
                self.queue.append(end)

    def _unassign(self, bond: str) -> None:
        b = self.g.bonds[bond]
        for end in (b.source, b.target):
            if self.kind[end] == "junction":
                self.open_count[end] += 1
                if bond in self.strong[end]:
                    self.strong[end].remove(bond)
        del self.strokes[bond]
        del self.origin[bond]

    def propagate(self) -> None:
        while self.queue:
            eid = self.queue.popleft()
            if self.kind[eid] == "junction":
                self._at_junction(eid)
            else:
                self._at_two_port(eid)

    # -- junction and two-port rules --------------------------------------------------
    def _is_strong(self, j: str, bond: str) -> bool:
        at_j = self.strokes[bond] == j
        return at_j if self.g.elements[j].type == "0" else not at_j

    def _strong_stroke(self, j: str, bond: str, strong: bool) -> str:
        at_j = strong if self.g.elements[j].type == "0" else not strong
        return j if at_j else self.g.bonds[bond].other(j)

    def _at_junction(self, j: str) -> None:
        strong, open_count = self.strong[j], self.open_count[j]
        if len(strong) > 1:
            el = self.g.elements[j]
            raise _Contradiction(j, tuple(strong[:2]), f"{el.type}-junction {j} would take its "
                                 f"{_VARIABLE[el.type]} from bonds {self._n(strong[0])} and "
                                 f"{self._n(strong[1])}")
        if strong and open_count:
            el = self.g.elements[j]
            var, s = _VARIABLE[el.type], self._n(strong[0])
            for b in [b for b in el.bonds if b not in self.strokes]:
                self.assign(b, self._strong_stroke(j, b, False), "junction", j,
                            f"{el.type}-junction {j} takes its {var} from bond {s}, so "
                            f"bond {self._n(b)} is given the {var} by {j}")
        elif not strong and open_count == 1:
            el = self.g.elements[j]
            var = _VARIABLE[el.type]
            b = next(b for b in el.bonds if b not in self.strokes)
            self.assign(b, self._strong_stroke(j, b, True), "junction-last", j,
                        f"every other bond of {el.type}-junction {j} takes its {var} from {j}, "
                        f"so bond {self._n(b)} must bring the {var} in")
        elif not strong and not open_count:
            el = self.g.elements[j]
            raise _Contradiction(j, tuple(el.bonds), f"no bond brings the {_VARIABLE[el.type]} "
                                 f"into {el.type}-junction {j}")

    def _at_two_port(self, t: str) -> None:
        el = self.g.elements[t]
        p1, p2 = el.port1, el.port2
        for a, b in ((p1, p2), (p2, p1)):
            if a not in self.strokes:
                continue
            a_at = self.strokes[a] == t
            b_at = a_at if el.type in ("GY", "MGY") else not a_at
            stroke = t if b_at else self.g.bonds[b].other(t)
            kind = "gyrator" if el.type in ("GY", "MGY") else "transformer"
            rule_text = (
                "takes effort in at both ports or at neither" if kind == "gyrator"
                else "takes effort in at exactly one port"
            )
            self.assign(b, stroke, "two-port", t,
                        f"{el.type} {t} is a {kind}: it {rule_text}; bond {self._n(a)} "
                        f"{'brings effort in' if a_at else 'takes effort out'}, so bond "
                        f"{self._n(b)} {'brings effort in' if b_at else 'takes effort out'}")

    # -- one-ports -----------------------------------------------------------------------
    def _bond_of(self, eid: str) -> str:
        return self.g.elements[eid].bonds[0]

    def _far_end(self, eid: str) -> str:
        return self.g.bonds[self._bond_of(eid)].other(eid)

    def _source_stroke(self, eid: str) -> str:
        # An effort source gives effort: the stroke is at the far end. A flow source
        # receives the effort: the stroke is at the source.
        return self._far_end(eid) if self.g.elements[eid].type == "Se" else eid

    def _integral_stroke(self, eid: str) -> str:
        # Integral I receives effort (stroke at I); integral C gives effort (stroke away).
        return eid if self.g.elements[eid].type == "I" else self._far_end(eid)

    def _one_port_note(self, ends: tuple[str, str], stroke_at: str) -> str:
        notes = []
        for end in ends:
            if self.kind[end] != "one-port":
                continue
            el = self.g.elements[end]
            if el.is_storage:
                if stroke_at == self._integral_stroke(end):
                    notes.append(f"{el.type} {end} is in integral causality")
                else:
                    given = "flow" if el.type == "I" else "effort"
                    notes.append(f"{el.type} {end} is in derivative causality (it is given its "
                                 f"{given}, so {el.state} is not a state)")
            elif el.type == "R":
                kind = "resistive (given flow, gives effort)" if stroke_at != end else \
                    "conductive (given effort, gives flow)"
                notes.append(f"R {end} is {kind}")
        return "; " + "; ".join(notes) if notes else ""

    def _n(self, bond: str) -> str:
        return self.numbers[bond]

    # -- decisions with undo ---------------------------------------------------------------
    def _try(self, origin: str, move) -> _Contradiction | None:
        mark_order, mark_trace = len(self.order), len(self.trace)
        self.wave_origin = origin
        try:
            move()
            self.propagate()
        except _Contradiction as exc:
            exc.wave = tuple(self.order[mark_order:])
            for bond in self.order[mark_order:]:
                self._unassign(bond)
            del self.order[mark_order:]
            del self.trace[mark_trace:]
            self.queue.clear()
            return exc
        return None

    # -- the procedure's stages --------------------------------------------------------
    def sources(self) -> None:
        for el in self.g.elements.values():
            if not el.is_source:
                continue
            bond = self._bond_of(el.id)
            if bond in self.strokes:
                continue  # already given by an earlier source's propagation, consistently
            var = "effort" if el.type == "Se" else "flow"
            far = self._far_end(el.id)
            why = (f"{el.type} {el.id} imposes the {var} of bond {self._n(bond)}: "
                   + (f"{far} receives the effort from it" if el.type == "Se"
                      else f"{el.id} gives the flow to {far} and receives the effort"))
            failure = self._try(el.id, lambda el=el, bond=bond, why=why: self.assign(
                bond, self._source_stroke(el.id), "source", el.id, why))
            if failure:
                raise self._conflict(el.id, failure)
        self.open_junctions()

    def open_junctions(self) -> None:
        """A junction with a single bond fixes that bond's causality, as a source would."""
        for el in self.g.elements.values():
            if not el.is_junction or len(el.bonds) != 1 or el.bonds[0] in self.strokes:
                continue
            bond = el.bonds[0]
            var, other = ("effort", "flow") if el.type == "0" else ("flow", "effort")
            why = (f"{el.type}-junction {el.id} has bond {self._n(bond)} only, so that bond must "
                   f"bring the {var} in; the junction's balance makes its {other} zero")
            failure = self._try(el.id, lambda el=el, bond=bond, why=why: self.assign(
                bond, self._strong_stroke(el.id, bond, True), "open junction", el.id, why))
            if failure:
                raise self._conflict(el.id, failure)

    def _met_by(self, failure: _Contradiction) -> set[str]:
        """Bonds already fixed at the junctions and two-ports a failed wave went through."""
        met = set()
        for b in set(failure.bonds) | set(failure.wave):
            bond = self.g.bonds[b]
            for end in (bond.source, bond.target):
                if self.kind[end] != "one-port":
                    met.update(x for x in self.g.elements[end].bonds if x in self.strokes)
        return met

    def _imposes(self, eid: str) -> str:
        # What a source, or an open junction (one bond), imposes on its bond.
        el = self.g.elements[eid]
        return "effort" if el.type in ("Se", "1") else "flow"

    def _imposer(self, eid: str) -> str:
        el = self.g.elements[eid]
        if el.is_source:
            return f"{el.type} {eid}"
        zero = "effort" if el.type == "1" else "flow"
        return f"open {el.type}-junction {eid} (one bond: it imposes zero {zero})"

    def _conflict(self, source: str, failure: _Contradiction) -> CausalityConflict:
        imposers = self.fixed.keys() | {e.id for e in self.g.elements.values()
                                        if e.is_junction and len(e.bonds) == 1}
        others = {self.origin.get(b) for b in failure.bonds} & imposers - {source}
        for b in failure.bonds:  # a source's (or an open junction's) bond forced the wrong way
            for end in (self.g.bonds[b].source, self.g.bonds[b].target):
                if end in imposers and end != source:
                    others.add(end)
        if not others:  # who fixed the bonds this wave met on its way?
            others = {self.origin.get(b) for b in self._met_by(failure)} & imposers - {source}
        rank = {eid: i for i, eid in enumerate(self.g.elements)}
        other = min(others, key=rank.__getitem__) if others else None
        place = self.g.elements[failure.place]
        where = (f"{place.type}-junction {place.id}" if place.is_junction
                 else f"{place.type} {place.id}")
        both = tuple(sorted({s for s in (other, source) if s}, key=rank.__getitem__))
        who = (f"{self._imposer(both[0])} and {self._imposer(both[1])} both impose"
               if len(both) == 2 else f"{self._imposer(source)} imposes")
        return CausalityConflict(
            f"causality conflict at {where}: {who} the {self._imposes(source)} there "
            f"({failure}). Two sources cannot set the same variable; remove one or put an "
            "element between them.",
            sources=both, at=place.id,
        )

    def storage(self) -> None:
        for el in self.g.elements.values():
            if not el.is_storage or self._bond_of(el.id) in self.strokes:
                continue
            bond = self._bond_of(el.id)
            what = "receives the effort and integrates it to its momentum" if el.type == "I" \
                else "receives the flow and integrates it to its displacement"
            why = (f"nothing left to propagate: {el.type} {el.id} gets integral causality "
                   f"(it {what} {el.state})")
            failure = self._try(el.id, lambda el=el, bond=bond, why=why: self.assign(
                bond, self._integral_stroke(el.id), "storage", el.id, why))
            if failure:
                other = self._far_end(el.id) if self._integral_stroke(el.id) == el.id else el.id
                why = (f"integral causality of {el.type} {el.id} contradicts what is fixed "
                       f"({failure}); it is given derivative causality")
                again = self._try(el.id, lambda b=bond, o=other, why=why, el=el: self.assign(
                    b, o, "storage", el.id, why))
                if again:
                    raise CausalityConflict(f"no causality fits {el.type} {el.id}: {again}",
                                            at=again.place)

    def resistors(self) -> list[str]:
        arbitrary = []
        for el in self.g.elements.values():
            if el.type != "R" or self._bond_of(el.id) in self.strokes:
                continue
            bond = self._bond_of(el.id)
            arbitrary.append(el.id)
            why = (f"no storage element left: R {el.id} is given an arbitrary causality, "
                   f"resistive (it is given the flow of bond {self._n(bond)} and gives the effort)")
            failure = self._try(el.id, lambda b=bond, el=el, why=why: self.assign(
                b, self._far_end(el.id), "R arbitrary", el.id, why))
            if failure:
                why = (f"resistive causality of R {el.id} led to a contradiction ({failure}); "
                       "reversed: conductive (given the effort, gives the flow)")
                again = self._try(el.id, lambda b=bond, el=el, why=why: self.assign(
                    b, el.id, "R reversal", el.id, why))
                if again:
                    raise CausalityConflict(f"no causality fits R {el.id}: {again}",
                                            at=again.place)
        return arbitrary

    def internal_bonds(self) -> None:
        for bond in self.g.bonds.values():
            if bond.id in self.strokes:
                continue
            why = (f"only internal bonds are left: bond {self._n(bond.id)} between {bond.source} "
                   f"and {bond.target} is given an arbitrary stroke at {bond.target}")
            failure = self._try(bond.id, lambda b=bond, why=why: self.assign(
                b.id, b.target, "internal bond", b.target, why))
            if failure:
                why = f"reversed: the stroke of bond {self._n(bond.id)} goes to {bond.source}"
                again = self._try(bond.id, lambda b=bond, why=why: self.assign(
                    b.id, b.source, "internal bond", b.source, why))
                if again:
                    raise CausalityConflict(f"no causality fits bond {bond.id}: {again}",
                                            at=again.place)


def assign_causality(graph: BondGraph) -> CausalityResult:
    """Run the sequential causality assignment procedure on ``graph``.

    Raises :class:`~bondgraph_teach.core.errors.CausalityConflict` when two sources impose the
    same variable (the message names both sources and where they meet).

    >>> import bondgraph_teach as bgt
    >>> g = bgt.BondGraph()
    >>> _ = [g.add("Se", "F", id="F"), g.add("1", id="J"), g.add("I", "m", id="mass")]
    >>> _ = g.chain("F", "J", "mass")
    >>> assign_causality(g).integral
    ['mass']
    """
    proc = _Procedure(graph)
    proc.sources()
    proc.storage()
    arbitrary = proc.resistors()
    proc.internal_bonds()
    missing = [b for b in graph.bonds if b not in proc.strokes]
    if missing:  # cannot happen for a validated graph; kept as a guard
        raise GraphError(f"bonds left without causality: {', '.join(missing)}")
    integral, derivative = [], []
    for el in graph.elements.values():
        if el.is_storage:
            at = proc.strokes[proc._bond_of(el.id)]
            (integral if at == proc._integral_stroke(el.id) else derivative).append(el.id)
    r_causality = {
        el.id: ("conductive" if proc.strokes[proc._bond_of(el.id)] == el.id else "resistive")
        for el in graph.elements.values() if el.type == "R"
    }
    loops = find_causal_loops(graph, proc.strokes)
    proc.trace.append(Step(
        len(proc.trace) + 1, "causal loop check", None, None,
        "loops found" if loops else "none",
        ("junctions that set each other's variables in a ring: "
         + "; ".join(" -> ".join(c) for c in loops)) if loops
        else "no ring of junctions sets its own variables: the assignment is complete",
    ))
    return CausalityResult(graph, dict(proc.strokes), integral, derivative, arbitrary,
                           r_causality, loops, proc.trace, list(proc.order))


# -- who computes what: the causal dependency graph ---------------------------------------
Variable = tuple[str, str]  # ("e" | "f", bond id)


def computed_variables(
    graph: BondGraph, strokes: dict[str, str]
) -> dict[Variable, tuple[str, list[Variable]]]:
    """For each bond variable, the element that computes it and the variables it uses.

    The effort of a bond is computed by the element *without* the stroke, the flow by the
    element *with* it. Storage elements in integral causality use no variable (their
    output comes from their state); in derivative causality they use their input.

    >>> import bondgraph_teach as bgt
    >>> g = bgt.BondGraph(); _ = [g.add("Sf", "v", id="S"), g.add("R", "b", id="R")]
    >>> _ = g.connect("S", "R")
    >>> computed_variables(g, {"b1": "S"})[("e", "b1")]
    ('R', [('f', 'b1')])
    """
    out: dict[Variable, tuple[str, list[Variable]]] = {}
    for el in graph.elements.values():
        gives_effort = [b for b in el.bonds if strokes[b] != el.id]
        gives_flow = [b for b in el.bonds if strokes[b] == el.id]
        if el.is_junction:
            strong = gives_flow if el.type == "0" else gives_effort
            s = strong[0]
            if el.type == "0":
                for b in gives_effort:
                    out[("e", b)] = (el.id, [("e", s)])
                out[("f", s)] = (el.id, [("f", b) for b in el.bonds if b != s])
            else:
                for b in gives_flow:
                    out[("f", b)] = (el.id, [("f", s)])
                out[("e", s)] = (el.id, [("e", b) for b in el.bonds if b != s])
        elif el.is_two_port:
            a, b = el.port1, el.port2
            for x, y in ((a, b), (b, a)):
                if el.type in ("TF", "MTF"):
                    if x in gives_effort:
                        out[("e", x)] = (el.id, [("e", y)])
                    else:
                        out[("f", x)] = (el.id, [("f", y)])
                else:
                    if x in gives_effort:
                        out[("e", x)] = (el.id, [("f", y)])
                    else:
                        out[("f", x)] = (el.id, [("e", y)])
        else:
            b = el.bonds[0]
            kind = "e" if gives_effort else "f"
            other = "f" if kind == "e" else "e"
            uses: list[Variable] = []
            if el.type == "R" or (el.is_storage and _is_derivative(el.type, kind)):
                uses = [(other, b)]
            out[(kind, b)] = (el.id, uses)
    return out


def _is_derivative(storage_type: str, output: str) -> bool:
    # Integral I outputs flow and integral C outputs effort; the other output is derivative.
    return (storage_type == "I" and output == "e") or (storage_type == "C" and output == "f")


def find_causal_loops(graph: BondGraph, strokes: dict[str, str]) -> list[list[str]]:
    """Rings of junctions and two-ports whose variables determine each other.

    Only the junction structure is followed (no R, no storage element), so every ring
    found is a causal loop in the sense of the procedure's last step. A ring of variables
    walks around a ring of junctions and two-ports, so a junction structure that is a tree
    (or a forest) has none and is not searched.
    """
    if _junction_structure_is_forest(graph):
        return []
    deps = computed_variables(graph, strokes)
    structural = {
        v: [u for u in uses if deps.get(u, ("", []))[0] and
            (graph.elements[deps[u][0]].is_junction or graph.elements[deps[u][0]].is_two_port)]
        for v, (eid, uses) in deps.items()
        if graph.elements[eid].is_junction or graph.elements[eid].is_two_port
    }
    loops, seen = [], set()
    for component in strongly_connected(structural):
        if len(component) > 1:
            ids = []
            for v in component:
                eid = deps[v][0]
                if eid not in ids:
                    ids.append(eid)
            if frozenset(ids) not in seen:  # the effort ring and its flow ring: one loop
                seen.add(frozenset(ids))
                loops.append(ids)
    return loops


def _junction_structure_is_forest(graph: BondGraph) -> bool:
    """True when the bonds between junctions and two-ports close no ring (union-find)."""
    parent: dict[str, str] = {}

    def root(x: str) -> str:
        while parent.get(x, x) != x:
            parent[x] = parent.get(parent[x], parent[x])
            x = parent[x]
        return x

    for bond in graph.bonds.values():
        a, b = graph.elements[bond.source], graph.elements[bond.target]
        if a.is_one_port or b.is_one_port:
            continue
        ra, rb = root(a.id), root(b.id)
        if ra == rb:
            return False
        parent[ra] = rb
    return True


def strongly_connected(edges: dict) -> list[list]:
    """Tarjan's strongly connected components, iterative (no recursion limit)."""
    index: dict = {}
    low: dict = {}
    on_stack: set = set()
    stack: list = []
    result: list[list] = []
    counter = 0
    for root in edges:
        if root in index:
            continue
        work = [(root, iter(edges.get(root, ())))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            node, it = work[-1]
            advanced = False
            for nxt in it:
                if nxt not in index:
                    index[nxt] = low[nxt] = counter
                    counter += 1
                    stack.append(nxt)
                    on_stack.add(nxt)
                    work.append((nxt, iter(edges.get(nxt, ()))))
                    advanced = True
                    break
                if nxt in on_stack:
                    low[node] = min(low[node], index[nxt])
            if advanced:
                continue
            work.pop()
            if work:
                low[work[-1][0]] = min(low[work[-1][0]], low[node])
            if low[node] == index[node]:
                comp = []
                while True:
                    v = stack.pop()
                    on_stack.discard(v)
                    comp.append(v)
                    if v == node:
                        break
                result.append(comp)
    return result
