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

Propagation (steps *junction*, *junction-last* and *two-port*) applies the rules of
:mod:`.rules`. A choice of steps 3 and 4 that leads to a contradiction, or to a causal loop,
later on is taken back and the other choice tried (backtracking). When every choice still
ends in a causal loop, a storage element's integral causality is the cause: the procedure
is run again with that element in derivative causality (a *hidden* derivative causality).

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph("RC")
>>> _ = g.add("Se", "V", id="battery"), g.add("0", id="J"), g.add("C", "Cap", id="cap")
>>> _ = g.chain("battery", "J", "cap")
>>> result = assign_causality(g)
>>> result.derivative
['cap']
"""

from __future__ import annotations

from collections.abc import Mapping
from itertools import combinations

from ..core.errors import CausalityConflict, GraphError
from ..core.graph import BondGraph
from .loops import Variable, computed_variables, find_causal_loops, junction_structure_is_forest
from .propagation import Contradiction, Propagation
from .result import CausalityResult
from .rules import derivative_end, integral_end, only_bond, r_causality, storage_split
from .trace import Step

__all__ = ["CausalityResult", "Variable", "assign_causality", "computed_variables"]

CHOICE_BUDGET = 2_000  # propagation waves tried while backtracking over R and internal bonds
HIDDEN_BUDGET = 64  # runs of the procedure tried while looking for hidden derivative causality
CAUSALITIES = ("integral", "derivative")


class _DeadEnd(Exception):
    """No assignment completes this run of the procedure."""


class _Procedure(Propagation):
    """One run of the procedure; one method per step of the chapter's description.

    ``fixed`` maps storage elements to the causality they must end in; ``hidden`` maps
    storage elements to the reason they are given derivative causality at their turn.
    """

    def __init__(self, graph: BondGraph, fixed: Mapping[str, str],
                 hidden: Mapping[str, str]):
        super().__init__(graph)
        self.fixed_storage, self.hidden = dict(fixed), dict(hidden)
        self.check_loops = not junction_structure_is_forest(graph)
        self.fallback: tuple | None = None  # the first complete assignment, if it has loops
        self.loops: list[list[str]] = []

    # -- steps 1 and 2 --------------------------------------------------------------------
    def sources(self) -> None:
        for el in self.g.elements.values():
            if not el.is_source or only_bond(self.g, el.id) in self.strokes:
                continue  # a bond given by an earlier source's propagation, consistently
            bond, far = only_bond(self.g, el.id), self.far_end(el.id)
            var = "effort" if el.type == "Se" else "flow"
            why = (f"{el.type} {el.id} imposes the {var} of bond {self.n(bond)}: "
                   + (f"{far} receives the effort from it" if el.type == "Se"
                      else f"{el.id} gives the flow to {far} and receives the effort"))
            failure = self.attempt(el.id, bond, self.fixed_end[el.id], "source", el.id, why)
            if failure:
                raise self.conflict(el.id, failure)
        self.open_junctions()

    def open_junctions(self) -> None:
        """A junction with a single bond fixes that bond's causality, as a source would."""
        for el in self.g.elements.values():
            if not el.is_junction or len(el.bonds) != 1 or el.bonds[0] in self.strokes:
                continue
            bond = el.bonds[0]
            var, other = ("effort", "flow") if el.type == "0" else ("flow", "effort")
            why = (f"{el.type}-junction {el.id} has bond {self.n(bond)} only, so that bond "
                   f"must bring the {var} in; the junction's balance makes its {other} zero")
            failure = self.attempt(el.id, bond, self.strong_end(el.id, bond), "open junction",
                                   el.id, why)
            if failure:
                raise self.conflict(el.id, failure)

    def storage(self) -> None:
        """Integral causality for each storage element in turn (the ones asked for first)."""
        elements = [self.g.elements[e] for e in self.fixed_storage] + \
            [el for el in self.g.elements.values() if el.is_storage]
        for el in elements:
            bond, wanted = only_bond(self.g, el.id), self.fixed_storage.get(el.id)
            if bond in self.strokes:
                if wanted and self.causality_of(el.id) != wanted:
                    raise _DeadEnd(f"{el.type} {el.id} is reached by propagation in "
                                   f"{self.causality_of(el.id)} causality, not {wanted}")
                continue
            if wanted or el.id in self.hidden:
                self._storage_as(el, wanted or "derivative")
                continue
            what = "receives the effort and integrates it to its momentum" if el.type == "I" \
                else "receives the flow and integrates it to its displacement"
            why = (f"nothing left to propagate: {el.type} {el.id} gets integral causality "
                   f"(it {what} {el.state})")
            failure = self.attempt(el.id, bond, integral_end(self.g, el.id), "storage", el.id,
                                   why)
            if failure:
                why = (f"integral causality of {el.type} {el.id} contradicts what is fixed "
                       f"({failure}); it is given derivative causality")
                again = self.attempt(el.id, bond, derivative_end(self.g, el.id), "storage",
                                     el.id, why)
                if again:
                    raise _DeadEnd(f"no causality fits {el.type} {el.id}: {again}")

    def _storage_as(self, el, causality: str) -> None:
        end = integral_end if causality == "integral" else derivative_end
        why = self.hidden.get(el.id) or f"{el.type} {el.id} is given {causality} causality, " \
            "as asked"
        failure = self.attempt(el.id, only_bond(self.g, el.id), end(self.g, el.id), "storage",
                               el.id, why)
        if failure:
            raise _DeadEnd(f"{causality} causality of {el.type} {el.id} contradicts what is "
                           f"fixed ({failure})")

    def causality_of(self, storage: str) -> str:
        at = self.strokes[only_bond(self.g, storage)]
        return CAUSALITIES[at != integral_end(self.g, storage)]

    # -- steps 3 and 4, with backtracking ---------------------------------------------------
    def choices(self) -> None:
        """Give the R elements, then the internal bonds, a causality; backtrack on failure."""
        items = [("R", el.id) for el in self.g.elements.values() if el.type == "R"] + \
            [("bond", b) for b in self.g.bonds]
        frames: list[tuple[int, tuple[int, int], bool]] = []  # (item, mark, second choice?)
        position = tries = 0
        while True:
            position = self._next_open(items, position)
            if position == len(items):
                failure = self._leaf()
                if failure is None:
                    return
            else:
                failure = self._choose(items, position, frames)
                if failure is None:
                    continue
            tries += 1
            position = self._backtrack(frames, items, failure)
            if position is None or tries > CHOICE_BUDGET:
                self._give_up(failure)
                return

    def _choose(self, items, position: int, frames: list) -> Contradiction | None:
        """The first choice for an item, or the second when the first contradicts at once."""
        mark = self.mark()
        failure = self._option(items[position], 0, "")
        if failure is None:
            frames.append((position, mark, False))
            return None
        failure = self._option(items[position], 1, str(failure))
        if failure is None:
            frames.append((position, mark, True))
        return failure

    def _backtrack(self, frames: list, items, failure: Contradiction) -> int | None:
        """Undo the latest first choice and take its second one; the position to go on from."""
        while frames:
            position, mark, second = frames.pop()
            self.rollback(mark)
            if not second and self._option(items[position], 1, str(failure), later=True) is None:
                frames.append((position, mark, True))
                return position
        return None

    def _give_up(self, failure: Contradiction) -> None:
        """Out of choices (or of budget): keep the first complete assignment, loops and all."""
        if self.fallback is None:
            raise _DeadEnd(str(failure))
        self.restore(self.fallback[0])
        self.loops = self.fallback[1]

    def _next_open(self, items: list[tuple[str, str]], position: int) -> int:
        while position < len(items):
            kind, item = items[position]
            if (only_bond(self.g, item) if kind == "R" else item) not in self.strokes:
                break
            position += 1
        return position

    def _leaf(self) -> Contradiction | None:
        """Every bond is assigned: accept it, unless it has a causal loop."""
        self.loops = find_causal_loops(self.g, self.strokes) if self.check_loops else []
        if not self.loops:
            return None
        if self.fallback is None:
            self.fallback = (self.snapshot(), self.loops)
        ring = " -> ".join(self.loops[0])
        return Contradiction(self.loops[0][0], (), f"the junctions {ring} would set each "
                             "other's variables in a ring (a causal loop)")

    def _option(self, entry: tuple[str, str], which: int, failure: str,
                later: bool = False) -> Contradiction | None:
        """Choice 0 or 1 for an R element (resistive, conductive) or an internal bond."""
        kind, item = entry
        when = " later" if later else ""
        if kind == "R":
            bond = only_bond(self.g, item)
            if which == 0:
                why = (f"no storage element left: R {item} is given an arbitrary causality, "
                       f"resistive (it is given the flow of bond {self.n(bond)} and gives the "
                       "effort)")
                return self.attempt(item, bond, self.far_end(item), "R arbitrary", item, why)
            why = (f"resistive causality of R {item} led to a contradiction{when} ({failure}); "
                   "reversed: conductive (given the effort, gives the flow)")
            return self.attempt(item, bond, item, "R reversal", item, why)
        b = self.g.bonds[item]
        if which == 0:
            why = (f"only internal bonds are left: bond {self.n(item)} between {b.source} and "
                   f"{b.target} is given an arbitrary stroke at {b.target}")
            return self.attempt(item, item, b.target, "internal bond", b.target, why)
        why = (f"reversed (the stroke at {b.target} led to a contradiction{when}: {failure}): "
               f"the stroke of bond {self.n(item)} goes to {b.source}")
        return self.attempt(item, item, b.source, "internal bond", b.source, why)

    # -- step 5 and the result ---------------------------------------------------------------
    def result(self) -> CausalityResult:
        missing = [b for b in self.g.bonds if b not in self.strokes]
        if missing:  # cannot happen for a validated graph; kept as a guard
            raise GraphError(f"bonds left without causality: {', '.join(missing)}")
        loops = self.loops
        self.trace.append(Step(
            len(self.trace) + 1, "causal loop check", None, None,
            "loops found" if loops else "none",
            ("junctions that set each other's variables in a ring: "
             + "; ".join(" -> ".join(c) for c in loops)) if loops
            else "no ring of junctions sets its own variables: the assignment is complete",
        ))
        integral, derivative = storage_split(self.g, self.strokes)
        arbitrary = [s.element for s in self.trace if s.rule in ("R arbitrary", "R reversal")]
        return CausalityResult(self.g, dict(self.strokes), integral, derivative, arbitrary,
                               r_causality(self.g, self.strokes), loops, self.trace,
                               list(self.order))


