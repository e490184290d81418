"""Quarter-car ride models: one degree of freedom (body on the suspension) and two (body and
wheel on suspension and tyre), plus the wheel *corner* the larger ride models reuse.

Conventions of every ride model in this package:

* vertical coordinates positive **up**, measured from static equilibrium (gravity is balanced
  by the springs' preload and does not appear);
* the road's vertical **velocity** under each wheel is a flow source (``Sf: v_r``);
* spring and tyre deflections ``q`` are positive in **compression**
  (dq/dt = velocity of the lower end minus velocity of the upper end);
* the states are momenta ``p`` of the masses and deflections ``q`` of the springs.

The bond graph of a corner, from the road up (``Sf`` road, tyre ``C``/``R`` on a 1-junction
of the tyre's compression rate, wheel ``I`` on the wheel's 1-junction, suspension ``C``/``R``
on a 1-junction of the suspension's compression rate), ends at a 0-junction whose effort is
the suspension force; the body side is joined to it.

>>> model = quarter_car_2dof()
>>> [round(float(f), 2) for f in model.linear().natural_frequencies()]   # |lambda| / 2 pi
[1.12, 9.26]
"""

from __future__ import annotations

from ..core.errors import GraphError
from ..core.graph import BondGraph
from .model import VehicleModel

QUARTER_CAR_CITATION = (
    "MathWorks, Robust Control Toolbox example 'Robust Control of Active Suspension' "
    "(quarter-car model): mb = 300 kg, mw = 60 kg, bs = 1000 N s/m, ks = 16000 N/m, "
    "kt = 190000 N/m; tyre damping is not in that set (ct = 0, the usual simplification)."
)

RIDE_UNITS = {
    "m": "kg", "ms": "kg", "mu": "kg", "k": "N/m", "ks": "N/m", "kt": "N/m",
    "c": "N s/m", "cs": "N s/m", "ct": "N s/m", "Ix": "kg m^2", "Iy": "kg m^2",
    "a": "m", "b": "m", "t": "m", "karb": "N m/rad",
}

RIDE_DESCRIPTION = {
    "m": "body mass on the corner", "ms": "sprung (body) mass", "mu": "unsprung (wheel) mass",
    "k": "suspension stiffness", "c": "suspension damping",
    "ks": "suspension stiffness", "cs": "suspension damping", "kt": "tyre stiffness",
    "ct": "tyre damping", "Ix": "body roll inertia about the centre of mass",
    "Iy": "body pitch inertia about the centre of mass",
    "a": "centre of mass to front axle", "b": "centre of mass to rear axle",
    "t": "track width", "karb": "anti-roll bar stiffness (torque per relative roll of body "
    "and axle)", "c_sa": "semi-active damper coefficient (the control input)",
}

#: parameters that come per axle (``ksf``, ``ksr``...) or per side (``ks_l``, ``ks_r``)
_PER_WHEEL = ("mu", "ks", "cs", "kt", "ct", "karb", "t")

#: what ``actuator=`` may be: none, a force source (active) or a modulated damper
ACTUATORS = ("", "active", "semi_active")


def describe(name: str) -> tuple[str | None, str | None]:
    """(unit, description) of a ride parameter, per-axle and per-side names included.

    >>> describe("ksr")
    ('N/m', 'suspension stiffness, rear axle')
    """
    if name in RIDE_UNITS:
        return RIDE_UNITS[name], RIDE_DESCRIPTION.get(name)
    for ending, where in (("_l", "left"), ("_r", "right"), ("f", "front axle"),
                          ("r", "rear axle")):
        stem = name[: -len(ending)]
        if name.endswith(ending) and stem in _PER_WHEEL:
            return RIDE_UNITS[stem], f"{RIDE_DESCRIPTION[stem]}, {where}"
    return None, None


#: drawing: how far a corner's springs, dampers and tyre stand beside their 1-junction's column
#: and its wheel mass beside the wheel's (one step up the column is 1)
SPRING_ARM, WHEEL_ARM = 2.2, 1.3


