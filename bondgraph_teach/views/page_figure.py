"""Page-computed explorers of linear models: continuous sliders whose figures the browser
recomputes at every move, in the built book and in JupyterLab, with no kernel.

The output is one HTML block: a plain picture of the default parameters (what a reader
sees where scripts do not run, such as a reopened untrusted notebook), and the live
explorer that replaces it: the model function generated from the derived equations
(:mod:`.page_code`), the kernels (``js/linear_kernel.js``; ``js/riccati_kernel.js`` for a page
that designs an LQR gain at every move), ml-matrix and uPlot, all inlined.

>>> import bondgraph_teach as bgt
>>> model = bgt.vehicles.quarter_car_1dof()
>>> fig = page_explorer(model, [Slider("c", 200.0, 6000.0)],
...                     [panel("frequency", ["v_body"], ["body"], "|z_body / z_road|", "")])
>>> html = fig._repr_html_()
>>> "bgt-fallback" in html and "LinearKernel" in html
True
"""

from __future__ import annotations

import base64
import html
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
from ..inputs import roads
from ..vehicles.model import VehicleModel
from .page_code import _matrices, _with_integrals, model_javascript
from .page_road_inputs import Bump

__all__ = ["Bump", "PageFigure", "Slider", "page_explorer", "panel"]

