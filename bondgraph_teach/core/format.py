"""The ``bg-neutral-1`` file format: a graph to a JSON document and back, files read and written.

Reading reports every problem as a :class:`FormatError` naming the file, element or bond and
what to do; writing is atomic and refuses what reading would refuse.

>>> from bondgraph_teach.teaching import examples
>>> doc = document_of(examples.series_rlc())
>>> graph_of(doc).to_dict() == doc
True
"""

from __future__ import annotations

import codecs
import difflib
import json
import os
import stat
import tempfile
from pathlib import Path
from typing import Any

from .elements import ELEMENT_TYPES, STORAGE, TWO_PORTS, article
from .errors import FormatError, GraphError
from .expressions import expression_text, is_name, shown
from .graph import BondGraph
from .pipeline import provide

FORMAT = "bg-neutral-1"
MAX_FILE_BYTES = 10 * 2**20  # 10 MB; a bond graph of a full car is about 5 kB
DOCUMENT_FIELDS = ("format", "id", "title", "elements", "bonds")
ELEMENT_FIELDS = ("id", "type", "param", "state", "port1", "port2", "label", "pos")
BOND_FIELDS = ("id", "from", "to")
_OTHER_BOMS = {codecs.BOM_UTF32_LE: "UTF-32", codecs.BOM_UTF32_BE: "UTF-32",
               codecs.BOM_UTF16_LE: "UTF-16", codecs.BOM_UTF16_BE: "UTF-16"}


# -- graph -> document ---------------------------------------------------------------------
def document_of(graph: BondGraph) -> dict[str, Any]:
    """The graph as a ``bg-neutral-1`` document; refuses what the format cannot say."""
    _refuse_declared_inputs(graph)
    doc: dict[str, Any] = {"format": FORMAT, "id": graph.id}
    if graph.title:
        doc["title"] = graph.title
    doc["elements"] = [_element_document(e) for e in graph.elements.values()]
    doc["bonds"] = [{"id": b.id, "from": b.source, "to": b.target} for b in graph.bonds.values()]
    return doc


def _element_document(e: Any) -> dict[str, Any]:
    if e.law is not None:
        raise FormatError(f"element {e.id}: has a nonlinear law, which bg-neutral-1 cannot store")
    d: dict[str, Any] = {"id": e.id, "type": e.type}
    if e.param is not None:
        try:
            d["param"] = e.param_text or expression_text(e.param, f"element {e.id}, field param")
        except GraphError as exc:
            raise FormatError(str(exc)) from None
    if e.type in STORAGE and (e.explicit_state or e.state != e.default_state):
        d["state"] = e.state
    if e.type in TWO_PORTS:
        d["port1"], d["port2"] = e.port1, e.port2
    if e.label is not None:
        d["label"] = e.label
    if e.pos is not None:
        d["pos"] = list(e.pos)
    return d


def _refuse_declared_inputs(graph: BondGraph) -> None:
    if graph.input_names is None:
        return
    every = sorted({s.name for e in graph.elements.values() if e.is_source
                    for s in e.param.free_symbols})
    if sorted(graph.input_names) != every:
        raise FormatError(
            f"graph {graph.id}: declares its inputs ({', '.join(graph.input_names)}), which "
            "bg-neutral-1 cannot store (a file makes every symbol of a source an input); "
            "save it without declare_inputs and declare them again after loading")


# -- document -> graph ---------------------------------------------------------------------
def graph_of(doc: Any) -> BondGraph:
    """Read a ``bg-neutral-1`` document, reporting the first problem found."""
    _check_document(doc)
    g = BondGraph(doc.get("title", ""), id=doc.get("id"))
    ports: dict[str, tuple[str, str]] = {}
    for i, e in enumerate(doc["elements"]):
        _add_element(g, i, e, ports)
    seen: set[str] = set()
    for i, b in enumerate(doc["bonds"]):
        _add_bond(g, i, b, ports, seen)
    for eid, (p1, p2) in ports.items():
        for name, p in (("port1", p1), ("port2", p2)):
            if p not in g.elements[eid].bonds:
                raise FormatError(f"element {eid}: {name} {p!r} is not one of its bonds")
    try:
        g.validate()
    except GraphError as exc:
        raise FormatError(str(exc)) from None
    return g


def _check_document(doc: Any) -> None:
    if not isinstance(doc, dict):
        raise FormatError("a bond-graph document must be a JSON object")
    if doc.get("format") != FORMAT:
        raise FormatError(f"unknown format {shown(doc.get('format'))} (expected {FORMAT!r})")
    _refuse_unknown_fields(doc, DOCUMENT_FIELDS, "the document")
    for key in ("elements", "bonds"):
        if not isinstance(doc.get(key), list):
            raise FormatError(f"the document needs a list {key!r}")
    if "id" in doc and not is_name(doc["id"]):
        raise FormatError(f"the document's id {shown(doc['id'])} is not a valid name")
    if not isinstance(doc.get("title", ""), str):
        raise FormatError(f"the document's title must be a string, not {shown(doc['title'])}")
    _check_unicode(doc.get("title", ""), "the document's title")


