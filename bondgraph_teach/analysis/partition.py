"""Junction-level decoupling and partitioning (Rideout, Stein and Louca 2007): bonds whose
power is negligible at a junction become one-way couplings, and the graph may split into
driving and driven subsystems that are simulated one after the other.

At a junction, the share of a bond is its activity over the sum of the activities of the
junction's bonds. A bond joining two junctions (directly or through a TF or GY) whose share
at junction J is below the threshold is an unnecessary term of J's sum: J drops the bond,
and the other side gets a source of J's common variable (an effort source for a 0-junction,
a flow source for a 1-junction), modulated by a signal from J's side. Negligible at both
ends, the coupling goes. If the cuts leave separate bond graphs joined only by signals that
never loop back, the signals give the order: driving subsystems first, driven after.

>>> import numpy as np
>>> from bondgraph_teach.analysis.activity import Scenario
>>> g = BondGraph("a capacitor charged, a light load across it")
>>> for kind, param, id in [("Sf", "I", "I"), ("0", None, "A"), ("C", "Ca", "Ca"),
...                         ("R", "Ra", "Ra"), ("1", None, "B"), ("R", "Rb", "Rb"),
...                         ("C", "Cb", "Cb")]:
...     _ = g.add(kind, param, id)
>>> _ = [g.connect(*pair) for pair in [("I", "A"), ("A", "Ca"), ("A", "Ra"), ("A", "B"),
...                                     ("B", "Rb"), ("B", "Cb")]]
>>> s = Scenario(np.linspace(0, 5, 501), {"I": 1.0}, {"Ca": 1, "Ra": 1, "Rb": 1e3, "Cb": 1e-4})
>>> p = partition(g, s, 0.01)
>>> p.order, p.one_way[0].signal, p.validation.worst < 1e-3
(['subsystem_1', 'subsystem_2'], 'e_A', True)
"""

from __future__ import annotations

import dataclasses
import graphlib
import html
from dataclasses import dataclass, field
from typing import Any

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import connected_components

from ..core import parse_expr
from ..core.errors import ParameterError
from ..core.graph import BondGraph
from ..equations import state_equations
from .activity import ActivityResult, Scenario, Trajectory, activity, parameter_values, run
from .reduction import Validation, compare


@dataclass
class Coupling:
    """A bond (or a TF/GY with its two bonds) between junction ``a`` and junction ``b``,
    with its share of each junction's activity and what the partition did with it:
    ``"kept"``, ``"dropped"`` (negligible at both ends) or ``"a drives b"`` / ``"b drives a"``.
    ``signal`` names the modulating signal of a one-way coupling."""

    bonds: tuple[str, ...]
    a: str
    b: str
    share_a: float
    share_b: float
    two_port: str | None = None
    fate: str = "kept"
    signal: str | None = None


@dataclass
class Subsystem:
    """One bond graph of a partition, with the outputs it gives (signals included) and
    the parameter values of the whole model; behaves as a model for :func:`~.activity.run`."""

    name: str
    graph: BondGraph
    outputs: dict[str, Any]
    values: dict[str, float]
    signals_in: list[str] = field(default_factory=list)
    signals_out: list[str] = field(default_factory=list)
    inputs: list[str] | None = None

    def equations(self):
        """Derived once per graph version (``state_equations`` caches on the graph)."""
        return state_equations(self.graph, outputs=self.outputs, inputs=self.inputs)

    def parameters(self, **overrides: float) -> dict[str, float]:
        return {**self.values, **overrides}


def couplings(result: ActivityResult) -> list[Coupling]:
    """Every junction-to-junction link of the graph with its shares at both ends."""
    g = result.graph
    table = result.junction_table()
    found = []
    for bond in g.bonds.values():
        ends = [g[bond.source], g[bond.target]]
        if all(e.is_junction for e in ends):
            found.append(Coupling((bond.id,), ends[0].id, ends[1].id,
                                  table[ends[0].id][bond.id], table[ends[1].id][bond.id]))
    for el in g.elements.values():
        if el.is_two_port and el.port1 and el.port2:
            a, b = (g.bonds[p].other(el.id) for p in (el.port1, el.port2))
            if g[a].is_junction and g[b].is_junction:
                found.append(Coupling((el.port1, el.port2), a, b, table[a][el.port1],
                                      table[b][el.port2], two_port=el.id))
    return found


