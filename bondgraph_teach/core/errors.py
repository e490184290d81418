"""The package's own exceptions.

Every error names the element, bond or parameter it is about, so that a student reading
the message knows where to look. All derive from :class:`BondGraphError`.
"""

from __future__ import annotations


class BondGraphError(Exception):
    """Base class of every error raised by ``bondgraph_teach``."""


class GraphError(BondGraphError, ValueError):
    """A bond graph (built in Python or read from a file) is not valid."""


class FormatError(GraphError):
    """A ``bg-neutral-1`` document is malformed (unknown format, type, missing field...)."""


class ExpressionError(GraphError):
    """A parameter, law, output or answer string is not an expression the package reads."""


class CausalityConflict(BondGraphError):
    """Two sources impose the same variable at one place; no causal assignment exists."""

    def __init__(self, message: str, sources: tuple[str, ...] = (), at: str | None = None):
        super().__init__(message)
        self.sources = sources
        self.at = at


class DerivationError(BondGraphError):
    """State equations cannot be derived (nonlinear algebraic loop, causal loop...)."""


class NonlinearModelError(DerivationError):
    """``A``/``B`` were asked of a nonlinear model; use ``linearize(x0, u0)``."""


class ParameterError(BondGraphError, ValueError):
    """A parameter value is missing, unknown or physically impossible."""
