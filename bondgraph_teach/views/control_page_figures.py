"""The active-suspension chapter's page-computed explorers on the 2-DOF quarter car, with the
passive car dashed: ideal skyhook and groundhook gains (:func:`skyhook_page`), and LQR weights
(:func:`lqr_page`).

The skyhook actuator follows ``F_a = -c_sky v_body + c_gnd v_wheel``; that loop is closed in the
derived equations with the gains as symbols
(:func:`~bondgraph_teach.vehicles.control.gain_model.hooked_quarter_car`). An LQR gain has no
closed form in the parameters: the LQR page builds the active plant's matrices from the derived
equations, forms the problem of :func:`~bondgraph_teach.vehicles.control.lqr.lqr_problem` from
the output rows of ``a_body``, ``susp`` and ``tyre``, and solves the Riccati equation in the
browser at every move (``js/riccati_kernel.js``) before it closes the loop. Both pages then
recompute the transmissibility, the bump response and the RMS on an ISO road, as for the
passive cars.

>>> fig = skyhook_page()
>>> [s["name"] for s in fig.config["sliders"]]
['c_sky', 'c_gnd', 'cs']
>>> car = lqr_weights_car()
>>> bool(car.linear().eigenvalues().real.max() < 0), car.gain().shape
(True, (1, 4))
>>> bool(car.gain(lqr_on=0).any())      # switched off: the passive car
False
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields
from typing import Any

import numpy as np

from ..core.errors import ParameterError
from ..vehicles.control.closed_loop import ClosedLoopVehicle, actuators, close_loop
from ..vehicles.control.gain_model import hooked_quarter_car
from ..vehicles.control.lqr import lqr_gain, lqr_problem
from ..vehicles.quarter_car import quarter_car_2dof
from ..vehicles.ride_random import road_layout
from .page_figure import PageFigure, Slider, page_explorer, panel
from .ride_page_figures import FREQS, GRAVITY, T, _bump, around

#: the bump of the time panels, crossed at the road's speed (20 m/s): 5 cm over 5 m keeps the
#: passive car's wheel on the road (70 % of its static load at the least); over 2 m it took
#: off (-159 %), and the warning showed at every setting
BUMP_HEIGHT, BUMP_LENGTH = 0.05, 5.0

__all__ = ["LQRWeightsCar", "lqr_page", "lqr_weights_car", "skyhook_page"]

#: the chapter's LQR design: body acceleration weight 1, travel 1e3, tyre 1e4 (s^-4), force 1e-8
CHAPTER_WEIGHTS = {"w_susp": 1e3, "w_tyre": 1e4}
FORCE_WEIGHT = 1e-8
SWITCH = "lqr_on"


def skyhook_page(speed: float = 20.0, road_class: str = "C") -> PageFigure:
    """Skyhook and groundhook gains and the passive damper of the hooked quarter car: body and
    wheel transmissibility, body acceleration over a bump, and RMS body acceleration,
    suspension travel and tyre deflection on an ISO road relative to the passive car."""
    model = hooked_quarter_car()
    reference = f"class {road_class}, {speed:g} m/s, passive car"
    return page_explorer(
        model, [Slider("c_sky", 0.0, 6000.0, scale="linear", label="skyhook gain c_sky",
                       start=3000.0),
                Slider("c_gnd", 0.0, 3000.0, scale="linear", label="groundhook gain c_gnd",
                       start=1500.0),
                around(model, "cs", 6.0, "passive damper c_s")],
        _panels(reference),
        t=T, bump=_bump(1, height=BUMP_HEIGHT, length=BUMP_LENGTH), speed=speed,
        road={"layout": road_layout(model), "road_class": road_class},
        signals={"a_body": "a_body", "Ft": "Ft"},
        readouts=_readouts(),
        title=f"Ideal skyhook and groundhook on the quarter car (ISO class {road_class}, "
              f"{speed:g} m/s)")


def _panels(reference: str) -> list[dict]:
    return [panel("frequency", ["v_body", "v_wheel"], ["body", "wheel"], "|z / z_road| (ratio)",
                  "transmissibility", freqs=FREQS, referenceName="passive"),
            panel("time", ["a_body"], ["body"], "acceleration (m/s²)",
                  f"body acceleration over a {100 * BUMP_HEIGHT:g} cm, {BUMP_LENGTH:g} m bump",
                  referenceName="passive"),
            panel("rms", ["a_body", "susp", "tyre"],
                  ["body acceleration", "suspension travel", "tyre deflection"], "",
                  "RMS on the random road", units=["m/s²", "mm", "mm"],
                  scales=[1.0, 1000.0, 1000.0], ratioMax=2.0, referenceLabel=reference)]


def _readouts() -> list[dict]:
    return [{"kind": "rms", "index": 0, "scale": 1.0, "unit": "m/s²",
             "label": "RMS body acceleration"},
            {"kind": "lift", "signal": "Ft", "masses": ["ms", "mu"], "gravity": GRAVITY,
             "label": "lowest tyre force in the bump", "warning": "THE WHEEL LEAVES THE ROAD"}]


@dataclass
class LQRWeightsCar(ClosedLoopVehicle):
    """The active quarter car under the LQR design of its own parameters: the plant's, the
    weights ``w_susp`` and ``w_tyre`` on suspension travel and tyre deflection (body
    acceleration weight 1, force weight ``force_weight``) and the switch ``lqr_on`` (0: no
    control, the passive car). :meth:`linear` designs with :func:`lqr_gain` (python-control)
    at every parameter set, as the page does with its own Riccati solver."""

    force_weight: float = FORCE_WEIGHT
    weight_outputs: dict = field(default_factory=lambda: {"w_susp": "susp", "w_tyre": "tyre"})

    def weights(self, values: dict) -> dict[str, float]:
        """The output weights of the design at ``values``."""
        return {"a_body": 1.0, **{y: values[w] for w, y in self.weight_outputs.items()}}

    def _design(self, overrides: dict) -> tuple[Any, np.ndarray]:
        """The plant's linear model at these parameters and the gain designed on it."""
        values = self.parameters(**overrides)
        lm = self.plant.linear(**{k: v for k, v in values.items() if k in self.plant.defaults})
        if not values[SWITCH]:
            return lm, np.zeros((len(actuators(self.plant)), lm.n_states))
        return lm, lqr_gain(lqr_problem(lm, self.weights(values), self.force_weight))

    def gain(self, **overrides: float) -> np.ndarray:
        return self._design(overrides)[1]

    def linear(self, **overrides: float):
        lm, K = self._design(overrides)
        return close_loop(lm, actuators(self.plant), K)

    def page_design(self) -> dict:
        """The design as :func:`~.page_figure.page_explorer` hands it to the page."""
        return {"actuators": actuators(self.plant),
                "weights": {"a_body": 1.0, **{y: w for w, y in self.weight_outputs.items()}},
                "force": self.force_weight, "switch": SWITCH}


