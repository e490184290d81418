"""The derived state equations of one graph version, and what is read from them.

A :class:`StateEquations` is a snapshot: its matrices (``A, B, C, D``), its numeric
function of the parameters and its energy balance are computed once and kept on it.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> eq = mass_spring_damper().state_equations()
>>> eq.A
Matrix([
[-c/m, -k],
[ 1/m,  0]])
>>> eq.A is eq.A
True
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import sympy as sp
from sympy.solvers.solveset import NonlinearError

from ..core import GraphError, NonlinearModelError, ParameterError, parse_expr
from ..core.pipeline import stage
from ..core.values import parameter_values
from . import readings
from .derived import DerivedEquations
from .energy import EnergyBalance, energy_balance
from .lincomb import LinComb
from .symbols import dot_latex


@dataclass
class StateEquations(DerivedEquations):
    """The derived equations (see :class:`DerivedEquations`) and what is read from them."""

    _cache: dict = field(default_factory=dict, repr=False, compare=False)

    def _remember(self, key: str, compute: Any) -> Any:
        if key not in self._cache:
            self._cache[key] = compute()
        return self._cache[key]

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
        """``d(rhs)/d(states)`` of a linear graph."""
        return self._matrix("A", self.rhs, self.states)

    @property
    def B(self) -> sp.Matrix:
        """``d(rhs)/d(inputs)`` of a linear graph."""
        return self._matrix("B", self.rhs, self.inputs)

    @property
    def B_rate(self) -> sp.Matrix:
        """Coefficients of the input rates du/dt (non-zero only with derivative sources)."""
        return self._matrix("B_rate", self.rhs, self.input_rates)

    @property
    def output_names(self) -> list[str]:
        return list(self.outputs)

    @property
    def C(self) -> sp.Matrix:
        """``d(outputs)/d(states)`` of a linear graph."""
        return self._matrix("C", self._output_matrix(), self.states)

    @property
    def D(self) -> sp.Matrix:
        """``d(outputs)/d(inputs)`` of a linear graph."""
        return self._matrix("D", self._output_matrix(), self.inputs)

    def _output_matrix(self) -> sp.Matrix:
        return sp.Matrix(list(self.outputs.values())) if self.outputs else sp.zeros(0, 1)

    def _matrix(self, key: str, exprs: sp.Matrix, syms: list[sp.Symbol]) -> sp.Matrix:
        self._require_linear(key)
        if self.linear_rates is not None and key in ("A", "B", "B_rate"):
            return self._remember(key, lambda: _coefficient_matrix(self.linear_rates, syms))
        return self._remember(key, lambda: self._coefficients(key, exprs, syms))

    def _coefficients(self, key: str, exprs: sp.Matrix, syms: list[sp.Symbol]) -> sp.Matrix:
        if exprs.rows == 0 or not syms:
            return sp.zeros(exprs.rows, len(syms))
        names = self.output_names if key in ("C", "D") else [s.name for s in self.states]
        rows = []
        for name, expr in zip(names, exprs, strict=True):
            try:
                rows.append(sp.linear_eq_to_matrix([expr], syms)[0])
            except NonlinearError:
                raise NonlinearModelError(
                    f"{key}: {'output' if key in ('C', 'D') else 'the rate of'} {name} is "
                    "not linear in the states and inputs (a power, say); leave it out of "
                    "the linear model's outputs"
                ) from None
        return sp.Matrix.vstack(*rows)

    # -- numbers -----------------------------------------------------------------------
    def linear(self, params: dict | None = None, **more: float):
        """A numeric :class:`~bondgraph_teach.analysis.LinearModel` for parameter values.

        Time is in seconds, so the eigenvalues of its ``A`` are in rad/s; its
        ``natural_frequencies()`` and ``frequency_response(freqs_hz)`` speak Hz.

        >>> from bondgraph_teach.teaching.examples import mass_spring_damper
        >>> model = mass_spring_damper().state_equations().linear(m=1, k=4, c=0)
        >>> [round(float(abs(lam)), 6) for lam in np.linalg.eigvals(model.A)]  # rad/s
        [2.0, 2.0]
        """
        values = parameter_values(self.parameters, {**(params or {}), **more}, "linear")
        fn = self._remember("numeric", lambda: sp.lambdify(
            self.parameters, [self.A, self.B, self.C, self.D], modules="numpy"))
        with np.errstate(all="ignore"):  # a value whose square underflows: LinearModel refuses
            matrices = fn(*(np.float64(v) for v in values))
        A, B, C, D = (np.atleast_2d(np.asarray(m, dtype=float)) for m in matrices)
        n, m, p = len(self.states), len(self.inputs), len(self.outputs)
        return stage("linear_model")(
            A.reshape(n, n), B.reshape(n, m), C.reshape(p, n) if p else None,
            D.reshape(p, m) if p else None,
            states=[s.name for s in self.states], inputs=[u.name for u in self.inputs],
            outputs=list(self.outputs) if p else [s.name for s in self.states],
            name=self.graph.title,
        )

    def linearize(self, x0: dict | None = None, u0: dict | None = None, *,
                  outputs: bool = False) -> tuple[sp.Matrix, ...]:
        """Jacobians ``(A, B)`` of ``rhs`` at an operating point; ``(A, B, C, D)`` with outputs.

        ``x0`` and ``u0`` map state and input names (or symbols) to values: numbers, SymPy
        expressions or expression strings (read by :func:`bondgraph_teach.core.parse_expr`).
        States and inputs not given are taken as zero. For a linear graph the result is
        ``(A, B)`` (``(A, B, C, D)``) itself.

        >>> from bondgraph_teach.teaching.examples import mass_spring_damper
        >>> eq = mass_spring_damper().state_equations()
        >>> eq.linearize({"q_spring": "1/k"})[0] == eq.A
        True
        """
        point = self._operating_point(x0, u0)
        jacobians = [self.rhs]
        if outputs:
            jacobians.append(self._output_matrix())
        out = []
        for f in jacobians:
            out.append(sp.simplify(f.jacobian(self.states).xreplace(point))
                       if self.states else sp.zeros(f.rows, 0))
            out.append(sp.simplify(f.jacobian(self.inputs).xreplace(point))
                       if self.inputs else sp.zeros(f.rows, 0))
        return tuple(out)

    def _operating_point(self, x0: dict | None, u0: dict | None) -> dict[sp.Symbol, sp.Expr]:
        point: dict[sp.Symbol, sp.Expr] = {s: sp.S.Zero for s in
                                           self.states + self.inputs + self.input_rates}
        by_name = {s.name: s for s in point}
        for given in (x0 or {}, u0 or {}):
            for key, value in given.items():
                name = key.name if isinstance(key, sp.Symbol) else key
                if not isinstance(name, str) or name not in by_name:
                    raise ParameterError(f"linearize: {key!r} is neither a state nor an input "
                                         f"(they are {', '.join(by_name)})")
                try:
                    point[by_name[name]] = parse_expr(value, f"linearize: the value of {name}")
                except GraphError as exc:
                    raise ParameterError(str(exc)) from None
        return point

    # -- readings of the derivation ---------------------------------------------------
    def element_equations(self) -> list[tuple[str, sp.Eq]]:
        """Reading 1, *what each element gives the system*: one local law per variable."""
        return readings.element_equations(self)

    def derivation(self) -> list[readings.DerivationStep]:
        """Reading 2, *what the system gives each storage element*, substitution by substitution."""
        return readings.derivation(self)

    def derivation_latex(self) -> str:
        """The derivation as LaTeX ``aligned`` blocks, one per storage element."""
        return readings.derivation_latex(self)

    def energy_balance(self) -> EnergyBalance:
        """Stored energy and the powers of sources and dissipators; checks dH/dt."""
        return self._remember("energy", lambda: energy_balance(self))

    def latex(self) -> str:
        """d(states)/dt = rhs as a LaTeX ``aligned`` block."""
        rows = [dot_latex(s) + " &= " + sp.latex(r)
                for s, r in zip(self.states, self.rhs, strict=True)]
        return "\\begin{aligned}\n" + " \\\\\n".join(rows) + "\n\\end{aligned}"

    def _repr_latex_(self) -> str:
        return "$$" + self.latex() + "$$"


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


