"""Bond-graph elements: their types, ports and constitutive laws.

An element is a small record: an ``id``, a ``type`` (``Se Sf I C R TF GY MTF MGY 0 1``), a
parameter (a SymPy expression of plain symbols) and, for storage elements, the name of its
energy variable (``p_<id>`` for an I, ``q_<id>`` for a C).

Linear laws are the default (see the table in ``bondgraph-format.md``). A nonlinear law is
a SymPy expression given with ``law=``:

* ``C``: the effort as a function of the element's displacement ``q_<id>``
  (a hardening spring: ``law="k*q_s + k3*q_s**3"``);
* ``I``: the flow as a function of the momentum ``p_<id>``;
* ``R``: the effort as a function of the flow, written with the symbol ``f_<id>``
  (a quadratic damper: ``law="c2*f_d*Abs(f_d)"``).

>>> e = Element("spring", "C", param=parse_expr("1/k_s"))
>>> e.state, e.energy_symbol
('q_spring', q_spring)
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from .expressions import is_name, parse_expr, symbol

SOURCES = ("Se", "Sf")
STORAGE = ("I", "C")
ONE_PORTS = ("Se", "Sf", "I", "C", "R")
TWO_PORTS = ("TF", "GY", "MTF", "MGY")
JUNCTIONS = ("0", "1")
ELEMENT_TYPES = ONE_PORTS + TWO_PORTS + JUNCTIONS


def article(type: str) -> str:
    """The English article of an element type as it is read aloud.

    >>> article("I"), article("R"), article("MTF"), article("C"), article("0")
    ('an', 'an', 'an', 'a', 'a')
    """
    return "an" if str(type)[:1] in ("I", "R", "S", "M") else "a"


@dataclass
class Element:
    """One element of a bond graph.

    ``param`` is ``None`` for junctions, a SymPy expression otherwise. Two-ports record the
    bonds of their ``port1`` and ``port2``. ``law`` (optional) replaces the linear law.
    """

    id: str
    type: str
    param: sp.Expr | None = None
    state: str | None = None
    label: str | None = None
    pos: tuple[float, float] | None = None
    law: sp.Expr | None = None
    port1: str | None = None
    port2: str | None = None
    bonds: list[str] = field(default_factory=list)
    param_text: str | None = None  # the parameter as written, kept for exact round trips
    explicit_state: bool | None = None  # was ``state`` given (kept for exact round trips)?

    def attach(self, graph: Any) -> None:
        """Belong to ``graph``: from now on an edit of this element counts as its edit."""
        object.__setattr__(self, "_graph", graph)

    def __setattr__(self, name: str, value: Any) -> None:
        if name == "param" and "param_text" in self.__dict__:
            object.__setattr__(self, "param_text", None)  # the text no longer says the value
        object.__setattr__(self, name, value)
        graph = self.__dict__.get("_graph")
        if graph is not None:
            graph.touch()

    def __post_init__(self) -> None:
        if self.explicit_state is None:
            self.explicit_state = self.state is not None
        if self.type in STORAGE and self.state is None:
            self.state = self.default_state

    @property
    def default_state(self) -> str | None:
        """``p_<id>`` for an I, ``q_<id>`` for a C, ``None`` for other types."""
        if self.type not in STORAGE:
            return None
        return ("p_" if self.type == "I" else "q_") + self.id

    @property
    def is_junction(self) -> bool:
        return self.type in JUNCTIONS

    @property
    def is_source(self) -> bool:
        return self.type in SOURCES

    @property
    def is_storage(self) -> bool:
        return self.type in STORAGE

    @property
    def is_two_port(self) -> bool:
        return self.type in TWO_PORTS

    @property
    def is_one_port(self) -> bool:
        return self.type in ONE_PORTS

    @property
    def energy_symbol(self) -> sp.Symbol | None:
        """The state symbol (``p_<id>`` or ``q_<id>``) of a storage element."""
        return symbol(self.state) if self.state else None

    @property
    def law_variable(self) -> sp.Symbol | None:
        """The symbol a nonlinear ``law`` is written in (state for I/C, ``f_<id>`` for R)."""
        if self.type in STORAGE:
            return self.energy_symbol
        if self.type == "R":
            return symbol("f_" + self.id)
        return None

    @property
    def is_linear(self) -> bool:
        """No nonlinear law and, for MTF/MGY, checked by the graph against states/inputs."""
        return self.law is None

    @property
    def article(self) -> str:
        """``an`` before a type read with a vowel sound (an I, an R, an Se), else ``a``."""
        return article(self.type)

    def text(self) -> str:
        """Textbook label: ``I : m_s``, ``C : 1/k_s``, ``0``; the ``label`` when one is given."""
        if self.label:
            return self.label
        if self.is_junction:
            return self.type
        return f"{self.type} : {sp.sstr(self.param)}"


__all__ = ["ELEMENT_TYPES", "Element", "article", "is_name", "parse_expr", "symbol"]
