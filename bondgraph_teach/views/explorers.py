"""Explorers: sliders bound to one matplotlib figure (:func:`explore`), redrawn live in
JupyterLab or rendered once into nested frame stacks for the built book.
"""

from __future__ import annotations

import html
import itertools
import math
import traceback
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import ipywidgets as w

from ..core.errors import ParameterError
from .display import (
    LIVE_CLASS,
    STATIC_CLASS,
    close_figure,
    display_with_fallback,
    figure_png,
    image_widget,
    static_mode,
)
from .frames import label_width, stack_slider
from .params import MAX_FRAMES, Param, as_params, frame_grid, nice_step, value_labels


class Explorer:
    """What :func:`explore` returns: the widget, the figure and a way to update it directly.

    Display it (last expression of a cell, or ``display(ex)``) to show it. ``update_now(**v)``
    runs ``update`` and renders the figure without any display (benchmarks, tests).
    """

    def __init__(self, setup: Callable[[], tuple[Any, Any]], update: Callable[..., Any],
                 params: Mapping[str, Any] | Sequence[Param], *, static: bool | None,
                 grid: Any, title: str | None, dpi: float, max_frames: int) -> None:
        if not callable(setup) or not callable(update):
            raise ParameterError("explore needs callables: setup() and update(handles, **values)")
        self.params = as_params(params)
        self._update = update
        self.static = static_mode(static)
        self.title = title
        self.dpi = dpi
        self.values = {p.name: p.default for p in self.params}
        self.grid = frame_grid(self.params, grid, max_frames) if self.static else None
        made = setup()
        if not (isinstance(made, tuple) and len(made) == 2 and hasattr(made[0], "savefig")):
            raise ParameterError("setup() must return (fig, handles) with a matplotlib Figure")
        self.fig, self.handles = made
        close_figure(self.fig)
        self.updates = 0
        self.sliders: dict[str, w.Widget] = {}
        self.image: w.Image | None = None
        self.message = w.Output()
        self.frames: list[bytes] = []
        self.links: list[w.Widget] = []
        if self.static:
            self.widget = self._build_static()
        else:
            self.first_png = self.update_now()
            self.widget = self._build_live()

    # -- both modes ---------------------------------------------------------------------------

    def update_now(self, **values: Any) -> bytes:
        """Set ``values`` (others keep their current value), call ``update``, return the PNG.

        In live mode the displayed image shows the new frame too.
        """
        known = {p.name: p for p in self.params}
        for name, value in values.items():
            if name not in known:
                raise ParameterError(f"{name!r} is not a parameter of this figure "
                                     f"(parameters: {', '.join(known)})")
            self.values[name] = known[name].check(value)
        self._update(self.handles, **self.values)
        self.updates += 1
        png = figure_png(self.fig, self.dpi)
        if self.image is not None:
            self.image.value = png
        return png

    def _header(self) -> list[w.Widget]:
        if not self.title:
            return []
        return [w.HTML(f"<strong>{html.escape(self.title)}</strong>")]

    def _ipython_display_(self) -> None:
        display_with_fallback(self.widget, self.first_png, self.title or "first frame",
                              static=self.static)

    # -- live ---------------------------------------------------------------------------------

    @property
    def _label_width(self) -> str:
        return label_width([p.description for p in self.params])

    def _live_slider(self, p: Param) -> w.Widget:
        common = dict(description=p.description, continuous_update=False,
                      style={"description_width": self._label_width},
                      layout=w.Layout(width="min(100%, 36em)"))
        if p.kind == "choice":
            return w.SelectionSlider(options=list(p.options), value=p.default, **common)
        if p.kind == "int":
            return w.IntSlider(min=p.min, max=p.max, value=p.default, step=p.step or 1, **common)
        step = p.step or nice_step(p.max - p.min)
        decimals = max(0, -math.floor(math.log10(step) + 1e-9))
        return w.FloatSlider(min=p.min, max=p.max, value=p.default, step=step,
                             readout_format=f".{decimals}f", **common)

    def _build_live(self) -> w.VBox:
        self.image = image_widget(self.first_png)
        for p in self.params:
            slider = self._live_slider(p)
            slider.observe(self._on_change(p.name), names="value")
            self.sliders[p.name] = slider
        box = w.VBox(self._header() + list(self.sliders.values()) + [self.image, self.message])
        return box.add_class(LIVE_CLASS)

    def _on_change(self, name: str) -> Callable[[dict], None]:
        def changed(change: dict) -> None:
            self.message.clear_output()
            try:
                self.update_now(**{name: change["new"]})
            except Exception:  # show the error under the figure instead of losing it
                with self.message:
                    print(traceback.format_exc())

        return changed

    # -- static -------------------------------------------------------------------------------

    def _build_static(self) -> w.VBox:
        assert self.grid is not None
        for values in itertools.product(*self.grid):
            self.frames.append(self.update_now(**dict(zip(self.names, values, strict=True))))
        start = [values.index(p.default) if p.default in values else 0
                 for p, values in zip(self.params, self.grid, strict=True)]
        self.first_png = self.frames[_flat_index(start, [len(v) for v in self.grid])]
        self.update_now(**{p.name: p.default for p in self.params})  # back to the defaults
        for p, values, index in zip(self.params, self.grid, start, strict=True):
            self.sliders[p.name] = stack_slider(p.description, value_labels(p, values), index,
                                                 self._label_width)
        stack = self._nest(0, (), start)
        return w.VBox(self._header() + list(self.sliders.values()) + [stack]).add_class(
            STATIC_CLASS)

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.params]

    def _nest(self, level: int, prefix: tuple[int, ...], start: list[int]) -> w.Widget:
        """The stack for slider ``level`` given the indices of the sliders before it."""
        counts = [len(v) for v in self.grid]
        if level == len(counts):
            return image_widget(self.frames[_flat_index(list(prefix), counts)])
        children = [self._nest(level + 1, prefix + (i,), start) for i in range(counts[level])]
        stack = w.Stack(children, selected_index=start[level])
        slider = self.sliders[self.names[level]]
        self.links.append(w.jslink((slider, "index"), (stack, "selected_index")))
        return stack


