"""Numeric linear time-invariant models: modes, frequency, time and random response.

A :class:`LinearModel` holds ``x' = A x + B u``, ``y = C x + D u`` as NumPy arrays with named
states, inputs and outputs, and answers the questions a ride-comfort chapter asks of it:

* :meth:`~LinearModel.modes`: natural frequencies, damping ratios and mode shapes;
* :meth:`~LinearModel.frequency_response`: ``H(j 2 pi f)`` for one input and one output;
* :meth:`~LinearModel.time_response` / :meth:`~LinearModel.step_response`: the exact discrete
  solution for an input that is linear between the samples (first-order hold);
* :meth:`~LinearModel.mean_square_response`: the stationary mean squares under white noise
  (Lyapunov equation), ``inf`` with a reason when the answer is unbounded.

>>> m, k, c = 1.0, 100.0, 2.0            # mass-spring-damper, states (p, q)
>>> model = LinearModel([[-c / m, -k], [1 / m, 0]], [[1], [0]], states=("p", "q"),
...                     inputs=("F",))
>>> print(f"{model.natural_frequencies()[0]:.4f} Hz, zeta = {model.damping_ratios()[0]:.2f}")
1.5915 Hz, zeta = 0.10
>>> round(model.mean_square_response(1.0)["q"], 6)   # W / (2 c k)
0.0025
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from typing import Any

import numpy as np
import scipy.linalg as sla

from ..core.errors import ParameterError

__all__ = [
    "LinearModel",
    "MeanSquare",
    "Mode",
    "TimeResponse",
    "magnitude",
    "phase",
]

# Tolerances, relative to the size of the balanced A matrix (its 1-norm) unless said otherwise.
_ZERO_POLE = 1e-7  # |lambda| below this is a zero pole; Re(lambda) above -this is "not decaying"
_OSCILLATORY = 1e-7  # |Im lambda| / |lambda| above this makes a complex pair, not two real poles
_RANK = 1e-10  # Krylov directions smaller than this are not reachable / not observable


# --------------------------------------------------------------------------------------------
# Result records
# --------------------------------------------------------------------------------------------


@dataclass(repr=False)
class Mode:
    """One mode of a linear model: an oscillatory pair or a real pole.

    ``frequency_hz`` is the undamped natural frequency ``|lambda| / 2 pi``; ``damping_ratio``
    is ``-Re(lambda) / |lambda|`` (1 for a decaying real pole, -1 for a growing one, 0 for a
    zero pole). ``shape`` is the eigenvector over the states, scaled so that its largest
    component is exactly 1.

    >>> Mode(-1 + 2j, 0.356, 0.318, 0.447, True, np.array([1, 0.5j])).damping_ratio
    0.447
    """

    eigenvalue: complex
    frequency_hz: float
    damped_frequency_hz: float
    damping_ratio: float
    oscillatory: bool
    shape: np.ndarray
    label: str = ""
    dominant_state: str = ""

    def __repr__(self) -> str:
        kind = "oscillatory" if self.oscillatory else "real pole"
        lam = complex(self.eigenvalue)
        text = (
            f"Mode({kind}, f = {self.frequency_hz:.4g} Hz, zeta = {self.damping_ratio:.4g}, "
            f"lambda = {lam.real:.4g}{lam.imag:+.4g}j"
        )
        if self.dominant_state:
            text += f", dominant {self.dominant_state}"
        if self.label:
            text += f", {self.label!r}"
        return text + ")"


def _lookup(record: Any, name: str) -> np.ndarray:
    """Column ``name`` among a response's outputs, states and inputs (in that order)."""
    for names, values in (
        (record.outputs, record.y),
        (record.states, record.x),
        (record.inputs, record.u),
    ):
        if name in names:
            return values[:, list(names).index(name)]
    if name == "t":
        return record.t
    known = ", ".join((*record.outputs, *record.states, *record.inputs))
    raise ParameterError(f"no output, state or input named {name!r}; known names: {known}")