def suffix(corner: str) -> str:
    """``"_fl"`` for corner ``"fl"``, ``""`` for the quarter car's single corner."""
    return f"_{corner}" if corner else ""


def add_corner(
    g: BondGraph,
    corner: str,
    *,
    ks: str,
    cs: str,
    kt: str,
    mu: str,
    ct: str | None = None,
    x: float = 0.0,
    mirror: bool = False,
    y: float = 0.0,
    flip: bool = False,
    actuator: str = "",
) -> str:
    """Add one wheel corner (road, tyre, wheel, suspension) drawn in a column at ``x``, the
    road at height ``y`` and the suspension three steps above it: springs and dampers to the
    right of the column, the wheel's mass to the left (the other way round with
    ``mirror=True``). With ``flip=True`` the column hangs down from the road (a plan view's
    left wheels, whose roads are at the top of the page).

    Element ids end in ``_<corner>``; states are ``q_t<corner>`` (tyre), ``p_u<corner>``
    (wheel), ``q_s<corner>`` (suspension) and the input is ``v_r<corner>``. Returns the id
    of the suspension 0-junction: bonds from it to the body carry the body-point velocity
    and the suspension force (positive pushing the body up).

    ``actuator="active"`` adds ``Se: F_a<s>`` on the suspension's 1-junction (the relative
    velocity of wheel and body), the bond pointing into the source: ``F_a`` adds to the
    spring and damper forces (+ pushes body up and wheel down) and the power the actuator
    *delivers* is ``-F_a * dq_s/dt``. ``actuator="semi_active"`` adds a modulated damper
    ``R: c_sa<s>`` there instead: its coefficient is the control input, and it can only
    dissipate (``c_sa * (dq_s/dt)^2 >= 0``) whatever the controller asks.

    >>> g = BondGraph("corner")
    >>> add_corner(g, "f", ks="ksf", cs="csf", kt="ktf", mu="muf")
    'J0_susp_f'
    """
    s, d = suffix(corner), (-1.0 if mirror else 1.0)
    up = -1.0 if flip else 1.0

    def at(across: float, height: float) -> tuple[float, float]:
        return (x + across * d, y + height * up)

    g.add("Sf", f"v_r{corner}", id=f"road{s}", label=f"Sf: v_r{corner}", pos=at(0.0, 0.0))
    g.add("0", id=f"J0_tyre{s}", pos=at(0.0, 1.0))
    g.add("1", id=f"J1_tyre{s}", pos=at(1.0, 1.0))
    g.add("C", f"1/{kt}", id=f"tyre{s}", state=f"q_t{corner}", label=f"C: 1/{kt}",
          pos=at(SPRING_ARM, 1.35 if ct else 1.0))
    g.add("1", id=f"J1_wheel{s}", pos=at(0.0, 2.0))
    g.add("I", mu, id=f"wheel{s}", state=f"p_u{corner}", pos=at(-WHEEL_ARM, 2.0))
    g.add("0", id=f"J0_susp{s}", pos=at(0.0, 3.0))
    g.add("1", id=f"J1_susp{s}", pos=at(1.0, 3.0))
    g.add("C", f"1/{ks}", id=f"spring{s}", state=f"q_s{corner}", label=f"C: 1/{ks}",
          pos=at(SPRING_ARM, 3.35))
    g.add("R", cs, id=f"damper{s}", pos=at(SPRING_ARM, 2.65))
    g.chain(f"road{s}", f"J0_tyre{s}", f"J1_tyre{s}", f"tyre{s}")
    if ct:
        g.add("R", ct, id=f"tyre_damper{s}", pos=at(SPRING_ARM, 0.65))
        g.connect(f"J1_tyre{s}", f"tyre_damper{s}")
    g.chain(f"J0_tyre{s}", f"J1_wheel{s}", f"wheel{s}")
    g.chain(f"J1_wheel{s}", f"J0_susp{s}", f"J1_susp{s}", f"spring{s}")
    g.connect(f"J1_susp{s}", f"damper{s}")
    _add_actuator(g, corner, actuator, at(1.0, 3.85))
    return f"J0_susp{s}"


