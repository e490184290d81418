"""`VehicleModel`: a vehicle's bond graph with its default parameters and named outputs.

A builder in :mod:`bondgraph_teach.vehicles` returns one. The equations are derived from
the graph once and cached on the graph (:meth:`~bondgraph_teach.core.graph.BondGraph.derived`),
so editing ``model.graph`` gives new ones; :meth:`VehicleModel.linear` then only substitutes
numbers, which is what sliders call.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> m = VehicleModel("msd", mass_spring_damper(), {"m": 1.0, "k": 100.0, "c": 2.0},
...                  outputs={"x_rate": ("flow", "mass")}, positive=("m", "k"))
>>> round(float(m.linear().natural_frequencies()[0]), 3)
1.592
"""

from __future__ import annotations

import copy
from collections import OrderedDict
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field, replace
from typing import Any

from ..core.errors import ParameterError
from ..core.graph import BondGraph
from ..core.values import as_number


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
    _linear_cache: OrderedDict = field(default_factory=OrderedDict, repr=False)

    def equations(self):
        """The state equations derived from the graph, cached on the graph until it (or
        the outputs or inputs asked for) changes.

        >>> from bondgraph_teach.teaching.examples import mass_spring_damper
        >>> m = VehicleModel("msd", mass_spring_damper(), {"m": 1.0, "k": 100.0, "c": 2.0})
        >>> m.equations() is m.equations()
        True
        >>> _ = m.graph.add("R", "c2", id="extra"); _ = m.graph.connect("J", "extra")
        >>> [p.name for p in m.equations().parameters]
        ['c', 'c2', 'k', 'm']
        """
        return self.graph.derived(self._equations_key(), self._derive_equations)

    def _equations_key(self) -> tuple:
        return ("vehicle equations", _hashable(self.outputs), tuple(self.inputs))

    def _derive_equations(self):
        from ..equations import state_equations

        return state_equations(self.graph, outputs=self.outputs,
                               inputs=list(self.inputs) or None)

    def _shared_results(self) -> Iterator[tuple[Any, Callable[[], Any]]]:
        """``(key, compute)`` of the graph-derived results a :meth:`copy` starts with."""
        yield self._equations_key(), self._derive_equations

    def copy(self, **changes: Any) -> VehicleModel:
        """An independent model: its own graph (a copy), defaults, outputs and info, with
        ``changes`` applied; it starts with this model's derived equations (derived now if
        they were not), which stay its own until its graph is edited.

        >>> from bondgraph_teach.teaching.examples import mass_spring_damper
        >>> m = VehicleModel("msd", mass_spring_damper(), {"m": 1.0, "k": 100.0, "c": 2.0})
        >>> twin = m.copy(); twin.equations() is m.equations()
        True
        >>> twin.defaults["m"] = 2.0; _ = twin.graph.add("R", "c2", id="x")
        >>> _ = twin.graph.connect("J", "x")
        >>> m.defaults["m"], "x" in m.graph.elements, twin.equations() is m.equations()
        (1.0, False, False)
        """
        model = replace(self, graph=self.graph.copy(), defaults=dict(self.defaults),
                        outputs=copy.deepcopy(self.outputs), info=copy.deepcopy(self.info),
                        _linear_cache=OrderedDict(), **changes)
        for key, compute in list(self._shared_results()):
            shared = self.graph.derived(key, compute)
            model.graph.derived(key, lambda shared=shared: shared)
        return model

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
            values[name] = as_number(value, name, positive=name in self.positive,
                                     nonnegative=name in self.nonnegative, where=self.name,
                                     unit=self._unit(name), label=f"parameter {name}")
        return values

    def _unit(self, name: str) -> str:
        return f" {self.units[name]}" if name in self.units else ""

    def linear(self, **overrides: float):
        """The numeric :class:`~bondgraph_teach.analysis.linear.LinearModel` for these parameters.

        The last few are kept: analyses called one after the other with the same values (a
        slider update) share one LinearModel and its eigen-decomposition. LinearModel's
        matrices are read-only, so sharing is safe. They are keyed by the graph's version
        (and the outputs and inputs), so an edited graph gives a new model.

        >>> from bondgraph_teach.teaching.examples import mass_spring_damper
        >>> m = VehicleModel("msd", mass_spring_damper(), {"m": 1.0, "k": 100.0, "c": 2.0})
        >>> m.linear() is m.linear(), m.linear() is m.linear(m=2.0)
        (True, False)
        """
        values = self.parameters(**overrides)
        key = (self.graph.version, self._equations_key(), tuple(sorted(values.items())))
        cache = self._linear_cache
        if key in cache:
            cache.move_to_end(key)
            return cache[key]
        eq = self.equations()
        used = {p.name for p in eq.parameters}
        cache[key] = eq.linear({k: v for k, v in values.items() if k in used})
        if len(cache) > 8:
            cache.popitem(last=False)
        return cache[key]


def _hashable(value: Any) -> Any:
    """``value`` with its dicts, lists and sets made into (sorted) tuples, for a cache key.

    >>> _hashable({"y": ("flow", "mass"), "x": ["a", {"b": 1}]})
    (('x', ('a', (('b', 1),))), ('y', ('flow', 'mass')))
    """
    if isinstance(value, dict):
        return tuple(sorted((k, _hashable(v)) for k, v in value.items()))
    if isinstance(value, (list, tuple)):
        return tuple(_hashable(v) for v in value)
    if isinstance(value, (set, frozenset)):
        return tuple(sorted(_hashable(v) for v in value))
    return value
