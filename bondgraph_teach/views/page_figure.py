"""Page-computed explorers of linear models: continuous sliders whose figures the browser
recomputes at every move, in the built book and in JupyterLab, with no kernel.

The output is one HTML block: a plain picture of the default parameters (what a reader
sees where scripts do not run, such as a reopened untrusted notebook), and the live
explorer that replaces it: the model function generated from the derived equations
(:mod:`.page_code`), the kernel (``js/linear_kernel.js``), ml-matrix and uPlot, all inlined.

>>> import bondgraph_teach as bgt
>>> model = bgt.vehicles.quarter_car_1dof()
>>> fig = page_explorer(model, [Slider("c", 200.0, 6000.0)], frequency_outputs=["a_body"])
>>> html = fig._repr_html_()
>>> "bgt-fallback" in html and "LinearKernel" in html
True
"""

from __future__ import annotations

import base64
import html
import io
import json
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Any

import numpy as np

from ..analysis import LinearModel
from ..core.errors import ParameterError
from ..core.values import as_number
from ..vehicles.model import VehicleModel
from .page_code import _matrices, _with_integrals, model_javascript

__all__ = ["PageFigure", "Slider", "page_explorer"]

JS = Path(__file__).parent / "js"
SCRIPTS = ("vendor/ml-matrix-6.15.1.umd.js", "linear_kernel.js", "page_explorer.js")
UPLOT = "vendor/uPlot-1.6.32.iife.min.js"
STYLE = """
.bgt-page { font: 14px/1.4 system-ui, sans-serif; max-width: 100%; overflow-x: auto; }
.bgt-page .bgt-fallback { max-width: 100%; height: auto; }
.bgt-sliders { display: grid; grid-template-columns: repeat(auto-fill, minmax(280px, 1fr));
  gap: 4px 16px; margin: 4px 0 8px; }
.bgt-slider { display: grid; grid-template-columns: 7.5em 1fr 6.5em; align-items: center;
  gap: 6px; }
.bgt-slider output { font-variant-numeric: tabular-nums; }
.bgt-charts { display: flex; flex-wrap: wrap; gap: 16px; }
.bgt-modes-table { border-collapse: collapse; margin: 4px 0 8px; }
.bgt-modes-table td, .bgt-modes-table th { padding: 2px 10px; border-bottom: 1px solid #ddd;
  text-align: left; }
"""


@dataclass(frozen=True)
class Slider:
    """A continuous slider over one parameter: ``steps + 1`` positions from ``lo`` to
    ``hi`` (logarithmic by default: stiffnesses and dampings span decades)."""

    name: str
    lo: float
    hi: float
    scale: str = "log"
    steps: int = 60
    label: str | None = None

    def check(self, default: float) -> None:
        lo = as_number(self.lo, f"{self.name}: lo", positive=self.scale == "log")
        hi = as_number(self.hi, f"{self.name}: hi", positive=self.scale == "log")
        if not lo < hi or self.steps < 24 or self.scale not in ("log", "linear"):
            raise ParameterError(f"slider {self.name}: needs lo < hi, at least 24 steps and "
                                 "a 'log' or 'linear' scale")
        if not lo <= default <= hi:
            raise ParameterError(f"slider {self.name}: the default {default:g} is outside "
                                 f"[{lo:g}, {hi:g}]")


@cache
def _script(name: str) -> str:
    return (JS / name).read_text(encoding="utf-8")


def _inlined_libraries() -> str:
    # The UMD wrappers would register with require.js when the page has it (the built book
    # does): hide define/module/exports so that they set globals instead.
    parts = ["(function (define, module, exports) {", _script(SCRIPTS[0]),
             "}).call(globalThis);"]
    parts += ["if (!globalThis.uPlot) { (function () {", _script(UPLOT),
              "; globalThis.uPlot = uPlot; })(); }"]
    parts += ["(function (define, module, exports) {", _script(SCRIPTS[1]),
              _script(SCRIPTS[2]), "}).call(globalThis);"]
    return "\n".join(parts)


def _label(model: VehicleModel, name: str) -> str:
    return html.escape(model.description.get(name, name).split(",")[0])


@dataclass
class PageFigure:
    """The explorer's configuration, its model code and its default picture."""

    config: dict[str, Any]
    code: str
    fallback_png: bytes

    def _repr_html_(self) -> str:
        uid = f"bgt-page-{uuid.uuid4().hex[:10]}"
        picture = base64.b64encode(self.fallback_png).decode()
        return (
            f"<div class='bgt-page' id='{uid}'>"
            f"<style>{_script('vendor/uPlot-1.6.32.min.css')}{STYLE}</style>"
            f"<img class='bgt-fallback' alt='{html.escape(self.config['alt'])}' "
            f"src='data:image/png;base64,{picture}'>"
            "<div class='bgt-live' hidden><div class='bgt-sliders'></div>"
            "<div class='bgt-modes'></div><div class='bgt-charts'><div class='bgt-chart-f'>"
            "</div><div class='bgt-chart-t'></div></div></div></div>"
            f"<script>{_inlined_libraries()}\n(function () {{"
            f"const el = document.getElementById('{uid}');"
            f"const makeModel = {self.code};"
            f"BgtPageExplorer(el, {json.dumps(self.config)}, makeModel);}})();</script>"
        )