@dataclass(repr=False)
class TimeResponse:
    """Samples of a time response: ``t``, states ``x`` (len(t) x n), outputs ``y``, inputs ``u``.

    ``response["name"]`` is the column of the output, state or input of that name.
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    states: tuple[str, ...] = ()
    outputs: tuple[str, ...] = ()
    inputs: tuple[str, ...] = ()

    def __getitem__(self, name: str) -> np.ndarray:
        return _lookup(self, name)

    def __repr__(self) -> str:
        span = f"t = {self.t[0]:.4g}..{self.t[-1]:.4g} s" if len(self.t) else "empty"
        return (
            f"TimeResponse({len(self.t)} samples, {span}; states {list(self.states)}, "
            f"outputs {list(self.outputs)})"
        )


@dataclass(repr=False)
class MeanSquare:
    """Stationary mean squares of outputs under white noise.

    ``values[name]`` is ``E[y^2]`` (``inf`` when unbounded, with ``reasons[name]`` saying why);
    ``rms`` holds the square roots; ``covariance`` is the state covariance ``P`` (``None`` when
    the noise excites a mode that does not decay).
    """

    values: dict[str, float]
    reasons: dict[str, str] = field(default_factory=dict)
    covariance: np.ndarray | None = None

    @property
    def rms(self) -> dict[str, float]:
        return {name: float(np.sqrt(value)) for name, value in self.values.items()}

    def __getitem__(self, name: str) -> float:
        if name not in self.values:
            raise ParameterError(
                f"no mean square for {name!r}; computed for: {', '.join(self.values)}"
            )
        return self.values[name]

    def __repr__(self) -> str:
        lines = ["MeanSquare("]
        for name, value in self.values.items():
            if np.isfinite(value):
                lines.append(f"  {name}: {value:.6g} (rms {np.sqrt(value):.6g})")
            else:
                lines.append(f"  {name}: inf ({self.reasons.get(name, 'unbounded')})")
        return "\n".join(lines) + "\n)"


def magnitude(H: np.ndarray, db: bool = False) -> np.ndarray:
    """``|H|``, or ``20 log10 |H|`` with ``db=True``.

    >>> float(magnitude(np.array([10j]), db=True)[0])
    20.0
    """
    mag = np.abs(np.asarray(H))
    if not db:
        return mag
    with np.errstate(divide="ignore"):
        return 20.0 * np.log10(mag)


def phase(H: np.ndarray, deg: bool = True) -> np.ndarray:
    """The unwrapped phase of ``H`` (degrees by default), continuous along the frequency axis.

    >>> phase(np.array([1j, -1, -1j]))
    array([ 90., 180., 270.])
    """
    angle = np.unwrap(np.angle(np.asarray(H)))
    return np.degrees(angle) if deg else angle


# --------------------------------------------------------------------------------------------
# Validation of the matrices and names
# --------------------------------------------------------------------------------------------


def _as_matrix(value: Any, label: str) -> np.ndarray:
    try:
        array = np.array(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ParameterError(
            f"matrix {label} has non-numeric entries (substitute parameter values first): {exc}"
        ) from None
    if not np.all(np.isfinite(array)):
        raise ParameterError(f"matrix {label} has non-finite entries (inf or NaN)")
    return array


def _shaped(value: Any, label: str, rows: int, cols: int | None, meaning: str) -> np.ndarray:
    """``value`` as a (rows x cols) matrix; vectors and scalars are accepted where unambiguous."""
    array = _as_matrix(value, label)
    if array.ndim == 0 and rows == 1 and cols in (None, 1):
        array = array.reshape(1, 1)
    elif array.ndim == 1 and cols is not None and array.size == rows * cols:
        array = array.reshape(rows, cols)
    elif array.ndim == 1 and cols is None and array.size == rows:
        array = array.reshape(rows, 1)
    if array.ndim == 2 and array.shape[0] == 0 and rows == 0:
        cols = array.shape[1] if cols is None else cols
        array = array.reshape(0, cols)
    expected = f"{rows} x {'m' if cols is None else cols}"
    if array.ndim != 2 or array.shape[0] != rows or (cols is not None and array.shape[1] != cols):
        raise ParameterError(
            f"matrix {label} must be {expected} ({meaning}), got shape {array.shape}"
        )
    return array


def _names(given: Sequence[Any], count: int, prefix: str, kind: str) -> tuple[str, ...]:
    if given is None or len(given) == 0:
        return tuple(f"{prefix}{i}" for i in range(count))
    names = tuple(str(name) for name in given)
    if len(names) != count:
        raise ParameterError(f"{count} {kind} names expected, got {len(names)}: {list(names)}")
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise ParameterError(f"repeated {kind} names: {repeated}")
    return names


def _readonly(array: np.ndarray) -> np.ndarray:
    array = np.ascontiguousarray(array, dtype=float)
    array.setflags(write=False)
    return array


# --------------------------------------------------------------------------------------------
# Small numerical helpers (pure functions of arrays)
# --------------------------------------------------------------------------------------------


def _reachable_basis(A: np.ndarray, B: np.ndarray, tol: float) -> np.ndarray:
    """Orthonormal basis of the Krylov space span{B, AB, A^2 B, ...} (a staircase algorithm).

    >>> _reachable_basis(np.diag([-1.0, -2.0]), np.array([[1.0], [0.0]]), 1e-12).shape
    (2, 1)
    """
    n = A.shape[0]
    basis = np.zeros((n, 0))
    block = B
    block_tol = 1e-10 * max(np.linalg.norm(B, 2), 1e-300) if B.size else 0.0
    while basis.shape[1] < n and block.size:
        for _ in range(2):  # Gram-Schmidt twice keeps the basis orthogonal to working precision
            block = block - basis @ (basis.T @ block)
        U, sv, _ = np.linalg.svd(block, full_matrices=False)
        rank = int(np.sum(sv > block_tol))
        if rank == 0:
            break
        new = U[:, :rank]
        basis = np.hstack([basis, new])
        block = A @ new
        block_tol = tol
    return basis


def _minimal(A: np.ndarray, B: np.ndarray, C: np.ndarray, tol: float):
    """A minimal realisation (reachable and observable part) of (A, B, C)."""
    Qr = _reachable_basis(A, B, tol)
    Ar, Br, Cr = Qr.T @ A @ Qr, Qr.T @ B, C @ Qr
    Qo = _reachable_basis(Ar.T, Cr.T, tol)
    return Qo.T @ Ar @ Qo, Qo.T @ Br, Cr @ Qo


def _lyapunov_covariance(A: np.ndarray, G: np.ndarray) -> np.ndarray:
    """Stationary covariance P of x' = A x + G w, E[w w^T] = I delta (A Hurwitz)."""
    if A.shape[0] == 0:
        return np.zeros((0, 0))
    P = sla.solve_continuous_lyapunov(A, -G @ G.T)
    return 0.5 * (P + P.T)