def _run(graph: BondGraph, fixed: Mapping[str, str], hidden: Mapping[str, str]) -> _Procedure:
    proc = _Procedure(graph, fixed, hidden)
    proc.sources()
    proc.storage()
    proc.choices()
    return proc


def assign_causality(graph: BondGraph, *,
                     storage: Mapping[str, str] | None = None) -> CausalityResult:
    """Run the sequential causality assignment procedure on ``graph``.

    ``storage`` (optional) fixes the causality of some storage elements,
    ``{"mass2": "integral", "spring": "derivative"}``; the others get what the procedure
    gives them. Raises :class:`~bondgraph_teach.core.errors.CausalityConflict` when two
    sources impose the same variable (the message names both sources and where they meet),
    or when no assignment gives the storage elements the causality asked for.

    >>> import bondgraph_teach as bgt
    >>> g = bgt.BondGraph()
    >>> _ = [g.add("Se", "F", id="F"), g.add("1", id="J"), g.add("I", "m", id="mass")]
    >>> _ = g.chain("F", "J", "mass")
    >>> assign_causality(g).integral
    ['mass']
    >>> assign_causality(g, storage={"mass": "derivative"})  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    bondgraph_teach.core.errors.CausalityConflict: no causal assignment gives mass derivative ...
    """
    graph.validate()
    fixed = _checked_storage(graph, storage or {})
    try:
        first = _run(graph, fixed, {})
    except _DeadEnd as exc:
        first, detail = None, str(exc)
        reason = f"leads to a contradiction later ({detail})"
    else:
        if not first.loops:
            return first.result()
        reason = (f"leads to a causal loop later ({' -> '.join(first.loops[0])}), whatever R "
                  "elements and internal bonds are chosen")
    better, looped = _hidden_derivative(graph, fixed, reason)
    if better is not None:
        return better.result()
    first = first or looped  # every complete assignment has a causal loop: report it
    if first is None:
        asked = ", ".join(f"{e} {c}" for e, c in fixed.items())
        raise CausalityConflict(f"no causal assignment gives {asked} causality: {detail}"
                                if fixed else f"no causal assignment exists: {detail}")
    return first.result()


