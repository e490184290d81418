"""Power-based activity: how much power each bond and element handles in a scenario.

The activity of a bond over a scenario (inputs on a time window) is ``A = integral |e f| dt``,
the energy that passed through it either way; an element's activity is that of its bond and
its activity index is its share of the total over the I, C and R elements (Louca, Stein,
Hulbert et al., the MORA model-reduction algorithm). The powers come from one simulation of
the derived equations (exact linear time response or :func:`~.simulation.simulate`).

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> free = Scenario(np.linspace(0.0, 40.0, 8001), params={"m": 1.0, "k": 1.0, "c": 0.5},
...                 inputs={"F": 0.0}, x0={"q_spring": 1.0})
>>> act = activity(mass_spring_damper(), free)
>>> round(act.elements["damper"], 4)      # all the initial energy k x0^2 / 2 ends in the damper
0.5
"""

from __future__ import annotations

import html
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp
from scipy.integrate import trapezoid
from sympy.printing.numpy import NumPyPrinter

from ..core.errors import ParameterError
from ..core.graph import BondGraph
from ..equations import state_equations
from .linear import LinearModel
from .simulation import simulate

#: element types whose activity counts in the index (the ones a reduction may remove)
ENERGY_TYPES = ("I", "C", "R")


@dataclass
class Scenario:
    """What the model is asked to do: the sample times ``t``, the ``inputs`` by name (an
    array of len(t), a function of time or a constant), parameter values ``params`` (added
    to a model's defaults), an initial state ``x0`` (dict by state name) and a ``name``."""

    t: np.ndarray
    inputs: Mapping[str, Any] = field(default_factory=dict)
    params: Mapping[str, float] = field(default_factory=dict)
    x0: Mapping[str, float] | None = None
    name: str = ""

    def __post_init__(self) -> None:
        self.t = np.asarray(self.t, dtype=float)
        if self.t.ndim != 1 or self.t.size < 2 or np.any(np.diff(self.t) <= 0):
            raise ParameterError(f"scenario {self.name!r}: t must be increasing samples")

    def input_samples(self, names: list[str]) -> np.ndarray:
        """The inputs ``names`` sampled at ``t`` (len(t) x len(names)); a missing one is 0."""
        unknown = sorted(set(self.inputs) - set(names))
        if unknown:
            raise ParameterError(f"scenario {self.name!r}: input(s) {', '.join(unknown)} are "
                                 f"not inputs of the model ({', '.join(names) or 'none'})")
        columns = []
        for name in names:
            value = self.inputs.get(name, 0.0)
            if callable(value):
                value = value(self.t)
            column = np.broadcast_to(np.asarray(value, dtype=float), self.t.shape)
            columns.append(np.array(column))
        return np.column_stack(columns) if columns else np.zeros((self.t.size, 0))


@dataclass
class Trajectory:
    """One run of a model through a scenario: states ``x``, inputs ``u`` and outputs ``y``
    at the samples ``t``, with their names; ``seconds`` is the time the run took."""

    t: np.ndarray
    x: np.ndarray
    u: np.ndarray
    y: np.ndarray
    states: list[str]
    inputs: list[str]
    outputs: list[str]
    seconds: float = 0.0

    def __getitem__(self, name: str) -> np.ndarray:
        for names, values in ((self.outputs, self.y), (self.states, self.x),
                              (self.inputs, self.u)):
            if name in names:
                return values[:, names.index(name)]
        raise ParameterError(f"no output, state or input named {name!r}")


def equations_of(subject: Any):
    """The state equations of a model (anything with ``equations()``) or of a graph."""
    if isinstance(subject, BondGraph):
        return state_equations(subject)  # cached on the graph until it is edited
    if hasattr(subject, "equations"):
        return subject.equations()
    raise ParameterError(f"expected a bond graph or a model with equations(), got {subject!r}")


def parameter_values(subject: Any, scenario: Scenario) -> dict[str, float]:
    """A model's defaults updated with the scenario's ``params`` (a graph: the params)."""
    if hasattr(subject, "parameters") and not isinstance(subject, BondGraph):
        return subject.parameters(**dict(scenario.params))
    return {k: float(v) for k, v in scenario.params.items()}


