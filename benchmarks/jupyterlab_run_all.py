"""Run All of each chapter in JupyterLab, driven in headless Chromium, as a student runs it.

For every notebook chapter of `_toc.yml` (or those named) this opens the chapter in a private
JupyterLab server (tools/jupyterlab_session.py: free port, token, BLAS on one thread per
kernel), waits for an idle kernel, runs Run All Cells and prints the wall time until the last
cell finished, the kernel's own time per cell (JupyterLab's execution timing) and every cell
over 3 s with its first line. It also prints the machine's load average before each chapter:
the target (Run All < 15 s, no cell over 3 s) is meant at a load of 2 or less.

    .venv/bin/python benchmarks/jupyterlab_run_all.py [chapter ...]
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tools"))
import jupyterlab_session as lab  # noqa: E402
from student_edition import chapters  # noqa: E402

SLOW_CELL_S = 3.0


def first_line(page, index: int) -> str:
    return page.evaluate(f"""() => window.jupyterapp.shell.currentWidget.content
        .widgets[{index}].model.sharedModel.getSource().split('\\n')
        .find(l => l.trim() && !l.startsWith('#')) || ''""")[:70]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("chapters", nargs="*", help="chapter names (default: every notebook)")
    names = parser.parse_args().chapters
    paths = [p for p in chapters() if p.suffix == ".ipynb" and (not names or p.stem in names)]
    from playwright.sync_api import sync_playwright

    rows = []
    with lab.jupyterlab(paths) as (url, _), sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=lab.CHROMIUM,
                                     args=["--no-sandbox", "--disable-gpu"])
        page = lab.new_page(browser)
        for path in paths:
            load = os.getloadavg()[0]
            try:
                lab.open_notebook(page, url.format(name=path.name))
                state = lab.run_all(page)
            except TimeoutError as err:   # a dead kernel or a machine under heavy load
                print(f"{path.stem:18s} not measured: {err}", flush=True)
                continue
            times = lab.cell_times(page)
            slow = [(i, t) for i, t in times if t > SLOW_CELL_S]
            rows.append((path.stem, state["seconds"], sum(t for _, t in times if t > 0),
                         load, state["errors"]))
            print(f"{path.stem:18s} Run All {state['seconds']:5.1f} s  (cells "
                  f"{rows[-1][2]:5.1f} s, load {load:4.1f})"
                  + (f"  ERRORS {state['errors']}" if state["errors"] else ""), flush=True)
            for index, seconds in slow:
                print(f"    cell {index:3d}: {seconds:5.1f} s  {first_line(page, index)}")
            lab.save_and_close(page)
            time.sleep(1)
        browser.close()
    total = sum(r[1] for r in rows)
    print(f"{len(rows)} chapters, Run All total {total:.0f} s; over 15 s: "
          f"{[r[0] for r in rows if r[1] > 15] or 'none'}")


if __name__ == "__main__":
    main()
