"""The slider figures of the ride chapters, importable so that the book, the tests and
``benchmarks/sliders.py`` call the very same code.

Each ``*_explorer()`` returns an :class:`ExplorerSpec`: ``setup()`` draws the figure once,
``update(handles, **values)`` recomputes the model for the slider values and moves the
artists (it never makes a new figure), ``params`` are the sliders. A chapter shows it with
:func:`show`, which is :func:`bondgraph_teach.views.widgets.explore` with the spec's settings:
live sliders in JupyterLab, precomputed frames in the built book.

Every number drawn comes from the model's derived equations (``model.linear(...)``) through
:mod:`.analysis`; the models are built and their equations derived once per process.

>>> spec = quarter_car_1dof_explorer()
>>> fig, handles = spec.setup()
>>> spec.update(handles, **spec.defaults())
>>> handles["readout"].get_text()[:12]
'f_n = 1.16 H'
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cache
from typing import Any

import numpy as np

from ..inputs import roads
from ..vehicles import analysis
from ..vehicles.model import VehicleModel
from .widgets import Param, as_params, explore

__all__ = ["EXPLORERS", "ExplorerSpec", "ride_model", "show"]

FREQS = np.logspace(-1, np.log10(30.0), 240)  # Hz, for transmissibility plots
BUMP_FS = 200.0  # Hz, samples of the bump responses behind the sliders
BLUE, RED, GREEN, GREY, ORANGE = "#1f6fd1", "#c0392b", "#2e7d32", "0.45", "#e67e22"


def _frozen(setup: Callable[[], tuple[Any, Any]]) -> Callable[[], tuple[Any, Any]]:
    """``setup`` whose figure is laid out once (constrained layout) and then kept: a layout
    engine would measure every tick label again at every slider move, and the axes limits
    are fixed, so the layout would come out the same."""

    def frozen():
        fig, handles = setup()
        fig.canvas.draw()
        fig.set_layout_engine("none")
        return fig, handles

    frozen.__doc__ = setup.__doc__
    return frozen


@dataclass
class ExplorerSpec:
    """A slider figure: ``setup() -> (fig, handles)``, ``update(handles, **values)``,
    ``params`` (name -> spec for :func:`~bondgraph_teach.views.widgets.explore`)."""

    name: str
    setup: Callable[[], tuple[Any, Any]]
    update: Callable[..., None]
    params: dict[str, Any]
    title: str = ""
    grid: Any = None
    dpi: float = 80
    budget_ms: float = 50.0
    notes: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.setup = _frozen(self.setup)

    def defaults(self) -> dict[str, Any]:
        """The sliders' default values."""
        return {p.name: p.default for p in as_params(self.params)}

    def sample_values(self, count: int = 5, seed: int = 0) -> list[dict[str, Any]]:
        """``count`` slider settings spread over the ranges (what a reader's moves do)."""
        rng = np.random.default_rng(seed)
        out = []
        for _ in range(count):
            values = {}
            for p in as_params(self.params):
                if p.kind == "choice":
                    values[p.name] = p.options[int(rng.integers(len(p.options)))]
                else:
                    values[p.name] = float(p.min + (p.max - p.min) * rng.random())
            out.append(values)
        return out


def show(spec: ExplorerSpec, **kwargs: Any):
    """:func:`~bondgraph_teach.views.widgets.explore` of ``spec`` (live or static, as the
    environment says); ``kwargs`` override its settings (``static=True``, ``grid=3``)."""
    options = {"title": spec.title, "grid": spec.grid, "dpi": spec.dpi}
    options.update(kwargs)
    return explore(spec.setup, spec.update, spec.params, **options)


@cache
def ride_model(name: str) -> VehicleModel:
    """The ride model ``name`` (default parameters), built and derived once per process."""
    from ..vehicles import full_car_7dof, half_car_roll_4dof, pitch_plane_4dof
    from ..vehicles.quarter_car import quarter_car_1dof, quarter_car_2dof

    builders = {"quarter_car_1dof": quarter_car_1dof, "quarter_car_2dof": quarter_car_2dof,
                "pitch_plane_4dof": pitch_plane_4dof, "half_car_roll_4dof": half_car_roll_4dof,
                "full_car_7dof": full_car_7dof}
    model = builders[name]()
    model.linear()  # derive and compile the equations now, not at the first slider move
    return model


