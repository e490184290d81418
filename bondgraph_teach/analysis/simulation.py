"""Nonlinear and time-varying simulation of state equations with ``scipy.integrate.solve_ivp``.

:func:`simulate` takes the symbolic equations the package derives (any object with
``states``, ``inputs``, ``parameters``, ``rhs`` and ``outputs``), numbers for the parameters
and functions of time for the inputs, and integrates ``d(states)/dt = rhs``. The right-hand
side and its Jacobian are turned into NumPy functions once (:func:`compile_equations`); keep
the compiled object to re-run with other numbers (sliders) without paying for that again.

The default method, LSODA, switches between a non-stiff and a stiff (BDF) integrator by
itself, so a stiff tyre next to a soft suspension is no trouble.

>>> import sympy as sp
>>> from types import SimpleNamespace
>>> x, a = sp.symbols("x a", real=True)
>>> decay = SimpleNamespace(states=[x], inputs=[], parameters=[a], rhs=sp.Matrix([-a * x]),
...                         outputs={"twice": 2 * x})
>>> res = simulate(decay, {"a": 1.0}, (0.0, 1.0), x0={"x": 1.0}, t_eval=[0.0, 1.0])
>>> print(f"{res['x'][-1]:.6f} {res['twice'][-1]:.6f}")   # exp(-1), 2 exp(-1)
0.367879 0.735759
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import sympy as sp
from scipy.integrate import solve_ivp

from ..core import parse_expr
from ..core.errors import DerivationError, ParameterError
from ..core.values import as_finite_array, as_number, name_of, parameter_values
from .arguments import initial_state
from .response import TimeResponse

__all__ = ["CompiledEquations", "SimulationError", "compile_equations", "simulate"]

METHODS = ("RK45", "RK23", "DOP853", "Radau", "BDF", "LSODA")
IMPLICIT = ("Radau", "BDF", "LSODA")  # methods that use the Jacobian


class SimulationError(DerivationError):
    """The integrator failed (or the state became non-finite); ``t_reached`` says where.

    A subclass of :class:`DerivationError`, so ``except DerivationError`` catches it too.
    """

    def __init__(self, message: str, t_reached: float | None = None):
        super().__init__(message)
        self.t_reached = t_reached


# --------------------------------------------------------------------------------------------
# Compilation: SymPy -> NumPy functions, once per set of equations
# --------------------------------------------------------------------------------------------


@dataclass(repr=False)
class CompiledEquations:
    """NumPy functions ``rhs(t, x, u, p)``, ``jacobian(t, x, u, p)`` and ``outputs(...)``.

    ``u`` holds the inputs followed by the input rates (``dv_r``) the equations use;
    ``p`` the parameters in ``parameter_names`` order. The ``scalar_*`` functions are the
    same expressions printed as plain ``math`` code, for one sample of Python floats: a
    few times faster per call than NumPy on scalars, but ``math`` raises where NumPy
    returns inf or NaN, so a caller falls back on the NumPy function then (``simulate``
    does).
    """

    states: tuple[str, ...]
    inputs: tuple[str, ...]
    input_rates: tuple[str, ...]
    parameter_names: tuple[str, ...]
    output_names: tuple[str, ...]
    rhs: Callable
    jacobian: Callable
    outputs: Callable | None
    scalar_rhs: Callable | None = None
    scalar_jacobian: Callable | None = None
    scalar_outputs: Callable | None = None

    def sample(self, which: str, t: float, x: Sequence[float], u: Sequence[float],
               p: Sequence[float]) -> list[float]:
        """One sample of ``which`` ("rhs" or "outputs") as floats: the ``math`` code, or
        the NumPy function where ``math`` raises (an overflow, a domain error).

        >>> x, k = sp.symbols("x k", real=True)
        >>> from types import SimpleNamespace
        >>> c = compile_equations(SimpleNamespace(states=[x], inputs=[], parameters=[k],
        ...                                       rhs=sp.Matrix([-k * x**3]), outputs={}))
        >>> c.sample("rhs", 0.0, [2.0], [], [0.5]), c.sample("rhs", 0.0, [1e200], [], [1.0])
        ([-4.0], [-inf])
        """
        fast = getattr(self, f"scalar_{which}")
        if fast is not None:
            try:
                return fast(t, x, u, p)
            except (ArithmeticError, ValueError):
                pass
        with np.errstate(all="ignore"):
            return [float(v) for v in getattr(self, which)(t, np.asarray(x, float), u, p)]

    def __repr__(self) -> str:
        return (
            f"CompiledEquations(states {list(self.states)}, inputs {list(self.inputs)}, "
            f"parameters {list(self.parameter_names)})"
        )


def compile_equations(eq: Any) -> CompiledEquations:
    """Lambdify the right-hand side, its Jacobian in the states and the outputs of ``eq``.

    >>> x, k = sp.symbols("x k", real=True)
    >>> from types import SimpleNamespace
    >>> c = compile_equations(SimpleNamespace(states=[x], inputs=[], parameters=[k],
    ...                                       rhs=sp.Matrix([-k * x**3]), outputs={}))
    >>> c.rhs(0.0, [2.0], [], [0.5]), c.jacobian(0.0, [2.0], [], [0.5])
    ([-4.0], [[-6.0]])
    """
    if isinstance(eq, CompiledEquations):
        return eq
    states, inputs = list(eq.states), list(eq.inputs)
    rhs = sp.Matrix(eq.rhs)
    if rhs.shape != (len(states), 1):
        raise DerivationError(
            f"rhs must be a {len(states)} x 1 matrix (one rate per state), got {rhs.shape}"
        )
    outputs = dict(getattr(eq, "outputs", None) or {})
    declared_rates = list(getattr(eq, "input_rates", None) or [])
    known = {s.name: s for s in (*states, *inputs, *declared_rates, *eq.parameters)}
    exprs = [*rhs, *(_output_expression(str(n), e, known) for n, e in outputs.items())]
    time, exprs = _unify_time(exprs, states, inputs, eq.parameters)
    rhs = sp.Matrix(exprs[: len(states)])
    free = set().union(*(e.free_symbols for e in exprs)) if exprs else set()
    rates = [r for r in declared_rates if r in free]
    parameters = _parameter_symbols(eq.parameters, free, [*states, *inputs, *rates, time])
    args = (time, states, [*inputs, *rates], parameters)
    out_fn = scalar_out = None
    if outputs:
        out_fn = sp.lambdify(args, exprs[len(states):], modules="numpy", cse=True)
        scalar_out = _scalar_function(args, exprs[len(states):])
    jacobian = rhs.jacobian(states).tolist()
    return CompiledEquations(
        states=tuple(s.name for s in states),
        inputs=tuple(u.name for u in inputs),
        input_rates=tuple(r.name for r in rates),
        parameter_names=tuple(p.name for p in parameters),
        output_names=tuple(str(name) for name in outputs),
        rhs=sp.lambdify(args, list(rhs), modules="numpy", cse=True),
        jacobian=sp.lambdify(args, jacobian, modules="numpy", cse=True),
        outputs=out_fn,
        scalar_rhs=_scalar_function(args, list(rhs)),
        scalar_jacobian=_scalar_function(args, jacobian),
        scalar_outputs=scalar_out,
    )


def _scalar_function(args: tuple, exprs: list) -> Callable | None:
    """``exprs`` as plain ``math`` code (None if SymPy cannot print them so)."""
    try:
        return sp.lambdify(args, exprs, modules="math", cse=True)
    except (NameError, TypeError, ValueError, NotImplementedError):
        return None


def _output_expression(name: str, value: Any, known: dict[str, sp.Symbol]) -> sp.Expr:
    """An output as a SymPy expression: strings through the package's one reader, with
    their names bound to the equations' own symbols; numbers as constants."""
    if isinstance(value, str):
        read = parse_expr(value, f"simulate: output {name}")
        return read.xreplace({s: known[s.name] for s in read.free_symbols
                              if s.name in known and s != known[s.name]})
    if isinstance(value, sp.Expr):
        return value
    if isinstance(value, numbers.Real):
        return sp.Float(as_number(value, name, label=f"output {name}", where="simulate"))
    raise ParameterError(
        f"simulate: output {name} must be a SymPy expression or an expression string, "
        f"got {type(value).__name__}"
    )


