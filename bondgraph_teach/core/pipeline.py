"""The stages after the core, as the core sees them: looked up by name, never imported.

The core cannot import the layers built on it (the data flow one way), yet a graph offers
``g.assign_causality()``, ``g.state_equations()`` and ``g.draw()``, and a set of state
equations offers ``eq.linear()``. Each later layer registers its stage here when it is
imported, and ``import bondgraph_teach`` imports them all.

>>> import bondgraph_teach
>>> stage("assign_causality").__name__
'assign_causality'
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from .errors import BondGraphError

_STAGES: dict[str, Callable[..., Any]] = {}


def provide(name: str, function: Callable[..., Any]) -> None:
    """Register the function that carries out the stage ``name``."""
    _STAGES[name] = function


def stage(name: str) -> Callable[..., Any]:
    """The function registered for ``name`` (raises when its layer was never imported)."""
    try:
        return _STAGES[name]
    except KeyError:
        raise BondGraphError(
            f"the stage {name!r} is not available: import bondgraph_teach (the whole package) "
            "rather than bondgraph_teach.core alone"
        ) from None