def actuator_name(corner: str, actuator: str) -> str:
    """The input (active: ``F_a<s>``) or modulated coefficient (``c_sa<s>``) of a corner.

    >>> actuator_name("fl", "active"), actuator_name("", "semi_active")
    ('F_a_fl', 'c_sa')
    """
    return {"active": "F_a", "semi_active": "c_sa"}[actuator] + suffix(corner)


def _add_actuator(g: BondGraph, corner: str, actuator: str, pos: tuple[float, float]) -> None:
    if actuator not in ACTUATORS:
        raise GraphError(f"corner {corner or 'of the quarter car'}: actuator must be one of "
                         f"{ACTUATORS}, got {actuator!r}")
    if not actuator:
        return
    s, name = suffix(corner), actuator_name(corner, actuator)
    if actuator == "active":
        g.add("Se", name, id=f"actuator{s}", label=f"Se: {name}", pos=pos)
    else:
        g.add("R", name, id=f"actuator{s}", label=f"R: {name}", pos=pos)
    g.connect(f"J1_susp{s}", f"actuator{s}")


def add_body(g: BondGraph, mass: str, x: float = 0.0, y: float = 4.0,
             inertia_at: tuple[float, float] = (-1.0, 0.6)) -> str:
    """The body's bounce: a 1-junction (common flow: vertical velocity of the centre of mass)
    with the body's ``I`` (state ``p_z``), drawn ``inertia_at`` from the junction. Returns the
    junction id."""
    g.add("1", id="J1_body", pos=(x, y))
    g.add("I", mass, id="body", state="p_z", pos=(x + inertia_at[0], y + inertia_at[1]))
    g.connect("J1_body", "body")
    return "J1_body"


def corner_outputs(corner: str, *, kt: str, ks: str, mu: str, ct: str | None,
                   body_velocity: str, actuator: str = "") -> dict[str, str]:
    """Named outputs of one corner (expressions in states and inputs).

    ``susp`` suspension travel (compression +), ``tyre`` tyre deflection (compression +),
    ``Ft`` dynamic tyre force (N, + pushing the wheel up), ``v_wheel``/``a_wheel`` wheel
    velocity and acceleration, ``v_body``/``a_body`` of the body point above the corner
    (for the quarter car, the body itself). With an actuator also ``v_susp`` (the
    suspension's compression rate, the actuator's flow) and, active, ``F_a`` (its force).
    """
    s = suffix(corner)
    tyre_force = f"{kt}*q_t{corner}"
    if ct:
        tyre_force += f" + {ct}*(v_r{corner} - p_u{corner}/{mu})"
    out = {
        f"susp{s}": f"q_s{corner}",
        f"tyre{s}": f"q_t{corner}",
        f"Ft{s}": tyre_force,
        f"v_wheel{s}": f"p_u{corner}/{mu}",
        f"a_wheel{s}": f"dp_u{corner}/{mu}",
    }
    if corner:
        out[f"v_body{s}"] = body_velocity
    if actuator:
        out[f"v_susp{s}"] = f"dq_s{corner}"
    if actuator == "active":
        out[f"F_a{s}"] = f"F_a{s}"
    return out


def corner_info(corner: str, *, axle: str = "", side: str = "", x: tuple = (0.0, ""),
                y: tuple = (0.0, ""), tyre: bool = True, actuator: str = "") -> dict:
    """What the analyses need to know about a corner: names of its input and outputs, and
    where it is: ``x`` ahead of and ``y`` left of the centre of mass, each as
    ``(coefficient, parameter name)`` (``(-1.0, "b")`` is -b; ``(0.0, "")`` is 0)."""
    s = suffix(corner)
    info = {
        "input": f"v_r{corner}", "x": x, "y": y, "axle": axle, "side": side,
        "susp": f"susp{s}", "v_body": f"v_body{s}" if corner else "v_body",
        "a_body": f"a_body{s}" if corner else "a_body",
    }
    if tyre:
        info.update({"tyre": f"tyre{s}", "Ft": f"Ft{s}", "v_wheel": f"v_wheel{s}",
                     "a_wheel": f"a_wheel{s}"})
    if actuator:
        info.update({"actuator": actuator_name(corner, actuator), "v_susp": f"v_susp{s}"})
    return info