def signal_name(graph: BondGraph, junction: str) -> str:
    """``e_<junction>`` for a 0-junction's effort, ``f_<junction>`` for a 1-junction's flow."""
    return ("e_" if graph[junction].type == "0" else "f_") + junction


def cut_graph(graph: BondGraph, links: list[Coupling]) -> BondGraph:
    """``graph`` with each one-way link replaced by a source on its driven side and each
    dropped link removed (the two-port of a dropped link too)."""
    dropped_bonds: set[str] = set()
    dropped_elements: set[str] = set()
    sources: dict[str, tuple[str, str, str]] = {}  # bond -> (source id, type, signal)
    for link in links:
        if link.fate == "dropped":
            dropped_bonds.update(link.bonds)
            if link.two_port:
                dropped_elements.add(link.two_port)
        elif link.fate != "kept":
            driver = link.a if link.fate == "a drives b" else link.b
            bond = link.bonds[0] if driver == link.a else link.bonds[-1]
            kind = "Se" if graph[driver].type == "0" else "Sf"
            sources[bond] = (f"M{kind}_{bond}", kind, link.signal)
    g = BondGraph(graph.title + " (partitioned)", id=graph.id)
    for e in graph.elements.values():
        if e.id not in dropped_elements:
            g.add(e.type, e.param_text or e.param, e.id,
                  state=e.state if e.is_storage else None, label=e.label, pos=e.pos, law=e.law)
    ports = {e.id: (e.port1, e.port2) for e in graph.elements.values() if e.is_two_port}
    for b in graph.bonds.values():
        if b.id in dropped_bonds:
            continue
        if b.id in sources:
            sid, kind, signal = sources[b.id]
            driver = next(link for link in links if b.id in link.bonds)
            junction = driver.a if driver.fate == "a drives b" else driver.b
            other = b.other(junction)
            g.add(kind, signal, sid, label=f"M{kind}: {signal}")
            ends = (sid, other) if b.source == junction else (other, sid)
            g._connect_ports(*ends, b.id, ports)
        else:
            g._connect_ports(b.source, b.target, b.id, ports)
    for e in list(g.elements.values()):
        if e.is_junction and not e.bonds:
            del g.elements[e.id]
    return g


def _components(g: BondGraph) -> list[list[str]]:
    ids = list(g.elements)
    where = {e: i for i, e in enumerate(ids)}
    rows = [where[b.source] for b in g.bonds.values()]
    cols = [where[b.target] for b in g.bonds.values()]
    adjacency = coo_matrix((np.ones(len(rows)), (rows, cols)), shape=(len(ids), len(ids)))
    count, labels = connected_components(adjacency, directed=False)
    return [[ids[i] for i in np.flatnonzero(labels == k)] for k in range(count)]


def _subgraph(g: BondGraph, members: list[str], name: str) -> BondGraph:
    keep = set(members)
    sub = BondGraph(name, id=name)
    for e in g.elements.values():
        if e.id in keep:
            sub.add(e.type, e.param_text or e.param, e.id,
                    state=e.state if e.is_storage else None, label=e.label, pos=e.pos, law=e.law)
    ports = {e.id: (e.port1, e.port2) for e in g.elements.values() if e.is_two_port}
    for b in g.bonds.values():
        if b.source in keep:
            sub._connect_ports(b.source, b.target, b.id, ports)
    return sub


def _expressible(spec: Any, sub: BondGraph) -> Any:
    """The output ``spec`` if every symbol it uses belongs to ``sub``, else None."""
    if isinstance(spec, tuple):
        return spec if spec[1] in sub.elements or spec[1] in sub.bonds else None
    expr = parse_expr(spec, "output")  # text or SymPy: the one reader takes both
    known = {s.name for s in sub.state_symbols()} | {s.name for s in sub.parameters()}
    known |= {s.name for s in sub.inputs()} | {"d" + s.name for s in sub.state_symbols()}
    return expr if {s.name for s in expr.free_symbols} <= known else None