def _unify_time(exprs: list, states, inputs, parameters) -> tuple[sp.Symbol, list]:
    """The time symbol; any other free symbol named ``t`` is replaced by it."""
    time = sp.Symbol("t", real=True)
    taken = {s.name for s in (*states, *inputs, *parameters)}
    if "t" in taken:
        return sp.Dummy("t"), exprs  # 't' names a state, input or parameter here
    others = {s: time for e in exprs for s in e.free_symbols if s.name == "t" and s != time}
    return time, [e.xreplace(others) if others else e for e in exprs]


def _parameter_symbols(declared: Sequence[sp.Symbol], free: set, known: list) -> list:
    """The declared parameters, then any other free symbol of the equations (sorted)."""
    params = list(dict.fromkeys(declared))
    extra = sorted(free - set(params) - set(known), key=lambda s: s.name)
    return params + extra


# --------------------------------------------------------------------------------------------
# Numbers: parameters, inputs, initial state
# --------------------------------------------------------------------------------------------


def _parameter_values(model: CompiledEquations, params: dict | None) -> list[float]:
    hints = {n: "an input, give it in inputs=" for n in (*model.inputs, *model.input_rates)}
    hints.update({n: "a state, give its initial value in x0=" for n in model.states})
    return parameter_values(model.parameter_names, params, "simulate", hints=hints)


