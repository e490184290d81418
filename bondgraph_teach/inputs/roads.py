"""Road inputs for vehicle ride models: one namespace for the deterministic inputs
(:mod:`.deterministic`), the ISO 8608 roads (:mod:`.iso8608`) and the Pade delay.

The ride models take the road's vertical *velocity* under each wheel as a flow source
(``Sf``), and sometimes its displacement too. A :class:`RoadInput` gives both, vectorised
over time, with the velocity always the exact time derivative of the displacement.

Deterministic inputs: :func:`step`, :func:`bump`, :func:`sine`, :func:`swept_sine`.
Random roads after ISO 8608: :func:`iso8608_psd`, :func:`iso8608_profile`,
:func:`iso8608_road`, :func:`two_track_profiles`, :func:`two_track_roads`, and the white
road-velocity model :func:`white_velocity_intensity`. The rear axle sees the front road
later: :func:`wheelbase_delay`, :meth:`RoadInput.delayed` and the rational approximation
:func:`pade_delay` for linear models. :func:`estimate_psd` measures a profile's PSD.

Units: metres, seconds, hertz; spatial frequency ``n`` in cycles/m.

>>> road = bump(height=0.05, length=0.5, speed=10.0, t0=0.1)
>>> float(road.displacement(0.125))   # the crest: x = speed*(t - t0) = L/2
0.05
"""

from __future__ import annotations

from ..analysis import pade_delay
from .deterministic import RoadInput, bump, sine, step, swept_sine, wheelbase_delay
from .iso8608 import (
    ISO8608_CLASSES,
    N0,
    WAVINESS,
    estimate_psd,
    iso8608_profile,
    iso8608_psd,
    iso8608_road,
    two_track_profiles,
    two_track_roads,
    white_velocity_intensity,
)

__all__ = [
    "ISO8608_CLASSES",
    "N0",
    "WAVINESS",
    "RoadInput",
    "bump",
    "estimate_psd",
    "iso8608_profile",
    "iso8608_psd",
    "iso8608_road",
    "pade_delay",
    "sine",
    "step",
    "swept_sine",
    "two_track_profiles",
    "two_track_roads",
    "wheelbase_delay",
    "white_velocity_intensity",
]


