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

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import sympy as sp

from .elements import (
    ELEMENT_TYPES,
    STORAGE,
    TWO_PORTS,
    Element,
    article,
    is_name,
    parse_expr,
    symbol,
)
from .errors import FormatError, GraphError
from .pipeline import stage

FORMAT = "bg-neutral-1"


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
                raise GraphError(f"input {n!r} is not a symbol of any source's parameter")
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
            raise GraphError(
                f"element {id or '?'}: unknown type {type!r} (use one of {' '.join(ELEMENT_TYPES)})"
            )
        if id is None:
            id = self._fresh_id(type)
        if not is_name(id):
            raise GraphError(f"element {id!r}: an id must be a name like 'mass' or 'J1'")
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
                f"{where}: state {state!r} is not allowed"
                + (" (only I and C have a state)" if type not in STORAGE else " (not a name)")
            )
        if law is not None:
            if type not in ("I", "C", "R"):
                raise GraphError(f"{where}: only I, C and R elements take a nonlinear law")
            law = parse_expr(law, f"{where}: law")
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
            raise GraphError(f"bond {id!r}: an id must be a name like 'b1'")
        for end in (source, target):
            if end not in self.elements:
                raise GraphError(f"bond {id}: element {end!r} does not exist")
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
            raise GraphError(f"bond {bond_id}: port must be 1 or 2, not {port!r}")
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
            raise GraphError(f"no element {element_id!r} in graph {self.id}") from None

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
    def assign_causality(self):
        """Run the sequential causality assignment; see :mod:`bondgraph_teach.causality`."""
        return stage("assign_causality")(self)

    def state_equations(self, outputs: dict | None = None, **options: Any):
        """Derive the state equations; see :mod:`bondgraph_teach.equations`."""
        return stage("state_equations")(self, outputs=outputs, **options)

    def draw(self, *args: Any, **kwargs: Any):
        """Draw the graph; see :func:`bondgraph_teach.views.draw.draw`."""
        return stage("draw")(self, *args, **kwargs)

    # -- file format ------------------------------------------------------------------
    def to_dict(self) -> dict[str, Any]:
        """The graph as a ``bg-neutral-1`` document (raises for nonlinear laws)."""
        elements = []
        for e in self.elements.values():
            if e.law is not None:
                raise FormatError(
                    f"element {e.id}: has a nonlinear law, which bg-neutral-1 cannot store"
                )
            d: dict[str, Any] = {"id": e.id, "type": e.type}
            if e.param is not None:
                d["param"] = e.param_text or sp.sstr(e.param)
            if e.type in STORAGE and (e.explicit_state or e.state != e.default_state):
                d["state"] = e.state
            if e.type in TWO_PORTS:
                d["port1"], d["port2"] = e.port1, e.port2
            if e.label is not None:
                d["label"] = e.label
            if e.pos is not None:
                d["pos"] = list(e.pos)
            elements.append(d)
        bonds = [{"id": b.id, "from": b.source, "to": b.target} for b in self.bonds.values()]
        doc: dict[str, Any] = {"format": FORMAT, "id": self.id}
        if self.title:
            doc["title"] = self.title
        doc["elements"], doc["bonds"] = elements, bonds
        return doc

    @classmethod
    def from_dict(cls, doc: dict[str, Any]) -> BondGraph:
        """Read a ``bg-neutral-1`` document, reporting the first problem found."""
        if not isinstance(doc, dict):
            raise FormatError("a bond-graph document must be a JSON object")
        if doc.get("format") != FORMAT:
            raise FormatError(f"unknown format {doc.get('format')!r} (expected {FORMAT!r})")
        for key in ("elements", "bonds"):
            if not isinstance(doc.get(key), list):
                raise FormatError(f"the document needs a list {key!r}")
        if "id" in doc and not is_name(doc["id"]):
            raise FormatError(f"the document's id {doc['id']!r} is not a valid name")
        if not isinstance(doc.get("title", ""), str):
            raise FormatError(f"the document's title must be a string, not {doc['title']!r}")
        g = cls(doc.get("title", ""), id=doc.get("id"))
        ports: dict[str, tuple[Any, Any]] = {}
        for i, e in enumerate(doc["elements"]):
            if not isinstance(e, dict) or "id" not in e or "type" not in e:
                raise FormatError(f"elements[{i}] needs an 'id' and a 'type'")
            eid, etype = e["id"], e["type"]
            if not is_name(eid):
                raise FormatError(f"element {eid!r}: id is not a valid name")
            if etype not in ELEMENT_TYPES:
                raise FormatError(f"element {eid}: unknown type {etype!r}")
            if eid in g.elements:
                raise FormatError(f"element {eid}: duplicate id")
            param = e.get("param")
            if etype not in ("0", "1") and param is None:
                raise FormatError(f"element {eid}: {article(etype)} {etype} needs a 'param'")
            if "label" in e and not isinstance(e["label"], str):
                raise FormatError(f"element {eid}: label must be a string, not {e['label']!r}")
            if param is not None and not isinstance(param, str):
                raise FormatError(f"element {eid}: param must be a string, not {param!r}")
            if etype in TWO_PORTS:
                if "port1" not in e or "port2" not in e:
                    raise FormatError(f"element {eid}: {article(etype)} {etype} needs 'port1' "
                                      "and 'port2'")
                for name in ("port1", "port2"):
                    if not is_name(e[name]):
                        raise FormatError(f"element {eid}: {name} {e[name]!r} is not a bond id")
                if e["port1"] == e["port2"]:
                    raise FormatError(f"element {eid}: port1 and port2 are the same bond "
                                      f"{e['port1']}; a two-port needs two different bonds")
                ports[eid] = (e["port1"], e["port2"])
            try:
                g.add(etype, param, eid, state=e.get("state"), label=e.get("label"),
                      pos=e.get("pos"))
            except FormatError:
                raise
            except GraphError as exc:
                raise FormatError(str(exc)) from None
        seen: set[str] = set()
        for i, b in enumerate(doc["bonds"]):
            if not isinstance(b, dict) or not {"id", "from", "to"} <= set(b):
                raise FormatError(f"bonds[{i}] needs 'id', 'from' and 'to'")
            bid = b["id"]
            if not is_name(bid):
                raise FormatError(f"bond {bid!r}: id is not a valid name")
            for key in ("from", "to"):
                if not isinstance(b[key], str):
                    raise FormatError(f"bond {bid}: '{key}' must be an element id, "
                                      f"not {b[key]!r}")
            if bid in seen:
                raise FormatError(f"bond {bid}: duplicate id")
            seen.add(bid)
            for end in (b["from"], b["to"]):
                if end in ports:
                    p1, p2 = ports[end]
                    if bid not in (p1, p2):
                        raise FormatError(
                            f"bond {bid}: joins two-port {end} but is neither its port1 "
                            f"({p1}) nor its port2 ({p2})"
                        )
            try:
                g._connect_ports(b["from"], b["to"], bid, ports)
            except GraphError as exc:
                raise FormatError(str(exc)) from None
        for eid, (p1, p2) in ports.items():
            for name, p in (("port1", p1), ("port2", p2)):
                if p not in g.elements[eid].bonds:
                    raise FormatError(f"element {eid}: {name} {p!r} is not one of its bonds")
        try:
            g.validate()
        except GraphError as exc:
            raise FormatError(str(exc)) from None
        return g

    def _connect_ports(self, source: str, target: str, bid: str, ports: dict) -> None:
        if not is_name(bid):
            raise GraphError(f"bond {bid!r}: id is not a valid name")
        for end in (source, target):
            if end not in self.elements:
                raise GraphError(f"bond {bid}: element {end!r} does not exist")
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
    try:
        x, y = pos
        return (float(x), float(y))
    except (TypeError, ValueError):
        raise GraphError(f"{where}: pos must be [x, y], not {pos!r}") from None


def _parameter(param: Any, type: str, where: str) -> sp.Expr:
    """The parameter as an expression; the message names the element."""
    if isinstance(param, str) and type not in ("MTF", "MGY"):
        try:
            return parse_expr(param)
        except GraphError:
            raise GraphError(f"{where}: parameter {param!r} is not a valid name or "
                             "expression") from None
    return parse_expr(param, f"{where}: parameter")


def load(path: str | Path) -> BondGraph:
    """Read a ``bg-neutral-1`` JSON file."""
    try:
        doc = json.loads(Path(path).read_text())
    except json.JSONDecodeError as exc:
        raise FormatError(f"{path}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
    return BondGraph.from_dict(doc)


def save(graph: BondGraph, path: str | Path) -> None:
    """Write a graph as a ``bg-neutral-1`` JSON file."""
    Path(path).write_text(json.dumps(graph.to_dict(), indent=2) + "\n")


__all__ = ["Bond", "BondGraph", "load", "save", "symbol"]