def run(subject: Any, scenario: Scenario, solver: str = "auto",
        outputs: bool = True) -> Trajectory:
    """Simulate ``subject`` (model or graph) through ``scenario``.

    With ``solver="auto"`` a linear graph without input rates uses the exact linear time
    response; any other, or any with ``solver="ode"``, uses :func:`~.simulation.simulate`
    (LSODA, inputs interpolated between the samples) reporting at the samples. With
    ``outputs=False`` a linear run gives the states only (it skips the output matrices,
    0.45 s of the full car's first run).
    """
    if solver not in ("auto", "ode"):
        raise ParameterError(f"solver must be 'auto' or 'ode', not {solver!r}")
    import time

    eq = equations_of(subject)
    values = parameter_values(subject, scenario)
    used = {p.name for p in eq.parameters}
    params = {k: v for k, v in values.items() if k in used}
    names = [u.name for u in eq.inputs]
    U = scenario.input_samples(names)
    start = time.perf_counter()
    if solver == "auto" and eq.is_linear and not eq.input_rates:
        lm = eq.linear(params) if outputs else _state_model(eq, params)
        r = lm.time_response(scenario.t, U, x0=dict(scenario.x0 or {}) or None)
        X, Y = r.x, (r.y if eq.outputs and outputs else np.zeros((scenario.t.size, 0)))
    else:
        t = scenario.t
        functions = {n: _interpolant(t, U[:, i]) for i, n in enumerate(names)}
        res = simulate(eq, params, (t[0], t[-1]), inputs=functions, x0=scenario.x0,
                       t_eval=t, max_step=4 * (t[1] - t[0]))
        X = np.column_stack([res[s.name] for s in eq.states]) if eq.states else \
            np.zeros((t.size, 0))
        Y = np.column_stack([res[n] for n in eq.outputs]) if eq.outputs else \
            np.zeros((t.size, 0))
    seconds = time.perf_counter() - start
    return Trajectory(scenario.t, X, U, Y, [s.name for s in eq.states], names,
                      list(eq.outputs) if outputs or not eq.is_linear else [], seconds)


def _state_model(eq: Any, params: dict[str, float]) -> LinearModel:
    """The linear model of the states alone (A and B, no outputs), its code kept."""
    key = "activity:state_model"
    if key not in eq._cache:
        eq._cache[key] = sp.lambdify([list(eq.parameters)], [eq.A, eq.B], modules="numpy")
    A, B = (np.atleast_2d(np.asarray(m, dtype=float))
            for m in eq._cache[key]([params[p.name] for p in eq.parameters]))
    n, m = len(eq.states), len(eq.inputs)
    return LinearModel(A.reshape(n, n), B.reshape(n, m), states=[s.name for s in eq.states],
                       inputs=[u.name for u in eq.inputs])


def _interpolant(t: np.ndarray, values: np.ndarray) -> Callable[[float], float]:
    def value(time: float) -> float:
        return float(np.interp(time, t, values))

    return value


def bond_variables(eq: Any) -> tuple[list[str], Callable]:
    """(bond ids, f) with ``f(X, U, params)`` -> (efforts, flows), each len(t) x bonds.

    The functions are generated once per set of equations (SymPy's ``lambdify``) and kept.
    """
    key = "activity:bond_variables"
    if key not in eq._cache:
        bonds = list(eq.graph.bonds)
        exprs = [eq.values[(kind, b)] for b in bonds for kind in ("e", "f")]
        rates = list(eq.input_rates)
        args = [list(eq.states), list(eq.inputs), rates, list(eq.parameters)]
        # terms printed unsorted: 0.14 s instead of 0.31 s for the full car's 142 variables
        fn = sp.lambdify(args, exprs, modules="numpy", printer=NumPyPrinter({"order": "none"}))
        eq._cache[key] = (bonds, fn, rates)
    bonds, fn, rates = eq._cache[key]

    def evaluate(t, X, U, params):
        p = [params[s.name] for s in eq.parameters]
        R = [np.gradient(U[:, [u.name for u in eq.inputs].index(r.name[1:])], t)
             for r in rates]
        out = fn(list(X.T), list(U.T), R, p)
        columns = np.column_stack([np.broadcast_to(np.asarray(v, dtype=float), t.shape)
                                   for v in out]) if out else np.zeros((t.size, 0))
        return columns[:, 0::2], columns[:, 1::2]

    return bonds, evaluate


