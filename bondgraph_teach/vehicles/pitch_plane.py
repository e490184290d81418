"""Pitch-plane ("bicycle") ride model: body bounce and pitch on a front and a rear axle,
four degrees of freedom, and the lever (TF) that joins a body rotation to a corner.

Pitch ``theta`` is positive **nose down**, so the body point above the front axle moves
with z' - a theta' and the one above the rear axle with z' + b theta'. In the bond graph
the body has a 1-junction for bounce (``I: ms``) and one for pitch (``I: Iy``); each axle is
a quarter-car corner whose suspension 0-junction sums the bounce velocity and the pitch rate
scaled by a TF of modulus ``a`` or ``b`` (the lever arm). The TF's port 1 is always on the
rotation side (corner velocity = arm * angular rate); the bond directions give the sign.

>>> model = pitch_plane_4dof()
>>> [round(float(f), 2) for f in model.linear().natural_frequencies()]
[1.13, 1.48, 8.31, 9.88]
"""

from __future__ import annotations

from ..core.graph import BondGraph
from . import quarter_car as qc  # the corner pieces every ride model is made of
from .model import VehicleModel

JAZAR_FULL_CAR = (
    "R. N. Jazar, Vehicle Dynamics: Theory and Application, Springer, 2008, ch. 13 "
    "(vehicle vibrations), full-car vibrating model example: m = 840 kg, Ix = 820 kg m^2, "
    "Iy = 1100 kg m^2, a1 = 1.4 m, a2 = 1.47 m, b1 = 0.7 m, b2 = 0.75 m, mf = 53 kg, "
    "mr = 76 kg, kf = 10000 N/m, kr = 13000 N/m, ktf = ktr = 200000 N/m (per wheel). "
    "The values were checked against an independent public reimplementation of that "
    "example (GitHub); the book's chapter, example number and page were not checked."
)


def add_lever(g: BondGraph, id: str, rotation: str, corner: str, arm: str,
              adds: bool, pos: tuple[float, float]) -> str:
    """Join a rotation 1-junction to a corner 0-junction through a TF of modulus ``arm``.

    With ``adds=True`` the corner's body point moves with +arm * rate, with ``adds=False``
    with -arm * rate. Port 1 of the TF is on the rotation side in both cases.

    >>> g = BondGraph()
    >>> _ = g.add("1", id="J1_pitch"), g.add("0", id="J0_susp_r")
    >>> add_lever(g, "TF_pitch_r", "J1_pitch", "J0_susp_r", "b", True, (0, 0))
    'TF_pitch_r'
    """
    g.add("TF", arm, id=id, label=f"TF: {arm}", pos=pos)
    if adds:  # power from the corner to the body: bonds corner -> TF -> rotation
        g.connect(corner, id, port=2)
        g.connect(id, rotation, port=1)
    else:  # power from the body to the corner: rotation -> TF -> corner, standard ports
        g.connect(rotation, id, port=1)
        g.connect(id, corner, port=2)
    return id


def add_rotation(g: BondGraph, name: str, inertia: str, state: str,
                 pos: tuple[float, float], inertia_above: float = 1.0) -> str:
    """A body rotation: a 1-junction (common flow: angular rate) with its ``I``, drawn
    ``inertia_above`` above the junction (below when negative)."""
    g.add("1", id=f"J1_{name}", pos=pos)
    g.add("I", inertia, id=name, state=state, pos=(pos[0], pos[1] + inertia_above))
    g.connect(f"J1_{name}", name)
    return f"J1_{name}"


