"""Explorers: sliders bound to one matplotlib figure (:func:`explore`), redrawn live in
JupyterLab or rendered once into nested frame stacks for the built book.

Both lives render through :class:`BlitRenderer`: the figure is laid out once (its layout
engine then removed, so that no save runs a layout again), drawn once without the artists a
move changes (the background, cached), and each move restores the background, draws only the
changed artists and encodes the pixels as a PNG of low compression, re-encoding only the
bands of rows whose pixels changed (:class:`~.frames.BandedPNG`). A move that changes
anything else (axis limits, new artists) redraws the figure once and caches it again. Live
sliders update while dragging: moves are coalesced so that no backlog forms, and a busy sign
shows while one is pending.
"""

from __future__ import annotations

import asyncio
import html
import io
import itertools
import math
import time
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
    image_widget,
    static_mode,
)
from .frames import BandedPNG, label_width, stack_slider
from .params import (
    MAX_FRAMES,
    Param,
    as_params,
    frame_grid,
    nice_step,
    one_at_a_time,
    value_labels,
)
from .static_explorer import OneAtATime, sequence

MIN_WIDTH_PX = 900
"""Explorer figures show at least this wide (CSS pixels), drawn at twice that resolution."""
STATIC_SCALE = 1.5
"""Static frames are drawn at 1.5 times their CSS width (1350 px for 900: still more than
1.8 device pixels per CSS pixel in the book's 720-px column), which makes them about half
the bytes of frames at twice the width."""
THROTTLE_S = 0.03
"""Live moves closer together than this are coalesced into one render."""
_LEAVES = ("Line2D", "Text", "Annotation", "Rectangle", "Polygon", "Circle", "Ellipse",
           "Wedge", "FancyBboxPatch", "PathPatch", "PolyCollection", "PathCollection",
           "LineCollection", "FillBetweenPolyCollection", "AxesImage", "QuadMesh",
           "BarContainer", "Patch", "Legend")


def _leaf(artist: Any) -> bool:
    return type(artist).__name__ in _LEAVES


def _parts(artist: Any) -> list[Any]:
    """A legend's texts: setting one does not mark the legend stale (no stale callback)."""
    return list(artist.get_texts()) if type(artist).__name__ == "Legend" else []


def _is_stale(artist: Any) -> bool:
    return artist.stale or any(part.stale for part in _parts(artist))


def _settle(artist: Any) -> None:
    artist.stale = False
    for part in _parts(artist):
        part.stale = False


def _reaches(artist: Any, box: Any) -> bool:
    """Does ``artist`` (drawn in display coordinates) touch the display box ``box``? Lines
    and patches by their path, anything else by its bounding box."""
    from matplotlib.lines import Line2D
    from matplotlib.patches import Patch

    if isinstance(artist, (Line2D, Patch)):
        path = artist.get_transform().transform_path(artist.get_path())
        return bool(path.intersects_bbox(box, filled=isinstance(artist, Patch)))
    return bool(artist.get_window_extent().overlaps(box))