def quarter_car_1dof(**defaults: float) -> VehicleModel:
    """A body of mass ``m`` on a suspension spring ``k`` and damper ``c`` whose lower end
    follows the road (road velocity ``v_r``, a flow source): states ``p_z`` (body momentum)
    and ``q_s`` (spring compression).

    Default parameters: the body corner of the 2-DOF set (see :func:`quarter_car_2dof`):
    m = 300 kg, k = 16000 N/m, c = 1000 N s/m (MathWorks, Robust Control Toolbox example
    "Robust Control of Active Suspension"); it is the 2-DOF model with a rigid tyre and no
    wheel mass. ``defaults`` replaces any of them.

    Outputs: ``a_body``, ``v_body``, ``susp`` (spring compression = road minus body
    displacement), ``F_road`` (force of the suspension on the road side, + compressing).
    Under white road velocity ``a_body`` has infinite variance (the damper feeds road
    velocity straight into the body force); :mod:`.analysis` reports it as ``inf``.

    >>> m = quarter_car_1dof()
    >>> round(float(m.linear().natural_frequencies()[0]), 4)    # sqrt(k/m)/(2 pi)
    1.1623
    """
    g = BondGraph("quarter car, 1 DOF", id="quarter_car_1dof")
    g.add("Sf", "v_r", id="road", label="Sf: v_r", pos=(0.0, 0.0))
    g.add("0", id="J0_susp", pos=(0.0, 1.5))
    g.add("1", id="J1_susp", pos=(1.0, 1.5))
    g.add("C", "1/k", id="spring", state="q_s", label="C: 1/k", pos=(SPRING_ARM, 1.85))
    g.add("R", "c", id="damper", pos=(SPRING_ARM, 1.15))
    g.add("1", id="J1_body", pos=(0.0, 3.0))
    g.add("I", "m", id="body", state="p_z", pos=(-1.0, 3.6))
    g.chain("road", "J0_susp", "J1_susp", "spring")
    g.connect("J1_susp", "damper")
    g.chain("J0_susp", "J1_body", "body")
    values = {"m": 300.0, "k": 16000.0, "c": 1000.0}
    outputs = {
        "a_body": "dp_z/m",
        "v_body": "p_z/m",
        "susp": "q_s",
        "F_road": "k*q_s + c*(v_r - p_z/m)",
    }
    return _model(
        "quarter_car_1dof", g, values, defaults, outputs, positive=("m", "k"),
        nonnegative=("c",), citation=QUARTER_CAR_CITATION + " Same body values, rigid tyre.",
        inputs=("v_r",),
        info={"kind": "ride", "dof": 1, "body": "body", "body_mass": "m",
              "corners": {"": corner_info("", tyre=False)},
              "front": [""], "rear": [], "angular": {}, "wheels": {}},
    )


