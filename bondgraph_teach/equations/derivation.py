"""From a causal bond graph to state equations.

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
  arbitrary causality, and the loop equations are solved.

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph("mass-spring-damper")
>>> _ = [g.add("Se", "F", id="force"), g.add("1", id="J"), g.add("I", "m", id="mass"),
...      g.add("C", "1/k", id="spring"), g.add("R", "c", id="damper")]
>>> _ = [g.connect("force", "J"), g.connect("J", "mass"), g.connect("J", "spring"),
...      g.connect("J", "damper")]
>>> eq = state_equations(g)
>>> eq.rhs.T
Matrix([[F - c*p_mass/m - k*q_spring, p_mass/m]])
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp
from sympy.polys.constructor import construct_domain
from sympy.polys.matrices import DomainMatrix
from sympy.solvers.solveset import NonlinearError

from ..causality.procedure import CausalityResult, Variable, assign_causality, computed_variables
from ..core.elements import symbol
from ..core.errors import DerivationError, NonlinearModelError, ParameterError
from ..core.graph import BondGraph
from ..core.pipeline import stage
from .lincomb import LinComb, as_expr

# Time. Its assumptions differ from a parameter's (real only), so that a parameter named
# ``t`` (a track width, say) is a different symbol and is never differentiated against.
t = sp.Symbol("t", real=True, nonnegative=True)


def dot_latex(state: sp.Symbol) -> str:
    """LaTeX of a state's rate with the dot over the letter: ``\\dot{p}_{body}``."""
    head, _, tail = state.name.partition("_")
    dotted = r"\dot{" + sp.latex(sp.Symbol(head)) + "}"
    return dotted + (sp.latex(sp.Symbol("x_" + tail))[1:] if tail else "")


def bond_symbol(graph: BondGraph, var: Variable) -> sp.Symbol:
    """The symbol ``e_3`` / ``f_3`` of a bond variable (numbered as in the drawing)."""
    kind, bond = var
    return sp.Symbol(f"{kind}_{graph.bond_number(bond)}", real=True)


def rate_symbol(state: sp.Symbol) -> sp.Symbol:
    """Symbol for the time derivative of a state or input (``dp_body``)."""
    return sp.Symbol(f"d{state.name}", real=True)


