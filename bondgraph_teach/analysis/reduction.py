"""Activity-based model reduction (MORA): drop the least active I, C and R elements, re-derive
the equations and check the reduced model against the full one in the same scenario.

An element's power e f is small because one of its two variables is. If it is the one its
junction sums (the effort at a 1-junction, the flow at a 0-junction), the element is *cut*:
it and its bond are deleted and its term leaves the sum (at a 1-junction an I becomes
massless, a C infinitely compliant, an R a short; at a 0-junction a C rigid, an R open).
If instead the junction's common variable is the small one, the element is *grounded*:
replaced by a source holding that variable at zero (a body too heavy to move on the road's
time scale is held still; a spring too stiff to deflect becomes rigid).

>>> import numpy as np
>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> from bondgraph_teach.analysis.activity import Scenario
>>> push = Scenario(np.linspace(0, 10, 2001), {"F": 1.0}, {"m": 1.0, "k": 1.0, "c": 1e-4})
>>> r = reduce(mass_spring_damper(), push, keep=0.99)
>>> r.removed[0].element, r.removed[0].meaning
('damper', 'cut: a short, R = 0 (no effort)')
>>> r.validation.worst < 1e-3
True
"""

from __future__ import annotations

import dataclasses
import html
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp

from ..core import parse_expr, symbol
from ..core.errors import CausalityConflict, ParameterError
from ..core.graph import BondGraph
from ..equations import rate_symbol
from .activity import ActivityResult, Scenario, Trajectory, activity, equations_of, run

#: what a removal means, by (junction type, element type, the variable set to zero)
MEANING = {
    ("1", "I", "e"): "massless (no effort)", ("1", "C", "e"): "infinitely compliant (no effort)",
    ("1", "R", "e"): "a short, R = 0 (no effort)", ("0", "I", "f"): "held still (no flow)",
    ("0", "C", "f"): "rigid (no flow)", ("0", "R", "f"): "open, R infinite (no flow)",
    ("1", "I", "f"): "held still (no flow)", ("1", "C", "f"): "rigid (no flow)",
    ("1", "R", "f"): "locked, R infinite (no flow)", ("0", "I", "e"): "massless (no effort)",
    ("0", "C", "e"): "infinitely compliant (no effort)", ("0", "R", "e"): "a short, R = 0 "
    "(no effort)",
}

#: cut an element when its summed variable is below this share of the largest at its junction
CUT_RATIO = 0.1

#: an RMS below this (in SI units) is rounding noise, not a response
NUMERICAL_ZERO = 1e-12

#: a junction whose bonds carry less than this share of the total activity is idle
IDLE = 1e-9


@dataclass
class Removal:
    """One element taken out: its id, type, junction, activity index, ``how`` ("cut" or
    "ground") and what that means physically."""

    element: str
    type: str
    junction: str
    index: float
    how: str
    meaning: str


def zero_input(element: str) -> str:
    """Name of the input that holds a grounded element's junction variable at zero."""
    return f"zero_{element}"


def without(graph: BondGraph, removed: list[str], title: str = "",
            grounded: dict[str, str] | None = None) -> BondGraph:
    """A copy of ``graph`` without the elements ``removed`` and their bonds (junctions left
    with no bond go too); ``grounded`` maps element ids to ``"Se"`` or ``"Sf"``: those are
    replaced by a source of that type whose input :func:`zero_input` is zero. Positions and
    labels are kept, so both draw alike.

    >>> from bondgraph_teach.teaching.examples import mass_spring_damper
    >>> sorted(without(mass_spring_damper(), ["damper"]).elements)
    ['J', 'force', 'mass', 'spring']
    """
    grounded = dict(grounded or {})
    for e in [*removed, *grounded]:
        graph[e]  # names the missing element
    gone = set(removed)
    bonds = [b for b in graph.bonds.values() if b.source not in gone and b.target not in gone]
    linked = {e for b in bonds for e in (b.source, b.target)}
    g = BondGraph(title or graph.title, id=graph.id)
    for e in graph.elements.values():
        if e.id in gone or (e.is_junction and e.id not in linked):
            continue
        if e.id in grounded:
            kind = grounded[e.id]
            g.add(kind, zero_input(e.id), e.id, label=f"{kind}: 0", pos=e.pos)
            continue
        g.add(e.type, e.param_text or e.param, e.id, state=e.state if e.is_storage else None,
              label=e.label, pos=e.pos, law=e.law)
        g.elements[e.id].explicit_state = e.explicit_state
    ports = {e.id: (e.port1, e.port2) for e in graph.elements.values() if e.is_two_port}
    for b in bonds:
        g._connect_ports(b.source, b.target, b.id, ports)
    if graph.input_names is not None:
        g.input_names = list(graph.input_names) + [zero_input(e) for e in grounded]
    return g