def _figure(ncols: int, width: float = 8.6, height: float = 3.3):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, ncols, figsize=(width, height), layout="constrained")
    return fig, list(np.atleast_1d(axes))


def _readout(fig) -> Any:
    return fig.suptitle(" ", fontsize=10, x=0.01, ha="left")


def _modes_text(model: VehicleModel, overrides: dict, keep: int = 4) -> str:
    rows = [r for r in analysis.mode_table(model, **overrides) if r["frequency_hz"] > 0]
    return ",  ".join(f"{r['label']} {r['frequency_hz']:.2f} Hz (zeta {r['damping_ratio']:.2f})"
                      for r in rows[:keep])


# ----------------------------------------------------------------------- quarter car 1 DOF


def quarter_car_1dof_explorer(speed: float = 10.0, height: float = 0.05,
                              length: float = 1.0) -> ExplorerSpec:
    """Mass, stiffness and damping of the 1-DOF quarter car: transmissibility and the bump
    response (bump ``height`` x ``length`` at ``speed``)."""
    model = ride_model("quarter_car_1dof")

    def setup():
        fig, (ax1, ax2) = _figure(2)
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
        return fig, {"tr": tr, "fn": fn, "zb": zb, "readout": _readout(fig)}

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

    params = {"m": Param("m", 200.0, 500.0, 300.0, 10.0, label="body mass m", unit="kg"),
              "k": Param("k", 8000.0, 40000.0, 16000.0, 1000.0, label="spring k",
                         unit="N/m"),
              "c": Param("c", 200.0, 4000.0, 1000.0, 100.0, label="damper c", unit="N s/m")}
    return ExplorerSpec("quarter_car_1dof", setup, update, params,
                        title="Quarter car, 1 DOF: mass, spring and damper",
                        grid={"m": 3, "k": 4, "c": 3})


# ----------------------------------------------------------------------- quarter car 2 DOF


def quarter_car_2dof_explorer(speed: float = 10.0, height: float = 0.05,
                              length: float = 2.0) -> ExplorerSpec:
    """Suspension stiffness and damping and the wheel mass of the 2-DOF quarter car: body
    and wheel transmissibility, and the three design quantities in a bump (body
    acceleration = comfort, suspension travel = rattle space, tyre force = road holding)."""
    model = ride_model("quarter_car_2dof")
    static_load = 9.81 * (model.defaults["ms"] + model.defaults["mu"])

    def bump(values):
        return analysis.bump_response(model, height, length, speed, duration=2.5,
                                      fs=BUMP_FS * 2, **values)

    def setup():
        fig, (ax1, ax2, ax3) = _figure(3, width=9.6)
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
                     "readout": _readout(fig)}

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
                              + _modes_text(model, values)
                              + ("   WHEEL LEAVES THE ROAD" if lift else ""))

    params = {"ks": Param("ks", 8000.0, 40000.0, 16000.0, 1000.0, label="spring k_s",
                          unit="N/m"),
              "cs": Param("cs", 200.0, 4000.0, 1000.0, 100.0, label="damper c_s",
                          unit="N s/m"),
              "mu": Param("mu", 20.0, 100.0, 60.0, 5.0, label="wheel mass m_u", unit="kg")}
    return ExplorerSpec("quarter_car_2dof", setup, update, params,
                        title="Quarter car, 2 DOF: comfort, rattle space, road holding",
                        grid={"ks": 3, "cs": 4, "mu": 3})


# ------------------------------------------------------------------------- pitch plane


def pitch_plane_explorer(height: float = 0.05, length: float = 1.0) -> ExplorerSpec:
    """Speed and the front and rear spring rates of the pitch-plane car over a bump: the
    body above each axle and the pitch angle, with the wheelbase delay."""
    model = ride_model("pitch_plane_4dof")
    a, b = model.defaults["a"], model.defaults["b"]

    def bump(values, speed):
        return analysis.bump_response(model, height, length, speed, duration=3.0,
                                      fs=BUMP_FS, **values)

    def setup():
        fig, (ax1, ax2) = _figure(2)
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
                     "readout": _readout(fig)}

    def update(h, speed, ksf, ksr):
        values = {"ksf": ksf, "ksr": ksr}
        r = bump(values, speed)
        for key, name in (("zf", "z_body_f"), ("zr", "z_body_r"), ("rf", "z_road_f"),
                          ("rr", "z_road_r")):
            h[key].set_ydata(100 * r[name])
        h["th"].set_ydata(np.degrees(r["theta"]))
        tau = roads.wheelbase_delay(a + b, speed)
        h["readout"].set_text(f"delay {1000 * tau:.0f} ms;  " + _modes_text(model, values, 2))

    params = {"speed": Param("speed", 5.0, 35.0, 15.0, 1.0, label="speed V", unit="m/s"),
              "ksf": Param("ksf", 10000.0, 50000.0, 20000.0, 1000.0,
                           label="front springs k_sf", unit="N/m"),
              "ksr": Param("ksr", 10000.0, 50000.0, 26000.0, 1000.0,
                           label="rear springs k_sr", unit="N/m")}
    return ExplorerSpec("pitch_plane_4dof", setup, update, params,
                        title="Pitch-plane car over a bump: speed and spring balance",
                        grid={"speed": 4, "ksf": 3, "ksr": 3})