def _refuse_unknown_fields(d: dict, known: tuple[str, ...], where: str) -> None:
    for key in d:
        if key not in known:
            close = difflib.get_close_matches(str(key), known, n=1)
            hint = f" (did you mean {close[0]!r}?)" if close else ""
            raise FormatError(f"{where}: unknown field {shown(key)}{hint}; bg-neutral-1 "
                              f"knows {', '.join(known)}")


def _add_element(g: BondGraph, i: int, e: Any, ports: dict[str, tuple[str, str]]) -> None:
    if not isinstance(e, dict) or "id" not in e or "type" not in e:
        raise FormatError(f"elements[{i}] needs an 'id' and a 'type'")
    eid, etype = e["id"], e["type"]
    if not is_name(eid):
        raise FormatError(f"element {shown(eid)}: id is not a valid name")
    _refuse_unknown_fields(e, ELEMENT_FIELDS, f"element {eid}")
    if not isinstance(etype, str) or etype not in ELEMENT_TYPES:
        raise FormatError(f"element {eid}: unknown type {shown(etype)}")
    if eid in g.elements:
        raise FormatError(f"element {eid}: duplicate id")
    param = e.get("param")
    if etype not in ("0", "1") and param is None:
        raise FormatError(f"element {eid}: {article(etype)} {etype} needs a 'param'")
    if "label" in e and not isinstance(e["label"], str):
        raise FormatError(f"element {eid}: label must be a string, not {shown(e['label'])}")
    _check_unicode(e.get("label", ""), f"element {eid}: label")
    if param is not None and not isinstance(param, str):
        raise FormatError(f"element {eid}: param must be a string, not {shown(param)}")
    if "pos" in e and not isinstance(e["pos"], list):
        raise FormatError(f"element {eid}: pos must be [x, y], not {shown(e['pos'])}")
    if etype in TWO_PORTS:
        ports[eid] = _ports(eid, etype, e)
    try:
        g.add(etype, param, eid, state=e.get("state"), label=e.get("label"), pos=e.get("pos"))
    except FormatError:
        raise
    except GraphError as exc:
        raise FormatError(str(exc)) from None


def _check_unicode(text: str, where: str) -> None:
    try:
        text.encode("utf-8")
    except UnicodeEncodeError as exc:
        raise FormatError(f"{where}: is not valid Unicode text ({exc.reason} at position "
                          f"{exc.start})") from None


def _ports(eid: str, etype: str, e: dict) -> tuple[str, str]:
    if "port1" not in e or "port2" not in e:
        raise FormatError(f"element {eid}: {article(etype)} {etype} needs 'port1' and 'port2'")
    for name in ("port1", "port2"):
        if not is_name(e[name]):
            raise FormatError(f"element {eid}: {name} {shown(e[name])} is not a bond id")
    if e["port1"] == e["port2"]:
        raise FormatError(f"element {eid}: port1 and port2 are the same bond {e['port1']}; "
                          "a two-port needs two different bonds")
    return e["port1"], e["port2"]


def _add_bond(g: BondGraph, i: int, b: Any, ports: dict, seen: set[str]) -> None:
    if not isinstance(b, dict) or not {"id", "from", "to"} <= set(b):
        raise FormatError(f"bonds[{i}] needs 'id', 'from' and 'to'")
    bid = b["id"]
    if not is_name(bid):
        raise FormatError(f"bond {shown(bid)}: id is not a valid name")
    _refuse_unknown_fields(b, BOND_FIELDS, f"bond {bid}")
    for key in ("from", "to"):
        if not isinstance(b[key], str):
            raise FormatError(f"bond {bid}: '{key}' must be an element id, not {shown(b[key])}")
    if bid in seen:
        raise FormatError(f"bond {bid}: duplicate id")
    seen.add(bid)
    for end in (b["from"], b["to"]):
        if end in ports and bid not in ports[end]:
            p1, p2 = ports[end]
            raise FormatError(f"bond {bid}: joins two-port {end} but is neither its port1 "
                              f"({p1}) nor its port2 ({p2})")
    try:
        g._connect_ports(b["from"], b["to"], bid, ports)
    except GraphError as exc:
        raise FormatError(str(exc)) from None


# -- files ---------------------------------------------------------------------------------
def load(path: str | os.PathLike) -> BondGraph:
    """Read a ``bg-neutral-1`` JSON file (UTF-8, a UTF-8 byte-order mark is accepted)."""
    path = _as_path(path)
    doc = _json_of(_text_of(path), path)
    try:
        return graph_of(doc)
    except FormatError as exc:
        raise FormatError(f"{path}: {exc}") from None