def reduced_outputs(outputs: dict, graph: BondGraph, removed: list[str]) -> dict:
    """The outputs with the removed elements' states (and their rates) set to zero, and the
    parameters only they had (a tyre damping in a tyre-force output) set to zero too; an
    output naming a removed element or bond is dropped."""
    remaining = set().union(*[el.param.free_symbols for el in graph.elements.values()
                              if el.param is not None and el.id not in removed])
    zero, gone_params = {}, {}
    for e in removed:
        gone_params.update({s: sp.S.Zero for s in graph[e].param.free_symbols - remaining})
        el = graph[e]
        if el.is_storage:
            zero[el.energy_symbol] = sp.S.Zero
            zero[rate_symbol(el.energy_symbol)] = sp.S.Zero
    gone_bonds = {graph[e].bonds[0] for e in removed}
    kept = {}
    for name, spec in outputs.items():
        if isinstance(spec, tuple):
            if spec[1] not in removed and spec[1] not in gone_bonds:
                kept[name] = spec
            continue
        expr = parse_expr(spec, f"output {name}")  # text or SymPy: the one reader
        expr = expr.xreplace({symbol(k.name): v for k, v in zero.items()})  # states first:
        kept[name] = expr.xreplace(gone_params)  # p_phi/Ix -> 0, not 0/0
    return kept


def reduced_model(subject: Any, removed: list[str],
                  grounded: dict[str, str] | None = None) -> Any:
    """The model (or graph) with ``removed`` cut and ``grounded`` replaced by zero sources
    (see :func:`without`); a model keeps its parameters and gains the zero inputs."""
    grounded = dict(grounded or {})
    if isinstance(subject, BondGraph):
        return without(subject, removed, subject.title + " (reduced)", grounded)
    graph = subject.graph
    g = without(graph, removed, graph.title + " (reduced)", grounded)
    outputs = reduced_outputs(dict(subject.outputs), graph, [*removed, *grounded])
    integral = set(g.assign_causality().integral)
    dependent = {el.energy_symbol.name for el in g.elements.values()
                 if el.is_storage and el.id not in integral}
    dependent |= {"d" + name for name in dependent}
    outputs = {n: o for n, o in outputs.items() if isinstance(o, tuple)
               or not {s.name for s in o.free_symbols} & dependent}
    if dataclasses.is_dataclass(subject):
        inputs = tuple(subject.inputs) + tuple(zero_input(e) for e in grounded) \
            if subject.inputs else ()
        changes = {"name": subject.name + "_reduced", "graph": g, "outputs": outputs,
                   "inputs": inputs}
        for f in dataclasses.fields(subject):  # fresh caches, whatever the model keeps
            if f.name.startswith("_") and f.init:
                changes[f.name] = type(getattr(subject, f.name))() \
                    if getattr(subject, f.name) is not None else None
        return dataclasses.replace(subject, **changes)
    raise ParameterError(f"cannot reduce {subject!r}: give a bond graph or a VehicleModel")


@dataclass
class Validation:
    """Reduced against full in one scenario: per output the RMS of each and the RMS of the
    difference relative to the full RMS (``error``); ``worst`` is the largest error."""

    rows: list[tuple[str, float, float, float]]
    full_seconds: float
    reduced_seconds: float

    @property
    def worst(self) -> float:
        return max((r[3] for r in self.rows), default=0.0)

    def error(self, name: str) -> float:
        for row in self.rows:
            if row[0] == name:
                return row[3]
        raise ParameterError(f"no output {name!r} in the validation")

    def __str__(self) -> str:
        lines = [f"{'output':<14}{'RMS full':>12}{'RMS reduced':>13}{'error':>10}"]
        lines += [f"{n:<14}{a:>12.4g}{b:>13.4g}{e:>10.2%}" for n, a, b, e in self.rows]
        return "\n".join(lines)


