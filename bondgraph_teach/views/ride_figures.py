"""The default picture of a page-computed figure (:mod:`.page_figure`), computed by the package
in Python and drawn by matplotlib: what a reader sees where the page's scripts do not run
(a reopened, untrusted notebook; a viewer without JavaScript). The same panels, curves and
readout as the page; :func:`evaluate` is also the Python side of the test that the page
computes what the package computes.

>>> import numpy as np
>>> from bondgraph_teach.views.ride_page_figures import quarter_car_1dof_page
>>> fig = quarter_car_1dof_page()
>>> fig.fallback_png[:4] == b"\\x89PNG"
True
"""

from __future__ import annotations

import functools
import io
import textwrap
from typing import Any

import numpy as np

from ..analysis import LinearModel
from ..vehicles.model import VehicleModel
from ..vehicles.ride_random import random_road_model
from .page_road_inputs import Bump

COLOURS = ["#1f6fd1", "#c0392b", "#2e7d32", "#e67e22", "#7b3fa0", "#555555"]
DPI = 200  # the picture is drawn at twice its width in CSS pixels (sharp on HiDPI screens)


def _road(config: dict, model: VehicleModel, values: dict, scenario: dict) -> tuple:
    layout = config["road"]["layout"]
    speed = scenario.get("speed", config["speed"])
    lm = random_road_model(model, speed, correlation="independent" if layout["tracks"] == 2
                           else "identical", pade_order=len(layout["pade"]["A"]),
                           n_min=layout["corner"], **values)
    intensity = config["road"]["unitIntensity"][scenario.get("road_class",
                                                             config["road"]["roadClass"])]
    return lm, intensity * speed


def evaluate(config: dict, lm: LinearModel, model: VehicleModel, values: dict,
             scenario: dict) -> dict[str, Any]:
    """What the page shows for the model ``lm`` (at ``values``) in ``scenario`` (speed,
    road class): one list of curves per panel, the RMS values and the named signals."""
    speed = scenario.get("speed", config["speed"])
    out: dict[str, Any] = {"panels": [], "rms": None, "signals": {}, "speed": speed}
    response = None
    if "t" in config:
        t = np.array(config["t"])
        if "bump" in config:
            b = config["bump"]
            U = Bump(b["height"], b["length"], b["t0"], tuple(b["offsets"]),
                     tuple(b["on"])).velocities(t, speed)
        else:
            U = np.array(config["U"])
        response = lm.time_response(t, U)
    road = _road(config, model, values, scenario) if "road" in config else None
    for spec in config["panels"]:
        x = np.array(spec.get("x", []))
        if spec["kind"] == "frequency":
            out["panels"].append([spec["scale"] * np.abs(sum(
                w * lm.frequency_response(x, int(i), row) for i, w in spec["inputs"]))
                for row in spec["rows"]])
        elif spec["kind"] == "psd":
            road_lm, W = road
            out["panels"].append([sum(2 * W * np.abs(road_lm.frequency_response(x, k, row)) ** 2
                                      for k in range(road_lm.n_inputs))
                                  for row in spec["rows"]])
        elif spec["kind"] == "time":
            out["panels"].append([spec["scale"] * response.y[:, row] for row in spec["rows"]])
        else:
            road_lm, W = road
            names = [lm.outputs[row] for row in spec["rows"]]
            ms = road_lm.mean_square_response(W, outputs=names)
            out["rms"] = [float(np.sqrt(ms.values[n])) for n in names]
            out["panels"].append(None)
    for name, row in config["signals"].items():
        out["signals"][name] = response.y[:, row]
    return out


def readout_text(config: dict, values: dict, result: dict) -> str:
    """The line above the charts, as ``js/page_explorer.js`` writes it (plain numbers)."""
    parts = []
    for r in config["readouts"]:
        if r["kind"] == "delay":
            a, b = r["wheelbase"]
            parts.append(f"{r['label']} {1000 * (values[a] + values[b]) / result['speed']:.0f} ms")
        elif r["kind"] == "peak":
            s = result["signals"][r["signal"]]
            v = s.min() if r["sign"] < 0 else s.max() if r["sign"] > 0 else np.abs(s).max()
            parts.append(f"{r['label']} {v * r['scale']:.3g} {r['unit']}")
        elif r["kind"] == "lift":
            load = r["gravity"] * sum(values[m] for m in r["masses"])
            lowest = result["signals"][r["signal"]].min()
            text = f"{r['label']} {100 * (load + lowest) / load:.0f} % of the static load"
            parts.append(text + (" \u2014 " + r["warning"] if lowest < -load else ""))
        elif r["kind"] == "rms":
            parts.append(f"{r['label']} {result['rms'][r['index']] * r['scale']:.3g} {r['unit']}")
    return ";  ".join(parts)


def default_picture(config: dict, lm: LinearModel, lm_default: LinearModel,
                    model: VehicleModel) -> bytes:
    """The page's panels at the starting slider values, with the dashed default curves."""
    from matplotlib.figure import Figure

    values = {**config["defaults"], **config["start"]}
    scenario = dict(config["referenceScenario"])
    result = evaluate(config, lm, model, values, scenario)
    reference = evaluate(config, lm_default, model, config["defaults"], scenario)
    panels = config["panels"]
    columns = 2 if len(panels) > 1 else 1
    lines = -(-len(panels) // columns)
    width = config["width"] / 100
    fig = Figure(figsize=(width, 0.4 + 3.1 * lines), dpi=100, layout="constrained")
    # about 12 characters of 11-pt text to the inch: longer lines are wrapped, not cut off
    wrap = functools.partial(textwrap.fill, width=int(12 * width))
    fig.suptitle(wrap(config["title"]) + "\n" + wrap(readout_text(config, values, result)),
                 fontsize=11)
    for k, spec in enumerate(panels):
        ax = fig.add_subplot(lines, columns, k + 1)
        if spec["kind"] == "rms":
            ratios = np.array(result["rms"]) / np.array(reference["rms"])
            ax.barh(spec["labels"], ratios, color=COLOURS[:len(ratios)])
            ax.axvline(1.0, color="k", ls="--", lw=1)
            for i, (v, ratio) in enumerate(zip(result["rms"], ratios, strict=True)):
                ax.text(min(ratio, spec["ratioMax"]) * 1.02, i,
                        f"{v * spec['scales'][i]:.3g} {spec['units'][i]}", va="center",
                        fontsize=10)
            ax.set(xlim=(0, spec["ratioMax"]), xlabel=f"RMS / RMS ({spec['referenceLabel']})",
                   title=spec["title"])
            ax.invert_yaxis()
            continue
        x = np.array(spec["x"])
        for j, label in enumerate(spec["labels"]):
            ax.plot(x, result["panels"][k][j], color=COLOURS[j], lw=1.8, label=label)
            if spec["reference"][j]:
                ax.plot(x, reference["panels"][k][j], color=COLOURS[j], lw=1, ls="--",
                        alpha=0.6, label=f"{label}, {spec.get('referenceName', 'default')}")
        ax.set(xscale="log" if spec["xlog"] else "linear",
               yscale="log" if spec["ylog"] else "linear", xlim=(x[0], x[-1]),
               xlabel=spec["xlabel"], ylabel=spec["ylabel"], title=spec["title"])
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=9)
    from PIL import Image

    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=DPI)
    picture = Image.open(io.BytesIO(buffer.getvalue())).convert("RGB")
    buffer = io.BytesIO()  # 64 colours: a third of the bytes, the same picture to the eye
    picture.quantize(64, Image.Quantize.FASTOCTREE).save(buffer, format="png", optimize=True)
    return buffer.getvalue()