def _input_functions(model: CompiledEquations, inputs: dict | None) -> list[Callable]:
    """One scalar function of time per input, then one per input rate the equations use."""
    given = {name_of(key): value for key, value in (inputs or {}).items()}
    known = (*model.inputs, *model.input_rates)
    unknown = [name for name in given if name not in known]
    missing = [name for name in model.inputs if name not in given]
    if missing or unknown:
        parts = [f"missing input(s) {', '.join(missing)}"] if missing else []
        if unknown:
            parts.append(f"unknown input(s) {', '.join(unknown)}")
        raise ParameterError("; ".join(parts) + f" (inputs: {', '.join(model.inputs) or 'none'})")
    functions = [_as_function(given[name], name) for name in model.inputs]
    for rate in model.input_rates:
        source = rate[1:]  # 'dv_r' is the rate of 'v_r'
        if rate in given:
            functions.append(_as_function(given[rate], rate))
        else:
            functions.append(_derivative_of(given[source], source))
    return functions


class _Constant:
    """A constant input as a function of time (``simulate`` reads ``value`` once)."""

    def __init__(self, value: float) -> None:
        self.value = value

    def __call__(self, t: float) -> float:
        return self.value


def _as_function(value: Any, name: str) -> Callable[[float], float]:
    if callable(value):
        return value
    return _Constant(as_number(value, name, label=f"input {name}", where="simulate"))


def _derivative_of(value: Any, name: str) -> Callable[[float], float]:
    """d(input)/dt: zero for a constant, else a central difference of the callable."""
    if not callable(value):
        return _Constant(0.0)

    def rate(t: float) -> float:
        h = 1e-6 * max(1.0, abs(t))
        return (float(value(t + h)) - float(value(t - h))) / (2 * h)

    return rate


def _check_span(t_span: Any, t_eval: Any) -> tuple[tuple[float, float], np.ndarray | None]:
    try:
        start, stop = t_span
    except (TypeError, ValueError):
        raise ParameterError(f"t_span must be (t0, t1), got {t_span!r}") from None
    t0, t1 = (as_number(v, "t_span", where="simulate") for v in (start, stop))
    if not t1 > t0:
        raise ParameterError(f"t_span must have t1 > t0, got ({t0}, {t1})")
    if t_eval is None:
        return (t0, t1), None
    grid = as_finite_array(t_eval, "t_eval", where="simulate").ravel()
    if grid.size and (grid.min() < t0 or grid.max() > t1 or np.any(np.diff(grid) <= 0)):
        raise ParameterError(f"t_eval must be increasing and inside t_span ({t0}, {t1})")
    return (t0, t1), grid


# --------------------------------------------------------------------------------------------
# The simulation
# --------------------------------------------------------------------------------------------


