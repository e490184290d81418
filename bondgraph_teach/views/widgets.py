"""Sliders with two lives: live in JupyterLab, precomputed frames in the built book.

:func:`explore` binds parameter sliders to one matplotlib figure.

* **Live** (JupyterLab, the default): moving a slider calls ``update`` and redraws the same
  figure into an :class:`ipywidgets.Image` (PNG). No new figures, no ``ipympl``.
* **Static** (``BONDGRAPH_TEACH_STATIC=1`` in the environment, which ``make book`` sets, or
  ``static=True``): a small grid of slider values is rendered to PNG frames once, and the frames
  are shown in :class:`ipywidgets.Stack` widgets whose ``selected_index`` is ``jslink``-ed to the
  sliders. The links run in the browser, so the sliders work in the built HTML with no kernel.
  Two or three sliders nest the stacks: the outer stack follows slider 1, each of its children is
  a stack that follows slider 2, and so on.

Either way the first frame is also part of the output as a plain PNG, so the page is never blank
where widgets cannot be rendered (GitHub, no JavaScript).

>>> import numpy as np, matplotlib.pyplot as plt
>>> t = np.linspace(0, 10, 200)
>>> def setup():
...     fig, ax = plt.subplots()
...     (line,) = ax.plot(t, np.exp(-0.1 * t))
...     return fig, line
>>> def update(line, zeta):
...     line.set_ydata(np.exp(-zeta * t))
>>> ex = explore(setup, update, {"zeta": (0.05, 1.0, 0.1)}, static=False)
>>> png = ex.update_now(zeta=0.5)       # what a slider move does, without a display
>>> png[:4] == b"\\x89PNG"
True

:func:`image_stack` is the one-slider building block for pre-rendered frames (the causality
stepper uses it): a slider, a Play button and a stack of images, linked in the browser.
"""

from __future__ import annotations

import base64
import html
import io
import itertools
import math
import os
import traceback
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from numbers import Integral, Real
from typing import Any

import ipywidgets as w

from ..core.errors import ParameterError

STATIC_ENV = "BONDGRAPH_TEACH_STATIC"
"""Environment variable that switches :func:`explore` to static frames (``make book`` sets it)."""

MAX_FRAMES = 60
"""Default cap on the number of frames :func:`explore` precomputes in static mode."""

MAX_STATIC_SLIDERS = 3
VALUES_PER_SLIDER = 7
STATIC_CLASS = "bgt-static"
"""CSS class of the widgets whose sliders work with no kernel (the browser test moves them)."""
LIVE_CLASS = "bgt-live"
"""CSS class of the widgets that need a kernel (they do nothing in the built book)."""
FALLBACK_CLASS = "bgt-fallback"
"""CSS class of the plain first-frame image (``book/_static/custom.css`` hides it once the
widget next to it has rendered)."""


def static_mode(static: bool | None = None) -> bool:
    """Whether :func:`explore` precomputes frames: ``static`` if given, else the environment.

    >>> static_mode(True), static_mode(False)
    (True, False)
    """
    if static is not None:
        return bool(static)
    return os.environ.get(STATIC_ENV, "").strip().lower() in {"1", "true", "yes", "on"}


