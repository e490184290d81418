"""The hostile-input corpus: no string or file runs code, hangs or escapes as a foreign error.

Every case of ``tests/hostile/`` goes through every entry point that reads text (``load``,
``BondGraph.from_dict``, ``add(param=)``, ``add(law=)``, outputs, ``declare_inputs``,
``linearize``, the checkers) in a worker process of its own (:mod:`hostile.worker`), with a
2 s limit per case and a marker file that a successful attack would create. Every case must
end in one of the package's own errors or a correct result.
"""

from __future__ import annotations

import codecs
import json
import os
import resource
import select
import subprocess
import sys
from pathlib import Path

import pytest

from bondgraph_teach.teaching import examples

HERE = Path(__file__).parent / "hostile"
LIMIT = 2.0  # seconds a case may take
READERS = ("load", "from_dict", "add_param", "add_law", "outputs", "linearize")
CHECKERS = ("check_expression", "check_state_equations", "check_matrix", "check_number")


def corpus(name: str) -> list[str]:
    lines = (HERE / name).read_text(encoding="utf-8").split("\n")
    return [line for line in lines if line and not line.startswith("#")]


REFUSED = corpus("refused.txt") + [
    "(" * 100_000 + "k" + ")" * 100_000,  # nesting: RecursionError in a recursive parser
    "-" * 100_000 + "k",
    "k**" * 5_000 + "k",
    " + ".join(f"k{i}" for i in range(100_000)),  # 100k terms
    "9" * 5_000,  # more digits than int() may read
    "k" * 3_000,
    "sqrt(" * 300 + "k" + ")" * 300,
    " + ".join(f"sqrt(10**329 + {i})" for i in range(120)),
    "k\x00",
    "",
    "   ",
]
PLAIN = corpus("plain.txt")


class Worker:
    """One worker process; restarted after a case that hangs or kills it."""

    def __init__(self, folder: Path):
        self.folder = folder
        self.process: subprocess.Popen | None = None
        self.start()

    def start(self) -> None:
        env = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "MPLBACKEND": "Agg",
               "PYTHONPATH": os.pathsep.join([str(HERE.parent.parent), str(HERE)])}
        self.process = subprocess.Popen(
            [sys.executable, str(HERE / "worker.py")], stdin=subprocess.PIPE,
            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True, cwd=self.folder,
            env=env, preexec_fn=_limit_memory)
        assert self.ask("ping", "", "", limit=120.0)["outcome"] == "returned"

    def stop(self) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.kill()
            self.process.wait()

    def ask(self, entry: str, text: str, path: str, limit: float = LIMIT) -> dict:
        process = self.process
        process.stdin.write(json.dumps({"entry": entry, "text": text, "path": path}) + "\n")
        process.stdin.flush()
        ready, _, _ = select.select([process.stdout], [], [], limit)
        if not ready:
            self.stop()
            self.start()
            return {"outcome": "hang", "type": "", "message": f"no answer in {limit} s"}
        line = process.stdout.readline()
        if not line:
            self.stop()
            self.start()
            return {"outcome": "crashed", "type": "", "message": "the worker died"}
        return json.loads(line)


def _limit_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (4 << 30, 4 << 30))  # MemoryError, not swapping


@pytest.fixture(scope="module")
def worker(tmp_path_factory):
    w = Worker(tmp_path_factory.mktemp("hostile"))
    yield w
    w.stop()


def run_case(worker: Worker, entry: str, text: str) -> dict:
    marker = worker.folder / f"MARKER-{entry}"
    path = worker.folder / "graph.json"
    result = worker.ask(entry, text.replace("MARKER", str(marker)), str(path))
    assert not marker.exists(), f"{entry}: the attack ran: {text[:80]!r}"
    assert not (worker.folder / "MARKER").exists()
    assert result["outcome"] not in ("hang", "crashed", "foreign"), (entry, text[:80], result)
    return result


def _short(text: str) -> str:
    return text if len(text) < 40 else f"{text[:20]}...({len(text)} chars)"