# ---------------------------------------------------------------------------- half car


def half_car_explorer(speed: float = 10.0, height: float = 0.05,
                      length: float = 1.0) -> ExplorerSpec:
    """Anti-roll bar, damping and spring rate of the roll-plane half car: a bump under the
    left wheel only, and the roll transmissibility (body roll per road roll)."""
    model = ride_model("half_car_roll_4dof")
    track = model.defaults["t"]

    def roll_tr(values):
        H = analysis.road_frequency_response(model, FREQS, "v_roll", "roll", **values)
        return np.abs(H) * track / 2.0  # road roll rate is (v_l - v_r)/t = 2/t per unit

    def bump(values):
        return analysis.bump_response(model, height, length, speed, duration=3.0,
                                      fs=BUMP_FS, sides="left", **values)

    def setup():
        fig, (ax1, ax2) = _figure(2)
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
        return fig, {"tr": tr, "ph": ph, "zb": zb, "readout": _readout(fig)}

    def update(h, karb, cs, ks):
        values = {"karb": karb, "cs": cs, "ks": ks}
        h["tr"].set_ydata(roll_tr(values))
        r = bump(values)
        h["ph"].set_ydata(np.degrees(r["phi"]))
        h["zb"].set_ydata(100 * r["z_body"])
        h["readout"].set_text(_modes_text(model, values, 2))

    params = {"karb": Param("karb", 0.0, 40000.0, 0.0, 1000.0, label="anti-roll bar k_arb",
                            unit="N m/rad"),
              "cs": Param("cs", 200.0, 3000.0, 1000.0, 100.0, label="dampers c_s",
                          unit="N s/m"),
              "ks": Param("ks", 6000.0, 30000.0, 10000.0, 1000.0, label="springs k_s",
                          unit="N/m")}
    return ExplorerSpec("half_car_roll_4dof", setup, update, params,
                        title="Roll-plane half car: anti-roll bar, dampers, springs",
                        grid={"karb": 4, "cs": 3, "ks": 3})


# ---------------------------------------------------------------------------- full car


def full_car_explorer(height: float = 0.05, length: float = 1.0) -> ExplorerSpec:
    """Speed and the front and rear anti-roll bars of the full car crossing a bump with its
    left wheels only: bounce, pitch and roll."""
    model = ride_model("full_car_7dof")

    def bump(values, speed):
        return analysis.bump_response(model, height, length, speed, duration=3.0,
                                      fs=BUMP_FS, sides="left", **values)

    def setup():
        fig, (ax1, ax2) = _figure(2)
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
        return fig, {"zb": zb, "zs": zs, "th": th, "ph": ph, "readout": _readout(fig)}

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

    params = {"speed": Param("speed", 5.0, 35.0, 15.0, 1.0, label="speed V", unit="m/s"),
              "karbf": Param("karbf", 0.0, 40000.0, 0.0, 2000.0,
                             label="front anti-roll bar", unit="N m/rad"),
              "karbr": Param("karbr", 0.0, 40000.0, 0.0, 2000.0,
                             label="rear anti-roll bar", unit="N m/rad")}
    return ExplorerSpec("full_car_7dof", setup, update, params,
                        title="Full car, bump under the left wheels: speed and anti-roll bars",
                        grid={"speed": 4, "karbf": 3, "karbr": 3}, budget_ms=100.0)


# -------------------------------------------------------------------------- random road


