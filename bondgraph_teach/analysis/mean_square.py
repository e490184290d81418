"""Stationary mean squares of a linear model's outputs under white noise (Lyapunov equation),
``inf`` with a reason where the answer is unbounded.

>>> A, G = np.array([[-2.0]]), np.array([[np.sqrt(3.0)]])
>>> round(float(lyapunov_covariance(A, G)[0, 0]), 12)   # W / (2 a) with W = 3
0.75
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np
import scipy.linalg as sla

from ..core.errors import ParameterError
from .arguments import as_matrix
from .kernels import minimal, reachable_basis
from .modes import describe_pole, eigen_tolerances

__all__ = ["MeanSquare", "lyapunov_covariance", "noise_factor", "output_variances"]

_RANK = 1e-10  # Krylov directions smaller than this (relative to ||A||) are not reached


@dataclass(repr=False)
class MeanSquare:
    """Stationary mean squares of outputs under white noise.

    ``values[name]`` is ``E[y^2]`` (``inf`` when unbounded, with ``reasons[name]`` saying why);
    ``rms`` holds the square roots; ``covariance`` is the state covariance ``P`` (``None`` when
    the noise excites a mode that does not decay).

    >>> MeanSquare({"z": 4.0}).rms
    {'z': 2.0}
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


def lyapunov_covariance(A: np.ndarray, G: np.ndarray) -> np.ndarray:
    """Stationary covariance P of x' = A x + G w, E[w w^T] = I delta (A Hurwitz)."""
    if A.shape[0] == 0:
        return np.zeros((0, 0))
    P = sla.solve_continuous_lyapunov(A, -G @ G.T)
    return 0.5 * (P + P.T)


def noise_factor(W: Any, m: int) -> np.ndarray:
    """A matrix L with L L^T = W, checking that W is a valid noise intensity.

    >>> noise_factor(4.0, 1)
    array([[2.]])
    """
    Wa = as_matrix(W, "W")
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


def output_variances(Ab: np.ndarray, scale: np.ndarray, G: np.ndarray, rows: list,
                     L: np.ndarray, decaying: bool) -> MeanSquare:
    """Mean squares of ``y = c x + d w`` for ``x' = A x + B L w``, ``E[w w^T] = I delta``.

    Solved in balanced coordinates ``A_b = S^-1 A S`` (``S = diag(scale)``, ``G = S^-1 B L``);
    ``rows`` holds ``(name, c, d)``. ``decaying`` says every pole decays: then the whole
    space is solved at once (no rank decisions); otherwise only the part the noise reaches.

    >>> ms = output_variances(np.array([[-2.0]]), np.ones(1), np.ones((1, 1)),
    ...                       [("x", np.ones(1), np.zeros(1))], np.ones((1, 1)), True)
    >>> ms["x"]
    0.25
    """
    size = float(np.linalg.norm(Ab, 1)) if Ab.size else 0.0
    if decaying:
        Qr, Ar, Gr, stable = np.eye(Ab.shape[0]), Ab, G, True
    else:
        Qr = reachable_basis(Ab, G, _RANK * size)
        Ar = Qr.T @ Ab @ Qr
        lam, _, tol = eigen_tolerances(Ar, size)
        Gr, stable = Qr.T @ G, bool(np.all(lam.real < -tol))
    Pb = Qr @ lyapunov_covariance(Ar, Gr) @ Qr.T if stable else None
    values: dict[str, float] = {}
    reasons: dict[str, str] = {}
    for name, c, d in rows:
        cb = c * scale
        if float(d @ L @ L.T @ d) > 0:
            values[name] = np.inf
            reasons[name] = "white noise fed straight through D (infinite variance)"
        elif Pb is not None:
            values[name] = max(float(cb @ Pb @ cb), 0.0)
        else:
            values[name], reason = _seen_variance(Ar, Gr, cb @ Qr, size)
            if reason:
                reasons[name] = f"the output sees {reason} that the noise excites"
    P = None if Pb is None else scale[:, None] * Pb * scale[None, :]
    return MeanSquare(values, reasons, P)


def _seen_variance(Ar, Gr, cr, size: float) -> tuple[float, str]:
    """Variance of y = cr x for x' = Ar x + Gr w, or (inf, what diverges)."""
    Am, Gm, cm = minimal(Ar, Gr, cr[None, :], _RANK * size)
    if Am.shape[0] == 0:
        return 0.0, ""
    poles, _, tol = eigen_tolerances(Am, size)
    marginal = [describe_pole(lam, t) for lam, t in zip(poles, tol, strict=True)
                if lam.real >= -t]
    if marginal:
        return np.inf, " and ".join(sorted(set(marginal)))
    P = lyapunov_covariance(Am, Gm)
    return max(float(cm[0] @ P @ cm[0]), 0.0), ""