# -- the local laws: what each element computes from its inputs --------------------------
class _Laws:
    """The constitutive laws of the elements, written once for both representations.

    ``get(var)`` returns the value of an input variable; values are LinComb (linear path)
    or SymPy expressions. ``leaf(symbol)`` wraps a symbol in the representation.
    """

    def __init__(self, graph: BondGraph, c: CausalityResult, leaf, nonlinear: bool):
        self.g, self.c, self.leaf, self.nonlinear = graph, c, leaf, nonlinear
        self.zero = sp.S.Zero if nonlinear else LinComb()
        self.deps = computed_variables(graph, c.strokes)
        self.torn: dict[Variable, sp.Symbol] = {}
        for rid in c.arbitrary:
            var = self.output_of(rid)
            self.torn[var] = sp.Symbol(f"z_{rid}", real=True)
        for sid in c.derivative:
            var = self.output_of(sid)
            self.torn[var] = sp.Symbol(f"w_{sid}", real=True)

    def output_of(self, eid: str) -> Variable:
        bond = self.g.elements[eid].bonds[0]
        kind = "f" if self.c.strokes[bond] == eid else "e"
        return (kind, bond)

    def input_of(self, eid: str) -> Variable:
        kind, bond = self.output_of(eid)
        return ("e" if kind == "f" else "f", bond)

    def compute(self, var: Variable, get) -> Any:
        """The value of ``var`` from the element that computes it."""
        eid, uses = self.deps[var]
        el = self.g.elements[eid]
        kind, bond = var
        sign = self.g.port_sign
        if el.is_junction:
            if (el.type == "0") == (kind == "e"):  # a copy of the junction's common variable
                return get(uses[0])
            total = self.zero  # the strong bond's other variable balances the junction
            for _, b in uses:
                total = total + get((kind, b)) * (-sign(eid, b) * sign(eid, bond))
            return total
        if el.is_two_port:
            return self._two_port(el, var, get)
        p = el.param
        rho = sign(eid, bond)
        if el.type in ("Se", "Sf"):
            return self._source_value(el)
        if el.is_storage and var in self.torn:
            return self.leaf(self.torn[var])
        if el.type == "I":  # integral: the flow from the momentum
            return self._law(el, self.leaf(el.energy_symbol), lambda x: x * (1 / p)) * rho
        if el.type == "C":  # integral: the effort from the displacement
            return self._law(el, self.leaf(el.energy_symbol), lambda x: x * (1 / p))
        if el.type == "R":
            if var in self.torn:
                return self.leaf(self.torn[var])
            return self._resistor(el, var, get(uses[0]), rho)
        raise DerivationError(f"element {eid}: cannot compute {kind} of bond {bond}")

    def _source_value(self, el) -> Any:
        p = el.param
        if self.nonlinear:
            return p
        if p in self.input_set:
            return self.leaf(p)
        out = self.zero
        for term in sp.Add.make_args(sp.expand(p)):
            syms = [s for s in term.free_symbols if s in self.input_set]
            if not syms:
                raise DerivationError(
                    f"{el.type} {el.id}: the term {term} of its parameter {p} holds no input (a "
                    "constant source); name one of its symbols an input (inputs=[...]) or "
                    "measure the variables from the equilibrium it sets"
                )
            if len(syms) != 1 or not (term / syms[0]).free_symbols.isdisjoint(self.input_set):
                raise DerivationError(f"{el.type} {el.id}: its parameter {p} is not linear in "
                                      "the inputs")
            out = out + self.leaf(syms[0]) * (term / syms[0])
        return out

    def _law(self, el, value, linear):
        if el.law is None:
            return linear(value)
        return el.law.xreplace({el.law_variable: value})

    def _resistor(self, el, var, given, rho):
        kind = var[0]
        if kind == "e":  # resistive: effort from the port flow
            return self._law(el, given * rho, lambda f: f * el.param)
        if el.law is None:  # conductive: port flow from the effort
            return given * (1 / el.param) * rho
        e = sp.Symbol("e_", real=True)
        solutions = sp.solve(sp.Eq(el.law, e), el.law_variable)
        if len(solutions) != 1:
            raise DerivationError(
                f"R {el.id}: its law {el.law} cannot be inverted uniquely for the conductive "
                "causality it was given; write the law as flow = g(effort) or change the graph"
            )
        return solutions[0].xreplace({e: given}) * rho

    def _two_port(self, el, var, get):
        kind, bond = var
        r1, r2 = self.g.port_sign(el.id, el.port1), self.g.port_sign(el.id, el.port2)
        m = el.param
        other = el.port2 if bond == el.port1 else el.port1
        at_port1 = bond == el.port1
        if el.type in ("TF", "MTF"):  # e1 = m e2, f2 = m f1 (port variables)
            if kind == "e":
                return get(("e", other)) * (m if at_port1 else 1 / m)
            return get(("f", other)) * ((1 / m if at_port1 else m) * r1 * r2)
        # GY, MGY: e1 = r f2, e2 = r f1
        if kind == "e":
            rho_other = r2 if at_port1 else r1
            return get(("f", other)) * (m * rho_other)
        rho_here = r1 if at_port1 else r2
        return get(("e", other)) * (rho_here / m)


@dataclass
class DerivationStep:
    """One substitution in the derivation of a storage element's rate."""

    storage: str
    lhs: sp.Expr
    stages: list[sp.Expr]
    reason: str = ""


@dataclass
class EnergyBalance:
    """Stored energy, powers, and the check dH/dt = P_sources - P_dissipated."""

    H: sp.Expr
    dHdt: sp.Expr
    source_power: dict[str, sp.Expr]
    dissipated_power: dict[str, sp.Expr]
    residual: sp.Expr

    @property
    def holds(self) -> bool:
        return self.residual == 0

    def __repr__(self) -> str:
        return (f"EnergyBalance(holds={self.holds}, H={self.H}, sources={list(self.source_power)},"
                f" dissipators={list(self.dissipated_power)})")


