"""No exercise cell shows its answer: each chapter is run, its answer keys are read from the
kernel (``key_*`` variables and the ``expected`` dict of the hidden key cells), and the
source and the outputs of every cell a student answers in must not contain them.

A key is looked for as written (its ``repr`` or, for a number, rounded to 3 and 4
significant digits); keys too plain to be telling (small integers, one-letter strings) are
skipped, since they appear in any text.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

BOOK = Path(__file__).resolve().parents[1] / "book"
CHAPTERS = sorted(p.stem for p in BOOK.glob("*.ipynb"))

DUMP_KEYS = """
import json as _json
_keys = {k: v for k, v in globals().items() if k.startswith("key_")}
if isinstance(globals().get("expected"), dict):
    _keys.update({f"expected[{k!r}]": v for k, v in expected.items()})
def _plain(v):
    try:
        return float(v) if not isinstance(v, str) else v
    except (TypeError, ValueError):
        return str(v)
print("KEYS=" + _json.dumps({k: _plain(v) for k, v in _keys.items()}))
"""


def _answer_cells(nb) -> list[int]:
    """Cells where a student gives an answer: they call a checker on ``answer``."""
    return [i for i, c in enumerate(nb.cells) if c.cell_type == "code"
            and re.search(r"\bcheck_\w+\(\s*answer", c.source)
            and "answer-key" not in c.metadata.get("tags", [])]


def _forms(value) -> list[str]:
    if isinstance(value, str):
        return [value] if len(value.strip()) > 2 else []
    if value != value or abs(value) < 1e-12:  # nan, zero
        return []
    if float(value).is_integer() and abs(value) < 1000:
        return []
    return sorted({f"{value:.3g}", f"{value:.4g}", repr(value)})


def _text(cell) -> str:
    parts = [cell.source]
    for out in cell.get("outputs", []):
        parts.append(out.get("text", ""))
        for data in out.get("data", {}).values():
            parts.append(data if isinstance(data, str) else json.dumps(data))
    return "\n".join(parts)


def _leaks(nb) -> tuple[dict, list[str]]:
    """Run ``nb``; its keys, and every place an answer cell shows one."""
    cells = _answer_cells(nb)
    nb.cells.append(nbformat.v4.new_code_cell(DUMP_KEYS))
    NotebookClient(nb, timeout=600, kernel_name="python3",
                   resources={"metadata": {"path": str(BOOK)}}).execute()
    dump = "".join(o.get("text", "") for o in nb.cells[-1].outputs)
    keys = json.loads(dump.split("KEYS=", 1)[1])
    leaks = []
    for i in cells:
        text = _text(nb.cells[i])
        for name, value in keys.items():
            for form in _forms(value):
                if re.search(rf"(?<![\w.]){re.escape(form)}(?![\w])", text):
                    leaks.append(f"cell {i} shows {name} = {form}")
    return keys, leaks


@pytest.mark.parametrize("chapter", CHAPTERS)
def test_no_exercise_cell_shows_its_answer(chapter, monkeypatch):
    nb = nbformat.read(BOOK / f"{chapter}.ipynb", as_version=4)
    if not _answer_cells(nb):
        pytest.skip("no checked exercises")
    monkeypatch.delenv("MPLBACKEND", raising=False)  # the kernel's inline backend, as in the book
    keys, leaks = _leaks(nb)
    assert keys, f"{chapter}: exercises with checkers but no key_* or expected[...] found"
    assert not leaks, f"{chapter}: " + "; ".join(leaks)


def test_an_answer_cell_that_prints_its_key_is_caught():
    nb = nbformat.v4.new_notebook()
    nb.cells = [
        nbformat.v4.new_code_cell("key_ex1 = 2 * 3.14159 * 1.5\nkey_ex2 = 'zd + b*thd'"),
        nbformat.v4.new_code_cell("def check_number(a, k):\n    return 'Your turn.'"),
        nbformat.v4.new_code_cell("answer = None\nprint(round(key_ex1, 3))\n"
                                  "check_number(answer, key_ex1)"),
        nbformat.v4.new_code_cell("answer = None  # the formula zd + b*thd\n"
                                  "check_number(answer, key_ex2)"),
        nbformat.v4.new_code_cell("answer = None\ncheck_number(answer, key_ex1)"),
    ]
    keys, leaks = _leaks(nb)
    assert set(keys) == {"key_ex1", "key_ex2"}
    assert leaks == ["cell 2 shows key_ex1 = 9.425", "cell 3 shows key_ex2 = zd + b*thd"], leaks
