"""The numerical kernels of linear time-invariant models, as pure functions of arrays: the
Schur resolvent (frequency responses), the first-order-hold recursion (time responses) and
the Krylov staircase (reachable, observable, minimal parts).

Both responses are computed in the coordinates ``w = Z^H S^-1 x`` of the complex Schur form
``S^-1 A S = Z T Z^H`` of the balanced matrix: ``(sI - T)`` and ``exp(T dt)`` are triangular,
so both reduce to back substitutions that stay accurate even when the eigenvectors are
nearly parallel (no eigenvector inverse).

>>> T, Z = np.array([[-1.0 + 0j]]), np.eye(1, dtype=complex)
>>> schur_resolvent(T, Z, np.ones(1), np.array([[-1.0]]), np.array([0j]), np.ones(1))
array([[1.+0.j]])
"""

from __future__ import annotations

import numpy as np
import scipy.linalg as sla

__all__ = [
    "foh_matrices", "minimal", "reachable_basis", "schur_resolvent", "triangular_recursion",
    "triangular_solve",
]


def reachable_basis(A: np.ndarray, B: np.ndarray, tol: float) -> np.ndarray:
    """Orthonormal basis of the Krylov space span{B, AB, A^2 B, ...} (a staircase algorithm).

    >>> reachable_basis(np.diag([-1.0, -2.0]), np.array([[1.0], [0.0]]), 1e-12).shape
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


def minimal(A: np.ndarray, B: np.ndarray, C: np.ndarray, tol: float):
    """A minimal realisation (reachable and observable part) of (A, B, C).

    >>> Am, Bm, Cm = minimal(np.diag([-1.0, -2.0]), np.ones((2, 1)), np.array([[1.0, 0.0]]),
    ...                      1e-12)
    >>> Am.round(12).tolist()
    [[-1.0]]
    """
    Qr = reachable_basis(A, B, tol)
    Ar, Br, Cr = Qr.T @ A @ Qr, Qr.T @ B, C @ Qr
    Qo = reachable_basis(Ar.T, Cr.T, tol)
    return Qo.T @ Ar @ Qo, Qo.T @ Br, Cr @ Qo


def triangular_solve(T: np.ndarray, Y: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Rows z_i = (s_i I - T)^-1 y_i for upper triangular T: back substitution over all s.

    Row k of (sI - T) z = y reads (s - T[k, k]) z_k - sum_{j>k} T[k, j] z_j = y_k.

    >>> triangular_solve(np.array([[-1.0, 1.0], [0.0, -2.0]]), np.ones((1, 2)), np.zeros(1))
    array([[1.5+0.j, 0.5+0.j]])
    """
    n = T.shape[0]
    Y = np.asfortranarray(Y)  # the loop reads and writes columns
    z = np.empty((s.size, n), complex, order="F")
    for k in range(n - 1, -1, -1):
        z[:, k] = (Y[:, k] + z[:, k + 1 :] @ T[k, k + 1 :]) / (s - T[k, k])
    return z


def schur_resolvent(T, Z, scale, A, s: np.ndarray, b: np.ndarray) -> np.ndarray:
    """X[i] = (s_i I - A)^-1 b for every s_i (rows), by back substitution in Schur form.

    ``(T, Z)`` is the Schur form of the balanced ``S^-1 A S``, ``S = diag(scale)``. One step
    of iterative refinement with the original A brings the result close to a dense LU solve
    per frequency, also where |H| is many decades below its peak.
    """
    to_w = Z.conj().T / scale[None, :]  # w = Z^H S^-1 x
    from_w = scale[:, None] * Z
    X = triangular_solve(T, np.broadcast_to(to_w @ b, (s.size, b.size)), s) @ from_w.T
    residual = b[None, :] - s[:, None] * X + X @ A.T
    return X + triangular_solve(T, residual @ to_w.T, s) @ from_w.T


def foh_matrices(A: np.ndarray, B: np.ndarray, dt: float):
    """(Phi, G0, G1): x[k+1] = Phi x[k] + G0 u[k] + G1 (u[k+1] - u[k]) for a step dt.

    The matrix exponential of ``[[A, B, 0], [0, 0, I], [0, 0, 0]] dt``: exact for an input
    linear between the samples (first-order hold).

    >>> Phi, G0, G1 = foh_matrices(np.array([[-1.0]]), np.array([[1.0]]), 1.0)
    >>> print(f"{Phi[0, 0]:.6f} {G0[0, 0]:.6f} {G1[0, 0]:.6f}")   # e^-1, 1 - e^-1, e^-1
    0.367879 0.632121 0.367879
    """
    n, m = B.shape
    M = np.zeros((n + 2 * m, n + 2 * m))
    M[:n, :n] = A * dt
    M[:n, n : n + m] = B * dt
    M[n : n + m, n + m :] = np.eye(m)
    E = sla.expm(M)
    return E[:n, :n], E[:n, n : n + m], E[:n, n + m :]


def triangular_recursion(Z, scale, Phi, forcing, x0) -> np.ndarray:
    """x[k+1] = Phi x[k] + g[k] for all k, in Schur coordinates w = Z^H S^-1 x.

    There E = Z^H S^-1 Phi S Z = exp(T dt) is upper triangular, so the last coordinate is a
    scalar first-order recursion, and each one above it is a scalar recursion driven by
    the ones below, already known over the whole grid: one ``lfilter`` call (C loop) per
    state instead of a Python loop over time.

    >>> X = triangular_recursion(np.eye(1), np.ones(1), np.array([[0.5]]), np.ones((2, 1)),
    ...                          np.array([4.0]))
    >>> X.ravel().tolist()                  # 4, 0.5 * 4 + 1, 0.5 * 3 + 1
    [4.0, 3.0, 2.5]
    """
    n = Phi.shape[0]
    to_w = Z.conj().T / scale[None, :]
    from_w = scale[:, None] * Z
    E = np.triu(to_w @ Phi @ from_w)
    samples = np.empty((forcing.shape[0] + 1, n))
    samples[0], samples[1:] = x0, forcing
    projected = np.vstack([to_w.real, to_w.imag]) @ samples.T  # real products are cheaper
    W = projected[:n] + 1j * projected[n:]  # (n, K): one contiguous row per coordinate
    lfilter = _lfilter()
    for k in range(n - 1, -1, -1):
        if k < n - 1:
            W[k, 1:] += E[k, k + 1 :] @ W[k + 1 :, :-1]
        W[k] = lfilter([1.0], [1.0, -E[k, k]], W[k])
    # contiguous real and imaginary parts: strided views would miss the BLAS fast path
    re, im = np.ascontiguousarray(W.real), np.ascontiguousarray(W.imag)
    return re.T @ np.real(from_w).T - im.T @ np.imag(from_w).T


def _lfilter():
    # scipy.signal takes seconds to import on a loaded machine; only this path needs it.
    from scipy.signal import lfilter

    return lfilter
