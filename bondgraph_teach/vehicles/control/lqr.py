"""LQR on a ride model's actuators: minimise the stationary mean of a weighted sum of
squared outputs (body acceleration, suspension travel, tyre deflection...) plus the squared
actuator forces. The outputs depend on the forces too (``a_body`` does), so the cost has
cross terms: ``z = C_z x + D_z u`` gives ``Q = C_z' W C_z``, ``N = C_z' W D_z``,
``R = D_z' W D_z + r I``; ``control.lqr(A, B, Q, R, N)`` (python-control) solves it.

>>> from bondgraph_teach.vehicles.quarter_car import quarter_car_2dof
>>> from bondgraph_teach.vehicles.control import closed_loop
>>> law = lqr({"a_body": 1.0, "susp": 1e4, "tyre": 1e5}, force_weight=1e-6)
>>> car = closed_loop(quarter_car_2dof(active=True), law)
>>> bool(np.all(car.linear().eigenvalues().real < 0))
True
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import numpy as np
import scipy.linalg as sla

from ...analysis import LinearModel
from ...core.errors import ParameterError
from .closed_loop import Law


@dataclass
class LQRProblem:
    """The matrices of the LQR problem on the actuator inputs."""

    A: np.ndarray
    B: np.ndarray
    Q: np.ndarray
    R: np.ndarray
    N: np.ndarray


def lqr_problem(lm: LinearModel, weights: Mapping[str, float], force_weight: float,
                actuator_inputs: list[str] | None = None) -> LQRProblem:
    """``A``, ``B`` (actuator columns), ``Q``, ``R``, ``N`` of the cost
    ``sum_y w_y y^2 + force_weight sum_a u_a^2``.

    >>> from bondgraph_teach.vehicles.quarter_car import quarter_car_2dof
    >>> pb = lqr_problem(quarter_car_2dof(active=True).linear(), {"a_body": 1.0}, 0.0)
    >>> bool(np.isclose(pb.R[0, 0], 1 / 300**2))     # (1/ms)^2: a force is an acceleration
    True
    """
    acts = actuator_inputs or [u for u in lm.inputs if u.startswith("F_a")]
    cols = [lm.inputs.index(a) for a in acts]
    rows = []
    for name in weights:
        if name not in lm.outputs:
            raise ParameterError(f"LQR weight on {name!r}: no such output; outputs: "
                                 f"{lm.outputs}")
        rows.append(lm.outputs.index(name))
    W = np.diag([float(weights[n]) for n in weights])
    if np.any(np.diag(W) < 0) or force_weight < 0:
        raise ParameterError("LQR weights must not be negative")
    Cz, Dz = lm.C[rows], lm.D[np.ix_(rows, cols)]
    return LQRProblem(np.array(lm.A), lm.B[:, cols], Cz.T @ W @ Cz, Dz.T @ W @ Dz
                      + force_weight * np.eye(len(cols)), Cz.T @ W @ Dz)


def conserved_directions(A: np.ndarray, B: np.ndarray) -> np.ndarray:
    """Orthonormal ``w`` with ``w' A = 0`` and ``w' B = 0``: combinations of states that no
    input moves (an anti-roll bar's twist minus its suspensions' difference). They put an
    uncontrollable eigenvalue 0 on the imaginary axis, where the Riccati equation has no
    stabilising solution, so :func:`lqr_gain` designs on their complement.

    >>> conserved_directions(np.zeros((2, 2)), np.array([[1.0], [0.0]])).ravel()
    array([0., 1.])
    """
    return sla.null_space(np.hstack([A, B]).T, rcond=1e-10)


def lqr_gain(problem: LQRProblem) -> np.ndarray:
    """K of ``u = -K x`` from python-control's ``lqr``, designed on the states the inputs
    can move (see :func:`conserved_directions`; K is 0 along the conserved ones)."""
    import control

    A, B, Q, N = problem.A, problem.B, problem.Q, problem.N
    W = conserved_directions(A, B)
    V = sla.null_space(W.T, rcond=1e-10) if W.size else np.eye(A.shape[0])
    Qr = V.T @ Q @ V
    # method="scipy": slycot's solver (when installed) refuses the full car with body-only
    # weights as "poorly scaled"; SciPy's solves it (closed-loop max Re(lambda) = -1.04)
    K, _, _ = control.lqr(V.T @ A @ V, V.T @ B, 0.5 * (Qr + Qr.T), problem.R, V.T @ N,
                          method="scipy")
    return np.asarray(K) @ V.T


def lqr(weights: Mapping[str, float], force_weight: float = 0.0) -> Law:
    """A feedback law: the LQR gain for these output weights, designed again for every
    parameter set the closed loop is asked about (a slider moves the design)."""
    def law(lm: LinearModel, values: dict) -> np.ndarray:
        return lqr_gain(lqr_problem(lm, weights, force_weight))
    return law