def random_road_explorer() -> ExplorerSpec:
    """Speed, road class and damping of the 2-DOF quarter car on an ISO 8608 road: the PSD
    of body acceleration and the RMS of the three design quantities."""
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
        fig, (ax1, ax2) = _figure(2)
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
        return fig, {"line": line, "bars": bars, "texts": texts, "readout": _readout(fig)}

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

    params = {"speed": Param("speed", 5.0, 40.0, 20.0, 1.0, label="speed V", unit="m/s"),
              "road_class": Param("road_class", options=("A", "B", "C", "D", "E"),
                                  default="C", label="ISO 8608 class"),
              "cs": Param("cs", 200.0, 4000.0, 1000.0, 100.0, label="damper c_s",
                          unit="N s/m")}
    return ExplorerSpec("random_road", setup, update, params,
                        title="Quarter car on a random road: speed, road class, damping",
                        grid={"speed": 4, "road_class": 5, "cs": 2})


EXPLORERS: dict[str, Callable[[], ExplorerSpec]] = {
    "quarter-car-1dof": quarter_car_1dof_explorer,
    "quarter-car-2dof": quarter_car_2dof_explorer,
    "pitch-plane": pitch_plane_explorer,
    "half-car": half_car_explorer,
    "full-car": full_car_explorer,
    "random-roads": random_road_explorer,
}
"""Chapter (notebook name) -> the function making its slider figure."""


# ----------------------------------------------------------------------- chapter helpers

_GREEK_SUB = {"theta": "\\theta", "phi": "\\varphi"}


def latex_name(name: str) -> str:
    """LaTeX of a ride model's symbol: ``p_z`` -> ``p_{z}``, ``p_theta`` -> ``p_{\\theta}``,
    ``q_arbf`` -> ``q_{\\mathrm{arb},f}``, ``ksf`` -> ``k_{sf}``, ``ms`` -> ``m_{s}``.

    >>> [latex_name(n) for n in ("p_theta", "q_sf", "v_rrl", "karbr", "Iy", "t", "ks_l")]
    ['p_{\\\\theta}', 'q_{sf}', 'v_{rrl}', 'k_{\\\\mathrm{arb},r}', 'I_{y}', 't', 'k_{s,l}']
    """
    from .schematic import symbol_label

    if name[:2] in ("p_", "q_", "v_") and name[0] in "pqv":
        sub = name[2:]
        if sub in _GREEK_SUB:
            sub = _GREEK_SUB[sub]
        elif sub.startswith("arb"):
            sub = "\\mathrm{arb}" + (f",{sub[3:]}" if sub[3:] else "")
        return f"{name[0]}_{{{sub}}}"
    label = symbol_label(name)
    return label.strip("$")


def equations_latex(model: VehicleModel, rows: list[str] | None = None,
                    terms_per_line: int = 4) -> str:
    """The state equations the package derives for ``model``, as a LaTeX ``aligned`` block
    (``sympy.latex`` of the rows of ``eq.A`` and ``eq.B``, each coefficient factored, in the
    order of the states and inputs). ``rows``: only these states; a row longer than
    ``terms_per_line`` terms continues on the next line.

    >>> print(equations_latex(ride_model("quarter_car_1dof")))
    \\begin{aligned}
    \\dot{q}_{s} &= - \\frac{1}{m} p_{z} + v_{r} \\\\
    \\dot{p}_{z} &= k q_{s} - \\frac{c}{m} p_{z} + c v_{r}
    \\end{aligned}
    """
    import sympy as sp

    eq = model.equations()
    symbols = set(eq.states) | set(eq.inputs) | set(eq.parameters)
    names = {s: latex_name(s.name) for s in symbols}
    variables = list(eq.states) + list(eq.inputs)
    lines = []
    for i, state in enumerate(eq.states):
        if rows is not None and state.name not in rows:
            continue
        coefficients = list(eq.A.row(i)) + list(eq.B.row(i))
        text, count = "", 0
        for coefficient, var in zip(coefficients, variables, strict=True):
            c = sp.factor(coefficient)
            if c == 0:
                continue
            negative = c.could_extract_minus_sign()
            magnitude = -c if negative else c
            body = names[var] if magnitude == 1 else (
                _coefficient_latex(magnitude, names) + " " + names[var])
            if count and count % terms_per_line == 0:
                text += " \\\\\n&\\qquad"
            text += (" - " if negative else (" + " if count else "")) + body
            count += 1
        base, sub = names[state].split("_", 1)
        lines.append(f"\\dot{{{base}}}_{sub} &= " + (text.strip() or "0"))
    return "\\begin{aligned}\n" + " \\\\\n".join(lines) + "\n\\end{aligned}"