def _flat_index(indices: Sequence[int], counts: Sequence[int]) -> int:
    flat = 0
    for index, count in zip(indices, counts, strict=True):
        flat = flat * count + index
    return flat


def explore(
    setup: Callable[[], tuple[Any, Any]],
    update: Callable[..., Any],
    params: Mapping[str, Any] | Sequence[Param],
    *,
    static: bool | None = None,
    grid: int | Mapping[str, Any] | None = None,
    title: str | None = None,
    dpi: float = 100,
    max_frames: int = MAX_FRAMES,
) -> Explorer:
    """Sliders bound to one figure: live in JupyterLab, precomputed frames in the built book.

    ``setup()`` makes one figure and returns ``(fig, handles)``; ``update(handles, **values)``
    changes the existing artists for the slider values. ``params`` maps each name to
    ``(min, max, default)``, ``(min, max, default, step)``, a list of allowed values or a
    :class:`Param`. ``static`` (default: the ``BONDGRAPH_TEACH_STATIC`` environment variable)
    chooses precomputed frames; ``grid`` sets their slider values (see :func:`frame_grid`).

    Returns an :class:`Explorer`; as the last expression of a cell it displays itself.

    >>> import matplotlib.pyplot as plt
    >>> def setup():
    ...     fig, ax = plt.subplots()
    ...     return fig, ax.axhline(0.0)
    >>> def update(line, level):
    ...     line.set_ydata([level, level])
    >>> ex = explore(setup, update, {"level": (0.0, 1.0, 0.5)}, static=True, grid=3)
    >>> len(ex.frames), ex.grid
    (3, [[0.0, 0.5, 1.0]])
    """
    return Explorer(setup, update, params, static=static, grid=grid, title=title, dpi=dpi,
                    max_frames=max_frames)
