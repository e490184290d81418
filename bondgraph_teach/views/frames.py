"""Static frames behind linked sliders: :func:`image_stack`, pre-rendered PNGs in a
``Stack`` whose ``selected_index`` a slider (and a Play button) drives through ``jslink``, so
it works in the built book with no kernel; and :class:`BandedPNG`, the PNG encoder of the
live explorers' frames, which re-encodes only the bands of rows a move changed.
"""

from __future__ import annotations

import html
import struct
import zlib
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


def _adler32_combine(first: int, second: int, second_length: int) -> int:
    """The Adler-32 of two byte strings one after the other, from theirs (zlib's own
    ``adler32_combine``, which Python's zlib does not expose)."""
    base = 65521
    n = second_length % base
    low = ((first & 0xFFFF) + (second & 0xFFFF) - 1) % base
    high = ((first >> 16) + (second >> 16) + n * ((first & 0xFFFF) - 1)) % base
    return low | high << 16


class BandedPNG:
    """An RGB PNG encoder for frames that change in part: bands of ``rows`` rows are
    deflated each on its own (raw deflate closed by a sync flush: the bands' bytes follow one
    another in one zlib stream), and a band whose pixels are as in the last frame keeps its
    bytes. Rows unfiltered, zlib at ``level`` (PIL's adaptive filters took 3x longer).

    >>> import numpy as np, io
    >>> from PIL import Image
    >>> pixels = np.full((70, 5, 4), 255, np.uint8); enc = BandedPNG(rows=32)
    >>> first = enc.encode(pixels); pixels[40, 2, :3] = (10, 20, 30)
    >>> again = enc.encode(pixels); enc.encoded_bands    # 3 bands, then only the changed one
    4
    >>> np.asarray(Image.open(io.BytesIO(again)))[40, 2].tolist()
    [10, 20, 30]
    """

    def __init__(self, level: int = 1, rows: int = 16) -> None:
        self.level, self.rows = level, rows
        self.encoded_bands = 0
        self._last: Any = None  # the RGBA pixels of the last frame
        self._bands: list[tuple[bytes, int, int]] = []  # deflated bytes, Adler-32, length

    def _deflate(self, pixels: Any) -> tuple[bytes, int, int]:
        import numpy as np
        from PIL import Image

        height, width = pixels.shape[:2]
        # PIL drops the alpha channel in half the time of NumPy's strided copy
        rgb = Image.frombuffer("RGBA", (width, height), np.ascontiguousarray(pixels), "raw",
                               "RGBA", 0, 1)
        raw = np.empty((height, 3 * width + 1), np.uint8)
        raw[:, 0] = 0  # filter byte 0 (none) on each row
        raw[:, 1:] = np.frombuffer(rgb.convert("RGB").tobytes(), np.uint8).reshape(height, -1)
        packer = zlib.compressobj(self.level, zlib.DEFLATED, -15)
        return (packer.compress(raw) + packer.flush(zlib.Z_SYNC_FLUSH), zlib.adler32(raw),
                raw.size)

    def _refresh(self, rgba: Any, bands: range) -> int:
        """Re-encode the ``bands`` whose pixels changed; how many did."""
        import numpy as np

        encoded = 0
        for k in bands:
            top = k * self.rows
            now, before = rgba[top:top + self.rows], self._last[top:top + self.rows]
            if self._bands[k] is None or not np.array_equal(now, before):
                self._bands[k] = self._deflate(now)
                before[...] = now
                encoded += 1
        return encoded

    def encode(self, rgba: Any) -> bytes:
        """The PNG of ``rgba`` (height x width x 4 uint8; the alpha channel is dropped)."""
        import numpy as np

        height, width = rgba.shape[:2]
        count = -(-height // self.rows)
        if self._last is None or self._last.shape != rgba.shape:
            self._last, self._bands = np.empty_like(rgba), [None] * count
        # (the two halves on two threads, tried: no faster a whole move on this machine)
        self.encoded_bands += self._refresh(rgba, range(count))
        checksum = 1
        for band in self._bands:
            checksum = _adler32_combine(checksum, band[1], band[2])
        # an empty final fixed-Huffman block closes the stream after the bands' sync flushes
        stream = (b"\x78\x01" + b"".join(band[0] for band in self._bands) + b"\x03\x00"
                  + struct.pack(">I", checksum))
        header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
        return b"\x89PNG\r\n\x1a\n" + b"".join(
            struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
            for kind, data in ((b"IHDR", header), (b"IDAT", stream), (b"IEND", b"")))