def page_explorer(
    model: VehicleModel,
    sliders: Sequence[Slider],
    *,
    frequency_outputs: Sequence[str] = (),
    time_outputs: Sequence[str] = (),
    t: Any = None,
    u: Any = None,
    input: int = 0,
    time_scale: float = 1.0,
    frequency_label: str = "|H|",
    time_label: str = "",
    freqs: Any = None,
    width: int = 960,
    integrals: dict[str, str] | None = None,
    labels: dict[str, str] | None = None,
) -> PageFigure:
    """An explorer of ``model`` with ``sliders``: the magnitude of the frequency responses
    from input ``input`` to ``frequency_outputs`` and the time responses of
    ``time_outputs`` to the inputs ``u`` (samples at the uniform times ``t``, one column per
    input; scaled by ``time_scale`` for display, e.g. 1000 for mm). ``integrals`` adds
    outputs that integrate an output or an input exactly (``{"z_body": "v_body"}``), for
    displacements of models whose outputs are velocities. ``labels`` names the curves
    (default: the output names)."""
    eq = model.equations()
    integrals = dict(integrals or {})
    names = list(eq.outputs) + list(integrals)
    for name in (*frequency_outputs, *time_outputs):
        if name not in names:
            raise ParameterError(f"page_explorer: {model.name} has no output {name!r}; its "
                                 f"outputs are {', '.join(names)}")
    for s in sliders:
        if s.name not in model.defaults:
            raise ParameterError(f"page_explorer: {model.name} has no parameter {s.name!r}")
        s.check(model.defaults[s.name])
    used = {p.name for p in eq.parameters}
    defaults = {k: v for k, v in model.defaults.items() if k in used}

    def label(output: str) -> str:
        return (labels or {}).get(output, output)

    freqs = np.logspace(-1, np.log10(30.0), 200) if freqs is None else np.asarray(freqs, float)
    config: dict[str, Any] = {
        "defaults": defaults, "width": width,
        "alt": f"{model.name}: responses at the default parameters",
        "title": model.name,
        "sliders": [{"name": s.name, "lo": s.lo, "hi": s.hi, "scale": s.scale,
                     "steps": s.steps, "unit": model.units.get(s.name, ""),
                     "label": s.label or _label(model, s.name)} for s in sliders],
    }
    if frequency_outputs:
        config["frequency"] = {"freqs": freqs.tolist(), "input": input, "log": True,
                               "rows": [names.index(o) for o in frequency_outputs],
                               "labels": [label(o) for o in frequency_outputs],
                               "ylabel": frequency_label,
                               "title": "frequency response"}
    if time_outputs:
        if t is None or u is None:
            raise ParameterError("page_explorer: time_outputs need the samples t and inputs u")
        t = np.asarray(t, float)
        U = np.asarray(u, float).reshape(t.size, -1)
        config["time"] = {"t": t.tolist(), "U": U.tolist(), "scale": time_scale,
                          "rows": [names.index(o) for o in time_outputs],
                          "labels": [label(o) for o in time_outputs], "ylabel": time_label,
                          "title": "time response"}
    png = _fallback_png(_numeric_model(eq, integrals, defaults), config)
    return PageFigure(config, model_javascript(eq, integrals=integrals), png)


def _numeric_model(eq: Any, integrals: dict[str, str], values: dict[str, float]) -> LinearModel:
    """The model the page computes, at ``values``: the derived one with its integrals."""
    mats, names = _with_integrals(_matrices(eq), list(eq.outputs),
                                  [u.name for u in eq.inputs], integrals) \
        if integrals else (_matrices(eq), list(eq.outputs))
    subs = {p: values[p.name] for p in eq.parameters}
    A, B, C, D = (np.array(mats[k].subs(subs), dtype=float) for k in "ABCD")
    return LinearModel(A, B, C, D, inputs=[u.name for u in eq.inputs], outputs=names)


def _fallback_png(lm: LinearModel, config: dict) -> bytes:
    """The same panels at the default parameters, drawn by matplotlib."""
    from matplotlib.figure import Figure

    panels = [k for k in ("frequency", "time") if k in config]
    fig = Figure(figsize=(4.8 * max(len(panels), 1), 3.2), dpi=100, layout="constrained")
    for k, key in enumerate(panels):
        ax = fig.add_subplot(1, len(panels), k + 1)
        spec = config[key]
        if key == "frequency":
            for row, label in zip(spec["rows"], spec["labels"], strict=True):
                H = lm.frequency_response(spec["freqs"], spec["input"], row)
                ax.loglog(spec["freqs"], np.abs(H), label=label)
            ax.set_xlabel("frequency (Hz)")
        else:
            r = lm.time_response(np.array(spec["t"]), np.array(spec["U"]))
            for row, label in zip(spec["rows"], spec["labels"], strict=True):
                ax.plot(r.t, r.y[:, row] * spec["scale"], label=label)
            ax.set_xlabel("time (s)")
        ax.set_ylabel(spec["ylabel"])
        ax.set_title(spec["title"] + " (default parameters)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=9)
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png")
    return buffer.getvalue()
