"""A pure time delay as a linear model: the [N/N] Pade approximant of ``exp(-s tau)`` as a
balanced cascade of all-pass sections, and the series connection of two state spaces.

>>> A, B, C, D = pade_delay(0.1, 1)     # (1 - s tau/2)/(1 + s tau/2)
>>> round(A.item(), 9), D.item()
(-20.0, -1.0)
"""

from __future__ import annotations

import math

import numpy as np

from ..core.errors import ParameterError
from ..core.values import as_number

__all__ = ["cascade", "pade_delay"]

StateSpace = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def _allpass_section(poles: np.ndarray) -> StateSpace:
    """Balanced realisation of one all-pass section prod (-s - p)/(s - p) (gramians = I).

    A first-order section (a - s)/(a + s), a = -p: A = -a, B = C = sqrt(2a), D = -1.
    A second-order section (s^2 - 2 sig s + w0^2)/(s^2 + 2 sig s + w0^2):
    A = [[-2 sig, w0], [-w0, 0]], B = [2 sqrt(sig), 0]^T, C = -B^T, D = 1.
    Both satisfy A + A^T + B B^T = 0 and C = -D B^T, the balanced all-pass conditions.
    """
    if poles.size == 1:
        a = -poles[0].real
        b = math.sqrt(2.0 * a)
        return np.array([[-a]]), np.array([[b]]), np.array([[b]]), np.array([[-1.0]])
    sigma, w0 = -poles[0].real, abs(poles[0])
    b = 2.0 * math.sqrt(sigma)
    a_matrix = np.array([[-2.0 * sigma, w0], [-w0, 0.0]])
    b_column = np.array([[b], [0.0]])
    return a_matrix, b_column, -b_column.T, np.array([[1.0]])


def cascade(first: StateSpace, second: StateSpace) -> StateSpace:
    """Series connection (A, B, C, D): the output of ``first`` drives ``second``.

    >>> gain = (np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.array([[2.0]]))
    >>> cascade(gain, gain)[3]
    array([[4.]])
    """
    a1, b1, c1, d1 = first
    a2, b2, c2, d2 = second
    a = np.block([[a1, np.zeros((a1.shape[0], a2.shape[1]))], [b2 @ c1, a2]])
    return a, np.vstack([b1, b2 @ d1]), np.hstack([d2 @ c1, c2]), d2 @ d1


def pade_delay(tau: float, order: int) -> StateSpace:
    """State space (A, B, C, D) of the [order/order] Pade approximant of exp(-s tau).

    The approximant is the all-pass Q(-s tau)/Q(s tau) with Q(x) proportional to the reverse
    Bessel polynomial theta_N(x/2); its poles are 2 p_k/tau, p_k the roots of theta_N, which
    are the poles of the delay-normalised Bessel filter (``scipy.signal.bessel``, computed
    by SciPy to machine precision at any order). No polynomial coefficients are formed.
    The realisation is a cascade of balanced first- and second-order all-pass sections;
    the cascade is itself balanced (both gramians are the identity), so it stays
    well-conditioned at high order (tested to order 20). The magnitude is 1 at every
    frequency; the phase error is at most its leading term (N!)^2/((2N)! (2N+1)!)
    (omega tau)^(2N+1), which stays below 1e-6 up to omega tau = 0.023 (N = 1), 2.3 (5),
    8.0 (10) and 21.5 (20). ``tau = 0`` gives the identity (no states).
    """
    tau = as_number(tau, "tau", nonnegative=True, unit=" s")
    if isinstance(order, bool) or not isinstance(order, (int, np.integer)) or order < 1:
        raise ParameterError(f"order must be a positive integer, got {order!r}")
    if tau == 0.0:
        return np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
    # imported here: scipy.signal is a third of `import bondgraph_teach` (0.4 of 1.3 s)
    from scipy import signal

    _, bessel_poles, _ = signal.bessel(int(order), 1.0, analog=True, norm="delay", output="zpk")
    with np.errstate(over="ignore"):
        poles = 2.0 * bessel_poles / tau
    if not np.all(np.isfinite(poles)):
        raise ParameterError(f"tau = {tau!r} s is too small: the Pade poles 2 p_k / tau overflow")
    scale = np.max(np.abs(poles))
    real = poles[np.abs(poles.imag) <= 1e-12 * scale]
    upper = poles[poles.imag > 1e-12 * scale]
    sections = [np.array([p.real]) for p in real] + [np.array([p, p.conj()]) for p in upper]
    system = _allpass_section(sections[0])
    for section in sections[1:]:
        system = cascade(system, _allpass_section(section))
    return system
