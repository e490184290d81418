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

import keyword
import re
from dataclasses import dataclass, field
from typing import Any

import sympy as sp

from .errors import GraphError

SOURCES = ("Se", "Sf")
STORAGE = ("I", "C")
ONE_PORTS = ("Se", "Sf", "I", "C", "R")
TWO_PORTS = ("TF", "GY", "MTF", "MGY")
JUNCTIONS = ("0", "1")
ELEMENT_TYPES = ONE_PORTS + TWO_PORTS + JUNCTIONS

NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_SIMPLE = re.compile(r"^\s*(?P<inverse>1\s*/\s*)?(?P<name>[A-Za-z_][A-Za-z0-9_]*)\s*$")

# Functions a law or a modulus may call. Every other name is a plain symbol, so that
# ``E``, ``I``, ``S`` or ``N`` never take SymPy's built-in meanings.
_FUNCTIONS = {
    name: getattr(sp, name)
    for name in (
        "sin cos tan atan atan2 exp log sqrt Abs sign tanh sinh cosh asin acos Min Max".split()
    )
}
_FUNCTIONS["abs"] = sp.Abs


def article(type: str) -> str:
    """The English article of an element type as it is read aloud.

    >>> article("I"), article("R"), article("MTF"), article("C"), article("0")
    ('an', 'an', 'an', 'a', 'a')
    """
    return "an" if str(type)[:1] in ("I", "R", "S", "M") else "a"


def is_name(text: object) -> bool:
    """True when ``text`` is an ASCII identifier that can name an element, bond or symbol."""
    return isinstance(text, str) and bool(NAME.match(text)) and not keyword.iskeyword(text)


def symbol(name: str) -> sp.Symbol:
    """The SymPy symbol of a parameter, state or input name (real-valued)."""
    return sp.Symbol(name, real=True)


def parse_expr(text: str | sp.Expr | float | int, where: str = "expression") -> sp.Expr:
    """Parse a parameter or law string with every name a plain real symbol.

    >>> parse_expr("1/k_s")
    1/k_s
    >>> parse_expr("E*I")  # E and I are symbols here, not Euler's number and sqrt(-1)
    E*I
    """
    if isinstance(text, sp.Basic):
        return text
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise GraphError(f"{where}: expected a name or an expression string, got {text!r}")
    if isinstance(text, (int, float)):
        return sp.nsimplify(text) if isinstance(text, int) else sp.Float(text)
    simple = _SIMPLE.match(text)
    if simple and is_name(simple["name"]) and "__" not in text and simple["name"] not in _FUNCTIONS:
        # A name or 1/name, by far the most common parameters: no need for the parser.
        name = symbol(simple["name"])
        return 1 / name if simple["inverse"] else name
    names = set(re.findall(r"[A-Za-z_][A-Za-z0-9_]*", text))
    local = {n: symbol(n) for n in names if n not in _FUNCTIONS}
    local.update({n: f for n, f in _FUNCTIONS.items() if n in names})
    if not text.strip() or re.search(r"[^A-Za-z0-9_+\-*/()., ]", text) or "__" in text:
        raise GraphError(f"{where}: {text!r} is not a valid name or expression")
    try:
        expr = sp.sympify(text, locals=local, rational=True)
    except (sp.SympifyError, SyntaxError, TypeError, ValueError) as exc:
        raise GraphError(f"{where}: {text!r} is not a valid name or expression") from exc
    if not isinstance(expr, sp.Expr):
        raise GraphError(f"{where}: {text!r} is not an algebraic expression")
    return expr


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