# ---------------------------------------------------------------------------------------------
# Parameters
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Param:
    """One slider: a numeric range or a list of allowed values, with a label and a unit.

    >>> Param("k", 1e4, 5e4, 2e4, label="spring stiffness", unit="N/m").description
    'spring stiffness [N/m]'
    >>> Param("n", options=[1, 2, 4]).kind
    'choice'
    """

    name: str
    min: float | None = None
    max: float | None = None
    default: Any = None
    step: float | None = None
    label: str = ""
    unit: str = ""
    options: tuple | None = field(default=None)

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.isidentifier():
            raise ParameterError(f"parameter name {self.name!r} must be a Python identifier")
        if self.options is not None:
            self._check_options()
        else:
            self._check_range()

    def _check_options(self) -> None:
        options = tuple(self.options)
        object.__setattr__(self, "options", options)
        if not options:
            raise ParameterError(f"parameter {self.name!r}: the list of allowed values is empty")
        if len(set(map(repr, options))) != len(options):
            raise ParameterError(f"parameter {self.name!r}: allowed values repeat: {options}")
        if self.default is None:
            object.__setattr__(self, "default", options[0])
        elif self.default not in options:
            raise ParameterError(
                f"parameter {self.name!r}: default {self.default!r} is not one of {options}"
            )

    def _check_range(self) -> None:
        name = self.name
        for what in ("min", "max", "default"):
            value = getattr(self, what)
            if value is None:
                raise ParameterError(f"parameter {name!r}: {what} is missing")
            if not _is_number(value) or not math.isfinite(value):
                raise ParameterError(f"parameter {name!r}: {what}={value!r} is not a finite number")
        if not self.min < self.max:
            raise ParameterError(f"parameter {name!r}: min={self.min} must be below max={self.max}")
        if not self.min <= self.default <= self.max:
            raise ParameterError(
                f"parameter {name!r}: default={self.default} lies outside [{self.min}, {self.max}]"
            )
        if self.step is not None:
            if not _is_number(self.step) or not 0 < self.step <= self.max - self.min:
                raise ParameterError(
                    f"parameter {name!r}: step={self.step!r} must be > 0 and <= max - min"
                )

    @property
    def kind(self) -> str:
        """``'choice'``, ``'int'`` (min, max, default and step all integers) or ``'float'``."""
        if self.options is not None:
            return "choice"
        numbers = [self.min, self.max, self.default] + ([self.step] if self.step else [])
        return "int" if all(isinstance(v, Integral) for v in numbers) else "float"

    @property
    def description(self) -> str:
        """Text in front of the slider: the label (or the name) and the unit in brackets."""
        text = self.label or self.name
        return f"{text} [{self.unit}]" if self.unit else text

    def check(self, value: Any) -> Any:
        """Return ``value`` if this parameter allows it, else raise :class:`ParameterError`."""
        if self.kind == "choice":
            if value not in self.options:
                raise ParameterError(
                    f"parameter {self.name!r}: {value!r} is not one of {self.options}"
                )
            return value
        if not _is_number(value) or not self.min <= value <= self.max:
            raise ParameterError(
                f"parameter {self.name!r}: {value!r} lies outside [{self.min}, {self.max}]"
            )
        return value

    def grid(self, n: int) -> list:
        """``n`` values spread over the range (or the options), always including the default.

        >>> Param("z", 0.0, 1.0, 0.3).grid(5)
        [0.0, 0.3, 0.5, 0.75, 1.0]
        """
        if self.kind == "choice":
            return _spread(list(self.options), n, self.options.index(self.default))
        if self.kind == "int":
            step = self.step or 1
            every = list(range(self.min, self.max + 1, step))
            if self.default not in every:
                every = sorted(set(every) | {self.default})
            return _spread(every, n, every.index(self.default))
        values = [self.min + (self.max - self.min) * i / (n - 1) for i in range(n)]
        if self.step:
            values = sorted({self.min + round((v - self.min) / self.step) * self.step
                             for v in values})
        nearest = min(range(len(values)), key=lambda i: abs(values[i] - self.default))
        values[nearest] = self.default
        return sorted(set(values))


def _is_number(value: Any) -> bool:
    return isinstance(value, Real) and not isinstance(value, bool)


def _spread(values: list, n: int, keep: int) -> list:
    """``n`` of ``values`` spread evenly, the one at index ``keep`` among them."""
    if len(values) <= n:
        return list(values)
    picks = {round(i * (len(values) - 1) / (n - 1)) for i in range(n)}
    nearest = min(picks, key=lambda i: abs(i - keep))
    picks = (picks - {nearest}) | {keep}
    return [values[i] for i in sorted(picks)]


