"""Full-car ride model: body bounce, pitch and roll on four wheels, seven degrees of freedom,
with optional front and rear anti-roll bars.

Signs as in the smaller models: z up, pitch ``theta`` nose down, roll ``phi`` left side up.
The body point above corner (x ahead of, y left of the centre of mass) moves with
z' - x theta' + y phi': front left -a, +tf/2; front right -a, -tf/2; rear left +b, +tr/2;
rear right +b, -tr/2. Each corner is a quarter-car corner whose suspension 0-junction is
joined to the bounce 1-junction directly and to the pitch and roll 1-junctions through TFs
(moduli ``a``/``b`` and ``tf/2``/``tr/2``). The anti-roll bars (see
:func:`~bondgraph_teach.vehicles.half_car.add_anti_roll_bar`) add one dependent state each
(an eigenvalue 0 that the road does not excite).

>>> model = full_car_7dof()
>>> len(model.equations().states)     # 7 momenta, 8 deflections, 2 anti-roll bar twists
17
"""

from __future__ import annotations

from ..core.graph import BondGraph
from . import quarter_car as qc  # the corner pieces every ride model is made of
from .half_car import add_anti_roll_bar
from .model import VehicleModel
from .pitch_plane import JAZAR_FULL_CAR, add_lever, add_rotation

#: corner -> (axle, side)
CORNERS = {"fl": ("f", "l"), "fr": ("f", "r"), "rl": ("r", "l"), "rr": ("r", "r")}

#: The drawing is a plan view seen from above: front axle on the right of the page, rear on
#: the left, left wheels at the top, right wheels at the bottom. Each corner's column hangs
#: outwards from its suspension 0-junction (at x = +-HALF_WHEELBASE, y = +-HALF_TRACK) to its
#: road at the page's top or bottom edge, springs and tyre on the outer side of the column,
#: the wheel's mass on the inner side; the anti-roll bars run between the two suspensions of
#: their axle on the outer side; bounce, pitch and roll are in the middle, pitch towards the
#: left wheels and roll towards the right ones. Every corner meets all three (K(3,4)); with
#: the roads on the page's edge and no bond across a wheel's column, at least 2 crossings
#: between the bonds of each pair of the three are unavoidable: this drawing has those 6.
HALF_WHEELBASE, HALF_TRACK = 4.5, 3.0
LEVER_LEVEL, LEVER_ACROSS = 1.3, 1.0
"""How far a corner's lever TFs stand from its suspension 0-junction: one level with it
(towards the middle), the other in its column (towards the other side)."""
BODY_ROTATIONS = 2.0
"""How far pitch (up) and roll (down) stand from bounce."""