def compare(full: Trajectory, reduced: Trajectory, names: list[str] | None = None) -> Validation:
    """RMS of every output (and state) both runs have, and of their difference."""
    common = [n for n in full.outputs + full.states if n in reduced.outputs + reduced.states]
    rows = []
    for n in names or common:
        a, b = full[n], reduced[n]
        rms_a, rms_b = float(np.sqrt(np.mean(a**2))), float(np.sqrt(np.mean(b**2)))
        diff = float(np.sqrt(np.mean((a - b) ** 2)))
        if rms_a > NUMERICAL_ZERO:
            error = diff / rms_a
        else:  # the full model's output is zero up to rounding
            error = 0.0 if diff <= NUMERICAL_ZERO else float("inf")
        rows.append((n, rms_a, rms_b, error))
    return Validation(rows, full.seconds, reduced.seconds)


@dataclass(repr=False)
class Reduction:
    """The outcome of :func:`reduce`: the reduced model, graph and equations, what was
    removed and why, the validation against the full model and the two runs."""

    full: Any
    reduced: Any
    removed: list[Removal]
    activity: ActivityResult
    validation: Validation
    full_run: Trajectory | None = None
    reduced_run: Trajectory | None = None

    @property
    def graph(self) -> BondGraph:
        return equations_of(self.reduced).graph

    @property
    def equations(self):
        return equations_of(self.reduced)

    @property
    def kept_share(self) -> float:
        """The share of the total activity the kept elements carry."""
        return 1.0 - sum(r.index for r in self.removed)

    def energy_holds(self) -> bool:
        """dH/dt = source power - dissipation on the reduced equations (symbolically)."""
        return self.equations.energy_balance().holds

    def __str__(self) -> str:
        eq_full = equations_of(self.full)
        head = (f"reduced {len(eq_full.states)} -> {len(self.equations.states)} states, "
                f"keeping {self.kept_share:.2%} of the activity")
        gone = [f"  {r.element} ({r.type} on {r.junction}, index {r.index:.2e}) {r.meaning}"
                for r in self.removed]
        return "\n".join([head, "removed:", *gone, str(self.validation)])

    def __repr__(self) -> str:
        return (f"Reduction({len(self.removed)} removed, worst output error "
                f"{self.validation.worst:.2%})")

    def _repr_html_(self) -> str:
        items = "".join(f"<li>{html.escape(r.element)} ({r.type} on {html.escape(r.junction)}, "
                        f"index {r.index:.2e}) {html.escape(r.meaning)}</li>"
                        for r in self.removed)
        rows = "".join(f"<tr><td>{html.escape(n)}</td><td>{a:.4g}</td><td>{b:.4g}</td>"
                       f"<td>{e:.2%}</td></tr>" for n, a, b, e in self.validation.rows)
        return (f"<p>{html.escape(str(self).splitlines()[0])}</p><ul>{items}</ul><table>"
                "<tr><th>output</th><th>RMS full</th><th>RMS reduced</th><th>error</th></tr>"
                f"{rows}</table>")


def how_to_remove(result: ActivityResult, element: str) -> tuple[str, str]:
    """("cut" or "ground", the junction) for ``element``: cut when the variable its junction
    sums is under :data:`CUT_RATIO` of the largest there, else ground (see the module). An
    idle junction (no activity on any of its bonds: the roll of a car on a road the same
    under both tracks) is held at zero, which changes nothing and keeps the causality."""
    graph = result.graph
    bond = graph[element].bonds[0]
    junction = graph[graph.bonds[bond].other(element)]
    if not junction.is_junction:
        return "cut", junction.id
    if sum(result.bond_activity[b] for b in junction.bonds) <= IDLE * result.total:
        return "ground", junction.id  # nothing moves there: hold it, keep the structure
    summed = "e" if junction.type == "1" else "f"
    largest = max(result.rms(summed, b) for b in junction.bonds)
    small = result.rms(summed, bond) <= CUT_RATIO * largest
    return ("cut" if small else "ground"), junction.id


def _held(graph: BondGraph, junction: str, grounded: dict[str, str]) -> bool:
    """Does a source already set ``junction``'s common variable (or will a grounding)?"""
    setter = "Sf" if graph[junction].type == "1" else "Se"
    for b in graph[junction].bonds:
        other = graph.bonds[b].other(junction)
        if graph[other].type == setter or grounded.get(other) == setter:
            return True
    return False


