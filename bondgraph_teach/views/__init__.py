"""What a reader sees: drawings of bond graphs, schematics, animations and explorers.

The modules that need ipywidgets (``widgets``, ``stepper``, ``ride_explorers``) are not
imported here, so that the package works without that optional dependency.
"""

from ..core import pipeline
from .draw import draw, draw_steps

pipeline.provide("draw", draw)

__all__ = ["draw", "draw_steps"]
