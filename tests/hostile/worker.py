"""Runs hostile cases one by one for ``tests/test_hostile.py``, in a process of its own.

Reads one JSON request a line on stdin (``{"entry": ..., "text": ..., "path": ...}``), runs it
through the entry point named and answers one JSON line on stdout: how it ended (``returned``,
``package_error`` or ``foreign``), the exception type and message, and, for a checker, whether
the answer was judged right. The parent enforces the time limit and looks for the marker file.
"""

from __future__ import annotations

import copy
import json
import os
import sys
from typing import Any

import bondgraph_teach as bgt
from bondgraph_teach.core.errors import BondGraphError
from bondgraph_teach.teaching import examples, exercises

BASE = examples.mass_spring_damper().to_dict()


def _document(text: str) -> dict:
    doc = copy.deepcopy(BASE)
    next(e for e in doc["elements"] if e["id"] == "damper")["param"] = text
    return doc


def _load(text: str, path: str) -> Any:
    with open(path, "w", encoding="utf-8") as file:
        json.dump(_document(text), file)
    return bgt.load(path)


def _add(text: str, **law: Any) -> Any:
    g = examples.mass_spring_damper()
    if law:
        return g.add("R", "c2", id="extra", law=text)
    return g.add("R", text, id="extra")


ENTRIES = {
    "ping": lambda text, path: None,
    "load": _load,
    "load_file": lambda text, path: bgt.load(path),
    "from_dict": lambda text, path: bgt.BondGraph.from_dict(_document(text)),
    "add_param": lambda text, path: _add(text),
    "add_law": lambda text, path: _add(text, law=True),
    "outputs": lambda text, path: examples.mass_spring_damper().state_equations(
        outputs={"y": text}),
    "declare_inputs": lambda text, path: examples.mass_spring_damper().declare_inputs(text),
    "linearize": lambda text, path: examples.mass_spring_damper().state_equations().linearize(
        x0={"p_mass": text}),
    "check_expression": lambda text, path: exercises.check_expression(text, "k"),
    "check_state_equations": lambda text, path: exercises.check_state_equations(
        examples.mass_spring_damper(), [text, text]),
    "check_matrix": lambda text, path: exercises.check_matrix([[text]], [["k"]]),
    "check_number": lambda text, path: exercises.check_number(text, 7.0),
}


def run(request: dict) -> dict:
    """Run one case and say how it ended."""
    try:
        value = ENTRIES[request["entry"]](request["text"], request["path"])
    except BondGraphError as exc:
        return {"outcome": "package_error", "type": type(exc).__name__, "message": str(exc)[:300]}
    except BaseException as exc:  # noqa: BLE001 - a foreign exception is what we look for
        return {"outcome": "foreign", "type": type(exc).__name__, "message": str(exc)[:300]}
    correct = getattr(value, "correct", None)
    return {"outcome": "returned", "type": type(value).__name__,
            "correct": correct if isinstance(correct, bool) else None}


def main() -> None:
    answers = os.fdopen(os.dup(sys.stdout.fileno()), "w")
    sys.stdout = sys.stderr  # whatever the package prints must not mix with the answers
    for line in sys.stdin:
        answers.write(json.dumps(run(json.loads(line))) + "\n")
        answers.flush()


if __name__ == "__main__":
    main()
