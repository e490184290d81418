"""What a ride chapter's slider figure is (:class:`ExplorerSpec`: setup, update, sliders) and
how a chapter shows it (:func:`show`), with the figure pieces the explorers share.

>>> spec = ExplorerSpec("demo", lambda: figure_row(1), lambda h, x: None,
...                     {"x": Param("x", 0.0, 1.0, 0.5, 0.1)})
>>> spec.defaults(), len(spec.sample_values(3))
({'x': 0.5}, 3)
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..vehicles import analysis
from ..vehicles.model import VehicleModel
from .explorers import explore
from .params import Param, as_params

FREQS = np.logspace(-1, np.log10(30.0), 240)  # Hz, for transmissibility plots
BUMP_FS = 200.0  # Hz, samples of the bump responses behind the sliders
BLUE, RED, GREEN, GREY, ORANGE = "#1f6fd1", "#c0392b", "#2e7d32", "0.45", "#e67e22"


def _frozen(setup: Callable[[], tuple[Any, Any]]) -> Callable[[], tuple[Any, Any]]:
    """``setup`` whose figure is laid out once (constrained layout) and then kept: a layout
    engine would measure every tick label again at every slider move, and the axes limits
    are fixed, so the layout would come out the same."""

    def frozen():
        fig, handles = setup()
        fig.canvas.draw()
        fig.set_layout_engine("none")
        return fig, handles

    frozen.__doc__ = setup.__doc__
    return frozen


@dataclass
class ExplorerSpec:
    """A slider figure: ``setup() -> (fig, handles)``, ``update(handles, **values)``,
    ``params`` (name -> spec for :func:`~bondgraph_teach.views.widgets.explore`)."""

    name: str
    setup: Callable[[], tuple[Any, Any]]
    update: Callable[..., None]
    params: dict[str, Any]
    title: str = ""
    grid: Any = None
    dpi: float = 80
    budget_ms: float = 50.0
    notes: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.setup = _frozen(self.setup)

    def defaults(self) -> dict[str, Any]:
        """The sliders' default values."""
        return {p.name: p.default for p in as_params(self.params)}

    def sample_values(self, count: int = 5, seed: int = 0) -> list[dict[str, Any]]:
        """``count`` slider settings spread over the ranges (what a reader's moves do)."""
        rng = np.random.default_rng(seed)
        out = []
        for _ in range(count):
            values = {}
            for p in as_params(self.params):
                if p.kind == "choice":
                    values[p.name] = p.options[int(rng.integers(len(p.options)))]
                else:
                    values[p.name] = float(p.min + (p.max - p.min) * rng.random())
            out.append(values)
        return out


def show(spec: ExplorerSpec, **kwargs: Any):
    """:func:`~bondgraph_teach.views.widgets.explore` of ``spec`` (live or static, as the
    environment says); ``kwargs`` override its settings (``static=True``, ``grid=3``)."""
    options = {"title": spec.title, "grid": spec.grid, "dpi": spec.dpi}
    options.update(kwargs)
    return explore(spec.setup, spec.update, spec.params, **options)


def ride_model(name: str) -> VehicleModel:
    """A fresh copy of the ride model ``name`` (default parameters; the equations are
    derived once per process): :func:`bondgraph_teach.vehicles.analysis.ride_model`."""
    return analysis.ride_model(name)


def spec_of(name: str, setup: Callable[[], tuple[Any, Any]], update: Callable[..., None],
            title: str, sliders: Sequence[tuple], **options: Any) -> ExplorerSpec:
    """An :class:`ExplorerSpec` whose sliders are rows ``(name, min, max, default, step,
    label, unit, frames)``, or ``(Param, frames)``; ``frames``: how many static frames."""
    params, grid = {}, {}
    for row in sliders:
        p = row[0] if isinstance(row[0], Param) else Param(*row[:5], label=row[5], unit=row[6])
        params[p.name], grid[p.name] = p, row[-1]
    return ExplorerSpec(name, setup, update, params, title=title, grid=grid, **options)


def figure_row(ncols: int, width: float = 8.6, height: float = 3.3):
    """A figure with ``ncols`` axes side by side (constrained layout, frozen after setup)."""
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, ncols, figsize=(width, height), layout="constrained")
    return fig, list(np.atleast_1d(axes))


def readout(fig) -> Any:
    """The figure's one-line text above the plots, which ``update`` rewrites."""
    return fig.suptitle(" ", fontsize=10, x=0.01, ha="left")


def modes_text(model: VehicleModel, overrides: dict, keep: int = 4) -> str:
    """The first ``keep`` oscillating modes: label, frequency, damping ratio."""
    rows = [r for r in analysis.mode_table(model, **overrides) if r["frequency_hz"] > 0]
    return ",  ".join(f"{r['label']} {r['frequency_hz']:.2f} Hz (zeta {r['damping_ratio']:.2f})"
                      for r in rows[:keep])

