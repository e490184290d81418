"""Roll-plane half car: body bounce and roll on a left and a right wheel, four degrees of
freedom, with an anti-roll bar; and the anti-roll bar the full car reuses.

Roll ``phi`` is positive **left side up**: the body point above the left wheel moves with
z' + (t/2) phi', the one above the right wheel with z' - (t/2) phi'. The body has a
1-junction for bounce (``I: ms``) and one for roll (``I: Ix``); each side is a quarter-car
corner joined to them (roll through a TF of modulus ``t/2``).

The anti-roll bar (stiffness ``karb``, torque per radian of relative roll between body and
axle) is a ``C: 1/karb`` on a 0-junction whose flow is (left minus right suspension
compression rate)/t, reached through two TFs of modulus 1/t from the suspensions'
1-junctions. Its twist q_arb = (q_sl - q_sr)/t is the axle's roll (z_ul - z_ur)/t minus the
body's roll: a function of the two suspension deflections. So the graph has one state more
than it has degrees of freedom, and A has one eigenvalue 0 whose mode (a pre-twisted bar held
by the springs) the road never excites; transfer functions and variances do not see it.
``anti_roll_bar=False`` leaves the bar out (and ``karb`` with it).

>>> model = half_car_roll_4dof()
>>> [round(float(f), 2) for f in model.linear().natural_frequencies()]   # roll first
[0.79, 1.08, 9.91, 9.96]
"""

from __future__ import annotations

from ..core.graph import BondGraph
from . import quarter_car as qc  # the corner pieces every ride model is made of
from .model import VehicleModel
from .pitch_plane import JAZAR_FULL_CAR, add_lever, add_rotation


def add_anti_roll_bar(g: BondGraph, name: str, left: str, right: str, karb: str, track: str,
                      pos: tuple[float, float], reach: tuple[float, float] = (1.1, 0.0),
                      spring: tuple[float, float] = (0.0, -0.8)) -> str:
    """An anti-roll bar between the suspensions of corners ``left`` and ``right``.

    ``C: 1/karb`` (state ``q_<name>``, the twist in rad, + when the left suspension is more
    compressed) on a 0-junction fed by TFs ``1/track`` from the suspension 1-junctions.
    Drawn with the 0-junction at ``pos``, the right corner's TF at ``pos + reach``, the left
    one's at ``pos - reach`` and the ``C`` at ``pos + spring``.

    >>> m = half_car_roll_4dof()
    >>> "q_arb" in [s.name for s in m.equations().states]
    True
    """
    (x, y), (dx, dy) = pos, reach
    junction = f"J0_{name}"
    g.add("0", id=junction, pos=(x, y))
    g.add("C", f"1/{karb}", id=name, state=f"q_{name}", label=f"C: 1/{karb}",
          pos=(x + spring[0], y + spring[1]))
    g.add("TF", f"1/{track}", id=f"TF_{name}{qc.suffix(left)}", label=f"TF: 1/{track}",
          pos=(x - dx, y - dy))
    g.add("TF", f"1/{track}", id=f"TF_{name}{qc.suffix(right)}", label=f"TF: 1/{track}",
          pos=(x + dx, y + dy))
    g.connect(f"J1_susp{qc.suffix(left)}", f"TF_{name}{qc.suffix(left)}", port=1)
    g.connect(f"TF_{name}{qc.suffix(left)}", junction, port=2)
    g.connect(junction, name)
    g.connect(junction, f"TF_{name}{qc.suffix(right)}", port=2)
    g.connect(f"TF_{name}{qc.suffix(right)}", f"J1_susp{qc.suffix(right)}", port=1)
    return name


