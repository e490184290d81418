"""bondgraph_teach: bond graphs for teaching vehicle dynamics.

The data flow one way, one layer (a sub-package) a stage::

    core -> causality -> equations -> analysis -> inputs -> vehicles -> views / teaching

>>> import bondgraph_teach as bgt
>>> g = bgt.BondGraph("RC")
>>> _ = g.add("Se", "V", id="battery"), g.add("0", id="J"), g.add("C", "Cap", id="cap")
>>> _ = g.chain("battery", "J", "cap")
>>> g.assign_causality().derivative
['cap']
"""

from . import analysis, causality, equations, inputs, teaching, vehicles, views
from .analysis import LinearModel, activity, partition, simulate
from .causality import CausalityResult, assign_causality
from .core import (
    Bond,
    BondGraph,
    BondGraphError,
    CausalityConflict,
    DerivationError,
    Element,
    ExpressionError,
    FormatError,
    GraphError,
    NonlinearModelError,
    ParameterError,
    load,
    parse_expr,
    save,
    symbol,
)
from .equations import StateEquations, state_equations
from .inputs import roads, tyres
from .teaching import examples, exercises
from .views import draw, draw_steps

__version__ = "0.1.0"

__all__ = [
    "Bond", "BondGraph", "BondGraphError", "CausalityConflict", "CausalityResult",
    "DerivationError", "Element", "ExpressionError", "FormatError", "GraphError", "LinearModel",
    "NonlinearModelError", "ParameterError", "StateEquations", "activity", "analysis",
    "assign_causality",
    "causality", "causality_stepper", "draw", "draw_steps", "equations", "examples",
    "exercises", "explore", "inputs", "load", "parse_expr", "partition", "roads", "save",
    "simulate",
    "state_equations", "symbol", "teaching", "tyres", "vehicles", "views", "widgets",
]

# These need ipywidgets, an optional dependency (pip install bondgraph_teach[widgets]).
_NEEDS_IPYWIDGETS = {
    "causality_stepper": ("views.stepper", "causality_stepper"),
    "explore": ("views.widgets", "explore"),
    "widgets": ("views.widgets", None),
}


def __getattr__(name: str):
    # Imported on first use so that the package imports without ipywidgets.
    if name in _NEEDS_IPYWIDGETS:
        import importlib

        module_name, attribute = _NEEDS_IPYWIDGETS[name]
        module = importlib.import_module(f".{module_name}", __name__)
        value = module if attribute is None else getattr(module, attribute)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'bondgraph_teach' has no attribute {name!r}")