def simulate(
    eq: Any,
    params: dict,
    t_span: tuple[float, float],
    inputs: dict | None = None,
    x0: Any = None,
    t_eval: Any = None,
    method: str = "LSODA",
    rtol: float = 1e-8,
    atol: float = 1e-10,
    max_step: float | None = None,
) -> TimeResponse:
    """Integrate ``d(states)/dt = eq.rhs`` from ``t_span[0]`` to ``t_span[1]``.

    * ``params``: a number for every parameter (names or symbols);
    * ``inputs``: a function of time (scalar in, scalar out) or a constant per input; an
      input rate the equations need (``dv_r``, from derivative causality) may be given too,
      otherwise it is the central difference of the input's function;
    * ``x0``: dict by state name (missing states start at 0) or an array; default zeros;
    * ``t_eval``: where to report (default: the solver's own steps); ``max_step`` keeps the
      solver from stepping over short input events (a bump shorter than a step).

    Raises :class:`~bondgraph_teach.core.errors.ParameterError` for missing/unknown names and
    :class:`SimulationError` if the integration fails, with the solver's message and the
    time reached.

    >>> import sympy as sp
    >>> from types import SimpleNamespace
    >>> p, q, m, k, F = sp.symbols("p q m k F", real=True)
    >>> osc = SimpleNamespace(states=[p, q], inputs=[F], parameters=[k, m],
    ...                       rhs=sp.Matrix([F - k * q, p / m]), outputs={"v": p / m})
    >>> res = simulate(osc, {"m": 1.0, "k": 1.0}, (0, np.pi), inputs={"F": 0.0},
    ...                x0={"q": 1.0}, t_eval=[np.pi])
    >>> print(f"{res['q'][0]:.6f} {abs(res['v'][0]):.6f}")   # cos(pi), -sin(pi)
    -1.000000 0.000000
    """
    model = compile_equations(eq)
    if method not in METHODS:
        raise ParameterError(f"unknown method {method!r}; choose one of {', '.join(METHODS)}")
    p = _parameter_values(model, params)
    functions = _input_functions(model, inputs)
    x_start = initial_state(model.states, x0)
    (t0, t1), grid = _check_span(t_span, t_eval)
    reached = [t0]

    # constant inputs (the usual case) are read once, not called at every evaluation
    fixed = ([float(f.value) for f in functions]
             if all(isinstance(f, _Constant) for f in functions) else None)

    def input_values(t: float) -> list[float]:
        return fixed if fixed is not None else [float(f(t)) for f in functions]

    fast = _ScalarPath(model, t0, x_start, input_values(t0), p)

    def fun(t: float, x: np.ndarray) -> np.ndarray:
        reached[0] = t
        rates = fast.rhs(t, x, input_values(t))  # finite, or None
        if rates is not None:
            return rates
        with np.errstate(all="ignore"):
            rates = np.asarray(model.rhs(t, x, input_values(t), p), dtype=float)
        if not np.all(np.isfinite(rates)):
            # Without this LSODA carries on with inf/NaN and never stops.
            raise _NonFinite(t, x, rates)
        return rates

    def jac(t: float, x: np.ndarray) -> np.ndarray:
        matrix = fast.jacobian(t, x, input_values(t))
        if matrix is None:
            matrix = np.asarray(model.jacobian(t, x, input_values(t), p), dtype=float)
        return matrix

    try:
        _check_start(model, fun, t0, x_start)
    except _NonFinite as bad:
        raise SimulationError(
            f"the rates of {bad.names(model)} are not finite at t = {t0:.6g} s "
            "(check the initial state and the parameter values)", t0,
        ) from None
    options = {"rtol": rtol, "atol": atol, "max_step": np.inf if max_step is None else max_step}
    if method in IMPLICIT:
        options["jac"] = jac
    try:
        sol = solve_ivp(fun, (t0, t1), x_start, method=method, t_eval=grid, **options)
    except _NonFinite as bad:
        raise SimulationError(
            f"the solution diverges: the rates of {bad.names(model)} became non-finite at "
            f"t = {bad.t:.6g} s (largest |state| {np.abs(bad.x).max():.3g})", bad.t,
        ) from None
    except (ArithmeticError, ValueError, TypeError) as exc:
        raise SimulationError(
            f"evaluating the equations failed at t = {reached[0]:.6g} s: {exc}", reached[0]
        ) from exc
    if not sol.success:
        last = float(sol.t[-1]) if sol.t.size else reached[0]
        raise SimulationError(
            f"solve_ivp ({method}) stopped at t = {max(last, reached[0]):.6g} s of "
            f"[{t0:.6g}, {t1:.6g}]: {sol.message}",
            max(last, reached[0]),
        )
    X = sol.y.T
    _check_finite(model, sol.t, X)
    U = np.array([input_values(t) for t in sol.t]).reshape(sol.t.size, len(functions))
    Y = _outputs(model, sol.t, X, U, p)
    return TimeResponse(
        t=sol.t, x=X, y=Y, u=U[:, : len(model.inputs)],
        states=model.states, outputs=model.output_names, inputs=model.inputs,
        success=bool(sol.success), message=str(sol.message), nfev=int(sol.nfev),
        njev=int(getattr(sol, "njev", 0) or 0), method=method,
    )


