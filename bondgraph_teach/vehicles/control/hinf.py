"""H2 and H-infinity synthesis on a ride model's actuators with python-control
(``control.h2syn``, ``control.hinfsyn``), which need slycot (an optional extra:
``pip install slycot``; :func:`have_slycot` says whether it is there).

The generalised plant: disturbances ``w`` = road velocity and a small noise on each
measured state; performance outputs ``z`` = the weighted outputs (as for LQR, each scaled
by the square root of its weight) and the weighted actuator force; measurements ``y`` = the
states plus ``noise`` times the noise. The controller is dynamic (as many states as the
plant); the closed loop is returned as a LinearModel with the road input only.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np

from ...analysis import LinearModel
from ...core.errors import ParameterError
from ..model import VehicleModel
from .closed_loop import actuators, road_inputs


def have_slycot() -> bool:
    """Whether slycot (needed by ``control.h2syn`` / ``hinfsyn``) can be imported."""
    try:
        import slycot  # noqa: F401
    except ImportError:
        return False
    return True


def generalised_plant(lm: LinearModel, acts: list[str], roads: list[str],
                      weights: Mapping[str, float], force_weight: float, noise: float):
    """``control.StateSpace`` of the generalised plant (w, u) -> (z, y)."""
    import control

    n = lm.n_states
    ia, ir = [lm.inputs.index(a) for a in acts], [lm.inputs.index(r) for r in roads]
    rows = [lm.outputs.index(y) for y in weights]
    scale = np.sqrt(np.array([float(weights[y]) for y in weights]))[:, None]
    Cz = np.vstack([scale * lm.C[rows], np.zeros((len(acts), n))])
    Dzw = np.hstack([np.vstack([scale * lm.D[np.ix_(rows, ir)], np.zeros((len(acts), len(ir)))]),
                     np.zeros((len(rows) + len(acts), n))])
    Dzu = np.vstack([scale * lm.D[np.ix_(rows, ia)], np.sqrt(force_weight) * np.eye(len(acts))])
    B = np.hstack([lm.B[:, ir], np.zeros((n, n)), lm.B[:, ia]])
    C = np.vstack([Cz, np.eye(n)])
    D = np.block([[Dzw, Dzu],
                  [np.zeros((n, len(ir))), noise * np.eye(n), np.zeros((n, len(acts)))]])
    return control.ss(lm.A, B, C, D)


def synthesise(model: VehicleModel, weights: Mapping[str, float], force_weight: float = 1e-8,
               *, method: str = "hinf", noise: float = 1e-3, **overrides: float):
    """``(controller, closed_loop_linear_model)`` of an H2 (``method="h2"``) or H-infinity
    (``"hinf"``) design on an active ride model; raises ParameterError without slycot."""
    import control

    if not have_slycot():
        raise ParameterError("H2/H-infinity synthesis needs slycot: pip install slycot")
    if method not in ("h2", "hinf"):
        raise ParameterError(f"method must be 'h2' or 'hinf', got {method!r}")
    lm = model.linear(**overrides)
    acts, roads = actuators(model), road_inputs(model)
    P = generalised_plant(lm, acts, roads, weights, force_weight, noise)
    n = lm.n_states
    if method == "h2":
        K = control.h2syn(P, n, len(acts))
    else:
        K, _, _, _ = control.hinfsyn(P, n, len(acts))
    return K, _close(lm, acts, roads, K)


def _close(lm: LinearModel, acts, roads, K) -> LinearModel:
    """Plant (road and actuator inputs, all outputs) with u = K(s) x, noise-free."""
    ia, ir = [lm.inputs.index(a) for a in acts], [lm.inputs.index(r) for r in roads]
    Ak, Bk, Ck, Dk = (np.atleast_2d(np.asarray(M, dtype=float)) for M in (K.A, K.B, K.C, K.D))
    nk = Ak.shape[0]
    Ba, Br = lm.B[:, ia], lm.B[:, ir]
    A = np.block([[lm.A + Ba @ Dk, Ba @ Ck], [Bk, Ak]])
    B = np.vstack([Br, np.zeros((nk, len(ir)))])
    Da = lm.D[:, ia]
    C = np.hstack([lm.C + Da @ Dk, Da @ Ck])
    states = (*lm.states, *(f"k{i}" for i in range(nk)))
    return LinearModel(A, B, C, lm.D[:, ir], states, roads, lm.outputs,
                       name=f"{lm.name}, dynamic controller")