@pytest.mark.parametrize("entry", READERS + ("declare_inputs",))
@pytest.mark.parametrize("text", REFUSED, ids=_short)
def test_readers_refuse_hostile_text(worker, entry, text):
    result = run_case(worker, entry, text)
    assert result["outcome"] == "package_error", result


@pytest.mark.parametrize("entry", CHECKERS)
@pytest.mark.parametrize("text", REFUSED, ids=_short)
def test_checkers_answer_hostile_text_as_wrong(worker, entry, text):
    result = run_case(worker, entry, text)
    assert result["outcome"] == "package_error" or result["correct"] is False, result


@pytest.mark.parametrize("entry", ("load", "from_dict", "add_param"))
@pytest.mark.parametrize("text", PLAIN, ids=_short)
def test_plain_names_are_read_as_symbols(worker, entry, text):
    assert run_case(worker, entry, text)["outcome"] == "returned"


@pytest.mark.parametrize("entry", ("add_law", "outputs", "linearize", "declare_inputs")
                         + CHECKERS)
@pytest.mark.parametrize("text", PLAIN, ids=_short)
def test_plain_names_elsewhere_end_in_a_result_or_a_package_error(worker, entry, text):
    run_case(worker, entry, text)


# -- hostile files ------------------------------------------------------------------------
DOC = json.dumps(examples.mass_spring_damper().to_dict())
LATIN_1 = DOC.replace("mass-spring-damper", "Fédéric's car").encode("latin-1")


def _with(**change) -> bytes:
    doc = json.loads(DOC)
    doc.update(change)
    return json.dumps(doc).encode()


FILES = {
    "UTF-16 with BOM": DOC.encode("utf-16"),
    "UTF-16 without BOM": DOC.encode("utf-16-le"),
    "UTF-32": DOC.encode("utf-32"),
    "Latin-1": LATIN_1,
    "binary": bytes(range(256)) * 10,
    "empty": b"",
    "null": b"null",
    "a list": b"[]",
    "a string": b'"bg-neutral-1"',
    "[ nested 100,000 deep": b"[" * 100_000 + b"]" * 100_000,
    "{ nested 100,000 deep": b'{"a": ' * 100_000 + b"1" + b"}" * 100_000,
    "over 10 MB": DOC.encode() + b" " * (11 * 2**20),
    "NaN": DOC.replace('"id": "force"', '"id": "force", "pos": [NaN, 0]').encode(),
    "1e999": DOC.replace('"id": "force"', '"id": "force", "pos": [1e999, 0]').encode(),
    "5000-digit integer": DOC.replace('"id": "force"', '"id": "force", "pos": [' + "9" * 5000
                                      + ', 0]').encode(),
    "duplicate key": DOC.replace('"id": "force"', '"id": "force", "id": "push"').encode(),
    "a typo lable": DOC.replace('"id": "force"', '"id": "force", "lable": "F"').encode(),
    "100k-term parameter": DOC.replace('"param": "c"', '"param": "'
                                       + "+".join(["c"] * 100_000) + '"').encode(),
    "elements not a list": _with(elements={"a": 1}),
    "format missing": _with(format=None),
}


@pytest.mark.parametrize("name", list(FILES))
def test_hostile_files_end_in_a_format_error(worker, name):
    path = worker.folder / "hostile.json"
    path.write_bytes(FILES[name])
    result = worker.ask("load_file", "", str(path))
    assert result["outcome"] == "package_error" and result["type"] == "FormatError", result
    assert "hostile.json" in result["message"]


@pytest.mark.parametrize("name, path", [("missing", "nowhere/none.json"), ("folder", ".")])
def test_missing_paths_and_folders_end_in_a_format_error(worker, name, path):
    result = worker.ask("load_file", "", str(worker.folder / path))
    assert result["outcome"] == "package_error" and result["type"] == "FormatError", result


def test_a_utf8_byte_order_mark_is_accepted(worker):
    path = worker.folder / "bom.json"
    path.write_bytes(codecs.BOM_UTF8 + DOC.encode())
    assert worker.ask("load_file", "", str(path))["outcome"] == "returned"
