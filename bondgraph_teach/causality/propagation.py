"""Propagation of strokes by the junction and two-port rules, with undo, for the SCAP procedure.

A decision places one stroke; propagation then applies the rules (steps *junction*,
*junction-last* and *two-port*) until nothing more follows, writing one trace step per stroke.
A decision that contradicts a rule is undone with everything it propagated.

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph()
>>> _ = [g.add("Se", "F", id="F"), g.add("1", id="J"), g.add("I", "m", id="mass")]
>>> _ = g.chain("F", "J", "mass")
>>> p = Propagation(g)
>>> p.attempt("F", "b1", "J", "source", "F", "Se F imposes the effort")
>>> p.strokes, [s.rule for s in p.trace]
({'b1': 'J', 'b2': 'mass'}, ['source', 'junction-last'])
>>> p.attempt("mass", "b2", "J", "storage", "mass", "derivative causality")
Contradiction('bond 2 already has its stroke at mass')
"""

from __future__ import annotations

from collections import deque

from ..core.errors import CausalityConflict
from ..core.graph import BondGraph
from .rules import (
    GYRATORS,
    JUNCTION_VARIABLE,
    integral_end,
    is_strong,
    only_bond,
    source_end,
    strong_end,
    two_port_end,
)
from .trace import Step, Trace


class Contradiction(Exception):
    """A stroke that would break a rule; raised inside propagation and caught by ``attempt``."""

    def __init__(self, place: str, bonds: tuple[str, ...], message: str):
        super().__init__(message)
        self.place, self.bonds = place, bonds
        self.wave: tuple[str, ...] = ()  # the bonds the failed decision had assigned


def _kind(el) -> str:
    if el.is_junction:
        return "junction"
    return "two-port" if el.is_two_port else "one-port"


