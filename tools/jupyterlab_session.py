"""A private JupyterLab server and a Chromium page driving it, as a student uses the book.

Used by `tests/test_jupyterlab.py` (the acceptance test) and `benchmarks/jupyterlab_run_all.py`
(Run All times). The server runs on a free port with a random token, serves a copy of the
chapters (saving never touches `book/`), reads its settings from a temporary folder (the
book's `binder/overrides.json` plus `windowingMode: none`, so that every cell is rendered and
can be inspected) and is stopped at the end, with its kernels.

>>> free_port() > 1024
True
"""

from __future__ import annotations

import json
import os
import secrets
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
CHROMIUM = os.environ.get("BONDGRAPH_TEACH_CHROMIUM", "/usr/bin/chromium")
OVERRIDES = ROOT / "binder" / "overrides.json"

# JavaScript run in the page. The app object is exposed by --LabApp.expose_app_in_browser.
JS_STATE = """() => {
  const panel = window.jupyterapp.shell.currentWidget;
  if (!panel || !panel.content || !panel.sessionContext) return null;
  const kernel = panel.sessionContext.session && panel.sessionContext.session.kernel;
  const cells = panel.content.widgets.filter(c => c.model.type === 'code');
  return {
    kernel: kernel ? kernel.status : 'none',
    pending: cells.filter(c => c.model.executionCount === null).length,
    running: cells.filter(c => c.promptNode && c.promptNode.textContent.includes('*')).length,
    errors: cells.flatMap(c => c.model.outputs.toJSON()
                              .filter(o => o.output_type === 'error')
                              .map(o => o.ename + ': ' + o.evalue)),
    cells: cells.length,
  };
}"""


def free_port() -> int:
    """A TCP port nobody listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _settings(folder: Path) -> None:
    """User settings: the book's overrides, every cell rendered (no virtual scrolling) and
    each cell's execution timing recorded."""
    overrides = json.loads(OVERRIDES.read_text()) if OVERRIDES.exists() else {}
    tracker = overrides.setdefault("@jupyterlab/notebook-extension:tracker", {})
    tracker.update(windowingMode="none", recordTiming=True)   # recordTiming: cell_times()
    for plugin, values in overrides.items():
        package, name = plugin.split(":")
        target = folder / package / f"{name}.jupyterlab-settings"
        target.parent.mkdir(parents=True, exist_ok=True)
        target.write_text(json.dumps(values))


@contextmanager
def jupyterlab(notebooks: list[Path]) -> Iterator[tuple[str, Path]]:
    """Start JupyterLab on copies of ``notebooks``; yield (base URL with token, their folder)."""
    work = Path(tempfile.mkdtemp(prefix="bgt-lab-"))
    served = work / "book"
    served.mkdir()
    for nb in notebooks:
        shutil.copy(nb, served / nb.name)
    _settings(work / "settings")
    port, token = free_port(), secrets.token_hex(16)
    env = {k: v for k, v in os.environ.items() if k != "MPLBACKEND"}
    env.update(JUPYTERLAB_SETTINGS_DIR=str(work / "settings"),
               JUPYTERLAB_WORKSPACES_DIR=str(work / "workspaces"),
               JUPYTER_RUNTIME_DIR=str(work / "runtime"), OPENBLAS_NUM_THREADS="1")
    cmd = [str(Path(sys.executable).parent / "jupyter-lab"), "--no-browser",
           f"--port={port}", "--ServerApp.ip=127.0.0.1", f"--IdentityProvider.token={token}",
           f"--ServerApp.root_dir={served}", "--LabApp.expose_app_in_browser=True",
           "--LabApp.news_url=", "--allow-root"]
    log = open(work / "server.log", "w")
    server = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT,
                              start_new_session=True)
    previous = signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # so finally runs
    base = f"http://127.0.0.1:{port}"
    try:
        deadline = time.time() + 60
        while True:
            try:
                urllib.request.urlopen(f"{base}/api/status?token={token}", timeout=2)
                break
            except OSError:
                if time.time() > deadline or server.poll() is not None:
                    log.flush()
                    tail = (work / "server.log").read_text()[-3000:]
                    raise RuntimeError(f"JupyterLab did not start:\n{tail}") from None
                time.sleep(0.5)
        yield f"{base}/lab/tree/{{name}}?token={token}", served
    finally:
        signal.signal(signal.SIGTERM, previous)
        server.terminate()
        try:
            server.wait(timeout=20)
        except subprocess.TimeoutExpired:
            server.kill()
        log.close()
        shutil.rmtree(work, ignore_errors=True)


