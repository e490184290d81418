"""Autograded assignments (otter-grader) made from the chapters' checked exercises.

`make assignments` writes `_build/assignments/<chapter>/`: an Otter master notebook (the
chapter's setup cell, then one question per exercise whose checker compares with an answer key)
and what `otter assign` makes of it: `student/` (the release) and `autograder/` (the zip that
`otter run` grades a submission with, no container needed). The answer keys go only into the
hidden tests, so the release does not contain them.

An exercise is a code cell ``answer = None  # label: ...`` followed by a checker call
``check_number(answer, key_..., ...)`` or ``check_expression(answer, key_..., ...)``; its key is
computed in the chapter's cell tagged ``answer-key``.

>>> cell = 'answer = None  # fc-ex1: the states\\ncheck_number(answer, key_fc_ex1)'
>>> exercise_of(cell)
('fc-ex1', [('answer', 'key_fc_ex1', 'check_number(answer, key_fc_ex1)')])
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
from dataclasses import dataclass
from pathlib import Path

import nbformat

sys.path.insert(0, str(Path(__file__).resolve().parent))
from student_edition import ROOT, blocks, chapters  # noqa: E402

ANSWER = re.compile(r"^(\w+) = None\s*#\s*([\w-]+):", re.M)
CHECK = re.compile(r"check_(?:number|expression)\(\s*(\w+),\s*(key_\w+)")


@dataclass
class Exercise:
    """One autogradable exercise: its label, prompt, answer variable, checker cell and key."""

    label: str
    prompt: str
    checks: list[tuple[str, str, str]]   # (answer variable, key name, checker call)


def exercise_of(source: str) -> tuple[str, list[tuple[str, str, str]]] | None:
    """The exercise label of a checker cell and its ``(variable, key, call)`` checks, or None."""
    answers = {m.group(1): m.group(2) for m in ANSWER.finditer(source)}
    checks = [(m.group(1), m.group(2), _call(source, m.start())) for m in CHECK.finditer(source)]
    if not checks or any(variable not in answers for variable, _, _ in checks):
        return None
    return answers[checks[0][0]], checks


def _call(source: str, start: int) -> str:
    # the checker call that starts at `start`, up to its closing parenthesis, on one line
    depth = 0
    for end in range(start, len(source)):
        depth += {"(": 1, ")": -1}.get(source[end], 0)
        if source[end] == ")" and depth == 0:
            return " ".join(source[start:end + 1].split())
    raise ValueError(f"unclosed checker call in {source!r}")


def prompts(nb: nbformat.NotebookNode) -> dict[str, str]:
    """The text of every `{exercise}` directive of a notebook, by its `:label:`."""
    found = {}
    for cell in nb.cells:
        if cell.cell_type != "markdown":
            continue
        for name, body in blocks(cell.source):
            label = re.search(r"^:label:\s*(\S+)", body, re.M)
            if name == "exercise" and label:
                text = [line for line in body.split("\n")[1:-1] if not line.startswith(":")]
                title = re.match(r"\s*[`:]{3,}\{exercise\}[ \t]*(.*)", body).group(1)
                found[label.group(1)] = (f"**{title}**\n\n" if title else "") + \
                    "\n".join(text).strip()
    return found


def chapter_exercises(nb: nbformat.NotebookNode) -> tuple[str, list[str], list[Exercise]]:
    """The chapter's setup cell, the code cells up to its last answer key, and its exercises.

    The keys may use anything the chapter computed before them, so they are computed by
    running the chapter's code up to the last key cell.
    """
    code = [c for c in nb.cells if c.cell_type == "code"
            and "colab" not in c.metadata.get("tags", [])]
    keys = [i for i, c in enumerate(code) if "answer-key" in c.metadata.get("tags", [])]
    texts, exercises = prompts(nb), []
    for cell in code:
        found = exercise_of(cell.source)
        if found and found[0] in texts and keys:
            exercises.append(Exercise(found[0], texts[found[0]], found[1]))
    upto = [c.source for c in code[:keys[-1] + 1]] if keys else []
    return code[0].source if code else "", upto, exercises


def key_values(cells: list[str], names: list[str], cwd: Path) -> dict[str, str]:
    """The answer keys as Python literals (numbers, or text for expressions), computed by
    running the chapter's cells up to its last key cell in a fresh kernel."""
    from nbclient import NotebookClient

    pairs = ", ".join(f"{name!r}: {name}" for name in names)
    probe = ("import json, numbers\nprint(json.dumps({n: repr(float(v) if isinstance(v, "
             f"numbers.Real) else str(v)) for n, v in {{{pairs}}}.items()}}))")
    nb = nbformat.v4.new_notebook(cells=[nbformat.v4.new_code_cell(c)
                                         for c in [*cells, probe]])
    NotebookClient(nb, timeout=300, kernel_name="python3",
                   resources={"metadata": {"path": str(cwd)}}).execute()
    text = "".join(o.get("text", "") for o in nb.cells[-1].outputs if o.output_type == "stream")
    return json.loads(text.strip().splitlines()[-1])