def lqr_weights_car(**defaults: float) -> LQRWeightsCar:
    """The active 2-DOF quarter car with the chapter's LQR weights (travel 1e3, tyre 1e4,
    force 1e-8) as parameters; ``lqr_on`` = 1 (designed). ``defaults`` override them."""
    plant = quarter_car_2dof(active=True)
    copied = {f.name: getattr(plant, f.name) for f in fields(plant)
              if f.init and not f.name.startswith("_")}
    copied.update(name="quarter car 2 DOF, LQR", inputs=("v_r",),
                  defaults={**plant.defaults, **CHAPTER_WEIGHTS, SWITCH: 1.0, **defaults},
                  positive=(*plant.positive, "w_susp", "w_tyre"),
                  nonnegative=(*plant.nonnegative, SWITCH),
                  units={**plant.units, "w_susp": "", "w_tyre": ""},
                  description={**plant.description, "w_susp": "travel weight w_s",
                               "w_tyre": "tyre weight w_t", SWITCH: "LQR on (1) or off (0)"},
                  info={**plant.info, "controlled": True})
    return LQRWeightsCar(**copied, plant=plant, law=None)


def lqr_page(speed: float = 20.0, road_class: str = "C", decades: float = 2.0) -> PageFigure:
    """LQR weights on suspension travel and tyre deflection (logarithmic, ``decades`` either
    side of the chapter's 1e3 and 1e4) and the passive damper of the active quarter car: the
    page solves the Riccati equation at every move and shows body and wheel transmissibility,
    body acceleration over a bump, RMS body acceleration, suspension travel and tyre
    deflection on an ISO road relative to the passive car, the gain and the closed-loop modes.
    """
    model = lqr_weights_car(**{SWITCH: 0.0})  # the dashed curves: the passive car
    span = 10.0 ** decades
    reference = f"class {road_class}, {speed:g} m/s, passive car"
    w_s, w_t = CHAPTER_WEIGHTS["w_susp"], CHAPTER_WEIGHTS["w_tyre"]
    gain_terms = [{"index": 0, "symbol": "q_t", "unit": "N/m"},
                  {"index": 1, "symbol": "v_wheel", "unit": "N s/m", "mass": "mu"},
                  {"index": 2, "symbol": "q_s", "unit": "N/m"},
                  {"index": 3, "symbol": "v_body", "unit": "N s/m", "mass": "ms"}]
    states = list(model.plant.linear().states)
    if states != ["q_t", "p_u", "q_s", "p_z"]:  # the gain's terms above read this order
        raise ParameterError(f"lqr_page: the quarter car's states are {states}, not q_t, p_u, "
                             "q_s, p_z")
    return page_explorer(
        model, [Slider("w_susp", w_s / span, w_s * span, label="travel weight w_s"),
                Slider("w_tyre", w_t / span, w_t * span, label="tyre weight w_t"),
                around(model, "cs", 6.0, "passive damper c_s")],
        _panels(reference),
        t=T, bump=_bump(1, height=BUMP_HEIGHT, length=BUMP_LENGTH), speed=speed,
        road={"layout": road_layout(hooked_quarter_car()), "road_class": road_class},
        signals={"a_body": "a_body", "Ft": "Ft"},
        readouts=[*_readouts(),
                  {"kind": "gain", "label": "LQR gain (F_a = \u2212K x), K:", "terms": gain_terms},
                  {"kind": "riccati", "label": "Riccati residual"}],
        design=model.page_design(),
        title=f"LQR weights on the active quarter car (ISO class {road_class}, {speed:g} m/s)")