def new_page(browser):
    """A page of 1400 x 900 that leaves a notebook without asking: the browser's "leave
    this page?" dialog (a reopened notebook counts as changed) is accepted, where Playwright
    would dismiss it and so stay on the old notebook."""
    page = browser.new_page(viewport={"width": 1400, "height": 900})
    page.on("dialog", lambda dialog: dialog.accept())
    return page


def current_notebook(page) -> str:
    """A CSS selector of the notebook in the current tab (other tabs stay in the page, and
    their cells are not rendered while hidden)."""
    return "#" + page.evaluate("() => window.jupyterapp.shell.currentWidget.id") + " .jp-Notebook"


def wait_for(page, predicate: str, timeout_s: float, what: str) -> None:
    """Poll a JavaScript predicate in the page until it is true."""
    deadline = time.time() + timeout_s
    while not page.evaluate(predicate):
        if time.time() > deadline:
            raise TimeoutError(f"waited {timeout_s:.0f} s for {what}")
        time.sleep(0.25)


def open_notebook(page, url: str, timeout_s: float = 90) -> None:
    """Open a notebook page and wait for its kernel to be idle."""
    page.goto(url)
    name = url.split("/lab/tree/")[1].split("?")[0]
    wait_for(page, "() => !!window.jupyterapp && !!window.jupyterapp.shell.currentWidget"
             f" && window.jupyterapp.shell.currentWidget.context?.path === {name!r}",
             timeout_s, "the notebook to open")
    wait_for(page, f"() => {{ const s = ({JS_STATE})(); return s && s.kernel === 'idle'; }}",
             timeout_s, "an idle kernel")


def run_all(page, timeout_s: float = 300) -> dict:
    """Run All Cells and wait until every code cell ran (or one failed); return the state."""
    started = time.time()
    # not awaited: the state is polled, so that a cell that never ends is reported
    page.evaluate("() => { window.jupyterapp.commands.execute('notebook:run-all-cells'); }")
    while True:
        state = page.evaluate(JS_STATE)
        if state["kernel"] == "idle" and state["running"] == 0 and (
                state["pending"] == 0 or state["errors"]):
            state["seconds"] = time.time() - started
            return state
        if time.time() - started > timeout_s:
            raise TimeoutError(f"Run All still running after {timeout_s} s: {state}")
        time.sleep(0.2)


def cell_times(page) -> list[tuple[int, float]]:
    """(cell index, seconds) of every code cell, from the execution timing JupyterLab keeps."""
    return page.evaluate("""() => {
      const panel = window.jupyterapp.shell.currentWidget;
      return panel.content.widgets.map((c, i) => [i, c.model]).filter(([i, m]) => m.type === 'code')
        .map(([i, m]) => {
          const t = m.getMetadata ? m.getMetadata('execution') : null;
          if (!t || !t['shell.execute_reply'] || !t['iopub.execute_input']) return [i, -1];
          const ms = Date.parse(t['shell.execute_reply']) - Date.parse(t['iopub.execute_input']);
          return [i, ms / 1000];
        });
    }""")


def save_and_close(page) -> None:
    """Save the current notebook (widget state included, see binder/overrides.json)."""
    page.evaluate("() => window.jupyterapp.commands.execute('docmanager:save')")
    wait_for(page, "() => !window.jupyterapp.shell.currentWidget.context.model.dirty", 30,
             "the notebook to be saved")
    page.evaluate("() => window.jupyterapp.commands.execute('kernelmenu:shutdown')")