def _conflicting_groundings(graph: BondGraph, names: list[str], grounded: dict[str, str],
                            index: dict[str, float]) -> list[str]:
    """The grounded elements to cut instead, so that the reduced graph has a causality.

    Two groundings far apart can still over-determine the graph between them (a body held
    still and a damper locked fix the wheel too, which then has no inertia left to take the
    flow): the assignment reports the sources that collide, and the least active grounded
    one among them is cut instead, until the graph is causal. A conflict no grounding
    causes is the reduction's to report, naming the elements."""
    grounded, switched = dict(grounded), []
    while True:
        cut = [e for e in names if e not in grounded]
        try:
            without(graph, cut, grounded=grounded).assign_causality()
            return switched
        except CausalityConflict as conflict:
            culprits = [e for e in conflict.sources if e in grounded]
            if not culprits:
                raise ParameterError(f"removing {', '.join(names)} leaves no causal "
                                     f"assignment: {conflict}") from conflict
            weakest = min(culprits, key=lambda e: index.get(e, 0.0))
            del grounded[weakest]
            switched.append(weakest)


def reduce(subject: Any, scenario: Scenario | None = None, *, keep: float | None = 0.99,
           threshold: float | None = None, remove: list[str] | None = None,
           how: str = "auto", result: ActivityResult | None = None) -> Reduction:
    """Reduce ``subject`` (a model or a bond graph) by activity in ``scenario``.

    Removes the least active I, C and R elements that together carry at most ``1 - keep`` of
    the activity, or those whose index is below ``threshold``, or exactly ``remove``; each
    is cut or grounded as :func:`how_to_remove` decides (``how="auto"``) or as ``how``
    says for all. The reduced graph is re-derived and run through the same scenario
    (:class:`Validation`). An activity result already computed may be passed as ``result``.
    """
    if how not in ("auto", "cut", "ground"):
        raise ParameterError(f"how must be 'auto', 'cut' or 'ground', not {how!r}")
    if result is None:
        if scenario is None:
            raise ParameterError("reduce needs a scenario (or an activity result)")
        result = activity(subject, scenario)
    scenario = result.scenario
    names = list(remove) if remove is not None else result.removable(keep, threshold)
    graph = result.graph
    choices: dict[str, tuple[str, str]] = {}
    grounded: dict[str, str] = {}
    for e in names:
        el = graph[e]
        if el.type not in ("I", "C", "R"):
            raise ParameterError(f"element {e}: only I, C and R elements can be removed, "
                                 f"not {el.article} {el.type}")
        chosen, junction = how_to_remove(result, e)
        if how != "auto" and graph[junction].is_junction:
            chosen = how
        if chosen == "ground" and _held(graph, junction, grounded):
            chosen = "cut"  # one source holds a junction; a second would conflict with it
        choices[e] = (chosen, junction)
        if chosen == "ground":
            grounded[e] = "Sf" if graph[junction].type == "1" else "Se"
    for e in _conflicting_groundings(graph, names, grounded, result.index):
        choices[e] = ("cut", choices[e][1])
        del grounded[e]
    removals, cut = [], [e for e in names if choices[e][0] == "cut"]
    for e in names:
        chosen, junction = choices[e]
        jtype = graph[junction].type
        if chosen == "cut":
            zeroed = {"1": "e", "0": "f"}.get(jtype)
        else:
            zeroed = "f" if jtype == "1" else "e"
        meaning = MEANING.get((jtype, graph[e].type, zeroed), f"its bond to {junction} is cut")
        removals.append(Removal(e, graph[e].type, junction, result.index.get(e, 0.0), chosen,
                                f"{chosen}: {meaning}"))
    reduced = reduced_model(subject, cut, grounded)
    states = {s.name for s in equations_of(reduced).states}
    kept_x0 = {k: v for k, v in (scenario.x0 or {}).items() if k in states}
    reduced_run = run(reduced, dataclasses.replace(scenario, x0=kept_x0 or None))
    full_run = run(subject, scenario)
    return Reduction(subject, reduced, removals, result, compare(full_run, reduced_run),
                     full_run, reduced_run)
