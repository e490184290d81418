"""Causal checkers: a student's strokes, and a student's choice of states.

Both read the causal rules from :mod:`bondgraph_teach.causality` (the same rules the procedure
applies) and accept any valid answer, not only the one the procedure finds.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> print(check_states(mass_spring_damper(), ["q_spring"]))
Not yet. The graph has 2 states and you gave 1. Hint: mass can be in integral causality too.
"""

from __future__ import annotations

from typing import Any

from ..causality import assign_causality, find_causal_loops, rule_violations, storage_split
from ..core import CausalityConflict
from .answers import graph_of, read_states, read_strokes
from .feedback import Feedback, never_raise, right, wrong

__all__ = ["check_causality", "check_states"]


@never_raise
def check_causality(graph: Any, strokes: Any) -> Feedback:
    """Check causal strokes: ``strokes`` maps each bond id to the element at its stroke end.

    Any valid assignment is accepted, not only the one the procedure finds: every source,
    junction and two-port rule must hold, as many storage elements as possible must be in
    integral causality (which of two rigidly joined masses is integral is a free choice), and
    the junction structure must not form a causal loop. R elements may take either causality.
    Bond ids may be written ``'b3'`` or ``3``.

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> g = mass_spring_damper()
    >>> fb = check_causality(g, {"b1": "J", "b2": "mass", "b3": "J", "b4": "J"})
    >>> bool(fb)
    True
    >>> print(check_causality(g, {"b1": "J", "b2": "J", "b3": "J", "b4": "J"}).message)
    1-junction J: no bond brings its flow in.
    """
    g = graph_of(graph)
    g.validate()
    s = read_strokes(g, strokes)
    violations = rule_violations(g, s)
    if violations:
        first, *rest = violations
        details = [v.message for v in rest[:4]]
        if len(rest) > 4:
            details.append(f"... and {len(rest) - 4} more")
        return wrong(first.message, first.rule, details)
    integral, derivative = storage_split(g, s)
    ref = assign_causality(g)
    best = max(len(ref.integral), len(integral))
    total = len(integral) + len(derivative)
    loops = find_causal_loops(g, s)
    if loops and not ref.causal_loops:
        ring = " -> ".join(loops[0])
        return wrong(f"The junctions {ring} set each other's variables in a ring (a causal "
                     "loop)", "reverse an R element or an internal bond on that ring, or look "
                     "for a storage element that cannot be integral")
    if len(integral) < best:
        return wrong(
            f"The rules hold, but only {len(integral)} of {total} storage elements "
            f"{'is' if len(integral) == 1 else 'are'} in integral causality "
            f"({', '.join(derivative)} in derivative causality); a valid assignment with {best} "
            "exists", "give a storage element integral causality before you give an R or an "
            "internal bond an arbitrary one, and propagate after each choice")
    differs = [b for b in g.bonds if s[b] != ref.strokes.get(b)]
    extra = ""
    if differs:
        extra = (f". It differs from the procedure's choice at bond{'s' * (len(differs) > 1)} "
                 f"{', '.join(g.bond_number(b) for b in differs)}; both are valid")
    word = "the most possible" if total else "no storage elements"
    verb = "is" if len(integral) == 1 else "are"
    return right(f"Every source, junction and two-port rule holds and {len(integral)} of "
                 f"{total} storage elements {verb} in integral causality, {word}{extra}")


@never_raise
def check_states(graph: Any, states: Any) -> Feedback:
    """Check which energy variables are the states (the storage elements in integral causality).

    ``states`` lists state names (``'p_mass'``) or storage element ids (``'mass'``) in any
    order. When the choice is free (two rigidly joined masses) any valid choice is accepted.

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> bool(check_states(mass_spring_damper(), ["p_mass", "q_spring"]))
    True
    """
    g = graph_of(graph)
    g.validate()
    chosen = read_states(g, states)
    ref = assign_causality(g)
    n = len(ref.integral)
    if len(chosen) < n:
        left = [e for e in ref.integral if e not in chosen]
        return wrong(f"The graph has {n} states and you gave {len(chosen)}",
                     f"{left[0]} can be in integral causality too" if len(left) == 1 else
                     "more storage elements can be in integral causality")
    if len(chosen) > n:
        return wrong(f"The graph has only {n} independent state{'s' * (n != 1)} and you gave "
                     f"{len(chosen)}",
                     "look for storage elements whose variable is fixed by another one "
                     "(rigidly joined masses, a capacitor straight across a voltage source): "
                     "they are in derivative causality")
    if not _possible(g, chosen, allow_loops=bool(ref.causal_loops)):
        return wrong(f"{', '.join(chosen)} cannot all be in integral causality together",
                     "two storage elements tied by the junction structure (their flows or "
                     "efforts fixed by each other) cannot both be states")
    states_text = ", ".join(g.elements[e].state for e in chosen)
    if n == 1:
        return right(f"{states_text} is a valid choice of state")
    return right(f"The {n} states {states_text} are a valid choice")


def _possible(graph, chosen: list[str], allow_loops: bool) -> bool:
    """True when a valid assignment puts exactly ``chosen`` in integral causality."""
    storage = {el.id: "integral" if el.id in chosen else "derivative"
               for el in graph.elements.values() if el.is_storage}
    try:
        result = assign_causality(graph, storage=storage)
    except CausalityConflict:
        return False
    return allow_loops or not result.causal_loops
