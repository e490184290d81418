"""`VehicleModel`: a vehicle's bond graph with its default parameters and named outputs.

A builder in :mod:`bondgraph_teach.vehicles` returns one. The equations are derived from
the graph once (and cached); :meth:`VehicleModel.linear` then only substitutes numbers,
which is what sliders call.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> m = VehicleModel("msd", mass_spring_damper(), {"m": 1.0, "k": 100.0, "c": 2.0},
...                  outputs={"x_rate": ("flow", "mass")}, positive=("m", "k"))
>>> round(float(m.linear().natural_frequencies()[0]), 3)
1.592
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

from ..core.errors import ParameterError
from ..core.graph import BondGraph


@dataclass
class VehicleModel:
    """A bond graph plus what a designer needs to use it.

    ``positive`` names parameters that must be > 0 (masses, inertias, lengths, tyre
    stiffness), ``nonnegative`` those that may be zero (damping, anti-roll bars).
    """

    name: str
    graph: BondGraph
    defaults: dict[str, float]
    outputs: dict[str, Any] = field(default_factory=dict)
    positive: tuple[str, ...] = ()
    nonnegative: tuple[str, ...] = ()
    units: dict[str, str] = field(default_factory=dict)
    description: dict[str, str] = field(default_factory=dict)
    citation: str = ""
    inputs: tuple[str, ...] = ()
    info: dict[str, Any] = field(default_factory=dict)
    _equations: Any = field(default=None, repr=False)
    _linear_cache: dict = field(default_factory=dict, repr=False)

    def equations(self):
        """The state equations derived from the graph (derived once, then cached)."""
        if self._equations is None:
            from ..equations.derivation import state_equations

            self._equations = state_equations(
                self.graph, outputs=self.outputs, inputs=list(self.inputs) or None
            )
        return self._equations

    def parameters(self, **overrides: float) -> dict[str, float]:
        """Defaults updated with ``overrides``, checked: unknown names and impossible values
        raise :class:`~bondgraph_teach.core.errors.ParameterError` naming the parameter."""
        values = dict(self.defaults)
        for name, value in overrides.items():
            if name not in values:
                raise ParameterError(
                    f"{self.name}: unknown parameter {name!r}; the parameters are "
                    + ", ".join(sorted(values))
                )
            values[name] = value
        for name, value in values.items():
            try:
                x = float(value)
            except (TypeError, ValueError):
                raise ParameterError(f"{self.name}: parameter {name} = {value!r} is not a number") \
                    from None
            if not math.isfinite(x):
                raise ParameterError(f"{self.name}: parameter {name} = {value!r} is not finite")
            if name in self.positive and x <= 0:
                raise ParameterError(f"{self.name}: parameter {name} must be positive, got {x:g}"
                                     + self._unit(name))
            if name in self.nonnegative and x < 0:
                raise ParameterError(f"{self.name}: parameter {name} must not be negative, "
                                     f"got {x:g}" + self._unit(name))
            values[name] = x
        return values

    def _unit(self, name: str) -> str:
        return f" {self.units[name]}" if name in self.units else ""

    def linear(self, **overrides: float):
        """The numeric :class:`~bondgraph_teach.analysis.linear.LinearModel` for these parameters.

        The last few are kept: analyses called one after the other with the same values (a
        slider update) share one LinearModel and its eigen-decomposition. LinearModel's
        matrices are read-only, so sharing is safe.
        """
        values = self.parameters(**overrides)
        key = tuple(sorted(values.items()))
        if key not in self._linear_cache:
            eq = self.equations()
            used = {p.name for p in eq.parameters}
            if len(self._linear_cache) >= 8:
                self._linear_cache.pop(next(iter(self._linear_cache)))
            self._linear_cache[key] = eq.linear({k: v for k, v in values.items() if k in used})
        return self._linear_cache[key]