@dataclass
class StateEquations:
    """The derived equations; see the module docstring."""

    graph: BondGraph
    causality: CausalityResult
    states: list[sp.Symbol]
    inputs: list[sp.Symbol]
    parameters: list[sp.Symbol]
    rhs: sp.Matrix
    outputs: dict[str, sp.Expr]
    values: dict[Variable, sp.Expr]
    is_linear: bool
    input_rates: list[sp.Symbol] = field(default_factory=list)
    _cache: dict = field(default_factory=dict, repr=False)

    # -- matrices -------------------------------------------------------------------
    def _require_linear(self, what: str) -> None:
        if not self.is_linear:
            raise NonlinearModelError(
                f"{what} is defined for linear graphs only; this graph has nonlinear laws or "
                "modulated two-ports. Use linearize(x0, u0) for the Jacobians at an "
                "operating point."
            )

    @property
    def A(self) -> sp.Matrix:
        self._require_linear("A")
        return self._matrix("A", self.rhs, self.states)

    @property
    def B(self) -> sp.Matrix:
        self._require_linear("B")
        return self._matrix("B", self.rhs, self.inputs)

    @property
    def B_rate(self) -> sp.Matrix:
        """Coefficients of the input rates du/dt (non-zero only with derivative sources)."""
        self._require_linear("B_rate")
        return self._matrix("B_rate", self.rhs, self.input_rates)

    @property
    def output_names(self) -> list[str]:
        return list(self.outputs)

    @property
    def C(self) -> sp.Matrix:
        self._require_linear("C")
        return self._matrix("C", self._output_matrix(), self.states)

    @property
    def D(self) -> sp.Matrix:
        self._require_linear("D")
        return self._matrix("D", self._output_matrix(), self.inputs)

    def _output_matrix(self) -> sp.Matrix:
        return sp.Matrix([self.outputs[n] for n in self.outputs]) if self.outputs else \
            sp.zeros(0, 1)

    def _matrix(self, key: str, exprs: sp.Matrix, syms: list[sp.Symbol]) -> sp.Matrix:
        rows = self._cache.get("lin_rates")
        if key not in self._cache and rows is not None and key in ("A", "B", "B_rate"):
            self._cache[key] = _coefficient_matrix(rows, syms)
        if key not in self._cache:
            if exprs.rows == 0 or not syms:
                self._cache[key] = sp.zeros(exprs.rows, len(syms))
            else:
                rows = []
                names = self.output_names if key in ("C", "D") else [s.name for s in self.states]
                for name, expr in zip(names, exprs, strict=True):
                    try:
                        M, _ = sp.linear_eq_to_matrix([expr], syms)
                    except NonlinearError:
                        raise NonlinearModelError(
                            f"{key}: {'output' if key in ('C', 'D') else 'the rate of'} {name} is "
                            "not linear in the states and inputs (a power, say); leave it out of "
                            "the linear model's outputs"
                        ) from None
                    rows.append(M)
                self._cache[key] = sp.Matrix.vstack(*rows)
        return self._cache[key]

    # -- numbers -----------------------------------------------------------------------
    def linear(self, params: dict | None = None, **more: float):
        """A numeric :class:`~bondgraph_teach.analysis.LinearModel` for parameter values."""
        values = _parameter_values(self.parameters, {**(params or {}), **more})
        fn = self._cache.get("numeric")
        if fn is None:
            fn = sp.lambdify(self.parameters, [self.A, self.B, self.C, self.D], modules="numpy")
            self._cache["numeric"] = fn
        import numpy as np

        A, B, C, D = (np.atleast_2d(np.asarray(m, dtype=float)) for m in fn(*values))
        n, m, p = len(self.states), len(self.inputs), len(self.outputs)
        return stage("linear_model")(
            A.reshape(n, n), B.reshape(n, m), C.reshape(p, n) if p else None,
            D.reshape(p, m) if p else None,
            states=[s.name for s in self.states], inputs=[u.name for u in self.inputs],
            outputs=list(self.outputs) if p else [s.name for s in self.states],
            name=self.graph.title,
        )

    def linearize(self, x0: dict | None = None, u0: dict | None = None):
        """Jacobians ``(A, B)`` of ``rhs`` at the operating point (states and inputs by name).

        States and inputs not given are taken as zero.
        """
        point = {s: 0 for s in self.states + self.inputs + self.input_rates}
        for given in (x0 or {}, u0 or {}):
            for name, value in given.items():
                sym = next((s for s in point if s.name == str(name)), None)
                if sym is None:
                    raise ParameterError(f"linearize: {name!r} is neither a state nor an input")
                point[sym] = sp.sympify(value)
        A = self.rhs.jacobian(self.states).xreplace(point)
        B = self.rhs.jacobian(self.inputs).xreplace(point) if self.inputs else \
            sp.zeros(len(self.states), 0)
        return sp.simplify(A), sp.simplify(B)

    # -- readings of the derivation ---------------------------------------------------
    def element_equations(self) -> list[tuple[str, sp.Eq]]:
        """Reading 1, *what each element gives the system*: one local law per variable."""
        laws = self._cache.get("laws") or _Laws(self.graph, self.causality, lambda s: s, True)
        laws.input_set = set(self.inputs)
        out = []
        for var in self._causal_order():
            eid = laws.deps[var][0]
            el = self.graph.elements[eid]
            lhs = bond_symbol(self.graph, var)
            if var in laws.torn:
                rhs = _derivative_law(self, laws, var) if el.is_storage else \
                    laws._resistor(el, var, bond_symbol(self.graph, laws.input_of(eid)),
                                   self.graph.port_sign(eid, var[1]))
            else:
                rhs = laws.compute(var, lambda v: bond_symbol(self.graph, v))
            out.append((eid, sp.Eq(lhs, as_expr(rhs))))
        return out

    def derivation(self) -> list[DerivationStep]:
        """Reading 2, *what the system gives each storage element*, substitution by substitution."""
        local = {eq.lhs: eq.rhs for _, eq in self.element_equations()}
        steps = []
        for el in self.graph.elements.values():
            if el.id not in self.causality.integral:
                continue
            bond = el.bonds[0]
            first = bond_symbol(self.graph, ("e" if el.type == "I" else "f", bond))
            if el.type == "C":
                first = first * self.graph.port_sign(el.id, bond)
            stages, looped = _substitution_stages(first, local)
            final = self.rhs[self.states.index(el.energy_symbol)]
            if stages[-1] != final:
                stages.append(final)
            reason = (f"{el.type} {el.id} receives the {'effort' if el.type == 'I' else 'flow'} "
                      f"of bond {self.graph.bond_number(bond)}")
            if looped:
                reason += ("; the substitutions come back to a variable already replaced (an "
                           "algebraic loop), so the last line solves the loop equations")
            steps.append(DerivationStep(el.id, el.energy_symbol, stages, reason))
        return steps

    def derivation_latex(self) -> str:
        """The derivation as LaTeX ``aligned`` blocks, one per storage element."""
        blocks = []
        for step in self.derivation():
            lhs = dot_latex(step.lhs)
            body = " \\\\\n".join(
                ("" if i else lhs) + " &= " + sp.latex(s) for i, s in enumerate(step.stages)
            )
            blocks.append("\\begin{aligned}\n" + body + "\n\\end{aligned}")
        return "\n\n".join(blocks)

    def _causal_order(self) -> list[Variable]:
        return list(self.values)

    # -- energy ------------------------------------------------------------------------
    def energy_balance(self) -> EnergyBalance:
        """Stored energy and the powers of sources and dissipators; checks dH/dt."""
        return energy_balance(self)

    def latex(self) -> str:
        """d(states)/dt = rhs as a LaTeX ``aligned`` block."""
        rows = [dot_latex(s) + " &= " + sp.latex(r)
                for s, r in zip(self.states, self.rhs, strict=True)]
        return "\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}"

    def _repr_latex_(self) -> str:
        return "$$" + self.latex() + "$$"