@dataclass(repr=False)
class Partition:
    """The outcome of :func:`partition`: the junction shares, the couplings and their fate,
    the partitioned graph, its subsystems in driving-to-driven ``order`` (None when the
    signals loop), the parts left ``idle`` (nothing drives them), and the partitioned run
    against the full one."""

    activity: ActivityResult
    threshold: float
    links: list[Coupling]
    graph: BondGraph
    subsystems: dict[str, Subsystem]
    order: list[str] | None
    validation: Validation | None = None
    full_seconds: float = float("nan")
    partitioned_seconds: float = float("nan")
    trajectories: dict[str, Trajectory] = field(default_factory=dict)
    idle: list[str] = field(default_factory=list)

    @property
    def splits(self) -> bool:
        """True when the graph fell apart into subsystems that run one after the other."""
        return len(self.subsystems) > 1 and self.order is not None

    @property
    def one_way(self) -> list[Coupling]:
        return [c for c in self.links if "drives" in c.fate]

    @property
    def speedup(self) -> float:
        """Time of the full run over the sum of the subsystems' runs (best of ``repeats``)."""
        return self.full_seconds / self.partitioned_seconds

    def output(self, name: str) -> np.ndarray:
        """An output of the partitioned run, from the subsystem that gives it."""
        for traj in self.trajectories.values():
            if name in traj.outputs:
                return traj[name]
        raise ParameterError(f"no subsystem gives output {name!r}")

    def __str__(self) -> str:
        lines = [f"partition at threshold {self.threshold:g}: {len(self.subsystems)} "
                 f"subsystem(s), {'splits' if self.splits else 'does not split'}"]
        for c in self.links:
            if c.fate != "kept":
                via = f" via {c.two_port}" if c.two_port else ""
                lines.append(f"  {c.a} -- {c.b}{via}: shares {c.share_a:.2e} / "
                             f"{c.share_b:.2e} -> {c.fate}" + (f" ({c.signal})" if c.signal
                                                              else ""))
        if self.order:
            for name in self.order:
                sub = self.subsystems[name]
                lines.append(f"  {name}: {len(sub.equations().states)} states, driven by "
                             f"{sub.signals_in or 'the inputs only'}")
        if self.idle:
            lines.append(f"  at rest, not simulated: {', '.join(self.idle)}")
        if self.validation is not None:
            lines.append(f"speed-up {self.speedup:.2f} (full {1e3 * self.full_seconds:.2f} ms,"
                         f" partitioned {1e3 * self.partitioned_seconds:.2f} ms); worst output "
                         f"error {self.validation.worst:.2%}")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return f"Partition({len(self.subsystems)} subsystems, splits={self.splits})"

    def _repr_html_(self) -> str:
        return "<pre>" + html.escape(str(self)) + "</pre>"


def partition(subject: Any, scenario: Scenario | None = None, threshold: float = 0.01, *,
              result: ActivityResult | None = None, simulate: bool = True,
              solver: str = "auto", repeats: int = 3) -> Partition:
    """Partition ``subject`` (a model or a bond graph) at junction-share ``threshold``.

    With ``simulate``, the subsystems run in their order (each fed the signals of those
    before it) and the outputs are compared with the full run; the times are the best of
    three runs each, after one run that generates the code (``solver`` as in
    :func:`~.activity.run`).
    """
    if result is None:
        if scenario is None:
            raise ParameterError("partition needs a scenario (or an activity result)")
        result = activity(subject, scenario)
    scenario = result.scenario
    graph = result.graph
    links = couplings(result)
    for c in links:
        low_a, low_b = c.share_a < threshold, c.share_b < threshold
        if low_a and low_b:
            c.fate = "dropped"
        elif low_a or low_b:
            driver = c.a if low_a else c.b
            c.fate = "a drives b" if low_a else "b drives a"
            c.signal = signal_name(graph, driver)
    cut = cut_graph(graph, links)
    values = parameter_values(subject, scenario)
    idle: list[str] = []
    subsystems = _subsystems(subject, cut, links, values, scenario.x0, idle)
    order = _order(subsystems)
    part = Partition(result, threshold, links, cut, subsystems, order, idle=idle)
    if simulate and part.splits:
        _simulate(part, subject, scenario, solver, max(1, repeats))
    return part