@dataclass(repr=False)
class ActivityResult:
    """Activity of every bond and of every one-port element in one scenario.

    ``bond_activity[b]`` = integral of |e f| on bond b; ``elements[id]`` = activity of a
    one-port's bond; ``index[id]`` = its share of the total over the I, C and R elements.
    ``power`` (len(t) x bonds, signed, positive along the half-arrow), ``effort`` and
    ``flow`` are kept for plots and for deciding how a reduction removes an element.
    """

    subject: Any
    scenario: Scenario
    trajectory: Trajectory
    bonds: list[str]
    power: np.ndarray
    bond_activity: dict[str, float]
    elements: dict[str, float]
    index: dict[str, float]
    types: dict[str, str]
    effort: np.ndarray | None = None
    flow: np.ndarray | None = None

    def rms(self, kind: str, bond: str) -> float:
        """RMS of the effort (``kind="e"``) or flow (``"f"``) of ``bond`` over the run."""
        values = (self.effort if kind == "e" else self.flow)[:, self.bonds.index(bond)]
        return float(np.sqrt(np.mean(values**2)))

    @property
    def graph(self) -> BondGraph:
        return equations_of(self.subject).graph

    @property
    def total(self) -> float:
        """Sum of the activities of the I, C and R elements."""
        return float(sum(self.elements[e] for e in self.index))

    def ranked(self) -> list[tuple[str, float, float]]:
        """(element, activity, index) of the I, C and R elements, most active first."""
        order = sorted(self.index, key=lambda e: (-self.elements[e], e))
        return [(e, self.elements[e], self.index[e]) for e in order]

    def removable(self, keep: float | None = 0.99, threshold: float | None = None) -> list[str]:
        """Elements a reduction may drop: below ``threshold`` index, or else the least active
        whose indices together stay under ``1 - keep`` (MORA's cumulative rule).

        >>> from bondgraph_teach.teaching.examples import mass_spring_damper
        >>> s = Scenario(np.linspace(0, 10, 2001), {"F": 1.0}, {"m": 1, "k": 1, "c": 1e-4})
        >>> activity(mass_spring_damper(), s).removable(keep=0.99)
        ['damper']
        """
        if threshold is not None:
            return [e for e, _, i in self.ranked() if i < threshold]
        if keep is None or not 0 < keep <= 1:
            raise ParameterError(f"keep must be in (0, 1], got {keep!r}")
        dropped, share = [], 0.0
        for e, _, i in reversed(self.ranked()):
            if share + i > 1 - keep + 1e-12:
                break
            share += i
            dropped.append(e)
        return dropped

    def junction_table(self) -> dict[str, dict[str, float]]:
        """junction -> {bond: activity of the bond / sum of the junction's bond activities}."""
        g = self.graph
        table = {}
        for el in g.elements.values():
            if not el.is_junction:
                continue
            total = sum(self.bond_activity[b] for b in el.bonds)
            table[el.id] = {b: (self.bond_activity[b] / total if total > 0 else 0.0)
                            for b in el.bonds}
        return table

    def rows(self) -> list[tuple[str, str, str, float, float]]:
        """(element, type, bond, activity in J, index) rows, most active first."""
        g = self.graph
        rows = [(e, self.types[e], g.bond_number(g.elements[e].bonds[0]), a, i)
                for e, a, i in self.ranked()]
        for e in self.elements:
            if e not in self.index:
                rows.append((e, self.types[e], g.bond_number(g.elements[e].bonds[0]),
                             self.elements[e], float("nan")))
        return rows

    def __str__(self) -> str:
        lines = [f"activity in {self.scenario.name or 'the scenario'} "
                 f"(total of I, C, R: {self.total:.4g} J)",
                 f"{'element':<16}{'type':<6}{'bond':<6}{'activity (J)':>14}{'index':>9}"]
        for e, kind, b, a, i in self.rows():
            shown = "source" if np.isnan(i) else f"{i:.4f}"
            lines.append(f"{e:<16}{kind:<6}{b:<6}{a:>14.4g}{shown:>9}")
        return "\n".join(lines)

    def __repr__(self) -> str:
        return (f"ActivityResult({self.scenario.name or 'scenario'}: {len(self.index)} "
                f"elements, total {self.total:.4g} J)")

    def _repr_html_(self) -> str:
        head = "".join(f"<th>{h}</th>" for h in ("element", "type", "bond", "activity (J)",
                                                 "index"))
        body = []
        for e, kind, b, a, i in self.rows():
            shown = "source" if np.isnan(i) else f"{i:.4f}"
            body.append(f"<tr><td>{html.escape(e)}</td><td>{kind}</td><td>{b}</td>"
                        f"<td>{a:.4g}</td><td>{shown}</td></tr>")
        caption = html.escape(f"activity in {self.scenario.name or 'the scenario'}")
        return (f"<table><caption>{caption}</caption><tr>{head}</tr>" + "".join(body)
                + "</table>")


def activity(subject: Any, scenario: Scenario) -> ActivityResult:
    """Bond and element activities of ``subject`` (a model or a bond graph) in ``scenario``.

    Each bond's effort and flow are evaluated from the derived equations along one run
    (:func:`run`); the activity is the trapezoidal integral of |e f| over the samples, so
    sample finely enough for the fastest mode (ten samples a period or more).
    """
    eq = equations_of(subject)
    traj = run(subject, scenario, outputs=False)
    values = parameter_values(subject, scenario)
    bonds, evaluate = bond_variables(eq)
    E, F = evaluate(traj.t, traj.x, traj.u, values)
    power = E * F
    totals = trapezoid(np.abs(power), traj.t, axis=0) if bonds else np.zeros(0)
    bond_activity = {b: float(a) for b, a in zip(bonds, totals, strict=True)}
    g = eq.graph
    elements, types = {}, {}
    for el in g.elements.values():
        if el.is_one_port:
            elements[el.id] = bond_activity[el.bonds[0]]
            types[el.id] = el.type
    total = sum(a for e, a in elements.items() if types[e] in ENERGY_TYPES)
    index = {e: (a / total if total > 0 else 0.0) for e, a in elements.items()
             if types[e] in ENERGY_TYPES}
    return ActivityResult(subject, scenario, traj, bonds, power, bond_activity, elements,
                          index, types, E, F)
