"""The core: elements, the bond graph, the ``bg-neutral-1`` file format and the errors."""

from .elements import Element, parse_expr, symbol
from .errors import (
    BondGraphError,
    CausalityConflict,
    DerivationError,
    FormatError,
    GraphError,
    NonlinearModelError,
    ParameterError,
)
from .graph import Bond, BondGraph, load, save

__all__ = [
    "Bond", "BondGraph", "BondGraphError", "CausalityConflict", "DerivationError", "Element",
    "FormatError", "GraphError", "NonlinearModelError", "ParameterError", "load", "parse_expr",
    "save", "symbol",
]