def _subsystems(subject: Any, cut: BondGraph, links: list[Coupling], values: dict[str, float],
                x0: Any, idle: list[str]) -> dict[str, Subsystem]:
    """The connected parts of ``cut`` that something drives, as subsystems; the ids of the
    others (at rest: no source and no initial state) are appended to ``idle``."""
    wanted = {} if isinstance(subject, BondGraph) else dict(getattr(subject, "outputs", {}))
    subs = {}
    for k, members in enumerate(sorted(_components(cut), key=lambda m: -len(m))):
        sub_graph = _subgraph(cut, members, f"subsystem_{k + 1}")
        driven = any(e.is_source for e in sub_graph.elements.values()) or any(
            s.name in (x0 or {}) for s in sub_graph.state_symbols())
        if not driven or not any(e.is_storage for e in sub_graph.elements.values()):
            idle.append(sub_graph.id)  # nothing drives it, or nothing in it moves
            continue
        outputs = {}
        for name, spec in wanted.items():
            expr = _expressible(spec, sub_graph)
            if expr is not None:
                outputs[name] = expr
        signals_out = sorted({c.signal for c in links if c.signal and
                              (c.a if c.fate == "a drives b" else c.b) in sub_graph.elements})
        for s in signals_out:
            outputs[s] = ("effort" if s.startswith("e_") else "flow", s[2:])
        signals_in = sorted({e.param.name for e in sub_graph.elements.values()
                             if e.is_source and e.id.startswith("MS")})
        declared = list((subject.input_names if isinstance(subject, BondGraph) else
                         getattr(subject, "inputs", None)) or [])
        present = {s.name for s in sub_graph.inputs()}
        inputs = [n for n in declared if n in present] + signals_in if declared else None
        subs[sub_graph.id] = Subsystem(sub_graph.id, sub_graph, outputs, values,
                                       signals_in, signals_out, inputs)
    return subs


def _order(subs: dict[str, Subsystem]) -> list[str] | None:
    giver = {s: name for name, sub in subs.items() for s in sub.signals_out}
    sorter = graphlib.TopologicalSorter({name: {giver[s] for s in sub.signals_in if s in giver}
                                         for name, sub in subs.items()})
    try:
        return list(sorter.static_order())
    except graphlib.CycleError:
        return None


def _best_of(runs: int, fn):
    best, out = float("inf"), None
    for _ in range(runs):
        out = fn()
        best = min(best, out.seconds)
    return out, best


def _simulate(part: Partition, subject: Any, scenario: Scenario, solver: str,
              repeats: int) -> None:
    full, part.full_seconds = _best_of(repeats, lambda: run(subject, scenario, solver=solver))
    signals: dict[str, np.ndarray] = {}
    total = 0.0
    for name in part.order or []:
        sub = part.subsystems[name]
        names = [u.name for u in sub.equations().inputs]
        inputs = {n: v for n, v in scenario.inputs.items() if n in names}
        inputs.update({s: signals[s] for s in sub.signals_in})
        states = {s.name for s in sub.equations().states}
        x0 = {k: v for k, v in (scenario.x0 or {}).items() if k in states} or None
        local = dataclasses.replace(scenario, inputs=inputs, x0=x0, name=name)
        traj, seconds = _best_of(repeats, lambda local=local, sub=sub: run(sub, local,
                                                                       solver=solver))
        total += seconds
        part.trajectories[name] = traj
        for s in sub.signals_out:
            signals[s] = traj[s]
    part.partitioned_seconds = total
    given = [n for n in full.outputs if any(n in t.outputs for t in part.trajectories.values())]
    merged = Trajectory(full.t, np.zeros((full.t.size, 0)), full.u,
                        np.column_stack([part.output(n) for n in given]) if given else
                        np.zeros((full.t.size, 0)), [], full.inputs, given, total)
    part.validation = compare(full, merged, given)