def _noise_factor(W: Any, m: int) -> np.ndarray:
    """A matrix L with L L^T = W, checking that W is a valid noise intensity."""
    Wa = _as_matrix(W, "W")
    if Wa.ndim == 0:
        Wa = Wa * np.eye(m)
    elif Wa.ndim == 1 and Wa.size == m:
        Wa = np.diag(Wa)
    if Wa.shape != (m, m):
        raise ParameterError(
            f"noise intensity W must be a scalar, {m} diagonal values or {m} x {m}, "
            f"got shape {Wa.shape}"
        )
    if not np.allclose(Wa, Wa.T, rtol=1e-10, atol=1e-300):
        raise ParameterError("noise intensity W must be symmetric")
    values, vectors = np.linalg.eigh(Wa)
    if m and values.min() < -1e-12 * max(abs(values.max()), 1e-300):
        raise ParameterError(f"noise intensity W must be positive semi-definite: {values}")
    return vectors * np.sqrt(np.clip(values, 0.0, None))


def _describe_pole(lam: complex, tol: float) -> str:
    if abs(lam) <= tol:
        return "an integrating (zero-eigenvalue) mode"
    if lam.real > tol:
        return f"an unstable mode (lambda = {lam.real:.4g}{lam.imag:+.4g}j)"
    return f"an undamped mode at {abs(lam.imag) / (2 * np.pi):.4g} Hz"


# --------------------------------------------------------------------------------------------
# The model
# --------------------------------------------------------------------------------------------


