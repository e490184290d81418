"""The core: elements, the bond graph, the ``bg-neutral-1`` file format, the one expression
reader and the errors."""

from .elements import Element
from .errors import (
    BondGraphError,
    CausalityConflict,
    DerivationError,
    ExpressionError,
    FormatError,
    GraphError,
    NonlinearModelError,
    ParameterError,
)
from .expressions import parse_expr, symbol
from .format import load, save
from .graph import Bond, BondGraph

__all__ = [
    "Bond", "BondGraph", "BondGraphError", "CausalityConflict", "DerivationError", "Element",
    "ExpressionError", "FormatError", "GraphError", "NonlinearModelError", "ParameterError",
    "load", "parse_expr", "save", "symbol",
]