def save(graph: BondGraph, path: str | os.PathLike) -> None:
    """Write a graph as a ``bg-neutral-1`` JSON file, atomically: all of it or nothing.

    The text goes to a temporary file in the same folder, is flushed to the disk and then
    takes the old file's place in one step, so a failed write leaves the old file intact.
    """
    path = _as_path(path)
    text = json.dumps(document_of(graph), indent=2, ensure_ascii=False, allow_nan=False) + "\n"
    try:
        graph_of(json.loads(text))
    except FormatError as exc:
        raise FormatError(f"{path}: not written, because it could not be loaded back: "
                          f"{exc}") from None
    _write_atomically(Path(os.path.realpath(path)), text)


def _as_path(path: Any) -> Path:
    if isinstance(path, bool) or not isinstance(path, (str, os.PathLike)) or path == "":
        raise FormatError(f"{shown(path)} is not a file path; give the path as text")
    return Path(path)


def _text_of(path: Path) -> str:
    try:
        info = path.stat()
        if stat.S_ISDIR(info.st_mode):
            raise FormatError(f"{path}: is a folder, not a file; give the path of a .json file")
        if not stat.S_ISREG(info.st_mode):
            raise FormatError(f"{path}: is not a regular file")
        if info.st_size > MAX_FILE_BYTES:
            raise FormatError(f"{path}: is {info.st_size / 2**20:.0f} MB; bond-graph files are "
                              f"limited to {MAX_FILE_BYTES // 2**20} MB (is it the right file?)")
        with open(path, "rb") as file:
            data = file.read(MAX_FILE_BYTES + 1)
    except FileNotFoundError:
        raise FormatError(f"{path}: no such file; check the name and the folder") from None
    except PermissionError:
        raise FormatError(f"{path}: cannot be read (permission denied)") from None
    except OSError as exc:
        raise FormatError(f"{path}: cannot be read ({exc.strerror or exc})") from None
    if len(data) > MAX_FILE_BYTES:
        raise FormatError(f"{path}: is larger than {MAX_FILE_BYTES // 2**20} MB")
    return _decoded(data, path)


def _decoded(data: bytes, path: Path) -> str:
    for bom, name in _OTHER_BOMS.items():
        if data.startswith(bom):
            raise FormatError(f"{path}: is {name} text; save it as UTF-8")
    if b"\x00" in data:
        raise FormatError(f"{path}: contains NUL bytes (UTF-16 text?); save it as UTF-8")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as exc:
        raise FormatError(f"{path}: is not UTF-8 text (byte 0x{data[exc.start]:02x} at position "
                          f"{exc.start}); save it as UTF-8") from None


def _json_of(text: str, path: Path) -> Any:
    try:
        return json.loads(text, parse_constant=_refuse_constant,
                          object_pairs_hook=_object_without_duplicates)
    except json.JSONDecodeError as exc:
        raise FormatError(f"{path}: not valid JSON ({exc.msg} at line {exc.lineno})") from None
    except FormatError as exc:
        raise FormatError(f"{path}: {exc}") from None
    except (RecursionError, MemoryError):
        raise FormatError(f"{path}: is nested too deeply to read (a bond-graph document is "
                          "four levels deep)") from None
    except ValueError as exc:  # e.g. an integer of more than 4300 digits
        raise FormatError(f"{path}: not valid JSON ({exc})") from None


def _refuse_constant(name: str) -> None:
    raise FormatError(f"{name} is not a JSON number; write a finite number")


def _object_without_duplicates(pairs: list[tuple[str, Any]]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in pairs:
        if key in out:
            raise FormatError(f"the field {shown(key)} is given twice in one object")
        out[key] = value
    return out


def _write_atomically(target: Path, text: str) -> None:
    if target.is_dir():
        raise FormatError(f"{target}: is a folder; give the path of a .json file")
    try:
        mode = stat.S_IMODE(target.stat().st_mode) if target.exists() else _default_mode()
        fd, temporary = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.",
                                         suffix=".tmp")
    except OSError as exc:
        raise FormatError(f"{target}: cannot be written ({exc.strerror or exc}); check that "
                          "the folder exists and may be written") from None
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as file:
            file.write(text)
            file.flush()
            os.fsync(file.fileno())
        os.chmod(temporary, mode)
        os.replace(temporary, target)
    except BaseException as exc:
        Path(temporary).unlink(missing_ok=True)
        if isinstance(exc, OSError):
            raise FormatError(f"{target}: not written ({exc.strerror or exc}); the old file, "
                              "if any, is unchanged") from None
        raise
    _sync_folder(target.parent)


def _default_mode() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return 0o666 & ~umask


def _sync_folder(folder: Path) -> None:
    try:  # so that the rename itself survives a power cut (POSIX; not possible on Windows)
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


provide("document_of", document_of)  # BondGraph.to_dict (graph.py cannot import this module)
provide("graph_of", graph_of)  # BondGraph.from_dict

__all__ = ["FORMAT", "MAX_FILE_BYTES", "document_of", "graph_of", "load", "save"]
