"""Mutated bond-graph documents for the fuzzers (``tests/test_hostile_fuzz.py``,
``tools/fuzz_format.py``): the package's example graphs, with values, keys, types and strings
changed, deleted, duplicated or replaced by hostile ones.

>>> from hypothesis import find
>>> doc = find(mutated_documents(), lambda d: isinstance(d, dict) and "lable" in str(d))
"""

from __future__ import annotations

import copy
import json
import time
from pathlib import Path
from typing import Any

from hypothesis import strategies as st

import bondgraph_teach as bgt
from bondgraph_teach import examples, vehicles
from bondgraph_teach.core.errors import BondGraphError
from bondgraph_teach.core.format import document_of, graph_of

HERE = Path(__file__).parent


def _seeds() -> list[dict]:
    graphs = [getattr(examples, name)() for name in (
        "capacitor_on_source", "dc_motor_gear", "gear_train", "lever", "mass_spring_damper",
        "modulated_lever", "parallel_rlc", "quarter_car_1dof", "quarter_car_2dof",
        "resistor_ladder", "rigid_masses", "series_rlc", "two_tanks")]
    graphs.append(examples.msd_chain(3))
    graphs += [vehicles.full_car_7dof().graph, vehicles.half_car_roll_4dof().graph,
               vehicles.pitch_plane_4dof().graph]
    track = vehicles.single_track().graph.copy()
    track.input_names = None  # bg-neutral-1 has no field for declared inputs
    graphs.append(track)
    return [document_of(g) for g in graphs]


SEEDS = _seeds()
HOSTILE = [line for line in (HERE / "refused.txt").read_text(encoding="utf-8").split("\n")
           if line and not line.startswith("#")]
FIELDS = ["format", "id", "title", "elements", "bonds", "type", "param", "state", "port1",
          "port2", "label", "pos", "from", "to", "lable", "Param", "law", "__class__", ""]

json_values = st.recursive(
    st.none() | st.booleans() | st.integers() | st.floats() | st.text(max_size=20),
    lambda inner: st.lists(inner, max_size=4) | st.dictionaries(st.text(max_size=8), inner,
                                                                 max_size=4),
    max_leaves=12)
odd_values = st.sampled_from([
    [], {}, [0], [1, 2, 3], "", " ", "0", "1/0", "x" * 5000, "(" * 5000, 10**400, -1, 1e308,
    float("nan"), float("inf"), True, None, [[[[[[[]]]]]]], "é", "\x00", "\ud800", (1, 2),
])
# deep copies: a mutation must never change the shared lists of odd_values
values = (json_values | odd_values | st.sampled_from(HOSTILE) | st.text()).map(copy.deepcopy)


def _places(doc: Any) -> list[tuple[Any, Any]]:
    """Every (container, key) in the document, found without recursion (a swap may have put
    a list inside itself: each container is visited once)."""
    places, stack, seen = [], [doc], set()
    while stack:
        node = stack.pop()
        if id(node) in seen:
            continue
        seen.add(id(node))
        keys = list(node) if isinstance(node, dict) else range(len(node))
        for key in keys:
            places.append((node, key))
            if isinstance(node[key], (dict, list)):
                stack.append(node[key])
    return places


def _edit_text(text: str, draw: Any) -> str:
    i = draw(st.integers(0, len(text)))
    piece = draw(st.text(max_size=4) | st.sampled_from(["(", ")", "*", "**", ".", "j", "e999",
                                                         "__", "'", "0", "/0", " "]))
    return text[:i] + piece + text[i + draw(st.integers(0, 2)):]


def _mutate_once(doc: Any, draw: Any) -> Any:
    places = _places(doc) if isinstance(doc, (dict, list)) else []
    if not places:
        return draw(values)
    node, key = draw(st.sampled_from(places))
    action = draw(st.sampled_from(["replace", "delete", "add key", "rename", "duplicate",
                                   "edit text", "edit text", "swap"]))
    if action == "replace":
        node[key] = draw(values)
    elif action == "delete":
        del node[key]
    elif action == "add key" and isinstance(node, dict):
        node[draw(st.sampled_from(FIELDS) | st.text(max_size=6))] = draw(values)
    elif action == "rename" and isinstance(node, dict):
        node[draw(st.sampled_from(FIELDS))] = node.pop(key)
    elif action == "duplicate" and isinstance(node, list):
        node.append(copy.deepcopy(node[key]))
    elif action == "edit text" and isinstance(node[key], str):
        node[key] = _edit_text(node[key], draw)
    elif action == "swap":
        other_node, other_key = draw(st.sampled_from(places))
        node[key], other_node[other_key] = other_node[other_key], node[key]
    return doc


@st.composite
def mutated_documents(draw: Any) -> Any:
    """A seed document with one to four mutations."""
    doc = copy.deepcopy(draw(st.sampled_from(SEEDS)))
    for _ in range(draw(st.integers(1, 4))):
        doc = _mutate_once(doc, draw)
    return doc


def outcome(doc: Any, folder: Path) -> tuple[str, float, float, str]:
    """Read ``doc`` as a Python object and as a file: the kind of outcome (``graph``, ``error``
    or ``foreign``), the seconds it took on the clock and of CPU time, and why if foreign.

    A graph read must also survive ``save`` and ``load`` unchanged.
    """
    start, cpu = time.perf_counter(), time.process_time()
    try:
        results = [_read_object(doc), _read_file(doc, folder)]
        for g in results:
            if g is not None:
                _check_round_trip(g, folder)
        kind, why = ("graph" if any(results) else "error"), ""
    except BondGraphError as exc:
        kind, why = "foreign", f"round trip of a read graph failed: {exc}"
    except BaseException as exc:  # noqa: BLE001 - a foreign exception is what we count
        kind, why = "foreign", f"{type(exc).__name__}: {str(exc)[:200]}"
    return kind, time.perf_counter() - start, time.process_time() - cpu, why


def _read_object(doc: Any) -> bgt.BondGraph | None:
    try:
        return graph_of(doc)
    except BondGraphError:
        return None


def _read_file(doc: Any, folder: Path) -> bgt.BondGraph | None:
    path = folder / "fuzzed.json"
    try:
        text = json.dumps(doc)
    except (TypeError, ValueError, RecursionError):  # not JSON: tuples as keys, NaN is fine
        return None
    path.write_text(text, encoding="utf-8", errors="surrogatepass")
    try:
        return bgt.load(path)
    except BondGraphError:
        return None


def _check_round_trip(g: bgt.BondGraph, folder: Path) -> None:
    path = folder / "saved.json"
    try:
        bgt.save(g, path)
    except BondGraphError:
        if g.input_names is None and all(e.law is None for e in g.elements.values()):
            raise
        return
    again = bgt.load(path)
    if again.to_dict() != g.to_dict():
        raise bgt.FormatError(f"save then load changed the graph: {g.to_dict()}")
