"""What a response is: :class:`TimeResponse`, the samples of a linear or simulated time
response, and the magnitude and phase of a frequency response.

>>> r = TimeResponse(np.array([0.0, 1.0]), np.array([[1.0], [2.0]]), np.zeros((2, 0)),
...                  np.zeros((2, 0)), states=("x",))
>>> r["x"]
array([1., 2.])
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..core.errors import ParameterError

__all__ = ["TimeResponse", "magnitude", "phase"]


@dataclass(repr=False)
class TimeResponse:
    """Samples of a time response: ``t``, states ``x`` (len(t) x n), outputs ``y``, inputs ``u``.

    ``response["name"]`` is the column of the output, state or input of that name (outputs
    first). The linear model's exact responses and :func:`~bondgraph_teach.analysis.simulate`
    both return one; a simulation also fills ``method``, ``nfev``, ``njev`` and the solver's
    ``message`` (``success`` is always true: a failed integration raises instead).
    """

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    u: np.ndarray
    states: tuple[str, ...] = ()
    outputs: tuple[str, ...] = ()
    inputs: tuple[str, ...] = ()
    success: bool = True
    message: str = ""
    nfev: int = 0
    njev: int = 0
    method: str = ""
    info: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        for names, values in ((self.outputs, self.y), (self.states, self.x),
                              (self.inputs, self.u)):
            if name in names:
                return values[:, list(names).index(name)]
        if name == "t":
            return self.t
        known = ", ".join((*self.outputs, *self.states, *self.inputs))
        raise ParameterError(f"no output, state or input named {name!r}; known names: {known}")

    def __repr__(self) -> str:
        span = f"t = {self.t[0]:.4g}..{self.t[-1]:.4g} s" if len(self.t) else "no samples"
        solver = f"{self.method}, {self.nfev} rhs evaluations, " if self.method else ""
        return (
            f"TimeResponse({solver}{len(self.t)} samples, {span}; states {list(self.states)}, "
            f"outputs {list(self.outputs)})"
        )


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
