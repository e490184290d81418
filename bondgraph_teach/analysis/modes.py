"""Modes of a linear model: eigenvalues with the accuracy each one is known to, their
classification (oscillatory pair, real pole, zero pole), natural frequencies, damping
ratios and mode shapes.

Whether a pole is zero, or sits on the imaginary axis, is decided per eigenvalue, against
its own first-order error bound ``eps ||A|| / |y^H x|`` (``x``, ``y`` its unit right and left
eigenvectors): a single threshold relative to ``||A||`` would call the 1 Hz body bounce of a
quarter car with a 1e-6 kg wheel (``||A||`` ~ 1e9) a zero pole.

>>> lam, _, tol = eigen_tolerances(np.array([[-1e9, 0.0], [0.0, -1.0]]))
>>> bool(np.all(np.abs(lam) > tol))         # -1 is far above its error next to -1e9
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

__all__ = ["LARGEST_TOLERANCE", "Mode", "classify_modes", "describe_pole", "eigen_tolerances"]

# A pole must clear this many times its first-order error bound to count as nonzero (or off
# the imaginary axis): the bound is a first-order estimate, not a guarantee.
_SAFETY = 1e3
# The largest tolerance, relative to ||A||: the bound of a (nearly) defective eigenvalue is
# huge or infinite, and its true error is of order sqrt(eps) ||A||. Callers screen with it
# before paying for the left eigenvectors.
LARGEST_TOLERANCE = 1e-7
# |Im lambda| / |lambda| above this makes a complex pair, not two real poles.
_OSCILLATORY = 1e-7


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


def eigen_tolerances(A: np.ndarray, size: float | None = None
                     ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(eigenvalues, unit right eigenvectors, tolerance of each eigenvalue) of a square A.

    Give it a balanced matrix: the bound ``eps size / |y^H x|`` is then close to the true
    error. ``size`` defaults to ``||A||_1``; a part of a larger model (a minimal
    realisation) must pass the larger model's norm, since its entries carry that model's
    rounding errors. A 0 x 0 matrix gives empty arrays.

    >>> _, _, tol = eigen_tolerances(np.array([[0.0, 1.0], [0.0, 0.0]]))  # a Jordan block
    >>> tol.tolist()                        # the cap, 1e-7 ||A||_1
    [1e-07, 1e-07]
    """
    if A.shape[0] == 0:
        return np.zeros(0, complex), np.zeros((0, 0), complex), np.zeros(0)
    lam, left, right = sla.eig(A, left=True, right=True)
    size = float(np.linalg.norm(A, 1)) if size is None else size
    alignment = np.abs(np.sum(left.conj() * right, axis=0))  # |y^H x|, 0 when defective
    with np.errstate(divide="ignore"):
        bound = _SAFETY * np.finfo(float).eps * size / alignment
    return lam, right, np.minimum(bound, LARGEST_TOLERANCE * size)


def classify_modes(lam: np.ndarray, vectors: np.ndarray, tol: np.ndarray,
                   states: tuple[str, ...]) -> list[Mode]:
    """One :class:`Mode` per oscillatory pair and per real pole, by ascending frequency.

    ``vectors`` are the right eigenvectors over ``states``; ``tol`` from
    :func:`eigen_tolerances`.

    >>> lam, V, tol = eigen_tolerances(np.array([[-0.2, -1.0], [1.0, 0.0]]))
    >>> [f"{m.frequency_hz:.4f}" for m in classify_modes(lam, V, tol, ("p", "q"))]
    ['0.1592']
    """
    found = []
    for j, value in enumerate(lam):
        oscillatory = bool(
            abs(value) > tol[j] and abs(value.imag) > max(tol[j], _OSCILLATORY * abs(value))
        )
        if oscillatory and value.imag < 0:
            continue  # the conjugate of a pair already kept
        if not oscillatory:
            value = complex(0.0 if abs(value) <= tol[j] else value.real, 0.0)
        found.append(_mode(complex(value), vectors[:, j], oscillatory, states))
    found.sort(key=lambda mode: (mode.frequency_hz, mode.eigenvalue.real))
    return found


def _mode(value: complex, vector: np.ndarray, oscillatory: bool, states) -> Mode:
    size = abs(value)
    biggest = int(np.argmax(np.abs(vector)))
    shape = vector / vector[biggest]
    shape[biggest] = 1.0
    return Mode(
        eigenvalue=value,
        frequency_hz=size / (2 * np.pi),
        damped_frequency_hz=abs(value.imag) / (2 * np.pi) if oscillatory else 0.0,
        damping_ratio=float(-value.real / size) if size > 0 else 0.0,
        oscillatory=oscillatory,
        shape=shape,
        dominant_state=states[biggest],
    )


def describe_pole(lam: complex, tol: float) -> str:
    """What a pole that does not decay is, in words.

    >>> describe_pole(0.0, 1e-9), describe_pole(2j * np.pi, 1e-9)
    ('an integrating (zero-eigenvalue) mode', 'an undamped mode at 1 Hz')
    """
    lam = complex(lam)
    if abs(lam) <= tol:
        return "an integrating (zero-eigenvalue) mode"
    if lam.real > tol:
        return f"an unstable mode (lambda = {lam.real:.4g}{lam.imag:+.4g}j)"
    return f"an undamped mode at {abs(lam.imag) / (2 * np.pi):.4g} Hz"