def half_car_roll_4dof(asymmetric: bool = False, anti_roll_bar: bool = True,
                       active: bool = False, semi_active: bool = False,
                       tyre_dampers: bool = True, **defaults: float) -> VehicleModel:
    """Bounce and roll of the body ``ms``, ``Ix`` on a left and a right wheel (track ``t``).

    Parameters: ``ms, Ix, t`` and, per side, ``mu, ks, cs, kt``, and ``karb`` (anti-roll
    bar, N m/rad). With ``asymmetric=True`` each per-side parameter comes twice, ``ks_l`` and
    ``ks_r`` and so on, so left and right can differ. States ``p_z``, ``p_phi``,
    ``q_tl, p_ul, q_sl``, ``q_tr, p_ur, q_sr`` (and ``q_arb``); inputs ``v_rl``, ``v_rr``.

    Default parameters: the front half of the full-car example of Jazar (2008, ch. 13; see
    :func:`~bondgraph_teach.vehicles.full_car.full_car_7dof`): ms = 840/2 kg,
    Ix = 820/2 kg m^2, t = b1 + b2 = 1.45 m (the centre of mass put midway), mu = 53 kg,
    ks = 10000 N/m, kt = 200000 N/m per wheel. Not from the table: cs = 1000 N s/m (typical)
    and karb = 0 (the example has no bar; passenger cars have some 10-40 kN m/rad per axle).

    Tyre damping ``ct`` (per side, N s/m; ``ct_l``, ``ct_r`` when asymmetric) defaults to
    0, which gives exactly the model without tyre dampers (``tyre_dampers=False``).
    ``active=True`` puts a force actuator (inputs ``F_a_l``, ``F_a_r``) and
    ``semi_active=True`` a modulated damper (``c_sa_l``, ``c_sa_r``) across each suspension.

    Outputs: ``a_body``, ``v_body``, ``a_roll``, ``v_roll`` and per side (``_l``, ``_r``)
    ``susp``, ``tyre``, ``Ft``, ``v_wheel``, ``a_wheel``, ``v_body``, ``a_body``.

    >>> sorted(half_car_roll_4dof(asymmetric=True).defaults)[:4]
    ['Ix', 'cs_l', 'cs_r', 'ct_l']
    """
    actuator = qc.actuation(active, semi_active)
    g = BondGraph("roll-plane half car, 4 DOF", id="half_car_roll_4dof")
    body = qc.add_body(g, "ms", x=0.0, y=5.0)
    roll = add_rotation(g, "roll", "Ix", "p_phi", (0.0, 6.5))
    per_side = {"mu": 53.0, "ks": 10000.0, "cs": 1000.0, "kt": 200000.0}
    if tyre_dampers:
        per_side["ct"] = 0.0
    values = {"ms": 420.0, "Ix": 410.0, "t": 1.45}
    outputs = {"a_body": "dp_z/ms", "v_body": "p_z/ms", "a_roll": "dp_phi/Ix",
               "v_roll": "p_phi/Ix"}
    corners = {}
    # seen from behind: left wheel on the left; both suspensions face the anti-roll bar
    for side, adds, x in (("l", True, -4.0), ("r", False, 4.0)):
        name = {k: f"{k}_{side}" if asymmetric else k for k in per_side}
        values.update({name[k]: v for k, v in per_side.items()})
        ct = name.get("ct")
        top = qc.add_corner(g, side, ks=name["ks"], cs=name["cs"], kt=name["kt"],
                         mu=name["mu"], ct=ct, x=x, mirror=side == "r", actuator=actuator)
        g.connect(top, body)
        add_lever(g, f"TF_roll{qc.suffix(side)}", roll, top, "t/2", adds, (x * 0.6, 5.8))
        sign = "+" if adds else "-"
        outputs.update(qc.corner_outputs(side, kt=name["kt"], ks=name["ks"], mu=name["mu"],
                                      ct=ct, body_velocity=f"p_z/ms {sign} t/2*p_phi/Ix",
                                      actuator=actuator))
        outputs[f"a_body{qc.suffix(side)}"] = f"dp_z/ms {sign} t/2*dp_phi/Ix"
        corners[side] = qc.corner_info(side, side="left" if side == "l" else "right",
                                    y=(0.5 if adds else -0.5, "t"), actuator=actuator)
    if anti_roll_bar:
        add_anti_roll_bar(g, "arb", "l", "r", "karb", "t", (0.0, 1.9), (2.5, 0.0),
                          (0.0, -1.0))
        values["karb"] = 0.0
        outputs["arb_twist"] = "q_arb"
    side_names = [k for k in values if k[:2] in ("mu", "ks", "kt")]
    inputs = qc.declare_actuated(g, ["v_rl", "v_rr"], ["l", "r"], actuator, values)
    return qc._model(
        "half_car_roll_4dof", g, values, defaults, outputs,
        positive=("ms", "Ix", "t", *side_names),
        nonnegative=tuple(k for k in values if k.startswith(("cs", "ct", "karb"))),
        citation=JAZAR_FULL_CAR + " Half-car values: half the body's mass and roll inertia, "
        "front wheel values, t = b1 + b2; cs = 1000 N s/m and karb = 0 are typical values, "
        "not from the table.",
        inputs=inputs,
        info={"kind": "ride", "dof": 4, "body": "body", "body_mass": "ms",
              "corners": corners, "front": ["l", "r"], "rear": [], "qc.actuation": actuator,
              "angular": {"roll": ("a_roll", "v_roll")},
              "wheels": {"l": "wheel_l", "r": "wheel_r"},
              "asymmetric": asymmetric, "anti_roll_bar": anti_roll_bar},
    )