class Propagation:
    """The strokes placed so far, the trace, and the bookkeeping that spares propagation a
    rescan of every bond of a junction (its open bonds, and which bring its variable in)."""

    def __init__(self, graph: BondGraph):
        self.g = graph  # validated by the caller
        self.strokes: dict[str, str] = {}
        self.origin: dict[str, str] = {}  # bond -> the decision (element id) that caused it
        self.trace = Trace()
        self.order: list[str] = []
        self.queue: deque[str] = deque()
        self.wave_origin = ""
        self.kind = {eid: _kind(el) for eid, el in graph.elements.items()}
        self.open_count = {eid: len(el.bonds) for eid, el in graph.elements.items()
                           if el.is_junction}
        self.strong: dict[str, list[str]] = {eid: [] for eid in self.open_count}
        self.fixed_end = {eid: source_end(graph, eid) for eid, el in graph.elements.items()
                          if el.is_source}
        self.numbers = {bid: graph.bond_number(bid) for bid in graph.bonds}

    def n(self, bond: str) -> str:
        return self.numbers[bond]

    def far_end(self, one_port: str) -> str:
        return self.g.bonds[only_bond(self.g, one_port)].other(one_port)

    def strong_end(self, junction: str, bond: str, strong: bool = True) -> str:
        return strong_end(self.g, junction, bond, strong)

    # -- the elementary move -----------------------------------------------------------
    def assign(self, bond: str, stroke_at: str, rule: str, element: str, why: str) -> None:
        current = self.strokes.get(bond)
        if current is not None:
            if current != stroke_at:
                raise Contradiction(element, (bond,), f"bond {self.n(bond)} already has its "
                                    f"stroke at {current}")
            return
        b = self.g.bonds[bond]
        ends = (b.source, b.target)
        for end in ends:
            if end in self.fixed_end and stroke_at != self.fixed_end[end]:
                src = self.g.elements[end]
                var = "effort" if src.type == "Se" else "flow"
                raise Contradiction(element, (bond,), f"{src.type} {end} would have to receive "
                                    f"the {var} of bond {self.n(bond)} instead of imposing it")
        self.strokes[bond] = stroke_at
        self.origin[bond] = self.wave_origin
        self.order.append(bond)
        note = "" if rule in ("storage", "R arbitrary", "R reversal") else \
            self._one_port_note(ends, stroke_at)
        self.trace.append(Step(len(self.trace) + 1, rule, element, bond,
                               "stroke at " + stroke_at, why + note))
        for end in ends:
            if self.kind[end] == "junction":
                self.open_count[end] -= 1
                if is_strong(self.g, end, bond, stroke_at):
                    self.strong[end].append(bond)
            if self.kind[end] != "one-port":
                self.queue.append(end)

    def propagate(self) -> None:
        while self.queue:
            eid = self.queue.popleft()
            if self.kind[eid] == "junction":
                self._at_junction(eid)
            else:
                self._at_two_port(eid)

    def attempt(self, origin: str, bond: str, stroke_at: str, rule: str, element: str,
                why: str) -> Contradiction | None:
        """Place one stroke and propagate; on a contradiction undo it all and return it."""
        mark = self.mark()
        self.wave_origin = origin
        try:
            self.assign(bond, stroke_at, rule, element, why)
            self.propagate()
        except Contradiction as exc:
            exc.wave = tuple(self.order[mark[0]:])
            self.rollback(mark)
            return exc
        return None

    # -- undo ------------------------------------------------------------------------------
    def mark(self) -> tuple[int, int]:
        return len(self.order), len(self.trace)

    def rollback(self, mark: tuple[int, int]) -> None:
        """Take back every stroke placed since ``mark``."""
        for bond in self.order[mark[0]:]:
            b = self.g.bonds[bond]
            for end in (b.source, b.target):
                if self.kind[end] == "junction":
                    self.open_count[end] += 1
                    if bond in self.strong[end]:
                        self.strong[end].remove(bond)
            del self.strokes[bond]
            del self.origin[bond]
        del self.order[mark[0]:]
        del self.trace[mark[1]:]
        self.queue.clear()

    def snapshot(self) -> tuple:
        return dict(self.strokes), dict(self.origin), list(self.order), list(self.trace)

    def restore(self, snapshot: tuple) -> None:
        self.rollback((0, 0))
        strokes, origin, order, trace = snapshot
        for bond in order:
            self.strokes[bond], self.origin[bond] = strokes[bond], origin[bond]
            self.order.append(bond)
            for end in (self.g.bonds[bond].source, self.g.bonds[bond].target):
                if self.kind[end] == "junction":
                    self.open_count[end] -= 1
                    if is_strong(self.g, end, bond, strokes[bond]):
                        self.strong[end].append(bond)
        self.trace.extend(trace)

    # -- junction and two-port rules --------------------------------------------------
    def _at_junction(self, j: str) -> None:
        strong, open_count = self.strong[j], self.open_count[j]
        el = self.g.elements[j]
        var = JUNCTION_VARIABLE[el.type]
        if len(strong) > 1:
            raise Contradiction(j, tuple(strong[:2]), f"{el.type}-junction {j} would take its "
                                f"{var} from bonds {self.n(strong[0])} and {self.n(strong[1])}")
        if strong and open_count:
            s = self.n(strong[0])
            for b in [b for b in el.bonds if b not in self.strokes]:
                self.assign(b, self.strong_end(j, b, False), "junction", j,
                            f"{el.type}-junction {j} takes its {var} from bond {s}, so "
                            f"bond {self.n(b)} is given the {var} by {j}")
        elif not strong and open_count == 1:
            b = next(b for b in el.bonds if b not in self.strokes)
            self.assign(b, self.strong_end(j, b, True), "junction-last", j,
                        f"every other bond of {el.type}-junction {j} takes its {var} from {j}, "
                        f"so bond {self.n(b)} must bring the {var} in")
        elif not strong and not open_count:
            raise Contradiction(j, tuple(el.bonds), f"no bond brings the {var} into "
                                f"{el.type}-junction {j}")

    def _at_two_port(self, t: str) -> None:
        el = self.g.elements[t]
        gyrator = el.type in GYRATORS
        kind = "gyrator" if gyrator else "transformer"
        rule_text = ("takes effort in at both ports or at neither" if gyrator
                     else "takes effort in at exactly one port")
        for a, b in ((el.port1, el.port2), (el.port2, el.port1)):
            if a not in self.strokes:
                continue
            stroke = two_port_end(self.g, t, a, self.strokes[a])
            a_in, b_in = self.strokes[a] == t, stroke == t
            self.assign(b, stroke, "two-port", t,
                        f"{el.type} {t} is a {kind}: it {rule_text}; bond {self.n(a)} "
                        f"{'brings effort in' if a_in else 'takes effort out'}, so bond "
                        f"{self.n(b)} {'brings effort in' if b_in else 'takes effort out'}")

    def _one_port_note(self, ends: tuple[str, str], stroke_at: str) -> str:
        notes = []
        for end in ends:
            if self.kind[end] != "one-port":
                continue
            el = self.g.elements[end]
            if el.is_storage:
                if stroke_at == integral_end(self.g, end):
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

    # -- the message of a conflict between sources ----------------------------------------
    def conflict(self, source: str, failure: Contradiction) -> CausalityConflict:
        """The error for a source (or open junction) whose causality cannot be met."""
        imposers = self.fixed_end.keys() | {e.id for e in self.g.elements.values()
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
        imposed = "effort" if self.g.elements[source].type in ("Se", "1") else "flow"
        return CausalityConflict(
            f"causality conflict at {where}: {who} the {imposed} there ({failure}). Two "
            "sources cannot set the same variable; remove one or put an element between them.",
            sources=both, at=place.id,
        )

    def _met_by(self, failure: Contradiction) -> set[str]:
        """Bonds already fixed at the junctions and two-ports a failed wave went through."""
        met = set()
        for b in set(failure.bonds) | set(failure.wave):
            bond = self.g.bonds[b]
            for end in (bond.source, bond.target):
                if self.kind[end] != "one-port":
                    met.update(x for x in self.g.elements[end].bonds if x in self.strokes)
        return met

    def _imposer(self, eid: str) -> str:
        el = self.g.elements[eid]
        if el.is_source:
            return f"{el.type} {eid}"
        zero = "effort" if el.type == "1" else "flow"
        return f"open {el.type}-junction {eid} (one bond: it imposes zero {zero})"
