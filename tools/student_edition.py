"""The student edition: every chapter of `_toc.yml` without its solutions or hidden checks.

`make student` writes `_build/student/`: the chapter notebooks with every `{solution}` block
and every cell tagged `solution` removed, the hidden checks (cells tagged `remove-cell`) dropped,
the answer keys (`answer-key`) and the Colab install cell (`colab`) kept so that the checkers
still work, outputs cleared, and a README for students.

>>> text = "Intro.\\n\\n```{solution} ex-1\\n:class: dropdown\\n\\n42\\n```\\n\\nAfter."
>>> print(strip_solutions(text))
Intro.
<BLANKLINE>
After.
"""

from __future__ import annotations

import argparse
import re
import shutil
from pathlib import Path

import nbformat
import yaml

ROOT = Path(__file__).resolve().parent.parent
FENCE = re.compile(r"^\s*(`{3,}|:{3,})\s*(.*)$")
KEPT_HIDDEN = {"answer-key", "colab"}   # remove-cell cells a student edition needs

README = """\
# Bond graphs for vehicle dynamics: student edition

Every chapter of the book as a notebook, without the solutions.

* Open the folder in JupyterLab (`jupyter lab` in this folder) and run a chapter from the top
  (Run > Run All Cells). A grey "..." line is a cell whose code is folded: the book computes a
  figure or a sentence with it; click it to see the code.
* Each exercise has a cell like `answer = None  # ...`: put your answer there and run the cell.
  The checker below it says "Right.", or what is wrong and a hint. It compares with a key
  computed in a folded cell before the exercises: reading it gives the answer away.
* The package: `pip install "bondgraph_teach[widgets]"` from the book's repository (or run the
  first cell on Colab, which installs it). The sliders need `ipywidgets`.
"""


def chapters(root: Path = ROOT) -> list[Path]:
    """The chapter files named by `_toc.yml`, in book order (suffix resolved).

    >>> [p.name for p in chapters()][:2]
    ['intro.md', 'how-to-use.ipynb']
    """
    toc = yaml.safe_load((root / "_toc.yml").read_text())
    names = [toc["root"]]
    for part in toc.get("parts", []):
        names += [chapter["file"] for chapter in part.get("chapters", [])]
    paths = []
    for name in names:
        found = [root / f"{name}{suffix}" for suffix in (".ipynb", ".md")]
        paths += [p for p in found if p.exists()][:1]
    return paths


def blocks(text: str) -> list[tuple[str, str]]:
    """Split Markdown into top-level pieces: ``(directive_name, text)``, "" for plain text.

    >>> [name for name, _ in blocks("a\\n\\n```{exercise}\\nx\\n```\\nb")]
    ['', 'exercise', '']
    """
    pieces: list[tuple[str, list[str]]] = []
    stack: list[str] = []
    for line in text.split("\n"):
        fence = FENCE.match(line)
        if fence and stack and not fence.group(2) and fence.group(1)[0] == stack[-1][0] \
                and len(fence.group(1)) >= len(stack[-1]):
            stack.pop()
            pieces[-1][1].append(line)
            if not stack:
                pieces.append(("", []))
            continue
        if fence and not stack:
            directive = re.match(r"\{([\w:-]+)\}", fence.group(2))
            pieces.append((directive.group(1) if directive else "code", [line]))
            stack.append(fence.group(1))
            continue
        if fence:
            stack.append(fence.group(1))
        if not pieces:
            pieces.append(("", []))
        pieces[-1][1].append(line)
    return [(name, "\n".join(lines)) for name, lines in pieces if lines]


def strip_solutions(text: str) -> str:
    """Markdown without its `{solution}` blocks (and without the blank lines they leave)."""
    kept = "\n".join(body for name, body in blocks(text) if name != "solution")
    return re.sub(r"\n{3,}", "\n\n", kept).strip("\n")


def student_notebook(nb: nbformat.NotebookNode) -> nbformat.NotebookNode:
    """A copy of a chapter notebook as a student gets it (see the module docstring)."""
    cells = []
    for cell in nb.cells:
        tags = set(cell.metadata.get("tags", []))
        if "solution" in tags or ("remove-cell" in tags and not tags & KEPT_HIDDEN):
            continue
        cell = nbformat.from_dict(dict(cell))
        if cell.cell_type == "markdown":
            cell.source = strip_solutions(cell.source)
            if not cell.source.strip():
                continue
        if cell.cell_type == "code":
            cell.outputs, cell.execution_count = [], None
        cells.append(cell)
    out = nbformat.from_dict(dict(nb))
    out.cells = cells
    return out


def write_student_edition(out: Path, root: Path = ROOT) -> list[Path]:
    """Write every chapter's student version and a README into `out`; return the files."""
    if out.exists():
        shutil.rmtree(out)
    out.mkdir(parents=True)
    written = []
    for path in chapters(root):
        target = out / path.name
        if path.suffix == ".ipynb":
            nbformat.write(student_notebook(nbformat.read(path, as_version=4)), target)
        else:
            target.write_text(strip_solutions(path.read_text()) + "\n")
        written.append(target)
    (out / "README.md").write_text(README)
    return written


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", type=Path, default=ROOT / "_build" / "student")
    files = write_student_edition(parser.parse_args().out)
    print(f"student edition: {len(files)} chapters in {files[0].parent}")


if __name__ == "__main__":
    main()