JS = Path(__file__).parent / "js"
SCRIPTS = ("vendor/ml-matrix-6.15.1.umd.js", "linear_kernel.js", "riccati_kernel.js",
           "road_kernel.js", "page_explorer.js")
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
.bgt-readout { font-variant-numeric: tabular-nums; margin: 2px 0 6px; min-height: 1.4em; }
.bgt-rms-title { font-weight: 600; text-align: center; margin: 6px 0; }
.bgt-rms-table { border-collapse: collapse; width: 100%; }
.bgt-rms-table td, .bgt-rms-table th { padding: 4px 6px; text-align: left; }
.bgt-rms-table td:nth-child(n+3) { white-space: nowrap; }
.bgt-bar-cell { position: relative; width: 45%; }
.bgt-bar { height: 16px; }
.bgt-bar-ref { position: absolute; top: 0; bottom: 0; border-left: 2px dashed #222; }
.bgt-modes-table { border-collapse: collapse; margin: 4px 0 8px; }
.bgt-modes-table td, .bgt-modes-table th { padding: 2px 10px; border-bottom: 1px solid #ddd;
  text-align: left; }
"""


@dataclass(frozen=True)
class Slider:
    """A continuous slider over one parameter: ``steps + 1`` positions from ``lo`` to
    ``hi`` (logarithmic by default: stiffnesses and dampings span decades), starting at
    ``start`` (default: the model's value, which the dashed curves show). With ``options``
    it steps through those values instead (an ISO road class), showing ``format``.
    ``speed`` and ``road_class`` are the scenario's, not the model's."""

    name: str
    lo: float = 0.0
    hi: float = 1.0
    scale: str = "log"
    steps: int = 60
    label: str | None = None
    start: float | None = None
    options: tuple | None = None
    format: str = "{}"
    unit: str | None = None

    def check(self, default: Any) -> None:
        if self.options is not None:
            if default not in self.options or (self.start is not None
                                                and self.start not in self.options):
                raise ParameterError(f"slider {self.name}: the default {default!r} is not one "
                                     f"of {self.options}")
            return
        lo = as_number(self.lo, f"{self.name}: lo", positive=self.scale == "log")
        hi = as_number(self.hi, f"{self.name}: hi", positive=self.scale == "log")
        if not lo < hi or self.steps < 24 or self.scale not in ("log", "linear"):
            raise ParameterError(f"slider {self.name}: needs lo < hi, at least 24 steps and "
                                 "a 'log' or 'linear' scale")
        for what, value in (("default", default), ("start", self.start)):
            if value is not None and not lo <= value <= hi:
                raise ParameterError(f"slider {self.name}: the {what} {value:g} is outside "
                                     f"[{lo:g}, {hi:g}]")


def panel(kind: str, outputs: Sequence[str], labels: Sequence[str], ylabel: str, title: str,
          **options: Any) -> dict[str, Any]:
    """One chart of a page figure: ``kind`` is ``"frequency"`` (magnitude of the response to
    ``inputs``, a list of ``(input index, weight)``, default ``[(0, 1)]``, at ``freqs``),
    ``"time"`` (the response to the bump or the samples ``u``), ``"psd"`` (one-sided PSD on
    the random road, at ``freqs``) or ``"rms"`` (RMS on the random road, with ``units`` and
    ``scales`` per output, relative to the reference scenario). ``scale`` multiplies the
    values for display; ``reference`` (one flag per output, default all) adds the dashed
    curve of the default parameters."""
    if kind not in ("frequency", "time", "psd", "rms"):
        raise ParameterError(f"panel {title!r}: kind {kind!r} is not frequency, time, psd "
                             "or rms")
    if len(labels) != len(outputs):
        raise ParameterError(f"panel {title!r}: {len(outputs)} outputs but {len(labels)} labels")
    spec = {"kind": kind, "outputs": list(outputs), "labels": list(labels), "ylabel": ylabel,
            "title": title, "scale": 1.0, "reference": [True] * len(outputs)}
    spec.update(options)
    return spec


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
    parts += ["(function (define, module, exports) {"] + [_script(k) for k in SCRIPTS[1:]]
    parts += ["}).call(globalThis);"]
    return "\n".join(parts)


def _label(model: VehicleModel, name: str) -> str:
    return html.escape(model.description.get(name, name).split(",")[0])


@dataclass
class PageFigure:
    """The explorer's configuration, its model code and its default picture."""

    config: dict[str, Any]
    code: str
    fallback_png: bytes

    def __repr__(self) -> str:  # the notebook's text/plain: short, not the whole config
        return f"<page-computed figure: {self.config['title']}>"

    def _repr_html_(self) -> str:
        uid = f"bgt-page-{uuid.uuid4().hex[:10]}"
        picture = base64.b64encode(self.fallback_png).decode()
        return (
            f"<div class='bgt-page' id='{uid}'>"
            f"<style>{_script('vendor/uPlot-1.6.32.min.css')}{STYLE}</style>"
            f"<img class='bgt-fallback' alt='{html.escape(self.config['alt'])}' "
            f"width='{self.config['width']}' src='data:image/png;base64,{picture}'>"
            # everything in the live part is made by the script: where scripts do not run
            # (an untrusted notebook, whose sanitizer also drops `hidden`) nothing but the
            # picture shows
            "<div class='bgt-page-live' hidden><div class='bgt-title'></div>"
            "<div class='bgt-sliders'></div>"
            "<div class='bgt-readout'></div><div class='bgt-modes'></div>"
            "<div class='bgt-charts'></div></div></div>"
            f"<script>{_inlined_libraries()}\n(function () {{"
            f"const el = document.getElementById('{uid}');"
            f"const makeModel = {self.code};"
            f"BgtPageExplorer(el, {json.dumps(self.config)}, makeModel);}})();</script>"
        )


def _rows(names: list[str], spec: dict, model: VehicleModel) -> list[int]:
    for name in spec["outputs"]:
        if name not in names:
            raise ParameterError(f"page_explorer: {model.name} has no output {name!r}; its "
                                 f"outputs are {', '.join(names)}")
    return [names.index(o) for o in spec["outputs"]]


def _slider_spec(model: VehicleModel, s: Slider, scenario: dict[str, Any]) -> dict[str, Any]:
    units = {"speed": "m/s", "road_class": ""}
    spec = {"name": s.name, "label": s.label or _label(model, s.name),
            "unit": s.unit if s.unit is not None else model.units.get(s.name,
                                                                       units.get(s.name, ""))}
    if s.options is not None:
        spec.update(options=list(s.options), format=s.format)
    else:
        spec.update(lo=s.lo, hi=s.hi, scale=s.scale, steps=s.steps)
    return spec


def page_explorer(
    model: VehicleModel,
    sliders: Sequence[Slider],
    panels: Sequence[dict[str, Any]],
    *,
    t: Any = None,
    u: Any = None,
    bump: Bump | None = None,
    speed: float | None = None,
    road: dict[str, Any] | None = None,
    readouts: Sequence[dict[str, Any]] = (),
    signals: dict[str, str] | None = None,
    integrals: dict[str, str] | None = None,
    title: str | None = None,
    width: int = 960,
    design: dict[str, Any] | None = None,
) -> PageFigure:
    """An explorer of ``model`` with ``sliders`` over the ``panels`` (see :func:`panel`).

    Time panels respond to the ``bump`` at ``speed`` (a ``speed`` slider moves it) or to
    the samples ``u`` (one column per input) at the uniform times ``t``. ``road``
    (``{"layout": ride_random.road_layout(...), "road_class": "C"}``) puts the model on an
    ISO 8608 road for the psd and rms panels (a ``road_class`` slider picks the class).
    ``integrals`` adds outputs that integrate an output or an input exactly
    (``{"z_body": "v_body"}``); ``signals`` names outputs that ``readouts`` (peaks, the
    wheelbase delay, lift-off, RMS: see ``js/page_explorer.js``) read.

    ``design`` makes the page design a state feedback at every move (``js/riccati_kernel.js``):
    ``model`` is then a closed loop with a ``plant`` (built with actuators) whose
    :meth:`linear` is the design at its parameters, and ``design`` names the LQR problem:
    ``{"actuators": [input names], "weights": {output: number or parameter name},
    "force": number or parameter name, "switch": parameter name}``; the page builds the
    plant's matrices, solves the Riccati equation and closes the loop (with
    ``switch`` = 0, the starting value of the dashed curves, the gain is zero).
    """
    plant = getattr(model, "plant", None) if design is not None else None
    if design is not None and (plant is None or integrals):
        raise ParameterError("page_explorer: a design needs a closed-loop model with a plant "
                             "and no integrals")
    eq = (plant or model).equations()
    integrals = dict(integrals or {})
    names = list(eq.outputs) + list(integrals)
    used = {p.name for p in eq.parameters}
    if design is not None:
        used |= {w for w in [*design["weights"].values(), design["force"], design["switch"]]
                 if isinstance(w, str)}
    defaults = {k: v for k, v in model.defaults.items() if k in used}
    scenario: dict[str, Any] = {}
    if speed is not None:
        scenario["speed"] = as_number(speed, "speed", positive=True, unit=" m/s")
    if road is not None:
        scenario["road_class"] = road.get("road_class", "C")
    for s in sliders:
        if s.name not in defaults and s.name not in scenario:
            raise ParameterError(f"page_explorer: {model.name} has no parameter {s.name!r}")
        s.check(defaults.get(s.name, scenario.get(s.name)))
    config: dict[str, Any] = {
        "defaults": defaults, "width": width, "speed": scenario.get("speed"),
        "start": {s.name: s.start for s in sliders if s.start is not None},
        "referenceScenario": scenario,
        "alt": f"{model.name}: responses at the starting parameters",
        "title": title or model.name,
        "sliders": [_slider_spec(model, s, scenario) for s in sliders],
        "panels": [], "readouts": list(readouts),
        "signals": {k: names.index(v) for k, v in (signals or {}).items()},
        "integrals": integrals,
    }
    if design is not None:
        config["design"] = _design_spec(eq, names, design)
        config["start"][design["switch"]] = 1.0
    if any(p["kind"] == "time" for p in panels) or signals:
        if t is None or (u is None and bump is None):
            raise ParameterError("page_explorer: time panels need the samples t and the "
                                 "inputs u or a bump")
        config["t"] = np.asarray(t, float).tolist()
        if bump is not None:
            config["bump"] = {"height": bump.height, "length": bump.length, "t0": bump.t0,
                              "offsets": list(bump.offsets), "on": [bool(x) for x in bump.on]}
        else:
            config["U"] = np.asarray(u, float).reshape(len(config["t"]), -1).tolist()
    if road is not None:
        config["road"] = {"layout": road["layout"], "roadClass": scenario["road_class"],
                          "unitIntensity": {c: roads.white_velocity_intensity(c, 1.0)
                                            for c in roads.ISO8608_CLASSES}}
    for spec in panels:
        spec = dict(spec)
        spec["rows"] = _rows(names, spec, model)
        if spec["kind"] in ("frequency", "psd"):
            spec["x"] = np.asarray(spec.pop("freqs", np.logspace(-1, np.log10(30.0), 200)),
                                   float).tolist()
            spec.setdefault("xlabel", "frequency (Hz)")
            spec.setdefault("xlog", spec["kind"] == "frequency")
            spec.setdefault("ylog", True)
            spec.setdefault("inputs", [[0, 1.0]])
        elif spec["kind"] == "time":
            spec.update(x=config["t"], xlabel="time (s)", xlog=False, ylog=False)
        if road is None and spec["kind"] in ("psd", "rms"):
            raise ParameterError(f"panel {spec['title']!r}: psd and rms panels need a road")
        config["panels"].append(spec)
    from .ride_figures import default_picture

    if design is not None:  # the package's own design (python-control) for the picture
        started, reference = model.linear(**config["start"]), model.linear()
    else:
        started = _numeric_model(eq, integrals, {**defaults, **config["start"]})
        reference = _numeric_model(eq, integrals, defaults)
    png = default_picture(config, started, reference, model)
    return PageFigure(config, model_javascript(eq, integrals=integrals), png)


def _design_spec(eq: Any, names: list[str], design: dict[str, Any]) -> dict[str, Any]:
    """The LQR problem as the page reads it: input columns and output rows by index."""
    inputs = [u.name for u in eq.inputs]
    for name in design["actuators"]:
        if name not in inputs:
            raise ParameterError(f"page_explorer: the design's actuator {name!r} is not an "
                                 f"input ({', '.join(inputs)})")
    for name in design["weights"]:
        if name not in names:
            raise ParameterError(f"page_explorer: the design weighs {name!r}, which is not an "
                                 f"output ({', '.join(names)})")
    return {"actuators": [inputs.index(a) for a in design["actuators"]],
            "weights": [[names.index(y), w] for y, w in design["weights"].items()],
            "force": design["force"], "switch": design["switch"]}


def _numeric_model(eq: Any, integrals: dict[str, str], values: dict[str, float]) -> LinearModel:
    """The model the page computes, at ``values``: the derived one with its integrals."""
    mats, names = _with_integrals(_matrices(eq), list(eq.outputs),
                                  [u.name for u in eq.inputs], integrals) \
        if integrals else (_matrices(eq), list(eq.outputs))
    subs = {p: values[p.name] for p in eq.parameters}
    A, B, C, D = (np.array(mats[k].subs(subs), dtype=float) for k in "ABCD")
    return LinearModel(A, B, C, D, inputs=[u.name for u in eq.inputs], outputs=names)
