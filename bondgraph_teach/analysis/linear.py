"""Numeric linear time-invariant models: :class:`LinearModel`, ``x' = A x + B u``,
``y = C x + D u`` with named states, inputs and outputs, and the questions a ride chapter
asks of it (the kernels live in :mod:`.kernels`, :mod:`.modes` and :mod:`.mean_square`):

* :meth:`~LinearModel.modes`: natural frequencies (Hz), damping ratios and mode shapes;
* :meth:`~LinearModel.frequency_response`: ``H(j 2 pi f)`` for one input and one output, with
  ``f`` in **Hz** (python-control, from :meth:`~LinearModel.to_control`, works in rad/s);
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

from functools import cached_property

import numpy as np
import scipy.linalg as sla

from ..core.errors import ParameterError
from ..core.values import as_finite_array
from .arguments import (
    as_keys,
    as_matrix,
    index_of,
    initial_state,
    names,
    readonly,
    rows_of,
    sample_callable,
    shaped,
    time_grid,
)
from .kernels import foh_matrices, minimal, schur_resolvent, triangular_recursion
from .mean_square import MeanSquare, noise_factor, output_variances
from .modes import LARGEST_TOLERANCE, Mode, classify_modes, eigen_tolerances
from .response import TimeResponse, magnitude, phase

__all__ = ["LinearModel", "MeanSquare", "Mode", "TimeResponse", "magnitude", "phase"]

_RANK = 1e-10  # Krylov directions smaller than this (relative to ||A||) are not reached


class LinearModel:
    """``x' = A x + B u``, ``y = C x + D u`` with named states, inputs and outputs.

    ``C`` defaults to the identity (the outputs are the states, with the states' names) and
    ``D`` to zeros. The matrices are read-only NumPy arrays of finite reals; derived
    quantities are cached. Frequencies are in Hz throughout (``to_control()`` gives rad/s).

    >>> model = LinearModel([[-2.0]], [[1.0]], states=["x"], inputs=["u"])
    >>> model
    LinearModel(1 state [x], 1 input [u], 1 output [x])
    >>> model.dc_gain()
    array([[0.5]])
    """

    magnitude = staticmethod(magnitude)
    phase = staticmethod(phase)

    def __init__(self, A, B, C=None, D=None, states=(), inputs=(), outputs=(), name=""):
        A = as_matrix(A, "A")
        if A.ndim == 0:
            A = A.reshape(1, 1)
        if A.ndim != 2 or A.shape[0] != A.shape[1]:
            raise ParameterError(f"matrix A must be square (n x n), got shape {A.shape}")
        n = A.shape[0]
        B = shaped(B, "B", n, None, "states x inputs")
        m = B.shape[1]
        C_given = C is not None
        C = np.eye(n) if C is None else shaped(C, "C", rows_of(C), n, "outputs x states")
        p = C.shape[0]
        D = np.zeros((p, m)) if D is None else shaped(D, "D", p, m, "outputs x inputs")
        self.A, self.B, self.C, self.D = (readonly(M) for M in (A, B, C, D))
        self.states = names(states, n, "x", "state")
        self.inputs = names(inputs, m, "u", "input")
        default_outputs = self.states if not C_given else ()
        self.outputs = names(tuple(outputs) or default_outputs, p, "y", "output")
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
        def part(count: int, word: str, labels: tuple[str, ...]) -> str:
            shown = ", ".join(labels[:8]) + (", ..." if len(labels) > 8 else "")
            return f"{count} {word}{'' if count == 1 else 's'} [{shown}]"

        title = f"{self.name!r}, " if self.name else ""
        return (
            f"LinearModel({title}{part(self.n_states, 'state', self.states)}, "
            f"{part(self.n_inputs, 'input', self.inputs)}, "
            f"{part(self.n_outputs, 'output', self.outputs)})"
        )

    def _input_index(self, key: int | str) -> int:
        return index_of(self.inputs, key, "input")

    def _output_row(self, key: int | str) -> tuple[str, np.ndarray, np.ndarray]:
        """(name, c row, d row) of an output given by index or name; a state name also works."""
        if isinstance(key, str) and key not in self.outputs and key in self.states:
            row = np.zeros(self.n_states)
            row[self.states.index(key)] = 1.0
            return key, row, np.zeros(self.n_inputs)
        i = index_of(self.outputs, key, "output")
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
        """(A_b, s) with A_b = S^-1 A S, S = diag(s): a better-scaled copy for rank decisions.

        Balancing matters: vehicle models mix entries from 1/m to k_t.
        """
        if self.n_states == 0:
            return self.A, np.ones(0)
        Ab, (scale, _) = sla.matrix_balance(self.A, permute=False, separate=True)
        return Ab, scale

    @cached_property
    def _scale(self) -> float:
        return float(np.linalg.norm(self._balanced[0], 1)) if self.n_states else 0.0

    @cached_property
    def _eig(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """(eigenvalues, right eigenvectors of A, tolerance of each eigenvalue)."""
        Ab, scale = self._balanced
        lam, vectors, tol = eigen_tolerances(Ab)
        return lam, scale[:, None] * vectors, tol

    @cached_property
    def _schur(self) -> tuple[np.ndarray, np.ndarray]:
        """(T, Z): complex Schur form of the balanced matrix, A_b = Z T Z^H (Z unitary)."""
        return sla.schur(self._balanced[0], output="complex")

    def eigenvalues(self) -> np.ndarray:
        """The eigenvalues of A (the poles, rad/s), as complex numbers."""
        return self._eig[0].copy()

    def modes(self) -> list[Mode]:
        """One :class:`Mode` per oscillatory pair and per real pole, by ascending frequency.

        A pole is zero, or real, when it is so within its own accuracy (see :mod:`.modes`).

        >>> [m.oscillatory for m in LinearModel([[-3.0, -2.0], [1.0, 0.0]], [[1], [0]]).modes()]
        [False, False]
        """
        return classify_modes(*self._eig, self.states)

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

        ``freqs_hz`` are in **Hz** (cycles per second): ``H`` here at ``f`` equals the
        python-control system of :meth:`to_control` evaluated at ``omega = 2 pi f`` rad/s.
        Every frequency is solved at once by back substitution in the Schur form of the
        balanced A, with one refinement step. At a pole that the output sees (within that
        pole's own accuracy, e.g. 0 Hz with an integrator) the value is ``inf``; a pole the
        output does not see, or the input does not excite, does not matter.

        >>> model = LinearModel([[-1.0]], [[1.0]])
        >>> H = model.frequency_response([0.0, 1 / (2 * np.pi)])   # 1 / (1 + j omega)
        >>> np.round(H, 12)
        array([1. +0.j , 0.5-0.5j])
        """
        f = as_finite_array(freqs_hz, "freqs_hz", where="frequency_response")
        i = self._input_index(input)
        _, c, d = self._output_row(output)
        H = self._transfer(2j * np.pi * f.ravel(), c, self.B[:, i], d[i])
        return H.reshape(f.shape)

    def _transfer(self, s: np.ndarray, c: np.ndarray, b: np.ndarray, d: float) -> np.ndarray:
        H = np.full(s.shape, complex(d))
        if self.n_states == 0 or s.size == 0:
            return H
        at_pole = self._near_pole(s)
        regular = ~at_pole
        if regular.any():
            T, Z = self._schur
            X = schur_resolvent(T, Z, self._balanced[1], self.A, s[regular], b)
            H[regular] = X @ c + d
        if at_pole.any():
            H[at_pole] = self._transfer_at_poles(s[at_pole], c, b, d)
        return H

    def _near_pole(self, s: np.ndarray) -> np.ndarray:
        """Which s lie on a pole, within that pole's accuracy. Screened first with the
        largest tolerance on the Schur diagonal: the left eigenvectors behind the precise
        tolerances cost more than the whole response (1.8 ms against 0.7 ms fresh, 14
        states and 400 frequencies, benchmarks/linear_speed.py) and are rarely needed."""
        diagonal = np.diag(self._schur[0])
        gap = np.abs(s[:, None] - diagonal[None, :]).min(axis=1)
        near = gap <= LARGEST_TOLERANCE * self._scale
        if near.any():
            lam, _, tol = self._eig
            near[near] = np.any(np.abs(s[near, None] - lam[None, :]) <= tol[None, :], axis=1)
        return near

    def _decaying(self) -> bool:
        """Every pole decays (within its accuracy); screened like :meth:`_near_pole`."""
        if np.all(np.diag(self._schur[0]).real < -LARGEST_TOLERANCE * self._scale):
            return True
        lam, _, tol = self._eig
        return bool(np.all(lam.real < -tol))

    def _transfer_at_poles(self, s, c, b, d) -> np.ndarray:
        """H where s is (nearly) a pole of A: only the poles the output sees count."""
        Ab, scale = self._balanced
        Am, bm, cm = minimal(Ab, (b / scale)[:, None], (c * scale)[None, :], _RANK * self._scale)
        if Am.shape[0] == 0:
            return np.full(s.shape, complex(d))
        poles, _, tol = eigen_tolerances(Am, self._scale)
        out = np.full(s.shape, complex(np.inf, 0.0))
        for k, value in enumerate(s):
            if np.all(np.abs(value - poles) > tol):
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
        t = time_grid(t)
        u = np.zeros((t.size, self.n_inputs))
        u[:, self._input_index(input)] = 1.0
        return self.time_response(t, u)

    def time_response(self, t, u=None, x0=None) -> TimeResponse:
        """Exact response at the samples ``t`` (s) to an input linear between them.

        ``u``: array (len(t) x m), (len(t),) when m == 1, a callable ``u(t)`` (vectorised or
        not), or ``None`` (no input). ``x0``: array or dict by state name (default zeros).
        Each step uses the first-order-hold matrices (:func:`.kernels.foh_matrices`),
        computed once per step size; on a uniform grid the recursion runs as one first-order
        filter per state in Schur coordinates (no Python loop over time). A non-uniform grid
        is stepped interval by interval.

        >>> r = LinearModel([[-1.0]], [[1.0]], states=["x"]).time_response([0, 1, 2], [0, 1, 2])
        >>> print(f"{r['x'][-1]:.12f}  {2 - 1 + np.exp(-2):.12f}")  # x' = -x + t: t - 1 + e^-t
        1.135335283237  1.135335283237
        """
        t = time_grid(t)
        U = self._input_samples(t, u)
        X = self._propagate(t, U, initial_state(self.states, x0))
        Y = X @ self.C.T + U @ self.D.T
        return TimeResponse(t, X, Y, U, self.states, self.outputs, self.inputs)

    def _input_samples(self, t: np.ndarray, u) -> np.ndarray:
        m, K = self.n_inputs, t.size
        if u is None:
            return np.zeros((K, m))
        if callable(u):
            u = sample_callable(u, t, m)
        U = as_matrix(u, "u")
        if U.ndim == 0:
            U = np.full((K, m), float(U))
        if U.ndim == 1 and m == 1 and U.size == K:
            U = U[:, None]
        if U.shape != (K, m):
            raise ParameterError(
                f"input u must have shape (len(t), m) = ({K}, {m}), got {U.shape}"
            )
        return U

    def _foh(self, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if dt not in self._foh_cache:
            if len(self._foh_cache) > 16:
                self._foh_cache.clear()
            self._foh_cache[dt] = foh_matrices(self.A, self.B, dt)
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
        return triangular_recursion(self._schur[1], self._balanced[1], Phi, forcing, x0)

    def _propagate_intervals(self, t, U, x0) -> np.ndarray:
        X = np.empty((t.size, self.n_states))
        X[0] = x0
        for k, dt in enumerate(np.diff(t)):
            Phi, G0, G1 = self._foh(float(dt))
            X[k + 1] = Phi @ X[k] + G0 @ U[k] + G1 @ (U[k + 1] - U[k])
        return X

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
        L = noise_factor(W, self.n_inputs)
        keys = self.outputs if outputs is None else as_keys(outputs)
        rows = [self._output_row(key) for key in keys]
        Ab, scale = self._balanced
        G = (self.B @ L) / scale[:, None] if self.n_states else np.zeros((0, L.shape[1]))
        return output_variances(Ab, scale, G, rows, L, self._decaying())

    # ---- conversions --------------------------------------------------------------------

    def to_scipy(self):
        """A ``scipy.signal.StateSpace`` with the same matrices (names are lost; rad/s)."""
        import scipy.signal

        return scipy.signal.StateSpace(*(np.array(M) for M in (self.A, self.B, self.C, self.D)))

    def to_control(self):
        """A python-control ``StateSpace`` with the state, input and output names.

        python-control works in **rad/s**: ``sys(1j * omega)`` with ``omega = 2 pi f`` equals
        ``frequency_response(f)`` (Hz) of this model.
        """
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
