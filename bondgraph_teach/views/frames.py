"""Static frames behind linked sliders: :func:`image_stack`, pre-rendered PNGs in a
``Stack`` whose ``selected_index`` a slider (and a Play button) drives through ``jslink``, so
it works in the built book with no kernel.
"""

from __future__ import annotations

import html
from collections.abc import Sequence
from typing import Any

import ipywidgets as w

from ..core.errors import ParameterError
from .display import STATIC_CLASS, display_with_fallback, image_widget, png_of


def label_width(descriptions: Sequence[str]) -> str:
    """One description width for a group of sliders, so that their tracks line up."""
    return f"{max(len(d) for d in descriptions) + 1}ch"


def stack_slider(description: str, labels: Sequence[str], index: int,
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
    pngs = [png_of(f, dpi) for f in frames]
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
    slider = stack_slider(description, labels, start)
    images = w.Stack([image_widget(png) for png in pngs], selected_index=start)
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