def _substitution_stages(first: sp.Expr, local: dict) -> tuple[list[sp.Expr], bool]:
    """Replace bond variables by their local laws until none is left or one comes back.

    Returns the stages and whether a variable came back (an algebraic loop).
    """
    stages, replaced = [first], set()
    for _ in range(len(local) + 1):
        current = stages[-1]
        here = {x for x in current.free_symbols if x in local}
        nxt = current.xreplace(local)
        if nxt == current:
            return stages, False
        replaced |= here
        if nxt.free_symbols & replaced:
            return stages, True
        stages.append(nxt)
    return stages, True


def _coefficient_matrix(rows: list[LinComb], syms: list[sp.Symbol]) -> sp.Matrix:
    """The matrix of the coefficients of ``syms`` in ``rows``, filling only the non-zeros."""
    M = sp.zeros(len(rows), len(syms))
    column = {x: j for j, x in enumerate(syms)}
    for i, row in enumerate(rows):
        for x, c in row.terms.items():
            j = column.get(x)
            if j is not None:
                M[i, j] = c
    return M


def _derivative_law(eq: StateEquations, laws: _Laws, var: Variable) -> sp.Expr:
    eid = laws.deps[var][0]
    el = eq.graph.elements[eid]
    rho = eq.graph.port_sign(eid, var[1])
    given = bond_symbol(eq.graph, laws.input_of(eid))
    return el.param * sp.Derivative(given, t) * rho


def _parameter_values(parameters: list[sp.Symbol], given: dict) -> list[float]:
    names = {p.name: p for p in parameters}
    values = {}
    for key, value in given.items():
        name = key.name if isinstance(key, sp.Symbol) else str(key)
        if name not in names:
            raise ParameterError(
                f"unknown parameter {name!r}; the model's parameters are {', '.join(names)}"
            )
        try:
            values[name] = float(value)
        except (TypeError, ValueError):
            raise ParameterError(f"parameter {name}: {value!r} is not a number") from None
    missing = [n for n in names if n not in values]
    if missing:
        raise ParameterError(f"missing value for parameter(s) {', '.join(missing)}")
    return [values[n] for n in names]