def as_param(name: str, spec: Any) -> Param:
    """Turn one entry of ``params`` into a :class:`Param`.

    ``spec`` is a :class:`Param`, a tuple ``(min, max, default)`` or ``(min, max, default, step)``,
    or a *list* of allowed values (the first is the default).

    >>> as_param("m", (200, 600, 400)).kind
    'int'
    >>> as_param("tyre", ["linear", "magic"]).default
    'linear'
    """
    if isinstance(spec, Param):
        if spec.name != name:
            raise ParameterError(f"parameter {name!r} is given a Param named {spec.name!r}")
        return spec
    if isinstance(spec, list):
        return Param(name, options=tuple(spec))
    if isinstance(spec, tuple) and len(spec) in (3, 4):
        return Param(name, *spec)
    raise ParameterError(
        f"parameter {name!r}: give (min, max, default), (min, max, default, step), "
        f"a list of allowed values or a Param, not {spec!r}"
    )


def as_params(params: Mapping[str, Any] | Sequence[Param]) -> tuple[Param, ...]:
    """All parameters of an :func:`explore` call as :class:`Param` objects, in order."""
    if isinstance(params, Mapping):
        result = tuple(as_param(name, spec) for name, spec in params.items())
    else:
        result = tuple(p if isinstance(p, Param) else _not_a_param(p) for p in params)
    if not result:
        raise ParameterError("explore needs at least one parameter")
    names = [p.name for p in result]
    for name in names:
        if names.count(name) > 1:
            raise ParameterError(f"parameter {name!r} is given twice")
    return result


def _not_a_param(p: Any) -> Param:
    raise ParameterError(f"{p!r} is not a Param; give params as a dict name -> spec")


def frame_grid(
    params: Sequence[Param], grid: int | Mapping[str, Any] | None = None,
    max_frames: int = MAX_FRAMES,
) -> list[list]:
    """The slider values rendered in static mode, one list per parameter.

    ``grid`` is ``None`` (7 values per slider, fewer until the product is at most
    ``max_frames``), an int (values per slider) or a dict name -> int or list of values.

    >>> ps = as_params({"a": (0.0, 1.0, 0.5), "b": (0.0, 1.0, 0.5), "c": (0.0, 1.0, 0.5)})
    >>> [len(v) for v in frame_grid(ps)]
    [4, 4, 3]
    """
    if len(params) > MAX_STATIC_SLIDERS:
        names = ", ".join(p.name for p in params)
        raise ParameterError(
            f"static frames support at most {MAX_STATIC_SLIDERS} sliders, got {len(params)} "
            f"({names}); fix the others or pass static=False"
        )
    explicit = grid if isinstance(grid, Mapping) else {}
    for name in explicit:
        if name not in {p.name for p in params}:
            raise ParameterError(f"grid names {name!r}, which is not a parameter")
    counts = []
    lists: dict[str, list] = {}
    for p in params:
        spec = explicit.get(p.name, grid if isinstance(grid, int) else None)
        if isinstance(spec, (list, tuple)):
            if not spec:
                raise ParameterError(f"grid for parameter {p.name!r} is empty")
            lists[p.name] = [p.check(v) for v in spec]
            counts.append(len(spec))
        elif spec is None:
            full = len(p.options) if p.kind == "choice" else VALUES_PER_SLIDER
            counts.append(min(full, VALUES_PER_SLIDER))
        elif isinstance(spec, Integral) and spec >= 1 and not isinstance(spec, bool):
            counts.append(int(spec))
        else:
            raise ParameterError(f"grid for parameter {p.name!r} must be a count >= 1 or a list")
    if grid is None:
        while math.prod(counts) > max_frames and max(counts) > 1:
            largest = max(range(len(counts)), key=lambda i: (counts[i], i))
            counts[largest] -= 1
    if math.prod(counts) > max_frames:
        raise ParameterError(
            f"grid {dict(zip([p.name for p in params], counts, strict=True))} gives "
            f"{math.prod(counts)} frames, more than max_frames={max_frames}"
        )
    return [lists.get(p.name) or _grid_of(p, n) for p, n in zip(params, counts, strict=True)]


def _grid_of(p: Param, n: int) -> list:
    if n == 1:
        return [p.default]
    return p.grid(n)