class BlitRenderer:
    """Renders one figure fast and repeatedly: one layout, a cached background, the changed
    artists drawn over it, a PNG of compression ``level`` (see the module docstring), drawn
    at ``scale`` times the CSS width it shows at.

    >>> import matplotlib.pyplot as plt
    >>> fig, ax = plt.subplots(figsize=(4, 2), layout="constrained")
    >>> (line,) = ax.plot([0, 1], [0, 1])
    >>> r = BlitRenderer(fig)
    >>> line.set_ydata([0.5, 0.5]); first = r.render()    # lays out, learns what moves
    >>> line.set_ydata([1, 0]); second = r.render()       # redraws just that
    >>> r.blits, r.full_draws, first != second, fig.get_layout_engine() is None
    (1, 1, True, True)
    """

    def __init__(self, fig: Any, dpi: float = 100, level: int = 1,
                 palette: bool = False, scale: float = 2.0) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg

        self.fig = fig
        FigureCanvasAgg(fig)  # our own Agg canvas, whatever the notebook backend
        width_in = fig.get_size_inches()[0]
        self.display_dpi = max(float(dpi), MIN_WIDTH_PX / width_in)
        fig.set_dpi(scale * self.display_dpi)
        self.width_px = int(round(width_in * self.display_dpi))
        self.level = level
        self.encoder = BandedPNG(level)
        self.palette = palette  # static frames: 64 colours, a third of the bytes
        self.animated: list[Any] = []
        self.background = None
        self.in_background: set[int] = set()
        self.limits: list = []
        self.blits = self.full_draws = 0
        fig.canvas.draw()
        for a in self._artists():
            _settle(a)
        self.laid_out = False

    def _artists(self) -> list[Any]:
        fig = self.fig
        found = list(fig.texts) + [t for t in (getattr(fig, "_suptitle", None),
                                               getattr(fig, "_supxlabel", None),
                                               getattr(fig, "_supylabel", None)) if t]
        found += list(fig.legends)
        for ax in fig.axes:
            found += ax.get_children()
        return found

    def _covering_legends(self) -> list[Any]:
        """The unchanged legends that a redrawn artist crosses: in a full draw they lie over
        the curves, so they are drawn over the new ones too (else a curve crosses its own
        legend). A legend no redrawn artist reaches is left alone: drawing one again costs
        about 0.1 ms per glyph (9 ms for which-parts-matter's, a third of its move)."""
        animated = {id(a) for a in self.animated}
        covering = []
        for ax in self.fig.axes:
            legend = ax.legend_
            if legend is None or id(legend) in animated:
                continue
            box = legend.get_window_extent()
            if any(getattr(a, "axes", None) is ax and _reaches(a, box) for a in self.animated):
                covering.append(legend)
        return covering

    def _limits(self) -> list:
        return [(tuple(ax.viewLim.bounds), ax.get_xscale(), ax.get_yscale())
                for ax in self.fig.axes]

    def render(self) -> bytes:
        """The PNG of the figure as it is now."""
        artists = self._artists()
        stale = [a for a in artists if _is_stale(a)]
        if not self.laid_out:  # the one layout, with the first move's texts in place
            self.fig.canvas.draw()
            self.fig.set_layout_engine(None)
            self.laid_out = True
            self.background = None
        present = {id(a) for a in artists}
        # blit when the background is still right: nothing in it changed or went away (a
        # new artist, or one drawn over it before, is simply drawn over it again)
        simple = (self.background is not None and self._limits() == self.limits
                  and all(_leaf(a) and id(a) not in self.in_background for a in stale)
                  and self.in_background <= present)
        canvas = self.fig.canvas
        if simple:
            canvas.restore_region(self.background)
            known = {id(a) for a in self.animated}
            self.animated = [a for a in self.animated if id(a) in present]
            for a in stale:
                if id(a) not in known:
                    a.set_animated(True)
                    self.animated.append(a)
            self.blits += 1
        else:
            for a in self.animated:
                a.set_animated(False)
            self.animated = [a for a in stale if _leaf(a)]
            for a in self.animated:
                a.set_animated(True)
            canvas.draw()
            self.background = canvas.copy_from_bbox(self.fig.bbox)
            self.in_background = present - {id(a) for a in self.animated}
            self.limits = self._limits()
            self.full_draws += 1
        for a in sorted(self.animated, key=lambda a: a.get_zorder()):
            self.fig.draw_artist(a)
        for legend in self._covering_legends():
            self.fig.draw_artist(legend)
        for a in artists:  # what a later move changes is then exactly what is stale
            _settle(a)
        return self.png()

    def png(self) -> bytes:
        """The canvas's pixels as an RGB PNG of low compression (see :class:`BandedPNG`);
        static frames as a 64-colour PNG."""
        import numpy as np

        rgba = np.asarray(self.fig.canvas.buffer_rgba())
        if self.palette:
            from PIL import Image

            buffer = io.BytesIO()
            Image.fromarray(rgba[..., :3]).quantize(64, Image.Quantize.FASTOCTREE).save(
                buffer, format="png", compress_level=self.level)
            return buffer.getvalue()
        return self.encoder.encode(rgba)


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
        self.renderer = BlitRenderer(self.fig, dpi, level=6 if self.static else 1,
                                     palette=self.static,
                                     scale=STATIC_SCALE if self.static else 2.0)
        self.updates = 0
        self.busy = w.HTML("")
        self._pending: dict[str, Any] = {}
        self._scheduled = False
        self._last_render = 0.0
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
        png = self.renderer.render()
        if self.image is not None:
            self.image.value = png
        return png

    def _header(self) -> list[w.Widget]:
        if not self.title:
            return []
        return [w.HTML(f"<strong>{html.escape(self.title)}</strong>")]

    def _ipython_display_(self) -> None:
        if isinstance(self.widget, OneAtATime):  # plain HTML: its picture is the fallback
            from IPython.display import display

            display({"text/html": self.widget._repr_html_(),
                     "text/plain": repr(self.widget)}, raw=True)
            return
        display_with_fallback(self.widget, self.first_png, self.title or "first frame",
                              static=self.static)

    # -- live ---------------------------------------------------------------------------------

    @property
    def _label_width(self) -> str:
        return label_width([p.description for p in self.params])

    def _live_slider(self, p: Param) -> w.Widget:
        common = dict(description=p.description, continuous_update=True,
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
        self.image = image_widget(self.first_png, self.renderer.width_px)
        for p in self.params:
            slider = self._live_slider(p)
            slider.observe(self._on_change(p.name), names="value")
            self.sliders[p.name] = slider
        box = w.VBox(self._header() + list(self.sliders.values())
                     + [self.busy, self.image, self.message])
        return box.add_class(LIVE_CLASS)

    def _on_change(self, name: str) -> Callable[[dict], None]:
        def changed(change: dict) -> None:
            self._pending[name] = change["new"]
            self.busy.value = "<span class='bgt-busy'>\u23f3 updating\u2026</span>"
            if self._scheduled:
                return  # a render is coming and will take this value
            try:
                loop = asyncio.get_running_loop()
            except RuntimeError:  # no event loop (a test, a script): render at once
                self._render_pending()
                return
            self._scheduled = True
            wait = max(0.0, THROTTLE_S - (time.monotonic() - self._last_render))
            loop.call_later(wait, self._render_pending)

        return changed

    def _render_pending(self) -> None:
        """Render the latest slider values: moves that came while waiting are one move."""
        self._scheduled = False
        values, self._pending = self._pending, {}
        self.message.clear_output()
        try:
            if values:
                self.update_now(**values)
        except Exception:  # show the error under the figure instead of losing it
            with self.message:
                print(traceback.format_exc())
        finally:
            self._last_render = time.monotonic()
            if not self._pending:
                self.busy.value = ""

    # -- static -------------------------------------------------------------------------------

    def _build_static(self) -> w.VBox | OneAtATime:
        assert self.grid is not None
        if one_at_a_time(self.params):
            return self._build_one_at_a_time()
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

    def _build_one_at_a_time(self) -> OneAtATime:
        """The default frame, then each slider's other values with the rest at defaults."""
        assert self.grid is not None
        defaults = {p.name: p.default for p in self.params}
        starts = [values.index(p.default) for p, values in zip(self.params, self.grid,
                                                                strict=True)]
        self.first_png = self.update_now(**defaults)
        self.frames = [self.first_png]
        pictures: list[list[bytes | None]] = [[None] * len(v) for v in self.grid]
        for i, j in sequence(self.grid, starts):
            p = self.params[i]
            png = self.update_now(**{**defaults, p.name: self.grid[i][j]})
            self.frames.append(png)
            pictures[i][j] = png
        self.update_now(**defaults)  # back to the defaults
        return OneAtATime(self.title, [p.description for p in self.params],
                          [value_labels(p, v) for p, v in zip(self.params, self.grid,
                                                              strict=True)],
                          starts, pictures, self.first_png, self.renderer.width_px)

    @property
    def names(self) -> list[str]:
        return [p.name for p in self.params]

    def _nest(self, level: int, prefix: tuple[int, ...], start: list[int]) -> w.Widget:
        """The stack for slider ``level`` given the indices of the sliders before it."""
        counts = [len(v) for v in self.grid]
        if level == len(counts):
            return image_widget(self.frames[_flat_index(list(prefix), counts)],
                                self.renderer.width_px)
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
