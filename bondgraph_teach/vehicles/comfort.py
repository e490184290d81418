"""Comfort by ISO 2631-1:1997: the frequency weightings Wk (vertical) and Wd (horizontal),
with their band limiting, as state-space filters appended to a ride model, so the weighted
RMS acceleration comes from the same Lyapunov solution as the other RMS values; and the
vibration dose value of a simulated ride.

The weightings are products of second-order sections (ISO 2631-1:1997, annex A), with
p = j 2 pi f: band limiting ``Hh = p^2/(p^2 + w1 p/Q1 + w1^2)`` and
``Hl = w2^2/(p^2 + w2 p/Q2 + w2^2)`` (Q1 = Q2 = 1/sqrt 2), the acceleration-velocity
transition ``Ht = (1 + p/w3)/(1 + p/(Q4 w4) + p^2/w4^2)`` and the upward step
``Hs = (p^2 + w5 p/Q5 + w5^2)/(p^2 + w6 p/Q6 + w6^2)`` (Wk only; Hs -> (f5/f6)^2 = 1/2 at
low frequency, 1 at high frequency).

>>> round(float(abs(weighting_response("Wk", [1.0, 6.3])[0])), 3)
0.482
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from ..analysis import LinearModel
from ..core.errors import ParameterError
from ..inputs import roads
from .model import VehicleModel

Q_BAND = 1.0 / np.sqrt(2.0)

#: ISO 2631-1:1997, table A.2 (Hz and quality factors); ``None``: the section is absent
WEIGHTINGS = {
    "Wk": {"f1": 0.4, "f2": 100.0, "f3": 12.5, "f4": 12.5, "Q4": 0.63,
           "f5": 2.37, "Q5": 0.91, "f6": 3.35, "Q6": 0.91},
    "Wd": {"f1": 0.4, "f2": 100.0, "f3": 2.0, "f4": 2.0, "Q4": 0.63,
           "f5": None, "Q5": None, "f6": None, "Q6": None},
}


def _sections(name: str) -> list[tuple[np.ndarray, np.ndarray]]:
    """(numerator, denominator) polynomials in s of the weighting's sections."""
    if name not in WEIGHTINGS:
        raise ParameterError(f"unknown ISO 2631-1 weighting {name!r}; known: "
                             f"{', '.join(WEIGHTINGS)}")
    p = WEIGHTINGS[name]
    w = {k: 2 * np.pi * v for k, v in p.items() if k.startswith("f") and v is not None}
    out = [(np.array([1.0, 0.0, 0.0]), np.array([1.0, w["f1"] / Q_BAND, w["f1"] ** 2])),
           (np.array([w["f2"] ** 2]), np.array([1.0, w["f2"] / Q_BAND, w["f2"] ** 2])),
           (np.array([1.0 / w["f3"], 1.0]),
            np.array([1.0 / w["f4"] ** 2, 1.0 / (p["Q4"] * w["f4"]), 1.0]))]
    if p["f5"] is not None:
        out.append((np.array([1.0, w["f5"] / p["Q5"], w["f5"] ** 2]),
                    np.array([1.0, w["f6"] / p["Q6"], w["f6"] ** 2])))
    return out


def weighting_response(name: str, freqs_hz) -> np.ndarray:
    """The complex weighting ``W(j 2 pi f)`` (``abs`` of it is the standard's factor).

    >>> round(float(abs(weighting_response("Wd", [1.0])[0])), 3)
    1.011
    """
    s = 2j * np.pi * np.asarray(freqs_hz, dtype=float)
    H = np.ones_like(s)
    for num, den in _sections(name):
        H = H * np.polyval(num, s) / np.polyval(den, s)
    return H