def pitch_plane_4dof(active: bool = False, semi_active: bool = False, tyre_dampers: bool = True,
                     **defaults: float) -> VehicleModel:
    """Bounce and pitch of the body ``ms``, ``Iy`` on front and rear axles (each a quarter
    car with the axle's two wheels, springs, dampers and tyres lumped).

    Parameters, per axle: ``ms, Iy, a, b, muf, mur, ksf, ksr, csf, csr, ktf, ktr``. States
    ``p_z``, ``p_theta`` and ``q_tf, p_uf, q_sf`` (front), ``q_tr, p_ur, q_sr`` (rear);
    inputs ``v_rf``, ``v_rr`` (road velocity under the front and rear axle).

    Default parameters: the axle sums (two wheels) of the full-car example of Jazar (2008,
    ch. 13; see :func:`~bondgraph_teach.vehicles.full_car.full_car_7dof`): ms = 840 kg,
    Iy = 1100 kg m^2, a = 1.4 m, b = 1.47 m, muf = 2*53 kg, mur = 2*76 kg,
    ksf = 2*10000 N/m, ksr = 2*13000 N/m, ktf = ktr = 2*200000 N/m. Damping is not in the
    example's table: csf = csr = 2*1000 N s/m are typical values (body bounce damping ratio
    about 0.25).

    Tyre damping ``ctf``, ``ctr`` (N s/m per axle) defaults to 0, which gives exactly the
    model without tyre dampers (``tyre_dampers=False``). ``active=True`` puts a force
    actuator (inputs ``F_a_f``, ``F_a_r``) and ``semi_active=True`` a modulated damper
    (``c_sa_f``, ``c_sa_r``) across each axle's suspension (see
    :func:`~bondgraph_teach.vehicles.quarter_car.add_corner`).

    Outputs: ``a_body``, ``v_body`` (centre of mass), ``a_pitch``, ``v_pitch`` (rad/s^2,
    rad/s), and per axle (qc.suffix ``_f``, ``_r``) ``susp``, ``tyre``, ``Ft``, ``v_wheel``,
    ``a_wheel``, ``v_body`` and ``a_body`` of the body point above the axle.

    >>> m = pitch_plane_4dof()
    >>> [s.name for s in m.equations().inputs]
    ['v_rf', 'v_rr']
    """
    actuator = qc.actuation(active, semi_active)
    g = BondGraph("pitch-plane car, 4 DOF", id="pitch_plane_4dof")
    body = qc.add_body(g, "ms", x=0.0, y=4.5)
    pitch = add_rotation(g, "pitch", "Iy", "p_theta", (0.0, 6.0))
    corners = {"f": ("a", False, 3.5, "muf", "ksf", "csf", "ktf", "ctf"),
               "r": ("b", True, -3.5, "mur", "ksr", "csr", "ktr", "ctr")}
    outputs = {"a_body": "dp_z/ms", "v_body": "p_z/ms", "a_pitch": "dp_theta/Iy",
               "v_pitch": "p_theta/Iy"}
    info_corners = {}
    for c, (arm, adds, x, mu, ks, cs, kt, ct) in corners.items():  # wheels out, springs in
        ct = ct if tyre_dampers else None
        top = qc.add_corner(g, c, ks=ks, cs=cs, kt=kt, mu=mu, ct=ct, x=x, mirror=x > 0,
                         actuator=actuator)
        g.connect(top, body)
        add_lever(g, f"TF_pitch{qc.suffix(c)}", pitch, top, arm, adds, (x * 0.6, 5.3))
        sign = "+" if adds else "-"
        outputs.update(qc.corner_outputs(c, kt=kt, ks=ks, mu=mu, ct=ct, actuator=actuator,
                                      body_velocity=f"p_z/ms {sign} {arm}*p_theta/Iy"))
        outputs[f"a_body{qc.suffix(c)}"] = f"dp_z/ms {sign} {arm}*dp_theta/Iy"
        info_corners[c] = qc.corner_info(c, axle="front" if c == "f" else "rear",
                                      x=(1.0, arm) if c == "f" else (-1.0, arm),
                                      actuator=actuator)
    values = {"ms": 840.0, "Iy": 1100.0, "a": 1.4, "b": 1.47, "muf": 106.0, "mur": 152.0,
              "ksf": 20000.0, "ksr": 26000.0, "csf": 2000.0, "csr": 2000.0,
              "ktf": 400000.0, "ktr": 400000.0}
    if tyre_dampers:
        values.update(ctf=0.0, ctr=0.0)
    inputs = qc.declare_actuated(g, ["v_rf", "v_rr"], list(corners), actuator, values)
    return qc._model(
        "pitch_plane_4dof", g, values, defaults, outputs,
        positive=("ms", "Iy", "a", "b", "muf", "mur", "ksf", "ksr", "ktf", "ktr"),
        nonnegative=("csf", "csr", "ctf", "ctr"),
        citation=JAZAR_FULL_CAR + " Pitch-plane values: axle sums of that example; "
        "damping csf = csr = 2000 N s/m per axle is a typical value, not from the table.",
        inputs=inputs,
        info={"kind": "ride", "dof": 4, "body": "body", "body_mass": "ms",
              "corners": info_corners, "front": ["f"], "rear": ["r"], "qc.actuation": actuator,
              "wheelbase": ("a", "b"), "angular": {"pitch": ("a_pitch", "v_pitch")},
              "wheels": {"f": "wheel_f", "r": "wheel_r"}},
    )
