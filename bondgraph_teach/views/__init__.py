"""What a reader sees: drawings of bond graphs, schematics, animations and explorers.

The modules that need ipywidgets (``widgets`` with ``display``, ``frames`` and ``explorers``;
``stepper``; ``ride_explorers`` with ``explorer_spec`` and ``ride_figures``) are not imported
here, so that the package works without that optional dependency.
"""

from ..core import pipeline
from .draw import draw, draw_steps

pipeline.provide("draw", draw)

__all__ = ["draw", "draw_steps"]
