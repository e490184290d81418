"""From a causal bond graph to state equations: :func:`state_equations`.

The states are the energy variables of the storage elements in integral causality: the
momentum ``p`` of each I and the displacement ``q`` of each C. Their rates are what the
system gives each storage element (the effort into an I, the flow into a C). Following
the causal strokes, every bond variable is computed by exactly one element from
variables computed before it; substituting along that order expresses every rate in
states and inputs.

* Linear graphs follow a fast path: each bond variable is kept as a linear combination
  of states and inputs (:class:`~bondgraph_teach.equations.lincomb.LinComb`) and ``A, B`` are
  assembled directly.
* Storage elements in **derivative causality** get an auxiliary unknown for their output;
  its equation (``e = m d f/dt`` for an I) is solved together with the states' rates.
* **Algebraic loops** are torn at the R elements that the causality procedure gave an
  arbitrary causality, and the loop equations are solved (:mod:`.loops`).

The result is remembered on the graph until the graph is next edited.

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph("mass-spring-damper")
>>> _ = [g.add("Se", "F", id="force"), g.add("1", id="J"), g.add("I", "m", id="mass"),
...      g.add("C", "1/k", id="spring"), g.add("R", "c", id="damper")]
>>> _ = [g.connect("force", "J"), g.connect("J", "mass"), g.connect("J", "spring"),
...      g.connect("J", "damper")]
>>> eq = state_equations(g)
>>> eq.rhs.T
Matrix([[F - c*p_mass/m - k*q_spring, p_mass/m]])
>>> state_equations(g) is eq
True
"""

from __future__ import annotations

from collections.abc import Hashable
from graphlib import CycleError, TopologicalSorter
from typing import Any

import sympy as sp

from ..causality import CausalityResult, Variable, assign_causality
from ..core import BondGraph, DerivationError, ParameterError
from .laws import ElementLaws
from .lincomb import LinComb, as_expr
from .loops import solve_auxiliaries
from .outputs import output_expr
from .result import StateEquations
from .symbols import t


def state_equations(
    graph: BondGraph, outputs: dict | None = None, causality: CausalityResult | None = None,
    inputs: list[str] | None = None,
) -> StateEquations:
    """Derive the state equations of ``graph`` (see the module docstring).

    ``outputs`` maps names to ``("effort" | "flow" | "power" | "state" | "rate", id)`` with
    ``id`` a bond or an element, or to an expression string of states, inputs, parameters
    and bond variables ``e_3``, ``f_3``. ``inputs`` names the input symbols when a source's
    parameter is an expression of inputs and parameters (default: every symbol of every
    source's parameter).

    The result is cached on the graph (``graph.derived``) unless ``causality`` is given or
    an output's description cannot be hashed; an edit of the graph clears the cache.
    """
    if causality is not None:
        return _derive(graph, outputs, causality, inputs)
    key = _cache_key(outputs, inputs)
    if key is None:
        return _derive(graph, outputs, graph_causality(graph), inputs)
    return graph.derived(key, lambda: _derive(graph, outputs, graph_causality(graph), inputs))


def graph_causality(graph: BondGraph) -> CausalityResult:
    """The causality of ``graph``, assigned once per version of the graph."""
    return graph.derived("causality", lambda: assign_causality(graph))


def _cache_key(outputs: dict | None, inputs: list[str] | None) -> Hashable | None:
    """A hashable key for one set of options, or None when one of them cannot be hashed."""
    frozen = tuple((name, tuple(spec) if isinstance(spec, list) else spec)
                   for name, spec in (outputs or {}).items())
    key = ("state_equations", frozen, None if inputs is None else tuple(inputs))
    try:
        hash(key)
    except TypeError:
        return None
    return key


def _derive(graph: BondGraph, outputs: dict | None, c: CausalityResult,
            inputs: list[str] | None) -> StateEquations:
    if c.causal_loops:
        raise DerivationError(
            "causal loop among junctions " + "; ".join(" -> ".join(x) for x in c.causal_loops)
            + ": the junction structure determines its own variables; reformulate the graph"
        )
    input_syms = _input_symbols(graph, inputs)
    states = [graph.elements[i].energy_symbol for i in c.integral]
    linear = _is_linear_graph(graph, set(input_syms), set(graph.state_symbols()))
    leaf = LinComb.of if linear else (lambda s: s)
    laws = ElementLaws(graph, c, leaf, nonlinear=not linear, inputs=input_syms)
    values: dict[Variable, Any] = {}
    for var in evaluation_order(graph, laws):
        values[var] = laws.compute(var, values.__getitem__)
    rates = [_storage_rate(graph, values, eid) for eid in c.integral]
    rates, values, input_rates = solve_auxiliaries(graph, c, laws, values, rates, states,
                                                   input_syms, linear)
    rhs = sp.Matrix([as_expr(r) for r in rates]) if rates else sp.zeros(0, 1)
    exprs = {k: as_expr(v) for k, v in values.items()}
    found = rhs.free_symbols.union(*(v.free_symbols for v in exprs.values()))
    params = sorted((found | set(graph.parameters())) - set(states) - set(input_syms)
                    - set(input_rates) - {t}, key=lambda s: s.name)
    eq = StateEquations(graph, c, states, input_syms, params, rhs, {}, exprs, linear,
                        input_rates, linear_rates=rates if linear else None)
    eq.outputs = {name: output_expr(eq, name, spec) for name, spec in (outputs or {}).items()}
    return eq


def evaluation_order(graph: BondGraph, laws: ElementLaws) -> list[Variable]:
    """The bond variables in an order where each comes after the variables it uses.

    The torn variables (loop and derivative unknowns) use nothing. A cycle left among the
    others is a causal loop of the junction structure; the error names its elements.
    """
    uses = {var: [] if var in laws.torn else used for var, (_, used) in laws.deps.items()}
    try:
        return list(TopologicalSorter(uses).static_order())
    except CycleError as exc:
        cycle = exc.args[1]
        elements = list(dict.fromkeys(laws.deps[v][0] for v in cycle))
        bonds = ", ".join(f"{kind}_{graph.bond_number(b)}" for kind, b in cycle[:-1])
        raise DerivationError(
            f"the variables {bonds} around element(s) {', '.join(elements)} determine each "
            "other (a causal loop of the junction structure); check the graph for a ring of "
            "junctions with no element"
        ) from None


def _is_linear_graph(graph: BondGraph, inputs: set, states: set) -> bool:
    for el in graph.elements.values():
        if el.law is not None:
            return False
        if el.param is not None and not el.is_source and el.param.free_symbols & (inputs | states):
            return False
        if el.is_source and el.param is not None:
            try:
                if not sp.Poly(el.param, *sorted(inputs, key=str)).is_linear if inputs else False:
                    return False
            except sp.PolynomialError:
                return False
    return True


def _input_symbols(graph: BondGraph, names: list[str] | None) -> list[sp.Symbol]:
    if names is None:
        if not graph.input_names:
            return graph.inputs()
        names = list(graph.input_names)
    found = {s.name: s for e in graph.elements.values() if e.is_source
             for s in e.param.free_symbols}
    unknown = [n for n in names if n not in found]
    if unknown:
        raise ParameterError(f"input {unknown[0]!r} is not a symbol of any source's parameter")
    return [found[n] for n in names]


def _storage_rate(graph: BondGraph, values: dict, eid: str) -> Any:
    el = graph.elements[eid]
    bond = el.bonds[0]
    if el.type == "I":  # dp/dt = port effort = e_b
        return values[("e", bond)]
    return values[("f", bond)] * graph.port_sign(eid, bond)  # dq/dt = port flow
