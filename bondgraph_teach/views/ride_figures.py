"""The slider figures of the ride chapters: one function per chapter returning its
:class:`~.explorer_spec.ExplorerSpec` (``EXPLORERS`` maps the chapter to it). Every number drawn
comes from the model's derived equations through :mod:`bondgraph_teach.vehicles.analysis`.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..inputs import roads
from ..vehicles import analysis
from .explorer_spec import (
    BLUE,
    BUMP_FS,
    FREQS,
    GREEN,
    GREY,
    ORANGE,
    RED,
    ExplorerSpec,
    figure_row,
    modes_text,
    readout,
    ride_model,
    spec_of,
)
from .params import Param

SPEED = ("speed", 5.0, 35.0, 15.0, 1.0, "speed V", "m/s")
"""The speed slider of the bump figures (name, min, max, default, step, label, unit)."""
# ----------------------------------------------------------------------- quarter car 1 DOF


def quarter_car_1dof_explorer(speed: float = 10.0, height: float = 0.05,
                              length: float = 1.0) -> ExplorerSpec:
    """Mass, stiffness and damping of the 1-DOF quarter car: transmissibility and the bump
    response (bump ``height`` x ``length`` at ``speed``)."""
    sliders = [("m", 200.0, 500.0, 300.0, 10.0, "body mass m", "kg", 3),
               ("k", 8000.0, 40000.0, 16000.0, 1000.0, "spring k", "N/m", 4),
               ("c", 200.0, 4000.0, 1000.0, 100.0, "damper c", "N s/m", 3)]
    model = ride_model("quarter_car_1dof")

    def setup():
        fig, (ax1, ax2) = figure_row(2)
        (tr,) = ax1.loglog(FREQS, np.ones_like(FREQS), color=BLUE, lw=2, label="this design")
        base = analysis.transmissibility(model, FREQS)
        ax1.loglog(FREQS, base, color=GREY, lw=1, ls="--", label="default")
        fn = ax1.axvline(1.0, color=RED, lw=1, ls=":")
        ax1.axhline(1.0, color="k", lw=0.6)
        ax1.set(xlabel="road frequency [Hz]", ylabel="$|z_b / z_r|$", ylim=(0.02, 6),
                xlim=(FREQS[0], FREQS[-1]), title="transmissibility")
        ax1.legend(loc="lower left", fontsize=8)
        r = analysis.bump_response(model, height, length, speed, duration=3.0, fs=BUMP_FS)
        ax2.plot(r.t, 100 * r["z_road"], color=GREY, lw=1, label="road $z_r$")
        ax2.plot(r.t, 100 * r["z_body"], color=GREY, lw=1, ls="--", label="body, default")
        (zb,) = ax2.plot(r.t, 100 * r["z_body"], color=BLUE, lw=2, label="body $z_b$")
        ax2.set(xlabel="time [s]", ylabel="height [cm]", ylim=(-4, 10),
                title=f"bump {100 * height:.0f} cm x {length:g} m at {speed:g} m/s")
        ax2.legend(loc="upper right", fontsize=8)
        return fig, {"tr": tr, "fn": fn, "zb": zb, "readout": readout(fig)}

    def update(h, m, k, c):
        values = {"m": m, "k": k, "c": c}
        h["tr"].set_ydata(analysis.transmissibility(model, FREQS, **values))
        r = analysis.bump_response(model, height, length, speed, duration=3.0, fs=BUMP_FS,
                                   **values)
        h["zb"].set_ydata(100 * r["z_body"])
        mode = model.linear(**values).modes()[0]
        h["fn"].set_xdata([mode.frequency_hz] * 2)
        h["readout"].set_text(f"f_n = {mode.frequency_hz:.2f} Hz, zeta = "
                              f"{mode.damping_ratio:.2f}, peak body {100 * r['z_body'].max():.1f}"
                              f" cm over a {100 * height:.0f} cm bump")

    return spec_of("quarter_car_1dof", setup, update,
                   "Quarter car, 1 DOF: mass, spring and damper", sliders)


# ----------------------------------------------------------------------- quarter car 2 DOF


def quarter_car_2dof_explorer(speed: float = 10.0, height: float = 0.05,
                              length: float = 2.0) -> ExplorerSpec:
    """Suspension stiffness and damping and the wheel mass of the 2-DOF quarter car: body
    and wheel transmissibility, and the three design quantities in a bump (body
    acceleration = comfort, suspension travel = rattle space, tyre force = road holding)."""
    sliders = [("ks", 8000.0, 40000.0, 16000.0, 1000.0, "spring k_s", "N/m", 3),
               ("cs", 200.0, 4000.0, 1000.0, 100.0, "damper c_s", "N s/m", 4),
               ("mu", 20.0, 100.0, 60.0, 5.0, "wheel mass m_u", "kg", 3)]
    model = ride_model("quarter_car_2dof")
    static_load = 9.81 * (model.defaults["ms"] + model.defaults["mu"])

    def bump(values):
        return analysis.bump_response(model, height, length, speed, duration=2.5,
                                      fs=BUMP_FS * 2, **values)

    def setup():
        fig, (ax1, ax2, ax3) = figure_row(3, width=9.6)
        base_b = analysis.transmissibility(model, FREQS)
        base_w = analysis.transmissibility(model, FREQS, output="v_wheel")
        ax1.loglog(FREQS, base_b, color=GREY, lw=1, ls="--")
        ax1.loglog(FREQS, base_w, color=GREY, lw=1, ls=":")
        (tb,) = ax1.loglog(FREQS, base_b, color=BLUE, lw=2, label="body $z_b$")
        (tw,) = ax1.loglog(FREQS, base_w, color=ORANGE, lw=2, label="wheel $z_u$")
        ax1.axhline(1.0, color="k", lw=0.6)
        ax1.set(xlabel="road frequency [Hz]", ylabel="$|z / z_r|$", ylim=(0.005, 8),
                xlim=(FREQS[0], FREQS[-1]), title="transmissibility")
        ax1.legend(loc="lower left", fontsize=8)
        r = bump({})
        ax2.plot(r.t, r["a_body"], color=GREY, lw=1, ls="--")
        (ab,) = ax2.plot(r.t, r["a_body"], color=BLUE, lw=1.6)
        ax2.set(xlabel="time [s]", ylabel="body acceleration [m/s$^2$]", ylim=(-8, 8),
                title="comfort", xlim=(0, 1.5))
        ax3.plot(r.t, 100 * r["susp"], color=GREY, lw=1, ls="--")
        (su,) = ax3.plot(r.t, 100 * r["susp"], color=GREEN, lw=1.6, label="suspension travel")
        ax4 = ax3.twinx()
        (ft,) = ax4.plot(r.t, 100 * r["Ft"] / static_load, color=RED, lw=1.2,
                         label="dynamic tyre force")
        ax4.axhline(-100, color=RED, lw=0.6, ls=":")
        ax4.text(1.45, -104, "wheel lifts off below this line", fontsize=7, color=RED,
                 ha="right", va="top")
        ax3.set(xlabel="time [s]", ylabel="suspension travel [cm]",
                ylim=(-9, 9), title="rattle space and road holding", xlim=(0, 1.5))
        ax4.set(ylabel="tyre force [% of static load]", ylim=(-150, 150))
        ax3.legend(handles=[su, ft], loc="upper right", fontsize=7)
        return fig, {"tb": tb, "tw": tw, "ab": ab, "su": su, "ft": ft,
                     "readout": readout(fig)}

    def update(h, ks, cs, mu):
        values = {"ks": ks, "cs": cs, "mu": mu}
        h["tb"].set_ydata(analysis.transmissibility(model, FREQS, **values))
        h["tw"].set_ydata(analysis.transmissibility(model, FREQS, output="v_wheel", **values))
        r = bump(values)
        h["ab"].set_ydata(r["a_body"])
        h["su"].set_ydata(100 * r["susp"])
        load = 9.81 * (model.defaults["ms"] + mu)
        h["ft"].set_ydata(100 * r["Ft"] / load)
        lift = bool(np.min(r["Ft"]) < -load)
        h["readout"].set_text(f"bump {100 * height:.0f} cm x {length:g} m at {speed:g} m/s;  "
                              + modes_text(model, values)
                              + ("   WHEEL LEAVES THE ROAD" if lift else ""))

    return spec_of("quarter_car_2dof", setup, update,
                   "Quarter car, 2 DOF: comfort, rattle space, road holding", sliders)


# ------------------------------------------------------------------------- pitch plane


def pitch_plane_explorer(height: float = 0.05, length: float = 1.0) -> ExplorerSpec:
    """Speed and the front and rear spring rates of the pitch-plane car over a bump: the
    body above each axle and the pitch angle, with the wheelbase delay."""
    sliders = [(*SPEED, 4)] + [
        (f"ks{axle}", 10000.0, 50000.0, default, 1000.0, f"{where} springs k_s{axle}", "N/m", 3)
        for axle, where, default in (("f", "front", 20000.0), ("r", "rear", 26000.0))]
    model = ride_model("pitch_plane_4dof")
    a, b = model.defaults["a"], model.defaults["b"]

    def bump(values, speed):
        return analysis.bump_response(model, height, length, speed, duration=3.0,
                                      fs=BUMP_FS, **values)

    def setup():
        fig, (ax1, ax2) = figure_row(2)
        r = bump({}, 15.0)
        (zf,) = ax1.plot(r.t, 100 * r["z_body_f"], color=BLUE, lw=1.8, label="body over front")
        (zr,) = ax1.plot(r.t, 100 * r["z_body_r"], color=ORANGE, lw=1.8, label="body over rear")
        (rf,) = ax1.plot(r.t, 100 * r["z_road_f"], color=GREY, lw=1, label="road, front")
        (rr,) = ax1.plot(r.t, 100 * r["z_road_r"], color=GREY, lw=1, ls="--",
                         label="road, rear")
        ax1.set(xlabel="time [s]", ylabel="height [cm]", ylim=(-2, 6), xlim=(0, 3),
                title="bounce at each axle")
        ax1.legend(loc="upper right", fontsize=7)
        (th,) = ax2.plot(r.t, np.degrees(r["theta"]), color=RED, lw=1.8)
        ax2.axhline(0, color="k", lw=0.6)
        ax2.set(xlabel="time [s]", ylabel="pitch $\\theta$ [deg] (nose down +)",
                ylim=(-1.2, 1.2), xlim=(0, 3), title="pitch")
        return fig, {"zf": zf, "zr": zr, "rf": rf, "rr": rr, "th": th,
                     "readout": readout(fig)}

    def update(h, speed, ksf, ksr):
        values = {"ksf": ksf, "ksr": ksr}
        r = bump(values, speed)
        for key, name in (("zf", "z_body_f"), ("zr", "z_body_r"), ("rf", "z_road_f"),
                          ("rr", "z_road_r")):
            h[key].set_ydata(100 * r[name])
        h["th"].set_ydata(np.degrees(r["theta"]))
        tau = roads.wheelbase_delay(a + b, speed)
        h["readout"].set_text(f"delay {1000 * tau:.0f} ms;  " + modes_text(model, values, 2))

    return spec_of("pitch_plane_4dof", setup, update,
                   "Pitch-plane car over a bump: speed and spring balance", sliders)


# ---------------------------------------------------------------------------- half car


def half_car_explorer(speed: float = 10.0, height: float = 0.05,
                      length: float = 1.0) -> ExplorerSpec:
    """Anti-roll bar, damping and spring rate of the roll-plane half car: a bump under the
    left wheel only, and the roll transmissibility (body roll per road roll)."""
    sliders = [("karb", 0.0, 40000.0, 0.0, 1000.0, "anti-roll bar k_arb", "N m/rad", 4),
               ("cs", 200.0, 3000.0, 1000.0, 100.0, "dampers c_s", "N s/m", 3),
               ("ks", 6000.0, 30000.0, 10000.0, 1000.0, "springs k_s", "N/m", 3)]
    model = ride_model("half_car_roll_4dof")
    track = model.defaults["t"]

    def roll_tr(values):
        H = analysis.road_frequency_response(model, FREQS, "v_roll", "roll", **values)
        return np.abs(H) * track / 2.0  # road roll rate is (v_l - v_r)/t = 2/t per unit

    def bump(values):
        return analysis.bump_response(model, height, length, speed, duration=3.0,
                                      fs=BUMP_FS, sides="left", **values)

    def setup():
        fig, (ax1, ax2) = figure_row(2)
        base = roll_tr({})
        ax1.loglog(FREQS, base, color=GREY, lw=1, ls="--", label="default (no bar)")
        (tr,) = ax1.loglog(FREQS, base, color=RED, lw=2, label="this design")
        ax1.axhline(1.0, color="k", lw=0.6)
        ax1.set(xlabel="road roll frequency [Hz]", ylabel="$|\\varphi / \\varphi_r|$",
                ylim=(0.005, 12), xlim=(FREQS[0], FREQS[-1]), title="roll transmissibility")
        ax1.legend(loc="lower left", fontsize=8)
        r = bump({})
        ax2.plot(r.t, np.degrees(r["phi"]), color=GREY, lw=1, ls="--")
        (ph,) = ax2.plot(r.t, np.degrees(r["phi"]), color=RED, lw=1.8, label="roll $\\varphi$")
        ax3 = ax2.twinx()
        (zb,) = ax3.plot(r.t, 100 * r["z_body"], color=BLUE, lw=1.2, label="bounce $z$")
        ax2.set(xlabel="time [s]", ylabel="roll [deg] (left up +)", ylim=(-1.5, 1.5),
                title="bump under the left wheel", xlim=(0, 3))
        ax3.set(ylabel="bounce [cm]", ylim=(-2.5, 2.5))
        ax2.legend(handles=[ph, zb], loc="upper right", fontsize=8)
        return fig, {"tr": tr, "ph": ph, "zb": zb, "readout": readout(fig)}

    def update(h, karb, cs, ks):
        values = {"karb": karb, "cs": cs, "ks": ks}
        h["tr"].set_ydata(roll_tr(values))
        r = bump(values)
        h["ph"].set_ydata(np.degrees(r["phi"]))
        h["zb"].set_ydata(100 * r["z_body"])
        h["readout"].set_text(modes_text(model, values, 2))

    return spec_of("half_car_roll_4dof", setup, update,
                   "Roll-plane half car: anti-roll bar, dampers, springs", sliders)


# ---------------------------------------------------------------------------- full car


def full_car_explorer(height: float = 0.05, length: float = 1.0) -> ExplorerSpec:
    """Speed and the front and rear anti-roll bars of the full car crossing a bump with its
    left wheels only: bounce, pitch and roll."""
    sliders = [(*SPEED, 4)] + [
        (f"karb{axle}", 0.0, 40000.0, 0.0, 2000.0, f"{where} anti-roll bar", "N m/rad", 3)
        for axle, where in (("f", "front"), ("r", "rear"))]
    model = ride_model("full_car_7dof")

    def bump(values, speed):
        return analysis.bump_response(model, height, length, speed, duration=3.0,
                                      fs=BUMP_FS, sides="left", **values)

    def setup():
        fig, (ax1, ax2) = figure_row(2)
        r = bump({}, 15.0)
        (zb,) = ax1.plot(r.t, 100 * r["z_body"], color=BLUE, lw=1.8, label="centre of mass")
        (zs,) = ax1.plot(r.t, 100 * r["z_body_fl"], color=GREY, lw=1.2,
                         label="body above the front left wheel")
        ax1.set(xlabel="time [s]", ylabel="height [cm]", ylim=(-1.0, 2.0), xlim=(0, 3),
                title=f"bounce (bump {100 * height:.0f} cm x {length:g} m, left wheels)")
        ax1.legend(loc="upper right", fontsize=7)
        (th,) = ax2.plot(r.t, np.degrees(r["theta"]), color=ORANGE, lw=1.6,
                         label="pitch $\\theta$ (nose down +)")
        (ph,) = ax2.plot(r.t, np.degrees(r["phi"]), color=RED, lw=1.6,
                         label="roll $\\varphi$ (left up +)")
        ax2.axhline(0, color="k", lw=0.6)
        ax2.set(xlabel="time [s]", ylabel="angle [deg]", ylim=(-0.8, 0.8), xlim=(0, 3),
                title="pitch and roll")
        ax2.legend(loc="upper right", fontsize=7)
        return fig, {"zb": zb, "zs": zs, "th": th, "ph": ph, "readout": readout(fig)}

    def update(h, speed, karbf, karbr):
        values = {"karbf": karbf, "karbr": karbr}
        r = bump(values, speed)
        h["zb"].set_ydata(100 * r["z_body"])
        h["zs"].set_ydata(100 * r["z_body_fl"])
        h["th"].set_ydata(np.degrees(r["theta"]))
        h["ph"].set_ydata(np.degrees(r["phi"]))
        lm = model.linear(**values)
        moving = [m for m in lm.modes() if m.frequency_hz > 0][:3]
        h["readout"].set_text("body modes " + ", ".join(f"{m.frequency_hz:.2f}"
                                                        for m in moving) + " Hz;  peak roll "
                              f"{np.degrees(np.max(np.abs(r['phi']))):.2f} deg")

    return spec_of("full_car_7dof", setup, update,
                   "Full car, bump under the left wheels: speed and anti-roll bars", sliders,
                   budget_ms=100.0)


# -------------------------------------------------------------------------- random road


def random_road_explorer() -> ExplorerSpec:
    """Speed, road class and damping of the 2-DOF quarter car on an ISO 8608 road: the PSD
    of body acceleration and the RMS of the three design quantities."""
    road = Param("road_class", options=("A", "B", "C", "D", "E"), default="C",
                 label="ISO 8608 class")
    sliders = [("speed", 5.0, 40.0, 20.0, 1.0, "speed V", "m/s", 4), (road, 5),
               ("cs", 200.0, 4000.0, 1000.0, 100.0, "damper c_s", "N s/m", 2)]
    model = ride_model("quarter_car_2dof")
    f = np.linspace(0.05, 30.0, 400)
    outputs = ("a_body", "susp", "tyre")

    def psd(values, road_class, speed):
        W = roads.white_velocity_intensity(road_class, speed)
        H = analysis.road_frequency_response(model, f, "a_body", **values)
        return 2.0 * W * np.abs(H) ** 2  # one-sided PSD in (m/s^2)^2/Hz

    def rms(values, road_class, speed):
        ms = analysis.ride_rms(model, road_class, speed, outputs=list(outputs), **values)
        return ms.rms

    base = rms({}, "C", 20.0)

    def setup():
        fig, (ax1, ax2) = figure_row(2)
        p0 = psd({}, "C", 20.0)
        ax1.semilogy(f, p0, color=GREY, lw=1, ls="--", label="class C, 20 m/s, default")
        (line,) = ax1.plot(f, p0, color=BLUE, lw=2, label="this setting")
        ax1.set(xlabel="frequency [Hz]", ylabel="PSD of body acceleration [(m/s$^2$)$^2$/Hz]",
                xlim=(0, 20), ylim=(1e-4, 30), yscale="log", title="where the discomfort is")
        ax1.legend(loc="upper right", fontsize=8)
        labels = ["body accel.", "susp. travel", "tyre defl."]
        bars = ax2.bar(labels, [1, 1, 1], color=[BLUE, GREEN, RED])
        ax2.axhline(1.0, color="k", lw=0.8, ls="--")
        ax2.set(ylabel="RMS / RMS(class C, 20 m/s, default)", ylim=(0, 4),
                title="RMS, relative")
        texts = [ax2.text(i, 0, "", ha="center", va="bottom", fontsize=8) for i in range(3)]
        return fig, {"line": line, "bars": bars, "texts": texts, "readout": readout(fig)}

    def update(h, speed, road_class, cs):
        values = {"cs": cs}
        h["line"].set_ydata(psd(values, road_class, speed))
        r = rms(values, road_class, speed)
        units = (("m/s²", 1.0), ("mm", 1000.0), ("mm", 1000.0))
        for i, name in enumerate(outputs):
            ratio = r[name] / base[name]
            h["bars"][i].set_height(min(ratio, 3.9))
            h["texts"][i].set_position((i, min(ratio, 3.9) + 0.03))
            h["texts"][i].set_text(f"{r[name] * units[i][1]:.3g} {units[i][0]}")
        h["readout"].set_text(f"ISO 8608 class {road_class} at {speed:g} m/s: RMS body "
                              f"acceleration {r['a_body']:.2f} m/s²")

    return spec_of("random_road", setup, update,
                   "Quarter car on a random road: speed, road class, damping", sliders)


EXPLORERS: dict[str, Callable[[], ExplorerSpec]] = {
    "quarter-car-1dof": quarter_car_1dof_explorer,
    "quarter-car-2dof": quarter_car_2dof_explorer,
    "pitch-plane": pitch_plane_explorer,
    "half-car": half_car_explorer,
    "full-car": full_car_explorer,
    "random-roads": random_road_explorer,
}
"""Chapter (notebook name) -> the function making its slider figure."""