def full_car_7dof(anti_roll_bars: bool = True, active: bool = False, semi_active: bool = False,
                  tyre_dampers: bool = True, **defaults: float) -> VehicleModel:
    """Bounce, pitch and roll of the body (``ms``, ``Iy``, ``Ix``) on four wheel corners.

    Parameters: ``ms, Ix, Iy, a, b, tf, tr``; per corner of the front and rear axle
    ``muf, mur, ksf, ksr, csf, csr, ktf, ktr``; anti-roll bars ``karbf, karbr`` (N m/rad;
    ``anti_roll_bars=False`` leaves them out). States ``p_z, p_theta, p_phi`` and per corner
    ``q_t<c>, p_u<c>, q_s<c>`` with c in fl, fr, rl, rr (and ``q_arbf``, ``q_arbr``); inputs
    ``v_rfl, v_rfr, v_rrl, v_rrr``.

    Default parameters, Jazar (2008), Vehicle Dynamics: Theory and Application, ch. 13,
    full-car vibrating model example: ms = 840 kg, Ix = 820 kg m^2, Iy = 1100 kg m^2,
    a = 1.4 m, b = 1.47 m, muf = 53 kg, mur = 76 kg, ksf = 10000 N/m, ksr = 13000 N/m,
    ktf = ktr = 200000 N/m. The example puts the centre of mass 0.7 m from the left and
    0.75 m from the right wheels; this model keeps it on the centre line, with
    tf = tr = 0.7 + 0.75 = 1.45 m. Not from the table (typical values): csf = csr =
    1000 N s/m, karbf = karbr = 0. The values were checked against an independent public
    reimplementation of the example; the chapter (13, Vehicle Vibrations) is as recalled,
    and the example's number and page were not checked against the book.

    Tyre damping ``ctf``, ``ctr`` (N s/m per wheel) defaults to 0, which gives exactly the
    model without tyre dampers (``tyre_dampers=False``). ``active=True`` puts a force
    actuator at each corner (inputs ``F_a_fl`` ... ``F_a_rr``), ``semi_active=True`` a
    modulated damper (``c_sa_fl`` ...).

    Outputs: ``a_body``, ``v_body``, ``a_pitch``, ``v_pitch``, ``a_roll``, ``v_roll`` and
    per corner (qc.suffix ``_fl`` ...) ``susp``, ``tyre``, ``Ft``, ``v_wheel``, ``a_wheel``,
    ``v_body``, ``a_body`` (body point above the corner).

    >>> [round(float(f), 2) for f in full_car_7dof().linear().natural_frequencies()][:3]
    [0.84, 1.13, 1.48]
    """
    actuator = qc.actuation(active, semi_active)
    g = BondGraph("full car, 7 DOF", id="full_car_7dof")
    body = qc.add_body(g, "ms", x=0.0, y=0.0, inertia_at=(-1.5, 0.0))
    pitch = add_rotation(g, "pitch", "Iy", "p_theta", (0.0, BODY_ROTATIONS))
    roll = add_rotation(g, "roll", "Ix", "p_phi", (0.0, -BODY_ROTATIONS), inertia_above=-1.0)
    outputs = {"a_body": "dp_z/ms", "v_body": "p_z/ms", "a_pitch": "dp_theta/Iy",
               "v_pitch": "p_theta/Iy", "a_roll": "dp_phi/Ix", "v_roll": "p_phi/Ix"}
    corners = {}
    for c, (axle, side) in CORNERS.items():
        arm, track = ("a", "tf") if axle == "f" else ("b", "tr")
        names = {k: f"{k}{axle}" for k in ("mu", "ks", "cs", "kt", "ct")}
        ct = names["ct"] if tyre_dampers else None
        ahead, left = (1.0 if axle == "f" else -1.0), (1.0 if side == "l" else -1.0)
        x, y = ahead * HALF_WHEELBASE, left * HALF_TRACK
        top = qc.add_corner(g, c, ks=names["ks"], cs=names["cs"], kt=names["kt"],
                         mu=names["mu"], ct=ct, x=x, mirror=axle == "r", y=y + 3.0 * left,
                         flip=side == "l", actuator=actuator)
        g.connect(top, body)
        level, across = (x - ahead * LEVER_LEVEL, y), (x, y - left * LEVER_ACROSS)
        pitch_at, roll_at = (level, across) if side == "l" else (across, level)
        pitch_adds, roll_adds = axle == "r", side == "l"
        add_lever(g, f"TF_pitch{qc.suffix(c)}", pitch, top, arm, pitch_adds, pitch_at)
        add_lever(g, f"TF_roll{qc.suffix(c)}", roll, top, f"{track}/2", roll_adds, roll_at)
        sp, sr = ("+" if pitch_adds else "-"), ("+" if roll_adds else "-")
        velocity = f"p_z/ms {sp} {arm}*p_theta/Iy {sr} {track}/2*p_phi/Ix"
        outputs.update(qc.corner_outputs(c, kt=names["kt"], ks=names["ks"], mu=names["mu"],
                                      ct=ct, body_velocity=velocity, actuator=actuator))
        outputs[f"a_body{qc.suffix(c)}"] = velocity.replace("p_", "dp_")
        corners[c] = qc.corner_info(
            c, axle="front" if axle == "f" else "rear", side="left" if side == "l" else "right",
            x=(1.0 if axle == "f" else -1.0, arm), y=(0.5 if side == "l" else -0.5, track),
            actuator=actuator)
    values = {"ms": 840.0, "Ix": 820.0, "Iy": 1100.0, "a": 1.4, "b": 1.47, "tf": 1.45,
              "tr": 1.45, "muf": 53.0, "mur": 76.0, "ksf": 10000.0, "ksr": 13000.0,
              "csf": 1000.0, "csr": 1000.0, "ktf": 200000.0, "ktr": 200000.0}
    if tyre_dampers:
        values.update(ctf=0.0, ctr=0.0)
    if anti_roll_bars:
        for axle, track in (("f", "tf"), ("r", "tr")):
            ahead = 1.0 if axle == "f" else -1.0
            x = ahead * (HALF_WHEELBASE + 1.0)  # under the suspensions' 1-junctions
            add_anti_roll_bar(g, f"arb{axle}", f"{axle}l", f"{axle}r", f"karb{axle}", track,
                              (x, 0.0), reach=(0.0, -1.3), spring=(-ahead * 1.4, 0.0))
            values[f"karb{axle}"] = 0.0
            outputs[f"arb_twist_{axle}"] = f"q_arb{axle}"
    inputs = qc.declare_actuated(g, ["v_rfl", "v_rfr", "v_rrl", "v_rrr"], list(CORNERS),
                              actuator, values)
    return qc._model(
        "full_car_7dof", g, values, defaults, outputs,
        positive=("ms", "Ix", "Iy", "a", "b", "tf", "tr", "muf", "mur", "ksf", "ksr", "ktf",
                  "ktr"),
        nonnegative=("csf", "csr", "ctf", "ctr", "karbf", "karbr"),
        citation=JAZAR_FULL_CAR + " Centre of mass on the centre line (tf = tr = 1.45 m); "
        "csf = csr = 1000 N s/m and karbf = karbr = 0 are typical values, not from the table.",
        inputs=inputs,
        info={"kind": "ride", "dof": 7, "body": "body", "body_mass": "ms",
              "corners": corners, "front": ["fl", "fr"], "rear": ["rl", "rr"],
              "qc.actuation": actuator,
              "wheelbase": ("a", "b"),
              "angular": {"pitch": ("a_pitch", "v_pitch"), "roll": ("a_roll", "v_roll")},
              "wheels": {c: f"wheel{qc.suffix(c)}" for c in CORNERS},
              "anti_roll_bar": anti_roll_bars},
    )