def value_labels(p: Param, values: Sequence) -> list[str]:
    """Short, distinct readouts for the static slider of ``p`` (3 significant digits or more).

    >>> value_labels(Param("x", 0.0, 1.0, 0.5), [0.0, 0.3333, 0.3334])
    ['0', '0.3333', '0.3334']
    """
    if p.kind == "choice":
        labels = [str(v) for v in values]
    else:
        for digits in range(3, 12):
            labels = [f"{v:.{digits}g}" for v in values]
            if len(set(labels)) == len(labels):
                break
    if len(set(labels)) != len(labels):
        labels = [f"{i + 1}: {text}" for i, text in enumerate(labels)]
    return labels


# ---------------------------------------------------------------------------------------------
# Rendering
# ---------------------------------------------------------------------------------------------


def figure_png(fig: Any, dpi: float = 100) -> bytes:
    """Render a matplotlib figure to PNG bytes (same pixel size every time: no tight bbox).

    >>> import matplotlib.figure
    >>> figure_png(matplotlib.figure.Figure(figsize=(1, 1)), dpi=10)[:4] == b"\\x89PNG"
    True
    """
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=dpi)
    return buffer.getvalue()


def _png_of(frame: Any, dpi: float) -> bytes:
    if isinstance(frame, (bytes, bytearray)):
        return bytes(frame)
    if hasattr(frame, "savefig"):
        return figure_png(frame, dpi)
    raise ParameterError(f"a frame must be PNG bytes or a matplotlib Figure, not {type(frame)}")


def _close(fig: Any) -> None:
    """Detach ``fig`` from pyplot so the inline backend does not show it again at cell end."""
    try:
        import matplotlib.pyplot as plt

        plt.close(fig)
    except Exception:  # pragma: no cover - pyplot unavailable or figure not from pyplot
        pass


def _image(png: bytes) -> w.Image:
    return w.Image(value=png, format="png", layout=w.Layout(max_width="100%", height="auto"))


def _fallback_bundle(png: bytes, alt: str) -> dict[str, str]:
    """A plain image output (HTML with a class the book's CSS can hide, plus the PNG)."""
    data = base64.b64encode(png).decode("ascii")
    img = (f'<img class="{FALLBACK_CLASS}" alt="{html.escape(alt, quote=True)}" '
           f'src="data:image/png;base64,{data}"/>')
    return {"text/html": img, "image/png": data, "text/plain": f"<figure: {alt}>"}


def display_with_fallback(widget: w.Widget, png: bytes, alt: str = "first frame",
                          static: bool | None = None) -> None:
    """Display ``widget`` so that a plain image of ``png`` shows wherever widgets cannot.

    Static mode (the built book): the image is its own output before the widget, and the
    book's CSS hides it once the widget in the same cell has rendered. Live mode: the PNG
    rides along in the widget's output, which JupyterLab shows as the widget and viewers
    without widget support (GitHub) as the image.
    """
    from IPython.display import display

    bundle = dict(widget._repr_mimebundle_())
    if static_mode(static):
        display(_fallback_bundle(png, alt), raw=True)
    else:
        bundle["image/png"] = base64.b64encode(png).decode("ascii")
    display(bundle, raw=True)


# ---------------------------------------------------------------------------------------------
# Static frames behind linked sliders
# ---------------------------------------------------------------------------------------------


def _label_width(descriptions: Sequence[str]) -> str:
    """One description width for a group of sliders, so that their tracks line up."""
    return f"{max(len(d) for d in descriptions) + 1}ch"


def _stack_slider(description: str, labels: Sequence[str], index: int,
                  label_width: str = "initial",
                  width: str = "min(100%, 36em)") -> w.SelectionSlider:
    return w.SelectionSlider(
        options=[(text, i) for i, text in enumerate(labels)],
        index=index,
        description=description,
        continuous_update=True,
        style={"description_width": label_width},
        layout=w.Layout(width=width),
    )


class FrameStack(w.VBox):
    """What :func:`image_stack` returns: a VBox (slider, pictures) that shows a plain first
    frame where widgets cannot render (see :func:`display_with_fallback`)."""

    def __init__(self, children: list[w.Widget], links: list[w.Widget], first_png: bytes,
                 alt: str) -> None:
        super().__init__(children)
        self.add_class(STATIC_CLASS)
        self.links = links  # keeps the link models alive with the widget
        self.first_png = first_png
        self.alt = alt

    def _ipython_display_(self) -> None:
        display_with_fallback(self, self.first_png, self.alt)


