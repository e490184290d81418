"""The slider figures of the ride chapters, importable so that the book, the tests and
``benchmarks/sliders.py`` call the very same code.

Each ``*_explorer()`` returns an :class:`ExplorerSpec`: ``setup()`` draws the figure once,
``update(handles, **values)`` recomputes the model for the slider values and moves the
artists (it never makes a new figure), ``params`` are the sliders. A chapter shows it with
:func:`show`, which is :func:`bondgraph_teach.views.widgets.explore` with the spec's settings:
live sliders in JupyterLab, precomputed frames in the built book.

Every number drawn comes from the model's derived equations (``model.linear(...)``) through
:mod:`.analysis`; the models are built and their equations derived once per process.

The pieces: :mod:`.explorer_spec` (the spec, :func:`show`, shared figure pieces),
:mod:`.ride_figures` (one explorer per chapter) and :mod:`.ride_chapter` (equations in LaTeX,
mode shapes, model figures).

>>> spec = quarter_car_1dof_explorer()
>>> fig, handles = spec.setup()
>>> spec.update(handles, **spec.defaults())
>>> handles["readout"].get_text()[:12]
'f_n = 1.16 H'
"""


from __future__ import annotations

from .explorer_spec import BUMP_FS, FREQS, ExplorerSpec, ride_model, show
from .ride_chapter import (
    equations_latex,
    latex_name,
    mode_displacements,
    mode_shape_figure,
    model_figure,
)
from .ride_figures import (
    EXPLORERS,
    full_car_explorer,
    half_car_explorer,
    pitch_plane_explorer,
    quarter_car_1dof_explorer,
    quarter_car_2dof_explorer,
    random_road_explorer,
)

__all__ = ["BUMP_FS", "EXPLORERS", "FREQS", "ExplorerSpec", "equations_latex", "full_car_explorer",
           "half_car_explorer", "latex_name", "mode_displacements", "mode_shape_figure",
           "model_figure", "pitch_plane_explorer", "quarter_car_1dof_explorer",
           "quarter_car_2dof_explorer", "random_road_explorer", "ride_model", "show"]
