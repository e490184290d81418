"""The bond graph: elements joined by bonds that carry power in a stated direction.

Build one in a few lines, add elements with :meth:`BondGraph.add` and join them with
:meth:`BondGraph.connect` (power positive from the first element to the second):

>>> g = BondGraph("mass-spring-damper")
>>> g.add("Se", "F", id="force"); g.add("1", id="J")
'force'
'J'
>>> g.add("I", "m", id="mass"); g.add("C", "1/k", id="spring"); g.add("R", "c", id="damper")
'mass'
'spring'
'damper'
>>> [g.connect(a, b) for a, b in [("force", "J"), ("J", "mass"), ("J", "spring"), ("J", "damper")]]
['b1', 'b2', 'b3', 'b4']

Files in the ``bg-neutral-1`` format are read and written with :meth:`BondGraph.from_dict`,
:meth:`BondGraph.to_dict`, :func:`load` and :func:`save`.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from typing import Any

import sympy as sp

from .elements import (
    ELEMENT_TYPES,
    STORAGE,
    Element,
    article,
)
from .errors import GraphError
from .expressions import is_name, parse_expr, shown, symbol
from .pipeline import stage


@dataclass(frozen=True)
class Bond:
    """A power bond: positive power flows from ``source`` to ``target``."""

    id: str
    source: str
    target: str

    def other(self, element_id: str) -> str:
        """The element at the other end of the bond."""
        return self.target if element_id == self.source else self.source


class BondGraph:
    """Elements and bonds. See the module docstring for a worked example."""

    def __init__(self, title: str = "", id: str | None = None):
        self.title = title
        self.id = id or (title.replace(" ", "_") if is_name(title.replace(" ", "_")) else "graph")
        self.elements: dict[str, Element] = {}
        self.bonds: dict[str, Bond] = {}
        self._counts: dict[str, int] = {}
        self.input_names: list[str] | None = None  # None: every symbol of every source
        self._version = 0
        self._derived: dict[Any, tuple[int, Any]] = {}

    # -- the version and what is derived from it -----------------------------------------
    @property
    def version(self) -> int:
        """A number that every edit of the graph (or of one of its elements) increases.

        >>> g = BondGraph("v"); before = g.version; _ = g.add("1", id="J")
        >>> g.version > before
        True
        """
        return self._version

    def touch(self) -> None:
        """Record an edit: results derived before it are no longer returned."""
        self._version += 1

    def derived(self, key: Any, compute: Any) -> Any:
        """``compute()``, remembered under ``key`` until the graph is next edited.

        Causality, state equations and the models built from them are cached here, so an
        edited graph never answers with results of its former self.

        >>> g = BondGraph("cache"); calls = []
        >>> _ = [g.derived("n", lambda: calls.append(1)) for _ in range(3)]
        >>> len(calls)
        1
        >>> _ = g.add("1", id="J"); _ = g.derived("n", lambda: calls.append(1)); len(calls)
        2
        """
        hit = self._derived.get(key)
        if hit is not None and hit[0] == self._version:
            return hit[1]
        value = compute()
        self._derived[key] = (self._version, value)
        return value

    def declare_inputs(self, *names: str) -> None:
        """Say which symbols of the sources' parameters are inputs (the rest are parameters).

        A steering source ``Sf: u*delta`` has input ``delta`` and parameter ``u``.
        """
        found = {s.name for e in self.elements.values() if e.is_source
                 for s in e.param.free_symbols}
        for n in names:
            if n not in found:
                raise GraphError(f"input {shown(n)} is not a symbol of any source's parameter")
        self.input_names = list(names)
        self.touch()

    # -- building ---------------------------------------------------------------------
    def add(
        self,
        type: str,
        param: str | sp.Expr | float | None = None,
        id: str | None = None,
        *,
        state: str | None = None,
        label: str | None = None,
        pos: tuple[float, float] | None = None,
        law: str | sp.Expr | None = None,
    ) -> str:
        """Add an element and return its id (generated from the type when not given)."""
        type = str(type)
        if type not in ELEMENT_TYPES:
            named = id if is_name(id) else shown(id) if id else "?"
            raise GraphError(f"element {named}: unknown type {shown(type)} "
                             f"(use one of {' '.join(ELEMENT_TYPES)})")
        if id is None:
            id = self._fresh_id(type)
        if not is_name(id):
            raise GraphError(f"element {shown(id)}: an id must be a name like 'mass' or 'J1'")
        if id in self.elements:
            raise GraphError(f"element {id}: the id is used twice")
        where = f"element {id}"
        if type in ("0", "1"):
            if param is not None:
                raise GraphError(f"{where}: a {type}-junction takes no parameter")
            expr = None
        else:
            if param is None:
                raise GraphError(f"{where}: {article(type)} {type} element needs a parameter")
            expr = _parameter(param, type, where)
        if state is not None and (type not in STORAGE or not is_name(state)):
            raise GraphError(
                f"{where}: state {shown(state)} is not allowed"
                + (" (only I and C have a state)" if type not in STORAGE else " (not a name)")
            )
        if law is not None:
            if type not in ("I", "C", "R"):
                raise GraphError(f"{where}: only I, C and R elements take a nonlinear law")
            law = parse_expr(law, f"{where}, field law")
        if pos is not None:
            pos = _position(pos, where)
        element = Element(
            id, type, expr, state=state, label=label, pos=pos, law=law,
            param_text=param if isinstance(param, str) else None,
        )
        element.attach(self)
        self.elements[id] = element
        self.touch()
        return id

    def connect(
        self, source: str, target: str, id: str | None = None, *, port: int | None = None
    ) -> str:
        """Join two elements with a bond, power positive from ``source`` to ``target``.

        For a two-port, a bond into it is its port 1 and a bond out of it its port 2 (the
        standard orientation); give ``port=1`` or ``port=2`` to say otherwise.
        """
        id = id or f"b{len(self.bonds) + 1}"
        while id in self.bonds:
            id = f"b{int(id[1:]) + 1}" if id[1:].isdigit() else id + "_"
        if not is_name(id):
            raise GraphError(f"bond {shown(id)}: an id must be a name like 'b1'")
        for end in (source, target):
            if end not in self.elements:
                raise GraphError(f"bond {id}: element {shown(end)} does not exist")
        if source == target:
            raise GraphError(f"bond {id}: joins element {source} to itself")
        for end in (source, target):
            el = self.elements[end]
            if el.is_one_port and el.bonds:
                raise GraphError(
                    f"bond {id}: {el.type} element {end} is a one-port and has bond "
                    f"{el.bonds[0]} already"
                )
            if el.is_two_port and len(el.bonds) >= 2:
                raise GraphError(f"bond {id}: two-port {end} has two bonds already")
        self.bonds[id] = Bond(id, source, target)
        two_ports = [e for e in (source, target) if self.elements[e].is_two_port]
        for end in (source, target):
            el = self.elements[end]
            el.bonds.append(id)
            if el.is_two_port:
                self._assign_port(el, id, port if len(two_ports) == 1 else None)
        self.touch()
        return id

    def chain(self, *ids: str) -> list[str]:
        """Connect ``ids[0] -> ids[1] -> ...`` and return the new bond ids."""
        return [self.connect(a, b) for a, b in zip(ids, ids[1:], strict=False)]

    def _assign_port(self, el: Element, bond_id: str, port: int | None) -> None:
        bond = self.bonds[bond_id]
        if port is None:
            port = 1 if bond.target == el.id else 2
            if (port == 1 and el.port1) or (port == 2 and el.port2):
                port = 3 - port
        if port not in (1, 2):
            raise GraphError(f"bond {bond_id}: port must be 1 or 2, not {shown(port)}")
        if getattr(el, f"port{port}"):
            raise GraphError(f"bond {bond_id}: port {port} of {el.id} is bond "
                             f"{getattr(el, f'port{port}')} already")
        setattr(el, f"port{port}", bond_id)

    def _fresh_id(self, type: str) -> str:
        stem = {"0": "J0_", "1": "J1_"}.get(type, type)
        n = self._counts.get(stem, 0) + 1
        while f"{stem}{n}" in self.elements:
            n += 1
        self._counts[stem] = n
        return f"{stem}{n}"

    # -- queries ----------------------------------------------------------------------
    def __getitem__(self, element_id: str) -> Element:
        try:
            return self.elements[element_id]
        except KeyError:
            raise GraphError(f"no element {shown(element_id)} in graph {self.id}") from None

    def __repr__(self) -> str:
        return f"BondGraph({self.title!r}: {len(self.elements)} elements, {len(self.bonds)} bonds)"

    def bond_index(self, bond_id: str) -> int:
        """1-based number of a bond, the one drawn and used in the derivation."""
        return list(self.bonds).index(bond_id) + 1

    def bond_number(self, bond_id: str) -> str:
        """Short label of a bond: ``3`` for ``b3``, the id otherwise."""
        return bond_id[1:] if bond_id[:1] == "b" and bond_id[1:].isdigit() else bond_id

    def elements_of(self, *types: str) -> list[Element]:
        return [e for e in self.elements.values() if e.type in types]

    def parameters(self) -> list[sp.Symbol]:
        """Every parameter symbol (sources' inputs and states excluded), sorted by name."""
        inputs, states = set(self.inputs()), set(self.state_symbols())
        syms: set[sp.Symbol] = set()
        for e in self.elements.values():
            for expr in (e.param, e.law):
                if expr is not None:
                    syms |= expr.free_symbols
        syms -= inputs | states
        syms -= {e.law_variable for e in self.elements.values() if e.law_variable is not None}
        return sorted(syms, key=lambda s: s.name)

    def inputs(self) -> list[sp.Symbol]:
        """The sources' input symbols in the order the sources were added."""
        if self.input_names is not None:
            return [symbol(n) for n in self.input_names]
        out: list[sp.Symbol] = []
        for e in self.elements.values():
            if e.is_source:
                for s in sorted(e.param.free_symbols, key=lambda s: s.name):
                    if s not in out:
                        out.append(s)
        return out

    def state_symbols(self) -> list[sp.Symbol]:
        return [e.energy_symbol for e in self.elements.values() if e.is_storage]

    def validate(self) -> None:
        """Raise :class:`GraphError` naming the element when the graph is incomplete."""
        for e in self.elements.values():
            n = len(e.bonds)
            if e.is_one_port and n != 1:
                raise GraphError(f"element {e.id}: {e.article} {e.type} is a one-port and has "
                                 f"{n} bonds")
            if e.is_two_port and n != 2:
                raise GraphError(f"element {e.id}: {e.article} {e.type} is a two-port and has "
                                 f"{n} bonds")
            if e.is_junction and n == 0:
                raise GraphError(f"element {e.id}: a {e.type}-junction has no bond")
        owners: dict[str, list[str]] = {}
        for e in self.elements.values():
            if e.is_storage:
                owners.setdefault(e.state, []).append(e.id)
        dup = sorted(s for s, ids in owners.items() if len(ids) > 1)
        if dup:
            raise GraphError(f"state name {dup[0]!r} is used by two storage elements "
                             f"({', '.join(owners[dup[0]])})")
        self._check_state_names(owners)

    def _check_state_names(self, owners: dict[str, list[str]]) -> None:
        # A state named like a parameter would make two different quantities one symbol.
        # Modulated two-ports may use states in their modulus; laws use their own variable.
        for e in self.elements.values():
            if e.param is None or e.type in ("MTF", "MGY"):
                continue
            clash = sorted(s.name for s in e.param.free_symbols if s.name in owners)
            if clash:
                raise GraphError(
                    f"element {e.id}: its parameter uses {clash[0]!r}, which is the state of "
                    f"{owners[clash[0]][0]}; give the state or the parameter another name"
                )

    def port_sign(self, element_id: str, bond_id: str) -> int:
        """+1 where the bond has the standard orientation for this element's port, else -1.

        Standard: into I, C, R; into a two-port at port 1, out of it at port 2; out of a
        source. Junction sums use the same sign: +1 for a bond into the junction.
        """
        el, bond = self[element_id], self.bonds[bond_id]
        into = bond.target == element_id
        if el.is_source:
            return 1 if not into else -1
        if el.is_two_port and bond_id == el.port2:
            return 1 if not into else -1
        return 1 if into else -1

    # -- the later stages (registered by their layers, see :mod:`.pipeline`) -----------
    def assign_causality(self, *, storage: dict[str, str] | None = None):
        """Run the sequential causality assignment; see :mod:`bondgraph_teach.causality`.

        ``storage`` fixes the causality of some storage elements (``{"m2": "integral"}``).
        """
        return stage("assign_causality")(self, storage=storage)

    def state_equations(self, outputs: dict | None = None, **options: Any):
        """Derive the state equations; see :mod:`bondgraph_teach.equations`."""
        return stage("state_equations")(self, outputs=outputs, **options)

    def draw(self, *args: Any, **kwargs: Any):
        """Draw the graph; see :func:`bondgraph_teach.views.draw.draw`."""
        return stage("draw")(self, *args, **kwargs)

    # -- file format (see :mod:`.format`, which registers these with :mod:`.pipeline`) ----
    def to_dict(self) -> dict[str, Any]:
        """The graph as a ``bg-neutral-1`` document (raises for what the format cannot say)."""
        return stage("document_of")(self)

    @classmethod
    def from_dict(cls, doc: dict[str, Any]) -> BondGraph:
        """Read a ``bg-neutral-1`` document, reporting the first problem found."""
        return stage("graph_of")(doc)

    def _connect_ports(self, source: str, target: str, bid: str, ports: dict) -> None:
        if not is_name(bid):
            raise GraphError(f"bond {shown(bid)}: id is not a valid name")
        for end in (source, target):
            if end not in self.elements:
                raise GraphError(f"bond {bid}: element {shown(end)} does not exist")
        if source == target:
            raise GraphError(f"bond {bid}: joins element {source} to itself")
        for end in (source, target):
            el = self.elements[end]
            if el.is_one_port and el.bonds:
                raise GraphError(f"element {end}: {el.article} {el.type} is a one-port and has "
                                 f"more than one bond ({el.bonds[0]}, {bid})")
        self.bonds[bid] = Bond(bid, source, target)
        for end in (source, target):
            el = self.elements[end]
            el.bonds.append(bid)
            if end in ports:
                el.port1, el.port2 = ports[end]
        self.touch()

    def copy(self) -> BondGraph:
        """An independent copy (laws and positions included)."""
        g = BondGraph(self.title, id=self.id)
        g.input_names = None if self.input_names is None else list(self.input_names)
        for e in self.elements.values():
            g.add(e.type, e.param_text or e.param, e.id, state=e.state if e.is_storage else None,
                  label=e.label, pos=e.pos, law=e.law)
            g.elements[e.id].explicit_state = e.explicit_state
        ports = {e.id: (e.port1, e.port2) for e in self.elements.values() if e.is_two_port}
        for b in self.bonds.values():
            g._connect_ports(b.source, b.target, b.id, ports)
        return g


def _position(pos: Any, where: str) -> tuple[float, float]:
    """``[x, y]`` as two finite floats (``bool`` and text refused)."""
    if (isinstance(pos, (list, tuple)) and len(pos) == 2
            and all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in pos)):
        try:
            x, y = float(pos[0]), float(pos[1])
        except OverflowError:  # an integer beyond any float
            x = y = math.inf
        if math.isfinite(x) and math.isfinite(y):
            return (x, y)
    raise GraphError(f"{where}: pos must be [x, y] with two finite numbers, not {shown(pos)}")


def _parameter(param: Any, type: str, where: str) -> sp.Expr:
    """The parameter as an expression of real symbols; refused where its law divides by 0."""
    expr = parse_expr(param, f"{where}, field param")
    if isinstance(param, sp.Basic):  # the file and the graph know real symbols only
        expr = expr.xreplace({s: symbol(s.name) for s in expr.free_symbols
                              if isinstance(s, sp.Symbol) and not s.is_real})
    if type in STORAGE and expr.is_zero:
        law = "e = q/param" if type == "C" else "f = p/param"
        raise GraphError(f"{where}, field param: is zero, and the law of {article(type)} {type} "
                         f"divides by it ({law}); give a nonzero value")
    return expr


__all__ = ["Bond", "BondGraph", "symbol"]