def image_stack(
    frames: Sequence[bytes | Any],
    labels: Sequence[str],
    description: str = "step",
    *,
    captions: Sequence[str] | None = None,
    start: int = 0,
    play: bool = True,
    interval_ms: int = 1000,
    dpi: float = 100,
) -> FrameStack:
    """A slider (plus a Play button) stepping through pre-rendered frames with no kernel.

    ``frames`` are PNG bytes or matplotlib figures; ``labels`` are the slider's short readouts
    (one per frame, distinct); ``captions`` optional longer texts shown under the slider. The
    slider's ``index``, the Play button's ``value``, the image stack's and the caption stack's
    ``selected_index`` are joined by ``jslink``, so everything works in the static HTML.

    >>> box = image_stack([b"\\x89PNG a", b"\\x89PNG b"], ["1", "2"], "step")
    >>> [type(c).__name__ for c in box.children]
    ['HBox', 'Stack']
    """
    pngs = [_png_of(f, dpi) for f in frames]
    if not pngs:
        raise ParameterError(f"image_stack {description!r}: no frames")
    labels = [str(text) for text in labels]
    if len(labels) != len(pngs):
        raise ParameterError(
            f"image_stack {description!r}: {len(pngs)} frames but {len(labels)} labels"
        )
    if len(set(labels)) != len(labels):
        raise ParameterError(f"image_stack {description!r}: labels must be distinct: {labels}")
    if captions is not None and len(captions) != len(pngs):
        raise ParameterError(
            f"image_stack {description!r}: {len(pngs)} frames but {len(captions)} captions"
        )
    if not 0 <= start < len(pngs):
        raise ParameterError(f"image_stack {description!r}: start={start} is not a frame index")
    slider = _stack_slider(description, labels, start)
    images = w.Stack([_image(png) for png in pngs], selected_index=start)
    links = [w.jslink((slider, "index"), (images, "selected_index"))]
    controls: list[w.Widget] = [slider]
    if play:
        player = w.Play(value=start, min=0, max=len(pngs) - 1, step=1, interval=interval_ms,
                        description="play", show_repeat=False)
        links.append(w.jslink((player, "value"), (slider, "index")))
        controls.insert(0, player)
    children: list[w.Widget] = [w.HBox(controls)]
    if captions is not None:
        texts = w.Stack([w.HTML(f"<p>{html.escape(str(c))}</p>") for c in captions],
                        selected_index=start)
        links.append(w.jslink((slider, "index"), (texts, "selected_index")))
        children.append(texts)
    children.append(images)
    return FrameStack(children, links, pngs[start], f"{description} {labels[start]}")


# ---------------------------------------------------------------------------------------------
# explore
# ---------------------------------------------------------------------------------------------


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
        _close(self.fig)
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
        return _label_width([p.description for p in self.params])

    def _live_slider(self, p: Param) -> w.Widget:
        common = dict(description=p.description, continuous_update=False,
                      style={"description_width": self._label_width},
                      layout=w.Layout(width="min(100%, 36em)"))
        if p.kind == "choice":
            return w.SelectionSlider(options=list(p.options), value=p.default, **common)
        if p.kind == "int":
            return w.IntSlider(min=p.min, max=p.max, value=p.default, step=p.step or 1, **common)
        step = p.step or _nice_step(p.max - p.min)
        decimals = max(0, -math.floor(math.log10(step) + 1e-9))
        return w.FloatSlider(min=p.min, max=p.max, value=p.default, step=step,
                             readout_format=f".{decimals}f", **common)

    def _build_live(self) -> w.VBox:
        self.image = _image(self.first_png)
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
            self.sliders[p.name] = _stack_slider(p.description, value_labels(p, values), index,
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
            return _image(self.frames[_flat_index(list(prefix), counts)])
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


def _nice_step(span: float) -> float:
    """A round slider step of about a hundredth of ``span`` (1, 2 or 5 times a power of 10)."""
    raw = span / 100
    power = 10 ** math.floor(math.log10(raw))
    return next(m * power for m in (1, 2, 5, 10) if m * power >= raw)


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