# -- the derivation ------------------------------------------------------------------------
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


def _evaluation_order(deps: dict, torn: dict) -> list[Variable]:
    """Variables in an order where each comes after the variables it uses."""
    order: list[Variable] = []
    state: dict[Variable, int] = {}
    for root in deps:
        if root in state:
            continue
        stack = [(root, False)]
        while stack:
            var, done = stack.pop()
            if done:
                state[var] = 2
                order.append(var)
                continue
            if state.get(var) == 2:
                continue
            if state.get(var) == 1:
                continue
            state[var] = 1
            stack.append((var, True))
            uses = [] if var in torn else deps[var][1]
            for u in uses:
                if state.get(u) == 1:
                    raise _cycle_error(deps, u)
                if state.get(u) is None:
                    stack.append((u, False))
    return order


def _cycle_error(deps: dict, var: Variable) -> DerivationError:
    return DerivationError(
        f"the variables around element {deps[var][0]} determine each other (a causal loop "
        "of the junction structure); check the graph for a ring of junctions with no element"
    )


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
    """
    c = causality or assign_causality(graph)
    if c.causal_loops:
        raise DerivationError(
            "causal loop among junctions " + "; ".join(" -> ".join(x) for x in c.causal_loops)
            + ": the junction structure determines its own variables; reformulate the graph"
        )
    input_syms = _input_symbols(graph, inputs)
    states = [graph.elements[i].energy_symbol for i in c.integral]
    all_states = set(graph.state_symbols())
    linear = _is_linear_graph(graph, set(input_syms), all_states)
    leaf = LinComb.of if linear else (lambda s: s)
    laws = _Laws(graph, c, leaf, nonlinear=not linear)
    laws.input_set = set(input_syms)
    order = _evaluation_order(laws.deps, laws.torn)
    values: dict[Variable, Any] = {}
    for var in order:
        values[var] = laws.compute(var, values.__getitem__) if var not in laws.torn else \
            leaf(laws.torn[var])
    rates = [_storage_rate(graph, laws, values, eid) for eid in c.integral]
    rates, values, input_rates = _solve_auxiliaries(graph, c, laws, values, rates, states,
                                                    input_syms, linear)
    rhs = sp.Matrix([as_expr(r) for r in rates]) if rates else sp.zeros(0, 1)
    params = sorted(
        (rhs.free_symbols | set().union(*[as_expr(v).free_symbols for v in values.values()]))
        - set(states) - set(input_syms) - set(input_rates) - {t},
        key=lambda s: s.name,
    )
    params = sorted(set(params) | set(graph.parameters()) - set(input_syms), key=lambda s: s.name)
    eq = StateEquations(graph, c, states, input_syms, params, rhs, {},
                        {k: as_expr(v) for k, v in values.items()}, linear, input_rates)
    if linear:
        eq._cache["lin_rates"] = rates
    eq.outputs = {name: _output_expr(eq, name, spec) for name, spec in (outputs or {}).items()}
    return eq


def _input_symbols(graph: BondGraph, names: list[str] | None) -> list[sp.Symbol]:
    if names is None:
        declared = getattr(graph, "input_names", None)
        if declared:
            names = list(declared)
        else:
            return graph.inputs()
    found = {s.name: s for e in graph.elements.values() if e.is_source
             for s in e.param.free_symbols}
    unknown = [n for n in names if n not in found]
    if unknown:
        raise ParameterError(f"input {unknown[0]!r} is not a symbol of any source's parameter")
    return [found[n] for n in names]


def _storage_rate(graph: BondGraph, laws: _Laws, values: dict, eid: str) -> Any:
    el = graph.elements[eid]
    bond = el.bonds[0]
    if el.type == "I":  # dp/dt = port effort = e_b
        return values[("e", bond)]
    return values[("f", bond)] * graph.port_sign(eid, bond)  # dq/dt = port flow


def _solve_auxiliaries(graph, c, laws, values, rates, states, inputs, linear):
    """Solve the algebraic-loop unknowns z and the derivative-causality unknowns w."""
    z_syms = {laws.torn[laws.output_of(r)]: r for r in c.arbitrary}
    w_syms = {laws.torn[laws.output_of(s)]: s for s in c.derivative}
    input_rates: list[sp.Symbol] = []
    if not z_syms and not w_syms:
        return rates, values, input_rates
    if linear:
        return _solve_auxiliaries_linear(graph, laws, values, rates, states, inputs,
                                         z_syms, w_syms)
    to_expr = (lambda v: v.as_expr()) if linear else (lambda v: v)
    solution: dict[sp.Symbol, sp.Expr] = {}
    if z_syms:  # algebraic loops: z = R-law(input), solved as a system
        equations = []
        for z, rid in z_syms.items():
            el = graph.elements[rid]
            var = laws.output_of(rid)
            law = laws._resistor(el, var, values[laws.input_of(rid)],
                                 graph.port_sign(rid, var[1]))
            equations.append(sp.Eq(z, to_expr(law)))
        solution.update(_solve(equations, list(z_syms), "algebraic loop through R element(s) "
                               + ", ".join(z_syms.values()), linear))
    if w_syms:  # derivative causality: w = param * d(input)/dt, with d(state)/dt = rates
        state_rates = {s: to_expr(r).xreplace(solution) for s, r in zip(states, rates, strict=True)}
        rate_of_input = {}
        equations = []
        for w, sid in w_syms.items():
            el = graph.elements[sid]
            var = laws.output_of(sid)
            given = to_expr(values[laws.input_of(sid)]).xreplace(solution)
            if given.free_symbols & set(w_syms):
                raise DerivationError(
                    f"{el.type} {sid}: its input depends on another element in derivative "
                    "causality; this chain of dependent storage elements is not supported"
                )
            derivative = sum((sp.diff(given, s) * state_rates[s] for s in states), sp.S.Zero)
            for u in inputs:
                if given.has(u):
                    du = rate_of_input.setdefault(u, rate_symbol(u))
                    derivative += sp.diff(given, u) * du
            equations.append(sp.Eq(w, el.param * derivative * graph.port_sign(sid, var[1])))
        input_rates = list(rate_of_input.values())
        wsol = _solve(equations, list(w_syms), "storage elements in derivative causality "
                      + ", ".join(w_syms.values()), True)
        solution = {k: v.xreplace(wsol) for k, v in solution.items()}
        solution.update(wsol)
    syms = states + inputs + input_rates
    if linear:
        new_rates = [_to_lincomb(to_expr(r).xreplace(solution), syms) for r in rates]
        new_values = {k: _to_lincomb(to_expr(v).xreplace(solution), syms)
                      for k, v in values.items()}
    else:
        new_rates = [to_expr(r).xreplace(solution) for r in rates]
        new_values = {k: to_expr(v).xreplace(solution) for k, v in values.items()}
    return new_rates, new_values, input_rates


def _solve_auxiliaries_linear(graph, laws, values, rates, states, inputs, z_syms, w_syms):
    """The linear case of :func:`_solve_auxiliaries`, kept in LinComb form throughout.

    First the algebraic loops (z in states, inputs and w), then the derivative-causality
    outputs w (their inputs' rates follow from the state rates), then back-substitution.
    """
    solution: dict[sp.Symbol, LinComb] = {}
    if z_syms:
        loop = {}
        for z, rid in z_syms.items():
            var = laws.output_of(rid)
            loop[z] = laws._resistor(graph.elements[rid], var, values[laws.input_of(rid)],
                                     graph.port_sign(rid, var[1]))
        solution = _solve_lincomb(loop, "algebraic loop through R element(s) "
                                  + ", ".join(z_syms.values()))
    input_rates: dict[sp.Symbol, sp.Symbol] = {}
    if w_syms:
        state_rates = dict(zip(states, (r.substitute(solution) for r in rates), strict=True))
        input_set = set(inputs)
        derivative_laws = {}
        for w, sid in w_syms.items():
            el = graph.elements[sid]
            var = laws.output_of(sid)
            given = values[laws.input_of(sid)].substitute(solution)
            if given.symbols() & set(w_syms):
                raise DerivationError(
                    f"{el.type} {sid}: its input depends on another element in derivative "
                    "causality; this chain of dependent storage elements is not supported"
                )
            rate = LinComb()
            for sym, coeff in given.terms.items():
                if sym in state_rates:
                    rate = rate + state_rates[sym] * coeff
                elif sym in input_set:
                    du = input_rates.setdefault(sym, rate_symbol(sym))
                    rate = rate + LinComb.of(du) * coeff
            derivative_laws[w] = rate * (el.param * graph.port_sign(sid, var[1]))
        wsol = _solve_lincomb(derivative_laws, "storage elements in derivative causality "
                              + ", ".join(w_syms.values()))
        solution = {k: v.substitute(wsol) for k, v in solution.items()}
        solution.update(wsol)
    keys = list(values)
    substituted = _substituted(rates + [values[k] for k in keys], solution)
    new_rates = [r.map_coefficients(sp.factor) for r in substituted[:len(rates)]]
    new_values = dict(zip(keys, substituted[len(rates):], strict=True))
    return new_rates, new_values, list(input_rates.values())


def _substituted(combinations: list[LinComb], solution: dict) -> list[LinComb]:
    """The combinations with the solved unknowns replaced, coefficients in lowest terms.

    Combinations without an unknown are returned as they are; the others' coefficients
    are brought to lowest terms together, in one field of rational functions.
    """
    unknowns = set(solution)
    out = list(combinations)
    touched = [i for i, lc in enumerate(out) if not unknowns.isdisjoint(lc.terms)]
    raw = [out[i].substitute(solution) for i in touched]
    coefficients = _lowest_terms([c for lc in raw for c in lc.terms.values()])
    position = 0
    for i, lc in zip(touched, raw, strict=True):
        terms = dict(zip(lc.terms, coefficients[position:position + len(lc.terms)],
                         strict=True))
        position += len(lc.terms)
        out[i] = LinComb({x: c for x, c in terms.items() if c != 0})
    return out


def _lowest_terms(exprs: list[sp.Expr]) -> list[sp.Expr]:
    """Each expression as one fraction in lowest terms (like ``cancel``, but in one batch)."""
    if not exprs:
        return []
    try:
        domain, elements = construct_domain(exprs, field=True)
    except (sp.PolynomialError, sp.CoercionFailed, NotImplementedError):
        return [sp.cancel(e) for e in exprs]
    if domain.is_EX or domain.is_EXRAW:
        return [sp.cancel(e) for e in exprs]
    return [domain.to_sympy(x) for x in elements]


def _solve_lincomb(equations: dict[sp.Symbol, LinComb], what: str) -> dict[sp.Symbol, LinComb]:
    """Solve ``u_i = equations[u_i]`` (linear in the unknowns ``u``) for the unknowns."""
    unknowns = list(equations)
    known = sorted(set().union(*(lc.symbols() for lc in equations.values())) - set(unknowns),
                   key=lambda s: s.name)
    n = len(unknowns)
    M = sp.eye(n) - sp.Matrix(n, n, lambda i, j: equations[unknowns[i]].coefficient(unknowns[j]))
    rhs = sp.Matrix(n, len(known), lambda i, k: equations[unknowns[i]].coefficient(known[k]))
    # Exact arithmetic in a field of rational functions of the parameters: canonical, and
    # much faster than SymPy expressions with a cancel() after every step.
    both = DomainMatrix.from_Matrix(M.row_join(rhs)).to_field()
    Md, rd = both[:, :n], both[:, n:]
    if Md.det() == Md.domain.zero:
        raise DerivationError(f"{what}: the loop equations are singular")
    if not known:
        return {u: LinComb() for u in unknowns}
    X = Md.lu_solve(rd).to_Matrix()
    return {u: LinComb({s: X[i, k] for k, s in enumerate(known) if X[i, k] != 0})
            for i, u in enumerate(unknowns)}


def _to_lincomb(expr: sp.Expr, syms: list[sp.Symbol]) -> LinComb:
    expr = sp.expand(expr)
    terms = {}
    for s in syms:
        coeff = sp.factor(sp.cancel(expr.coeff(s)))
        if coeff != 0:
            terms[s] = coeff
    return LinComb(terms)


def _solve(equations, unknowns, what, linear):
    try:
        if linear:
            M, rhs = sp.linear_eq_to_matrix([e.lhs - e.rhs for e in equations], unknowns)
            if M.det() == 0:
                raise DerivationError(f"{what}: the loop equations are singular")
            sol = M.LUsolve(rhs)
            return {u: sp.cancel(v) for u, v in zip(unknowns, sol, strict=True)}
        degree = _polynomial_degree(equations, unknowns)
        if degree is not None and degree > 1:  # several roots: no need to find them all
            raise DerivationError(f"{what}: the loop equations are polynomial of degree {degree} "
                                  f"in the loop unknowns, with several solutions; {_BREAK_LOOP}")
        sols = sp.solve(equations, unknowns, dict=True)
    except (NotImplementedError, ValueError) as exc:
        raise DerivationError(f"{what}: cannot solve the loop equations ({exc}); "
                              f"{_BREAK_LOOP}") from None
    if len(sols) != 1:
        raise DerivationError(
            f"{what}: the nonlinear loop equations have {len(sols)} solutions; {_BREAK_LOOP}"
        )
    return sols[0]


_BREAK_LOOP = ("add a small storage element (a little mass or compliance) to break the "
               "algebraic loop")


def _polynomial_degree(equations, unknowns) -> int | None:
    """Total degree in the unknowns when every equation is a polynomial in them."""
    degree = 0
    for e in equations:
        try:
            degree = max(degree, sp.Poly(e.lhs - e.rhs, *unknowns).total_degree())
        except sp.PolynomialError:
            return None
    return degree


def _output_expr(eq: StateEquations, name: str, spec: Any) -> sp.Expr:
    g = eq.graph
    if isinstance(spec, (str, sp.Expr)) and not isinstance(spec, tuple):
        return _output_from_expression(eq, name, spec)
    try:
        kind, target = spec
    except (TypeError, ValueError):
        raise ParameterError(f"output {name}: give (kind, id) or an expression, not {spec!r}") \
            from None
    if target in g.bonds:
        bond, rho = target, 1
    elif target in g.elements:
        el = g.elements[target]
        if kind in ("state", "rate"):
            if el.energy_symbol not in eq.states:
                raise ParameterError(f"output {name}: {target} has no state in integral causality")
            i = eq.states.index(el.energy_symbol)
            return el.energy_symbol if kind == "state" else eq.rhs[i]
        if el.is_junction:
            bond = el.bonds[0]
            rho = 1
        elif el.is_one_port:
            bond, rho = el.bonds[0], g.port_sign(target, el.bonds[0])
        else:
            raise ParameterError(f"output {name}: name a bond of two-port {target}")
    else:
        raise ParameterError(f"output {name}: no bond or element {target!r}")
    e, f = eq.values[("e", bond)], eq.values[("f", bond)]
    if kind == "effort":
        return e
    if kind == "flow":
        return f * rho
    if kind == "power":
        return sp.expand(e * f * rho)
    raise ParameterError(f"output {name}: kind must be effort, flow, power, state or rate, "
                         f"not {kind!r}")


def _output_from_expression(eq: StateEquations, name: str, text: Any) -> sp.Expr:
    from ..core.elements import parse_expr

    expr = parse_expr(text, f"output {name}")
    subs = {bond_symbol(eq.graph, var): v for var, v in eq.values.items()}
    subs.update({symbol(rate_symbol(s).name): r for s, r in zip(eq.states, eq.rhs, strict=True)})
    subs = {symbol(k.name): v for k, v in subs.items()}
    known = set(subs) | set(eq.states) | set(eq.inputs) | set(eq.parameters)
    unknown = expr.free_symbols - known
    if unknown:
        raise ParameterError(f"output {name}: unknown symbol(s) "
                             f"{', '.join(sorted(s.name for s in unknown))}")
    return expr.xreplace(subs)


def energy_balance(eq: StateEquations) -> EnergyBalance:
    """dH/dt along the derived equations against the powers of sources and R elements."""
    g = eq.graph
    H = sp.S.Zero
    for el in g.elements.values():
        if not el.is_storage:
            continue
        if el.energy_symbol in eq.states:
            x = el.energy_symbol
            if el.law is None:
                H += x**2 / (2 * el.param)
            else:
                s = sp.Dummy("s")
                H += sp.integrate(el.law.xreplace({x: s}), (s, 0, x))
        else:  # derivative causality: energy of the co-energy variable it is given
            bond = el.bonds[0]
            if el.law is not None:
                raise DerivationError(f"{el.type} {el.id}: a nonlinear law in derivative "
                                      "causality is not supported")
            given = eq.values[("f", bond)] if el.type == "I" else eq.values[("e", bond)]
            H += el.param * given**2 / 2
    dHdt = sum((sp.diff(H, s) * r for s, r in zip(eq.states, eq.rhs, strict=True)), sp.S.Zero)
    for u in eq.inputs:
        if H.has(u):
            dHdt += sp.diff(H, u) * rate_symbol(u)
    sources, dissipated = {}, {}
    for el in g.elements.values():
        if el.is_source or el.type == "R":
            bond = el.bonds[0]
            power = eq.values[("e", bond)] * eq.values[("f", bond)] * g.port_sign(el.id, bond)
            (sources if el.is_source else dissipated)[el.id] = power
    residual = dHdt - sum(sources.values(), sp.S.Zero) + sum(dissipated.values(), sp.S.Zero)
    residual = _lowest_terms([residual])[0]  # exact for rational expressions, and fast
    if residual != 0:  # trigonometric or other identities: let simplify try
        residual = sp.simplify(residual)
    return EnergyBalance(H, dHdt, sources, dissipated, residual)