def _hidden_derivative(graph: BondGraph, fixed: Mapping[str, str],
                       reason: str) -> tuple[_Procedure | None, _Procedure | None]:
    """The run without causal loops with the most storage elements in integral causality,
    and the first complete run with causal loops; either may be None.

    Sets of one element are put in derivative causality first, then of two, and so on,
    until no larger set can leave more elements integral than the best run found (an
    element given derivative causality may force others into it by propagation).
    """
    candidates = [el.id for el in graph.elements.values() if el.is_storage and el.id not in fixed]
    asked = sum(c == "integral" for c in fixed.values())
    runs, best, looped = 0, None, None
    for size in range(1, len(candidates) + 1):
        if best is not None and _integral_count(best) >= asked + len(candidates) - size:
            break
        for chosen in combinations(candidates, size):
            runs += 1
            if runs > HIDDEN_BUDGET:
                return best, looped
            hidden = {e: f"integral causality of {graph[e].type} {e} {reason}: it is given "
                      "derivative causality (a hidden derivative causality)" for e in chosen}
            try:
                proc = _run(graph, fixed, hidden)
            except (_DeadEnd, CausalityConflict):
                continue
            if proc.loops:
                looped = looped or proc
            elif best is None or _integral_count(proc) > _integral_count(best):
                best = proc
    return best, looped


def _integral_count(proc: _Procedure) -> int:
    return len(storage_split(proc.g, proc.strokes)[0])


def _checked_storage(graph: BondGraph, storage: Mapping[str, str]) -> dict[str, str]:
    for eid, causality in storage.items():
        el = graph.elements.get(eid)
        if el is None or not el.is_storage:
            raise GraphError(f"{eid!r} is not a storage element (I or C) of this graph")
        if causality not in CAUSALITIES:
            raise GraphError(f"storage element {eid}: causality {causality!r} is neither "
                             "'integral' nor 'derivative'")
    return dict(storage)