def _coefficient_latex(c, names) -> str:
    import sympy as sp

    text = sp.latex(c, symbol_names=names)
    if isinstance(c, sp.Add):
        return f"\\left({text}\\right)"
    return text


def mode_displacements(model: VehicleModel, mode, **overrides: float) -> dict[str, Any]:
    """The displacements of a mode (free vibration, road still): body ``z``, ``theta``,
    ``phi`` and per corner ``wheels``, real, scaled so that the largest translation (or
    rotation times a metre) is 1. From the mode's state vector through the model's
    deflection outputs and :func:`~.analysis.displacement_outputs`."""
    lm = model.linear(**overrides)
    x = np.asarray(mode.shape, dtype=complex)
    y = lm.C @ x  # outputs (no input: D u = 0)
    values = dict(zip(lm.outputs, y, strict=True))
    rows = analysis.displacement_outputs(model, **overrides)
    disp = {}
    for name, combination in rows.items():
        disp[name] = sum(w * values.get(k, 0.0) for k, w in combination.items()
                         if not k.startswith("z_road"))
    biggest = max(disp.values(), key=abs)
    phase = biggest / abs(biggest) if abs(biggest) > 0 else 1.0
    real = {k: (v / phase).real / abs(biggest) for k, v in disp.items()}
    info = model.info
    wheels = {c: real.get(f"z_wheel_{c}" if c else "z_wheel", 0.0) for c in info["corners"]}
    return {"z": real.get("z_body", 0.0), "theta": real.get("theta", 0.0),
            "phi": real.get("phi", 0.0), "wheels": wheels, "all": real}


def mode_shape_figure(model: VehicleModel, amplitude: float = 0.22, columns: int = 4,
                      width: float = 9.6, **overrides: float):
    """Small schematics of the model, one per oscillating mode, deformed in the mode's shape
    (largest displacement ``amplitude`` in the drawing), titled with the mode's label,
    natural frequency and damping ratio."""
    import matplotlib.pyplot as plt

    from .schematic import schematic

    modes = [m for m in analysis.labelled_modes(model, **overrides) if m.frequency_hz > 0]
    n = len(modes)
    cols = min(columns, n)
    rows = -(-n // cols)
    tall = 1.0 if model.info["rear"] or len(model.info["corners"]) > 1 else 2.0
    if len(model.info["corners"]) == 4:  # the oblique view needs room
        tall = 1.7
    fig, axes = plt.subplots(rows, cols, figsize=(width, (1.45 + 0.9 * tall) * rows),
                             layout="constrained", squeeze=False)
    for ax in axes.flat[n:]:
        ax.axis("off")
    for ax, mode in zip(axes.flat, modes, strict=False):
        s = schematic(model, ax=ax, labels=False, arrows=False, scale=amplitude, **overrides)
        rest = s.masses[model.info["body"]].get_xy()
        ax.plot(rest[:, 0], rest[:, 1], color="0.5", lw=0.8, ls="--", zorder=10)
        pose = mode_displacements(model, mode, **overrides)
        s.set_pose(z=pose["z"], theta=pose["theta"], phi=pose["phi"], wheels=pose["wheels"])
        ax.set_title(f"{mode.label}\n{mode.frequency_hz:.2f} Hz, "
                     f"$\\zeta$ = {mode.damping_ratio:.2f}", fontsize=9)
        lo, hi = ax.get_ylim()
        ax.set_ylim(lo + 0.2, hi - 0.5 + amplitude)
    return fig


def model_figure(model: VehicleModel, causality: Any = None,
                 size: tuple[float, float] | None = None):
    """The model's schematic next to its bond graph with causal strokes
    (:func:`bondgraph_teach.views.draw.draw`), for the small models; the larger ones read better
    with each drawing in its own figure. Returns ``(fig, causality)``."""
    import matplotlib.pyplot as plt

    from .draw import draw
    from .schematic import schematic

    if causality is None:
        causality = model.graph.assign_causality()
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=size or (9.6, 4.0),
                                   width_ratios=[1.25, 1], layout="constrained")
    schematic(model, ax=ax1, title="the model")
    draw(model.graph, causality, ax=ax2, title="its bond graph, with causal strokes",
         fontsize=10)
    # draw() asks for equal data limits; with a shared figure the box must adjust instead
    ax2.set_aspect("equal", adjustable="box")
    return fig, causality