def quarter_car_2dof(active: bool = False, semi_active: bool = False,
                     **defaults: float) -> VehicleModel:
    """Body ``ms`` on suspension ``ks``, ``cs``; wheel ``mu`` on tyre ``kt``, ``ct``; road
    velocity ``v_r`` (flow source). States ``p_z`` (body), ``p_u`` (wheel), ``q_s``
    (suspension compression), ``q_t`` (tyre compression).

    Default parameters (MathWorks, Robust Control Toolbox example "Robust Control of Active
    Suspension", quarter-car data): ms = 300 kg, mu = 60 kg, ks = 16000 N/m,
    cs = 1000 N s/m, kt = 190000 N/m; ct = 0 N s/m is the usual simplification (not in
    that set). Natural frequencies |lambda|/2 pi with these: 1.12 Hz (body bounce, damping
    ratio 0.20) and 9.26 Hz (wheel hop, 0.15).

    Outputs: ``a_body``, ``v_body``, ``susp`` (suspension travel), ``tyre`` (tyre
    deflection), ``Ft`` (dynamic tyre force), ``v_wheel``, ``a_wheel``. Displacements
    follow from the deflections: wheel = road - ``tyre``, body = road - ``tyre`` - ``susp``
    (see :func:`bondgraph_teach.vehicles.analysis.road_response`).

    ``active=True`` adds a force actuator (input ``F_a``, output ``v_susp``), and
    ``semi_active=True`` a modulated damper ``R: c_sa`` (parameter ``c_sa``, default 0)
    across the suspension; see :func:`add_corner`.

    >>> eq = quarter_car_2dof().equations()
    >>> [s.name for s in eq.states]
    ['q_t', 'p_u', 'q_s', 'p_z']
    >>> quarter_car_2dof(active=True).equations().inputs
    [v_r, F_a]
    """
    actuator = actuation(active, semi_active)
    g = BondGraph("quarter car, 2 DOF", id="quarter_car_2dof")
    top = add_corner(g, "", ks="ks", cs="cs", kt="kt", mu="mu", ct="ct", actuator=actuator)
    body = add_body(g, "ms")
    g.connect(top, body)
    values = {"ms": 300.0, "mu": 60.0, "ks": 16000.0, "cs": 1000.0, "kt": 190000.0,
              "ct": 0.0}
    outputs = {"a_body": "dp_z/ms", "v_body": "p_z/ms"}
    outputs.update(corner_outputs("", kt="kt", ks="ks", mu="mu", ct="ct",
                                  body_velocity="p_z/ms", actuator=actuator))
    inputs = declare_actuated(g, ["v_r"], [""], actuator, values)
    return _model(
        "quarter_car_2dof", g, values, defaults, outputs,
        positive=("ms", "mu", "ks", "kt"), nonnegative=("cs", "ct", "c_sa"),
        citation=QUARTER_CAR_CITATION, inputs=inputs,
        info={"kind": "ride", "dof": 2, "body": "body", "body_mass": "ms",
              "corners": {"": corner_info("", actuator=actuator)},
              "front": [""], "rear": [], "angular": {}, "wheels": {"": "wheel"},
              "actuation": actuator},
    )


def actuation(active: bool, semi_active: bool) -> str:
    """``"active"``, ``"semi_active"`` or ``""`` from a builder's two switches.

    >>> actuation(False, True)
    'semi_active'
    """
    if active and semi_active:
        raise GraphError("a corner has either a force actuator (active=True) or a modulated "
                         "damper (semi_active=True), not both")
    return "active" if active else "semi_active" if semi_active else ""


def declare_actuated(g: BondGraph, road_inputs: list[str], corners: list[str],
                     actuator: str, values: dict[str, float]) -> tuple[str, ...]:
    """Declare the graph's inputs (roads, then active forces) and add the semi-active
    coefficients (default 0) to ``values``; returns the inputs."""
    names = [actuator_name(c, actuator) for c in corners] if actuator else []
    inputs = list(road_inputs) + (names if actuator == "active" else [])
    if actuator == "semi_active":
        values.update({n: 0.0 for n in names})
    if actuator:
        g.declare_inputs(*inputs)
    return tuple(inputs)


def _model(name, graph, values, overrides, outputs, *, positive, nonnegative, citation,
           inputs, info) -> VehicleModel:
    """A VehicleModel whose defaults are ``values`` updated (and checked) with ``overrides``."""
    described = {k: describe(k) for k in values}
    nonnegative = tuple(k for k in nonnegative if k in values) + tuple(
        k for k in values if k.startswith("c_sa") and k not in nonnegative)
    model = VehicleModel(
        name, graph, dict(values), outputs=outputs, positive=tuple(positive),
        nonnegative=tuple(nonnegative),
        units={k: u for k, (u, _) in described.items() if u},
        description={k: d for k, (_, d) in described.items() if d},
        citation=citation, inputs=tuple(inputs), info=info,
    )
    if overrides:
        model.defaults = model.parameters(**overrides)
    return model