def raw(text: str) -> nbformat.NotebookNode:
    return nbformat.v4.new_raw_cell(text)


def master_notebook(title: str, setup: str, exercises: list[Exercise],
                    keys: dict[str, str]) -> nbformat.NotebookNode:
    """The Otter master notebook: a config cell, the setup, one question per exercise.

    The solution line is the key's value (Otter releases it as ``answer = ...``); the test,
    hidden from students, is the chapter's own checker with the key written in.
    """
    cells = [raw("# ASSIGNMENT CONFIG\ninit_cell: false\nexport_cell: false\n"
                 "check_all_cell: false\nrun_tests: false"),
             nbformat.v4.new_markdown_cell(f"# {title}: exercises\n\nRun the first cell, then "
                                           "give each answer in the cell under its question."),
             nbformat.v4.new_code_cell(setup)]
    for n, ex in enumerate(exercises, 1):
        solution = "\n".join(f"{variable} = {keys[key]}  # SOLUTION"
                             for variable, key, _ in ex.checks)
        asserts = "\n".join(f"assert bool({call.replace(key, keys[key])})"
                            for _, key, call in ex.checks)
        cells += [
            raw(f"# BEGIN QUESTION\nname: q{n}\npoints: 1"),
            nbformat.v4.new_markdown_cell(f"**Question {n}** ({ex.label}). {ex.prompt}"),
            raw("# BEGIN SOLUTION"),
            nbformat.v4.new_code_cell(solution),
            raw("# END SOLUTION"),
            raw("# BEGIN TESTS"),
            nbformat.v4.new_code_cell(
                '""" # BEGIN TEST CONFIG\nhidden: true\n""" # END TEST CONFIG\n'
                "from bondgraph_teach.teaching.exercises import check_expression, check_number\n"
                + asserts),
            raw("# END TESTS"),
            raw("# END QUESTION"),
        ]
    nb = nbformat.v4.new_notebook(cells=cells)
    nb.metadata["kernelspec"] = {"display_name": "Python 3 (ipykernel)", "language": "python",
                                 "name": "python3"}
    return nb


def write_assignments(out: Path, root: Path = ROOT,
                      only: set[str] | None = None) -> dict[str, int]:
    """Build the assignment of every chapter (or of those named in ``only``) with
    `otter assign`; return the number of questions per chapter."""
    if out.exists():
        shutil.rmtree(out)
    counts = {}
    for path in chapters(root):
        if path.suffix != ".ipynb" or (only and path.stem not in only):
            continue
        nb = nbformat.read(path, as_version=4)
        setup, key_cells, exercises = chapter_exercises(nb)
        if not exercises:
            continue
        folder = out / path.stem
        folder.mkdir(parents=True)
        title = nb.cells[0].source.split("\n# ", 1)[-1].split("\n")[0].lstrip("# ")
        master = folder / f"{path.stem}.ipynb"
        keys = key_values(key_cells, [key for ex in exercises for _, key, _ in ex.checks],
                          path.parent)
        nbformat.write(master_notebook(title, setup, exercises, keys), master)
        done = subprocess.run([sys.executable, "-m", "otter", "assign", "--no-pdfs",
                               "--no-run-tests", str(master), str(folder / "dist")],
                              cwd=folder, capture_output=True, text=True)
        if done.returncode:
            raise RuntimeError(f"otter assign failed for {path.name}:\n{done.stderr[-2000:]}")
        counts[path.stem] = len(exercises)
    return counts


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("out", nargs="?", type=Path, default=ROOT / "_build" / "assignments")
    parser.add_argument("--only", nargs="*", help="chapter names (default: every chapter)")
    args = parser.parse_args()
    counts = write_assignments(args.out, only=set(args.only or []))
    print(f"assignments: {sum(counts.values())} questions in {len(counts)} chapters: {counts}")


if __name__ == "__main__":
    main()