class LinearModel:
    """``x' = A x + B u``, ``y = C x + D u`` with named states, inputs and outputs.

    ``C`` defaults to the identity (the outputs are the states, with the states' names) and
    ``D`` to zeros. The matrices are read-only NumPy arrays; derived quantities are cached.

    >>> model = LinearModel([[-2.0]], [[1.0]], states=["x"], inputs=["u"])
    >>> model
    LinearModel(1 state [x], 1 input [u], 1 output [x])
    >>> model.dc_gain()
    array([[0.5]])
    """

    magnitude = staticmethod(magnitude)
    phase = staticmethod(phase)

    def __init__(self, A, B, C=None, D=None, states=(), inputs=(), outputs=(), name=""):
        A = _as_matrix(A, "A")
        if A.ndim == 0:
            A = A.reshape(1, 1)
        if A.ndim != 2 or A.shape[0] != A.shape[1]:
            raise ParameterError(f"matrix A must be square (n x n), got shape {A.shape}")
        n = A.shape[0]
        B = _shaped(B, "B", n, None, "states x inputs")
        m = B.shape[1]
        C_given = C is not None
        C = np.eye(n) if C is None else _shaped(C, "C", _rows_of(C), n, "outputs x states")
        p = C.shape[0]
        D = np.zeros((p, m)) if D is None else _shaped(D, "D", p, m, "outputs x inputs")
        self.A, self.B, self.C, self.D = (_readonly(M) for M in (A, B, C, D))
        self.states = _names(states, n, "x", "state")
        self.inputs = _names(inputs, m, "u", "input")
        default_outputs = self.states if not C_given else ()
        self.outputs = _names(tuple(outputs) or default_outputs, p, "y", "output")
        self.name = str(name)
        self._foh_cache: dict[float, tuple[np.ndarray, np.ndarray, np.ndarray]] = {}

    # ---- sizes, names, display ----------------------------------------------------------

    @property
    def n_states(self) -> int:
        return self.A.shape[0]

    @property
    def n_inputs(self) -> int:
        return self.B.shape[1]

    @property
    def n_outputs(self) -> int:
        return self.C.shape[0]

    def __repr__(self) -> str:
        def part(count: int, word: str, names: tuple[str, ...]) -> str:
            shown = ", ".join(names[:8]) + (", ..." if len(names) > 8 else "")
            return f"{count} {word}{'' if count == 1 else 's'} [{shown}]"

        title = f"{self.name!r}, " if self.name else ""
        return (
            f"LinearModel({title}{part(self.n_states, 'state', self.states)}, "
            f"{part(self.n_inputs, 'input', self.inputs)}, "
            f"{part(self.n_outputs, 'output', self.outputs)})"
        )

    def _input_index(self, key: int | str) -> int:
        return _index(self.inputs, key, "input")

    def _output_row(self, key: int | str) -> tuple[str, np.ndarray, np.ndarray]:
        """(name, c row, d row) of an output given by index or name; a state name also works."""
        if isinstance(key, str) and key not in self.outputs and key in self.states:
            row = np.zeros(self.n_states)
            row[self.states.index(key)] = 1.0
            return key, row, np.zeros(self.n_inputs)
        i = _index(self.outputs, key, "output")
        return self.outputs[i], self.C[i], self.D[i]

    def with_outputs(self, C, D=None, outputs=()) -> LinearModel:
        """The same dynamics with other outputs: matrices, or a list of state/output names.

        >>> LinearModel(-np.eye(2), np.ones((2, 1)), states=("a", "b")).with_outputs(["b"])
        LinearModel(2 states [a, b], 1 input [u0], 1 output [b])
        """
        if isinstance(C, (list, tuple)) and C and all(isinstance(k, str) for k in C):
            rows = [self._output_row(k) for k in C]
            C = np.array([r[1] for r in rows])
            D = np.array([r[2] for r in rows])
            outputs = outputs or tuple(r[0] for r in rows)
        return LinearModel(self.A, self.B, C, D, self.states, self.inputs, outputs, self.name)

    # ---- eigen-analysis -----------------------------------------------------------------

    @cached_property
    def _balanced(self) -> tuple[np.ndarray, np.ndarray]:
        """(A_b, s) with A_b = S^-1 A S, S = diag(s): a better-scaled copy for rank decisions."""
        if self.n_states == 0:
            return self.A, np.ones(0)
        Ab, (scale, _) = sla.matrix_balance(self.A, permute=False, separate=True)
        return Ab, scale

    @cached_property
    def _scale(self) -> float:
        return float(np.linalg.norm(self._balanced[0], 1)) if self.n_states else 0.0

    @cached_property
    def _eig(self) -> tuple[np.ndarray, np.ndarray]:
        """(eigenvalues, eigenvectors) of A."""
        return sla.eig(self.A)

    @cached_property
    def _schur(self) -> tuple[np.ndarray, np.ndarray]:
        """(T, Z): complex Schur form of the balanced matrix, A_b = Z T Z^H (Z unitary).

        The responses are computed in these coordinates: (sI - T) is triangular at every s
        and exp(T dt) is triangular, so both reduce to back substitutions that stay
        accurate even when the eigenvectors are nearly parallel (no eigenvector inverse).
        Balancing first matters: vehicle models mix entries from 1/m to k_t.
        """
        return sla.schur(self._balanced[0], output="complex")

    def eigenvalues(self) -> np.ndarray:
        """The eigenvalues of A (the poles), as complex numbers."""
        return self._eig[0].copy()

    def modes(self) -> list[Mode]:
        """One :class:`Mode` per oscillatory pair and per real pole, by ascending frequency.

        >>> [m.oscillatory for m in LinearModel([[-3.0, -2.0], [1.0, 0.0]], [[1], [0]]).modes()]
        [False, False]
        """
        lam, V = self._eig
        zero_tol = _ZERO_POLE * self._scale
        found = []
        for j, value in enumerate(lam):
            oscillatory = bool(
                abs(value) > zero_tol and abs(value.imag) > _OSCILLATORY * abs(value)
            )
            if oscillatory and value.imag < 0:
                continue  # the conjugate of a pair already kept
            found.append(self._mode(value, V[:, j], oscillatory, zero_tol))
        found.sort(key=lambda mode: (mode.frequency_hz, mode.eigenvalue.real))
        return found

    def _mode(self, value: complex, vector: np.ndarray, oscillatory: bool, zero_tol: float):
        if not oscillatory:
            value = complex(0.0 if abs(value) <= zero_tol else value.real, 0.0)
        size = abs(value)
        biggest = int(np.argmax(np.abs(vector)))
        shape = vector / vector[biggest]
        shape[biggest] = 1.0
        ratio = -value.real / size if size > 0 else 0.0
        return Mode(
            eigenvalue=complex(value),
            frequency_hz=size / (2 * np.pi),
            damped_frequency_hz=abs(value.imag) / (2 * np.pi) if oscillatory else 0.0,
            damping_ratio=float(ratio),
            oscillatory=oscillatory,
            shape=shape,
            dominant_state=self.states[biggest],
        )

    def _oscillatory(self) -> list[Mode]:
        return [mode for mode in self.modes() if mode.oscillatory]

    def natural_frequencies(self) -> np.ndarray:
        """Undamped natural frequencies (Hz) of the oscillatory modes, ascending."""
        return np.array([mode.frequency_hz for mode in self._oscillatory()])

    def damping_ratios(self) -> np.ndarray:
        """Damping ratios of the oscillatory modes, in the order of natural_frequencies()."""
        return np.array([mode.damping_ratio for mode in self._oscillatory()])

    def mode_shapes(self) -> np.ndarray:
        """Mode shapes (columns, complex, largest component 1) of the oscillatory modes."""
        shapes = [mode.shape for mode in self._oscillatory()]
        return np.array(shapes).T if shapes else np.zeros((self.n_states, 0), complex)

    # ---- frequency response -------------------------------------------------------------

    def frequency_response(self, freqs_hz, input: int | str = 0, output: int | str = 0):
        """``H(j 2 pi f)`` from one input to one output (index or name), complex, vectorised.

        Every frequency is solved at once by back substitution in the Schur form of the
        balanced A, with one refinement step (as accurate as a dense solve per frequency,
        also for nearly defective models). At a pole that the output sees (within 1e-7 of
        the size of A, e.g. 0 Hz with an integrator) the value is ``inf``; a pole the output
        does not see, or the input does not excite, does not matter.

        >>> model = LinearModel([[-1.0]], [[1.0]])
        >>> H = model.frequency_response([0.0, 1 / (2 * np.pi)])   # 1 / (1 + j omega)
        >>> np.round(H, 12)
        array([1. +0.j , 0.5-0.5j])
        """
        f = np.asarray(freqs_hz, dtype=float)
        if not np.all(np.isfinite(f)):
            raise ParameterError("frequency_response: frequencies must be finite")
        i = self._input_index(input)
        _, c, d = self._output_row(output)
        H = self._transfer(2j * np.pi * f.ravel(), c, self.B[:, i], d[i])
        return H.reshape(f.shape)

    def _transfer(self, s: np.ndarray, c: np.ndarray, b: np.ndarray, d: float) -> np.ndarray:
        H = np.full(s.shape, complex(d))
        if self.n_states == 0 or s.size == 0:
            return H
        T = self._schur[0]
        gap = np.abs(s[:, None] - np.diag(T)[None, :]).min(axis=1)
        at_pole = gap <= _ZERO_POLE * self._scale
        regular = ~at_pole
        if regular.any():
            H[regular] = self._resolvent(s[regular], b) @ c + d
        if at_pole.any():
            H[at_pole] = self._transfer_at_poles(s[at_pole], c, b, d)
        return H

    def _resolvent(self, s: np.ndarray, b: np.ndarray) -> np.ndarray:
        """X[i] = (s_i I - A)^-1 b for every s_i (rows), by back substitution in Schur form.

        One step of iterative refinement with the original A brings the result close to a
        dense LU solve per frequency, also where |H| is many decades below its peak.
        """
        T, Z = self._schur
        scale = self._balanced[1]
        to_w = Z.conj().T / scale[None, :]  # w = Z^H S^-1 x
        from_w = scale[:, None] * Z
        X = _triangular_solve(T, np.broadcast_to(to_w @ b, (s.size, b.size)), s) @ from_w.T
        residual = b[None, :] - s[:, None] * X + X @ self.A.T
        return X + _triangular_solve(T, residual @ to_w.T, s) @ from_w.T

    def _transfer_at_poles(self, s, c, b, d) -> np.ndarray:
        """H where s is (nearly) a pole of A: only the poles the output sees count."""
        Ab, scale = self._balanced
        Am, bm, cm = _minimal(Ab, (b / scale)[:, None], (c * scale)[None, :], _RANK * self._scale)
        out = np.full(s.shape, complex(np.inf, 0.0))
        if Am.shape[0] == 0:
            return np.full(s.shape, complex(d))
        poles = np.linalg.eigvals(Am)
        for k, value in enumerate(s):
            if np.abs(value - poles).min() > _ZERO_POLE * self._scale:
                z = np.linalg.solve(value * np.eye(Am.shape[0]) - Am, bm[:, 0])
                out[k] = cm[0] @ z + d
        return out

    def dc_gain(self) -> np.ndarray:
        """The steady-state gains ``D - C A^-1 B`` (outputs x inputs); ``inf`` for an integrator.

        >>> LinearModel([[0.0]], [[1.0]]).dc_gain()
        array([[inf]])
        """
        gains = np.empty((self.n_outputs, self.n_inputs))
        zero = np.zeros(1, complex)
        for i in range(self.n_outputs):
            for j in range(self.n_inputs):
                value = self._transfer(zero, self.C[i], self.B[:, j], self.D[i, j])[0]
                gains[i, j] = np.inf if not np.isfinite(value) else value.real
        return gains

    # ---- time response ------------------------------------------------------------------

    def step_response(self, t, input: int | str = 0) -> TimeResponse:
        """Response to a unit step on one input from rest (exact at the samples).

        >>> r = LinearModel([[-1.0]], [[1.0]], states=["x"]).step_response([0.0, 1.0])
        >>> print(f"{r['x'][-1]:.12f}  {1 - np.exp(-1):.12f}")
        0.632120558829  0.632120558829
        """
        t = np.asarray(t, dtype=float)
        u = np.zeros((t.size, self.n_inputs))
        u[:, self._input_index(input)] = 1.0
        return self.time_response(t, u)

    def time_response(self, t, u=None, x0=None) -> TimeResponse:
        """Exact response at the samples ``t`` to an input linear between them.

        ``u``: array (len(t) x m), (len(t),) when m == 1, a callable ``u(t)`` (vectorised or
        not), or ``None`` (no input). ``x0``: array or dict by state name (default zeros).
        Each step uses the matrix exponential of the augmented matrix ``[[A, B, 0], [0, 0, I],
        [0, 0, 0]] dt`` (first-order hold), computed once per step size; on a uniform grid the
        recursion runs as one first-order filter per state in Schur coordinates (no Python
        loop over time). A non-uniform grid is stepped interval by interval.

        >>> r = LinearModel([[-1.0]], [[1.0]], states=["x"]).time_response([0, 1, 2], [0, 1, 2])
        >>> print(f"{r['x'][-1]:.12f}  {2 - 1 + np.exp(-2):.12f}")  # x' = -x + t: t - 1 + e^-t
        1.135335283237  1.135335283237
        """
        t = _time_grid(t)
        U = self._input_samples(t, u)
        x = self._initial_state(x0)
        X = self._propagate(t, U, x)
        Y = X @ self.C.T + U @ self.D.T
        return TimeResponse(t, X, Y, U, self.states, self.outputs, self.inputs)

    def _input_samples(self, t: np.ndarray, u) -> np.ndarray:
        m, K = self.n_inputs, t.size
        if u is None:
            return np.zeros((K, m))
        if callable(u):
            u = _sample_callable(u, t, m)
        U = _as_matrix(u, "u")
        if U.ndim == 0:
            U = np.full((K, m), float(U))
        if U.ndim == 1 and m == 1 and U.size == K:
            U = U[:, None]
        if U.shape != (K, m):
            raise ParameterError(
                f"input u must have shape (len(t), m) = ({K}, {m}), got {U.shape}"
            )
        return U

    def _initial_state(self, x0) -> np.ndarray:
        n = self.n_states
        if x0 is None:
            return np.zeros(n)
        if isinstance(x0, dict):
            unknown = sorted(str(k) for k in x0 if str(k) not in self.states)
            if unknown:
                raise ParameterError(f"x0: unknown states {unknown}; states: {self.states}")
            values = {str(k): v for k, v in x0.items()}
            return np.array([float(values.get(name, 0.0)) for name in self.states])
        x = _as_matrix(x0, "x0").ravel()
        if x.size != n:
            raise ParameterError(f"x0 must have {n} entries (one per state), got {x.size}")
        return x

    def _foh(self, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(Phi, G0, G1): x[k+1] = Phi x[k] + G0 u[k] + G1 (u[k+1] - u[k]) for a step dt."""
        if dt not in self._foh_cache:
            n, m = self.n_states, self.n_inputs
            M = np.zeros((n + 2 * m, n + 2 * m))
            M[:n, :n] = self.A * dt
            M[:n, n : n + m] = self.B * dt
            M[n : n + m, n + m :] = np.eye(m)
            E = sla.expm(M)
            if len(self._foh_cache) > 16:
                self._foh_cache.clear()
            self._foh_cache[dt] = (E[:n, :n], E[:n, n : n + m], E[:n, n + m :])
        return self._foh_cache[dt]

    def _propagate(self, t: np.ndarray, U: np.ndarray, x0: np.ndarray) -> np.ndarray:
        K, n = t.size, self.n_states
        if K == 1 or n == 0:
            return np.tile(x0, (K, 1))
        dt = (t[-1] - t[0]) / (K - 1)
        uniform = np.abs(t - (t[0] + dt * np.arange(K))).max() <= 1e-9 * dt
        if not uniform:
            return self._propagate_intervals(t, U, x0)
        Phi, G0, G1 = self._foh(dt)
        forcing = U[:-1] @ G0.T + np.diff(U, axis=0) @ G1.T
        return self._triangular_recursion(Phi, forcing, x0)

    def _propagate_intervals(self, t, U, x0) -> np.ndarray:
        X = np.empty((t.size, self.n_states))
        X[0] = x0
        for k, dt in enumerate(np.diff(t)):
            Phi, G0, G1 = self._foh(float(dt))
            X[k + 1] = Phi @ X[k] + G0 @ U[k] + G1 @ (U[k + 1] - U[k])
        return X

    def _triangular_recursion(self, Phi, forcing, x0) -> np.ndarray:
        """x[k+1] = Phi x[k] + g[k] for all k, in Schur coordinates w = Z^H S^-1 x.

        There E = Z^H S^-1 Phi S Z = exp(T dt) is upper triangular, so the last coordinate is a
        scalar first-order recursion, and each one above it is a scalar recursion driven by
        the ones below, already known over the whole grid: one ``lfilter`` call (C loop) per
        state instead of a Python loop over time.
        """
        _, Z = self._schur
        n, scale = self.n_states, self._balanced[1]
        to_w = Z.conj().T / scale[None, :]  # w = Z^H S^-1 x
        from_w = scale[:, None] * Z  # x = S Z w
        E = np.triu(to_w @ Phi @ from_w)
        samples = np.empty((forcing.shape[0] + 1, n))
        samples[0], samples[1:] = x0, forcing
        projected = np.vstack([to_w.real, to_w.imag]) @ samples.T  # real products are cheaper
        W = projected[:n] + 1j * projected[n:]  # (n, K): one contiguous row per coordinate
        for k in range(n - 1, -1, -1):
            if k < n - 1:
                W[k, 1:] += E[k, k + 1 :] @ W[k + 1 :, :-1]
            W[k] = _lfilter()([1.0], [1.0, -E[k, k]], W[k])
        # contiguous real and imaginary parts: strided views would miss the BLAS fast path
        re, im = np.ascontiguousarray(W.real), np.ascontiguousarray(W.imag)
        return re.T @ from_w.real.T - im.T @ from_w.imag.T

    # ---- random response ----------------------------------------------------------------

    def mean_square_response(self, W, outputs=None) -> MeanSquare:
        """Stationary mean squares of outputs when the inputs are white noise of intensity W.

        ``E[w(t) w(s)^T] = W delta(t - s)``; ``W`` is a scalar, the m diagonal values or an
        m x m matrix. ``outputs``: names or indices (states allowed), default all outputs.
        Only the part of the system the noise reaches is solved (Lyapunov equation); an
        output fed the noise straight through ``D``, or one that sees an excited mode that
        does not decay, gets ``inf`` and a reason.

        >>> ms = LinearModel([[-2.0]], [[1.0]], states=["x"]).mean_square_response(3.0)
        >>> round(ms["x"], 12)           # W / (2 a)
        0.75
        """
        L = _noise_factor(W, self.n_inputs)
        keys = self.outputs if outputs is None else _as_keys(outputs)
        rows = [self._output_row(key) for key in keys]
        Ab, scale = self._balanced
        tol = _ZERO_POLE * self._scale
        G = (self.B @ L) / scale[:, None] if self.n_states else np.zeros((0, L.shape[1]))
        Qr, Ar, Gr, stable = self._excited_part(G, tol)
        P = None
        if stable:
            Pb = Qr @ _lyapunov_covariance(Ar, Gr) @ Qr.T
            P = scale[:, None] * Pb * scale[None, :]
        values: dict[str, float] = {}
        reasons: dict[str, str] = {}
        for name, c, d in rows:
            feed = float(d @ L @ L.T @ d)
            if feed > 0:
                values[name] = np.inf
                reasons[name] = "white noise fed straight through D (infinite variance)"
            elif P is not None:
                values[name] = max(float(c @ P @ c), 0.0)
            else:
                value, reason = _seen_variance(Ar, Gr, (c * scale) @ Qr, tol, self._scale)
                values[name] = value
                if reason:
                    reasons[name] = f"the output sees {reason} that the noise excites"
        return MeanSquare(values, reasons, P)

    def _excited_part(self, G: np.ndarray, tol: float):
        """(Q, Q^T A_b Q, Q^T G, stable): the balanced dynamics on the subspace the noise
        reaches; when every mode decays the whole space is used (no rank decisions)."""
        Ab = self._balanced[0]
        if np.all(np.diag(self._schur[0]).real < -tol):
            return np.eye(self.n_states), Ab, G, True
        Qr = _reachable_basis(Ab, G, _RANK * self._scale)
        Ar = Qr.T @ Ab @ Qr
        stable = bool(np.all(np.linalg.eigvals(Ar).real < -tol)) if Ar.size else True
        return Qr, Ar, Qr.T @ G, stable

    # ---- conversions --------------------------------------------------------------------

    def to_scipy(self):
        """A ``scipy.signal.StateSpace`` with the same matrices (names are lost)."""
        import scipy.signal

        return scipy.signal.StateSpace(*(np.array(M) for M in (self.A, self.B, self.C, self.D)))

    def to_control(self):
        """A python-control ``StateSpace`` with the state, input and output names."""
        try:
            import control
        except ImportError as exc:
            raise ImportError(
                "LinearModel.to_control() needs the python-control package: "
                "pip install control"
            ) from exc
        extra = {"name": self.name} if self.name else {}
        return control.ss(
            np.array(self.A),
            np.array(self.B),
            np.array(self.C),
            np.array(self.D),
            states=list(self.states),
            inputs=list(self.inputs),
            outputs=list(self.outputs),
            **extra,
        )


# --------------------------------------------------------------------------------------------
# Helpers of the model's methods
# --------------------------------------------------------------------------------------------


def _rows_of(C: Any) -> int:
    """How many outputs a C given as a matrix (its rows) or a single row describes."""
    shape = np.shape(C)
    return shape[0] if len(shape) == 2 else 1


def _index(names: tuple[str, ...], key: int | str, kind: str) -> int:
    if isinstance(key, str):
        if key in names:
            return names.index(key)
        raise ParameterError(f"no {kind} named {key!r}; {kind}s: {list(names)}")
    if isinstance(key, (int, np.integer)) and -len(names) <= key < len(names):
        return int(key) % len(names)
    raise ParameterError(f"{kind} index {key!r} out of range: {len(names)} {kind}s {list(names)}")


def _as_keys(outputs: Any) -> list:
    if isinstance(outputs, (str, int, np.integer)):
        return [outputs]
    return list(outputs)


def _time_grid(t: Any) -> np.ndarray:
    grid = _as_matrix(t, "t").ravel()
    if grid.size == 0:
        raise ParameterError("time grid t is empty")
    if np.any(np.diff(grid) <= 0):
        raise ParameterError("time grid t must be strictly increasing")
    return grid


def _sample_callable(u: Callable, t: np.ndarray, m: int) -> np.ndarray:
    """Samples of u(t): one vectorised call if u accepts arrays, else one call per sample."""
    try:
        values = np.asarray(u(t), dtype=float)
        if values.shape in ((t.size, m),) or (m == 1 and values.shape == (t.size,)):
            return values.reshape(t.size, m)
    except Exception:  # noqa: BLE001 - a scalar-only callable; sample it point by point
        pass
    try:
        return np.array([np.asarray(u(tk), dtype=float).reshape(m) for tk in t])
    except Exception as exc:
        raise ParameterError(f"input callable u(t) must return {m} value(s): {exc}") from exc


def _triangular_solve(T: np.ndarray, Y: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Rows z_i = (s_i I - T)^-1 y_i for upper triangular T: back substitution over all s.

    Row k of (sI - T) z = y reads (s - T[k, k]) z_k - sum_{j>k} T[k, j] z_j = y_k.
    """
    n = T.shape[0]
    Y = np.asfortranarray(Y)  # the loop reads and writes columns
    z = np.empty((s.size, n), complex, order="F")
    for k in range(n - 1, -1, -1):
        z[:, k] = (Y[:, k] + z[:, k + 1 :] @ T[k, k + 1 :]) / (s - T[k, k])
    return z


def _seen_variance(Ar, Gr, cr, tol: float, scale: float) -> tuple[float, str]:
    """Variance of y = cr x for x' = Ar x + Gr w, or (inf, what diverges)."""
    Am, Gm, cm = _minimal(Ar, Gr, cr[None, :], _RANK * scale)
    if Am.shape[0] == 0:
        return 0.0, ""
    poles = np.linalg.eigvals(Am)
    marginal = [lam for lam in poles if lam.real >= -tol]
    if marginal:
        described = sorted({_describe_pole(lam, tol) for lam in marginal})
        return np.inf, " and ".join(described)
    P = _lyapunov_covariance(Am, Gm)
    return max(float(cm[0] @ P @ cm[0]), 0.0), ""


def _lfilter():
    # scipy.signal takes seconds to import on a loaded machine; only this path needs it.
    from scipy.signal import lfilter

    return lfilter