@lru_cache(maxsize=8)
def weighting_filter(name: str) -> LinearModel:
    """The weighting as a LinearModel (input ``a``, output ``a_w``): its sections in series,
    each realised by ``scipy.signal.tf2ss`` (built once per name: LinearModels are
    read-only).

    >>> weighting_filter("Wk").n_states           # four second-order sections
    8
    """
    A = np.zeros((0, 0))
    B, C, D = np.zeros((0, 1)), np.zeros((1, 0)), np.ones((1, 1))
    for num, den in _sections(name):
        # imported here: scipy.signal is a third of `import bondgraph_teach` (0.4 of 1.3 s)
        from scipy import signal

        a, b, c, d = signal.tf2ss(num, den)
        n, k = A.shape[0], a.shape[0]
        A = np.block([[A, np.zeros((n, k))], [b @ C, a]])
        B = np.vstack([B, b @ D])
        C = np.hstack([d @ C, c])
        D = d @ D
    return LinearModel(A, B, C, D, states=[f"{name}_{i}" for i in range(A.shape[0])],
                       inputs=["a"], outputs=["a_w"], name=f"ISO 2631-1 {name}")


def append_weighting(lm: LinearModel, output: str, name: str = "Wk",
                     weighted: str | None = None) -> LinearModel:
    """``lm`` with the weighting driven by its output ``output``: the filter's states are
    appended and a new output ``weighted`` (default ``<output>_<name>``) added.

    >>> from bondgraph_teach.vehicles import quarter_car_2dof
    >>> append_weighting(quarter_car_2dof().linear(), "a_body").outputs[-1]
    'a_body_Wk'
    """
    if output not in lm.outputs:
        raise ParameterError(f"no output {output!r} to weight; outputs: {lm.outputs}")
    f = weighting_filter(name)
    i = lm.outputs.index(output)
    c, d = lm.C[i:i + 1], lm.D[i:i + 1]
    n, k = lm.n_states, f.n_states
    A = np.block([[lm.A, np.zeros((n, k))], [f.B @ c, f.A]])
    B = np.vstack([lm.B, f.B @ d])
    C = np.vstack([np.hstack([lm.C, np.zeros((lm.n_outputs, k))]), np.hstack([f.D @ c, f.C])])
    D = np.vstack([lm.D, f.D @ d])
    return LinearModel(A, B, C, D, (*lm.states, *f.states), lm.inputs,
                       (*lm.outputs, weighted or f"{output}_{name}"), name=lm.name)


def weighted_rms(model: VehicleModel, road_class: str | float = "C", speed: float = 20.0, *,
                 weightings: dict[str, str] | None = None, outputs: list[str] = (),
                 **options) -> dict[str, float]:
    """RMS of the weighted outputs (``{"a_body": "Wk"}`` by default; ``a_body_Wk``) and of
    ``outputs`` unweighted, on an ISO 8608 road, from one Lyapunov solution. ``options``
    go to :func:`~bondgraph_teach.vehicles.ride_random.random_road_model` (parameter
    overrides included).

    >>> from bondgraph_teach.vehicles import quarter_car_2dof
    >>> rms = weighted_rms(quarter_car_2dof(), "C", 20.0, outputs=["a_body"])
    >>> rms["a_body_Wk"] < rms["a_body"]
    True
    """
    from .ride_random import random_road_model

    lm = random_road_model(model, speed, **options)
    names = list(outputs)
    for output, name in (weightings or {"a_body": "Wk"}).items():
        lm = append_weighting(lm, output, name)
        names.append(f"{output}_{name}")
    return lm.mean_square_response(roads.white_velocity_intensity(road_class, speed),
                                   outputs=names).rms


def weighted_signal(t, a, name: str = "Wk") -> np.ndarray:
    """A sampled acceleration ``a(t)`` through the weighting (from rest).

    >>> t = np.linspace(0.0, 20.0, 20001)
    >>> aw = weighted_signal(t, np.sin(2 * np.pi * 6.3 * t))
    >>> round(float(np.abs(aw[-2000:]).max()), 2)          # the factor at 6.3 Hz
    1.05
    """
    return weighting_filter(name).time_response(np.asarray(t, float), np.asarray(a, float)).y[:, 0]


def vibration_dose_value(t, a_w) -> float:
    """VDV = (integral of a_w^4 dt)^(1/4), m/s^1.75 (ISO 2631-1, 6.3.2; trapezoid rule).

    >>> t = np.linspace(0.0, 8.0, 8001)
    >>> round(vibration_dose_value(t, np.ones_like(t)), 4)      # 8 ** 0.25
    1.6818
    """
    t, a_w = np.asarray(t, float), np.asarray(a_w, float)
    return float(np.trapezoid(a_w**4, t) ** 0.25)