class _ScalarPath:
    """The ``math`` versions of the right-hand side and Jacobian for one simulation, used
    only if they agree with the NumPy ones at the start (to 1e-12 relative); a sample where
    they raise (a domain error, an overflow) or give a non-finite rate answers None, and
    the caller evaluates the NumPy function there instead."""

    def __init__(self, model: CompiledEquations, t0: float, x0: np.ndarray, u0: list,
                 p: list) -> None:
        self.p = p
        self._rhs = self._agreeing(model.scalar_rhs, model.rhs, t0, x0, u0)
        self._jac = self._agreeing(model.scalar_jacobian, model.jacobian, t0, x0, u0)

    def _agreeing(self, scalar: Callable | None, vectorised: Callable, t0: float,
                  x0: np.ndarray, u0: list) -> Callable | None:
        if scalar is None:
            return None
        try:
            fast = np.asarray(scalar(t0, x0.tolist(), u0, self.p), dtype=float)
            with np.errstate(all="ignore"):
                slow = np.asarray(vectorised(t0, x0, u0, self.p), dtype=float)
        except Exception:  # noqa: BLE001 - any failure: the NumPy path decides
            return None
        same = fast.shape == slow.shape and np.allclose(fast, slow, rtol=1e-12, atol=0.0)
        return scalar if same else None

    def rhs(self, t: float, x: np.ndarray, u: list) -> np.ndarray | None:
        if self._rhs is None:
            return None
        try:
            rates = self._rhs(t, x.tolist(), u, self.p)
        except (ArithmeticError, ValueError):
            return None
        if not all(map(math.isfinite, rates)):
            return None
        return np.array(rates, dtype=float)

    def jacobian(self, t: float, x: np.ndarray, u: list) -> np.ndarray | None:
        if self._jac is None:
            return None
        try:
            return np.array(self._jac(t, x.tolist(), u, self.p), dtype=float)
        except (ArithmeticError, ValueError):
            return None


class _NonFinite(Exception):
    """Raised inside the right-hand side to stop the integrator at an inf or NaN rate."""

    def __init__(self, t: float, x: np.ndarray, rates: np.ndarray):
        super().__init__(t)
        self.t, self.x, self.rates = float(t), np.array(x), rates

    def names(self, model: CompiledEquations) -> str:
        bad = [s for s, r in zip(model.states, self.rates, strict=True) if not np.isfinite(r)]
        return ", ".join(bad)


def _check_start(model: CompiledEquations, fun: Callable, t0: float, x: np.ndarray) -> None:
    """Evaluate the rates once at the start, so that a bad law fails with a clear message."""
    try:
        fun(t0, x)
    except _NonFinite:
        raise
    except Exception as exc:
        raise SimulationError(f"evaluating the equations at t = {t0:.6g} s failed: {exc}",
                              t0) from exc


def _check_finite(model: CompiledEquations, t: np.ndarray, X: np.ndarray) -> None:
    bad_rows = np.flatnonzero(~np.all(np.isfinite(X), axis=1))
    if bad_rows.size:
        k = bad_rows[0]
        names = [s for s, v in zip(model.states, X[k], strict=True) if not np.isfinite(v)]
        raise SimulationError(
            f"state(s) {', '.join(names)} became non-finite at t = {t[k]:.6g} s", float(t[k])
        )


def _outputs(model: CompiledEquations, t, X, U, p) -> np.ndarray:
    """The outputs at every sample: one vectorised call, or sample by sample if that fails."""
    K, count = t.size, len(model.output_names)
    if model.outputs is None or count == 0:
        return np.zeros((K, 0))
    try:
        with np.errstate(all="ignore"):
            values = model.outputs(t, list(X.T), list(U.T), p)
        return np.column_stack([np.broadcast_to(np.asarray(v, float), (K,)) for v in values])
    except (TypeError, ValueError):
        rows = [model.outputs(t[k], X[k], U[k], p) for k in range(K)]
        return np.array(rows, dtype=float).reshape(K, count)
