"""Schematic drawings of the ride models: masses as boxes, springs as zig-zags, dampers as
dashpots, the road as a hatched line, and the coordinates with their sign conventions.

One function, :func:`schematic`, draws any ride :class:`~.model.VehicleModel` from what the
model knows about itself (``model.info``: its corners, where they are, whether they have a
tyre, which body rotations it has) and from its bond graph (one spring per ``C``, one damper
per ``R``, one box per ``I`` that is a mass). Three views:

* ``"side"``: quarter cars and the pitch-plane car, seen from the right, driving to the right
  (front on the right). Pitch ``theta`` is positive **nose down**: clockwise in the picture.
* ``"rear"``: the roll-plane half car seen from behind, so the car's left is on the left of
  the picture. Roll ``phi`` is positive **left side up**: clockwise in the picture.
* ``"oblique"``: the full car seen from the front right and above; the left wheels are behind.

Vertical coordinates are positive **up** from static equilibrium. The drawing is a picture,
not a scale drawing: lengths along the car are in metres (wheelbase and track are the
model's), heights are schematic, and displacements given to :meth:`Schematic.set_pose` are
multiplied by ``scale`` so that centimetres become visible. The same artists are moved by
:meth:`Schematic.set_pose`, which is what the animations (:mod:`.animation`) call.

>>> from bondgraph_teach.vehicles import quarter_car_2dof
>>> s = schematic(quarter_car_2dof())
>>> sorted(s.masses), sorted(s.springs), sorted(s.dampers)
(['body', 'wheel'], ['spring', 'tyre'], ['damper', 'tyre_damper'])
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..core.errors import ParameterError
from ..vehicles.model import VehicleModel

__all__ = ["Schematic", "schematic", "symbol_label", "view_of"]

# Heights of the picture (schematic metres, at rest).
TYRE_HEIGHT = 0.30
WHEEL_HEIGHT = 0.24
SUSP_HEIGHT = 0.50
BODY_HEIGHT = 0.32
PLATE_HEIGHT = 0.14  # the full car's body: a thin plate, see-through
# Widths (m).
WHEEL_WIDTH = 0.34
COIL_WIDTH = 0.11
PAIR_GAP = 0.13  # spring and damper sit this far left and right of the corner's axis
DAMPER_WIDTH = 0.09
OVERHANG = 0.45  # body beyond the outermost corners
QUARTER_BODY = 0.80  # body width of a quarter car
DEPTH = (0.42, 0.36)  # oblique view: screen shift per metre to the car's left

BODY_COLOR = "#c9d7ea"
BODY_EDGE = "#2c4a70"
WHEEL_COLOR = "#555555"
SPRING_COLOR = "#1f6fd1"
DAMPER_COLOR = "#8a4b08"
ROAD_COLOR = "#333333"
ARROW_COLOR = "#c0392b"
FAR_ALPHA = 0.45


def view_of(model: VehicleModel) -> str:
    """The view a model is drawn in: ``"side"``, ``"rear"`` or ``"oblique"``.

    >>> from bondgraph_teach.vehicles import full_car_7dof, half_car_roll_4dof
    >>> view_of(half_car_roll_4dof()), view_of(full_car_7dof())
    ('rear', 'oblique')
    """
    info = _info(model)
    sided = any(c["side"] for c in info["corners"].values())
    if sided and info["rear"]:
        return "oblique"
    return "rear" if sided else "side"


def _info(model: Any) -> dict:
    if not isinstance(model, VehicleModel) or model.info.get("kind") != "ride":
        raise ParameterError(f"schematic: expected a ride VehicleModel, got {model!r:.60}")
    return model.info


_BASES = {"m": "m", "k": "k", "c": "c", "I": "I"}


def symbol_label(name: str) -> str:
    """Mathtext of a ride parameter name: ``ksf`` -> ``$k_{sf}$``, ``ks_l`` -> ``$k_{s,l}$``.

    >>> symbol_label("ms"), symbol_label("karbf"), symbol_label("Iy"), symbol_label("k")
    ('$m_{s}$', '$k_{\\\\mathrm{arb},f}$', '$I_{y}$', '$k$')
    """
    base, rest = name[0], name[1:].replace("_", "")
    if base not in _BASES or not rest:
        return f"${name}$" if re.fullmatch(r"[A-Za-z]", name) else name
    if rest.startswith("arb"):
        tail = rest[3:]
        sub = "\\mathrm{arb}" + (f",{tail}" if tail else "")
    elif "_" in name[1:]:
        sub = ",".join(name[1:].split("_"))
    else:
        sub = rest
    return f"${base}_{{{sub}}}$"


def _param_name(el) -> str:
    """The parameter name of an element: ``1/ks`` -> ``ks``."""
    names = sorted(s.name for s in el.param.free_symbols)
    return names[0] if len(names) == 1 else str(el.param)


# --------------------------------------------------------------------------------- shapes


def zigzag(x: float, y0: float, y1: float, width: float = COIL_WIDTH,
           coils: int = 5) -> tuple[np.ndarray, np.ndarray]:
    """A spring's zig-zag from (x, y0) to (x, y1): straight ends of 15 % each.

    >>> xs, ys = zigzag(0.0, 0.0, 1.0)
    >>> float(ys[0]), float(ys[-1]), len(xs) == len(ys)
    (0.0, 1.0, True)
    """
    length = y1 - y0
    ys = [y0, y0 + 0.15 * length]
    xs = [x, x]
    n = 2 * coils
    for i in range(1, n + 1):
        ys.append(y0 + length * (0.15 + 0.7 * (i - 0.5) / n))
        xs.append(x + (width / 2) * (1 if i % 2 else -1))
    ys += [y0 + 0.85 * length, y1]
    xs += [x, x]
    return np.array(xs), np.array(ys)


def dashpot(x: float, y0: float, y1: float, rest: float,
            width: float = DAMPER_WIDTH) -> tuple[tuple, tuple]:
    """A dashpot from (x, y0) (cylinder end) to (x, y1) (rod end); ``rest`` is its length at
    rest. Returns the cylinder's and the rod's (xs, ys)."""
    cyl_bottom = y0 + 0.15 * rest
    cyl_top = cyl_bottom + 0.55 * rest
    cylinder = ([x, x, np.nan, x - width / 2, x - width / 2, x + width / 2, x + width / 2],
                [y0, cyl_bottom, np.nan, cyl_top, cyl_bottom, cyl_bottom, cyl_top])
    piston = y1 - 0.55 * rest
    rod = ([x, x, np.nan, x - 0.4 * width, x + 0.4 * width], [y1, piston, np.nan, piston, piston])
    return cylinder, rod


# ------------------------------------------------------------------------------- geometry


@dataclass
class Corner:
    """Where one wheel corner is drawn: screen column ``X`` and base height ``Y0`` (the road
    line), its position ``x`` ahead of and ``y`` left of the centre of mass (m), whether it
    is behind the body (``far``), and its element ids."""

    name: str
    X: float
    Y0: float
    x: float
    y: float
    far: bool
    tyre: bool
    ids: dict[str, str] = field(default_factory=dict)


def _corners(model: VehicleModel, values: dict, view: str) -> list[Corner]:
    info = _info(model)
    out = []
    for c, spec in info["corners"].items():
        x = spec["x"][0] * values[spec["x"][1]] if spec["x"][1] else 0.0
        y = spec["y"][0] * values[spec["y"][1]] if spec["y"][1] else 0.0
        if view == "side":
            X, Y0, far = x, 0.0, False
        elif view == "rear":
            X, Y0, far = -y, 0.0, False
        else:
            X, Y0, far = x + DEPTH[0] * y, DEPTH[1] * y, y > 0
        s = f"_{c}" if c else ""
        ids = {"spring": f"spring{s}", "damper": f"damper{s}"}
        if "tyre" in spec:
            ids.update({"tyre": f"tyre{s}", "wheel": f"wheel{s}",
                        "tyre_damper": f"tyre_damper{s}"})
        out.append(Corner(c, X, Y0, x, y, far, "tyre" in spec, ids))
    return out


def _levels(corner: Corner) -> dict[str, float]:
    """Heights at rest above the corner's road line: wheel bottom/top, body bottom."""
    if corner.tyre:
        wheel_bottom = TYRE_HEIGHT
        wheel_top = wheel_bottom + WHEEL_HEIGHT
    else:
        wheel_bottom = wheel_top = 0.0
    return {"wheel_bottom": wheel_bottom, "wheel_top": wheel_top,
            "body_bottom": wheel_top + SUSP_HEIGHT}


# ------------------------------------------------------------------------------ the drawing


@dataclass
class Schematic:
    """A drawn ride model. ``masses``: element id -> the box (a Polygon) of each mass;
    ``springs``: C element id -> its zig-zag (Line2D); ``dampers``: R element id ->
    (cylinder, rod) lines; ``roads``: corner or track -> road line; ``arrows``: coordinate
    name -> arrow artist; ``texts``: label artists. :meth:`set_pose` moves them."""

    model: VehicleModel
    view: str
    fig: Any
    ax: Any
    values: dict
    corners: list[Corner]
    masses: dict[str, Any] = field(default_factory=dict)
    springs: dict[str, Any] = field(default_factory=dict)
    dampers: dict[str, tuple] = field(default_factory=dict)
    roads: dict[str, Any] = field(default_factory=dict)
    arrows: dict[str, Any] = field(default_factory=dict)
    texts: dict[str, Any] = field(default_factory=dict)
    faces: list[Any] = field(default_factory=list)
    scale: float = 1.0
    body_top: float = 0.0
    extent: tuple[float, float] = (0.0, 0.0)
    _moving_texts: list[tuple[Any, str, str, float, float]] = field(default_factory=list)

    # ------------------------------------------------------------------------ positions

    def _body_point(self, pose: dict, x: float, y: float) -> float:
        """Vertical displacement (m) of the body point (x ahead, y left of the CG)."""
        return pose["z"] - x * pose["theta"] + y * pose["phi"]

    def _screen(self, x: float, y: float, height: float) -> tuple[float, float]:
        """Screen point of the car point (x, y) at schematic ``height`` above the road."""
        if self.view == "side":
            return x, height
        if self.view == "rear":
            return -y, height
        return x + DEPTH[0] * y, height + DEPTH[1] * y

    def set_pose(self, z: float = 0.0, theta: float = 0.0, phi: float = 0.0,
                 wheels: Mapping[str, float] | None = None,
                 roads: Mapping[str, float] | None = None,
                 road_profile: Callable[[str, np.ndarray], np.ndarray] | None = None,
                 scale: float | None = None) -> None:
        """Move the drawing: body displacement ``z`` (m, up), pitch ``theta`` (rad, nose
        down), roll ``phi`` (rad, left up), wheel and road displacements per corner (m, up),
        all multiplied by ``scale`` (default: the drawing's). ``road_profile(track, x)``
        gives the road height at positions ``x`` along the car (m ahead of the CG) for the
        side and oblique views' road lines; ``track`` is ``""`` (side view), ``"l"``/``"r"``.
        """
        s = self.scale if scale is None else scale
        pose = {"z": s * z, "theta": s * theta, "phi": s * phi}
        wheels = {k: s * v for k, v in (wheels or {}).items()}
        road_z = {k: s * v for k, v in (roads or {}).items()}
        for c in self.corners:
            lv = _levels(c)
            r = road_z.get(c.name, 0.0)
            w = wheels.get(c.name, 0.0) if c.tyre else r
            b = self._body_point(pose, c.x, c.y)
            self._place_corner(c, lv, r, w, b)
        self._place_body(pose)
        self._place_roads(road_z, road_profile, s)

    def _place_corner(self, c: Corner, lv: dict, r: float, w: float, b: float) -> None:
        X, Y0 = c.X, c.Y0
        if c.tyre:
            wb, wt = Y0 + lv["wheel_bottom"] + w, Y0 + lv["wheel_top"] + w
            self.masses[c.ids["wheel"]].set_xy(_rectangle(X, wb, WHEEL_WIDTH, wt - wb))
            has_tyre_damper = c.ids["tyre_damper"] in self.dampers
            tx = X - PAIR_GAP * 0.7 if has_tyre_damper else X
            self.springs[c.ids["tyre"]].set_data(*zigzag(tx, Y0 + r, wb, COIL_WIDTH * 0.8, 4))
            if has_tyre_damper:
                cyl, rod = dashpot(X + PAIR_GAP * 0.7, Y0 + r, wb, TYRE_HEIGHT,
                                   DAMPER_WIDTH * 0.8)
                self.dampers[c.ids["tyre_damper"]][0].set_data(*cyl)
                self.dampers[c.ids["tyre_damper"]][1].set_data(*rod)
            lower = wt
        else:
            lower = Y0 + r
        upper = Y0 + lv["body_bottom"] + b
        self.springs[c.ids["spring"]].set_data(*zigzag(X - PAIR_GAP, lower, upper))
        cyl, rod = dashpot(X + PAIR_GAP, lower, upper, SUSP_HEIGHT)
        self.dampers[c.ids["damper"]][0].set_data(*cyl)
        self.dampers[c.ids["damper"]][1].set_data(*rod)
        for artist, key, corner, dx, dy in self._moving_texts:
            if corner != c.name:
                continue
            y = {"wheel": (lv["wheel_bottom"] + lv["wheel_top"]) / 2 + w,
                 "susp": (lv["wheel_top"] + lv["body_bottom"]) / 2 + (w + b) / 2,
                 "tyre": lv["wheel_bottom"] / 2 + (r + w) / 2}[key]
            artist.set_position((X + dx, Y0 + y + dy))

    def _body_outline(self, pose: dict) -> list[tuple[str, np.ndarray]]:
        """Polygons (name, vertices) of the body: one for side/rear views, three faces
        (near side, top, front) for the oblique view."""
        xs = [c.x for c in self.corners]
        ys = [c.y for c in self.corners]
        bottom = min(_levels(c)["body_bottom"] for c in self.corners)
        top = bottom + (BODY_HEIGHT if self.view != "oblique" else PLATE_HEIGHT)
        if self.view in ("side", "rear"):
            if self.view == "side":
                lo, hi = min(xs) - OVERHANG, max(xs) + OVERHANG
                if len(xs) == 1:
                    lo, hi = xs[0] - QUARTER_BODY / 2, xs[0] + QUARTER_BODY / 2
                points = [(lo, 0.0), (hi, 0.0)]
            else:
                w = max(abs(y) for y in ys) + 0.25
                points = [(0.0, w), (0.0, -w)]

            def at(p, h):
                return self._screen(p[0], p[1], h + self._body_point(pose, *p))

            verts = [at(points[0], bottom), at(points[1], bottom), at(points[1], top),
                     at(points[0], top)]
            return [("body", np.array(verts))]
        front, rear = max(xs) + OVERHANG, min(xs) - OVERHANG
        w = max(abs(y) for y in ys) + 0.12

        def v(x, y, h):
            return self._screen(x, y, h + self._body_point(pose, x, y))

        near = [v(rear, -w, bottom), v(front, -w, bottom), v(front, -w, top), v(rear, -w, top)]
        roof = [v(rear, -w, top), v(front, -w, top), v(front, w, top), v(rear, w, top)]
        nose = [v(front, -w, bottom), v(front, w, bottom), v(front, w, top), v(front, -w, top)]
        return [("body", np.array(near)), ("roof", np.array(roof)), ("nose", np.array(nose))]

    def _place_body(self, pose: dict) -> None:
        outline = self._body_outline(pose)
        body_id = self.model.info["body"]
        self.masses[body_id].set_xy(outline[0][1])
        for (_, verts), face in zip(outline[1:], self.faces, strict=True):
            face.set_xy(verts)
        centre = outline[0][1].mean(axis=0)
        if "body" in self.texts:
            self.texts["body"].set_position(centre)

    def _place_roads(self, road_z: dict, profile, s: float) -> None:
        if self.view == "rear":
            for c in self.corners:
                r = road_z.get(c.name, 0.0)
                self.roads[c.name].set_data([c.X - 0.32, c.X + 0.32], [c.Y0 + r, c.Y0 + r])
            return
        lo, hi = self.extent
        x = np.linspace(lo, hi, 160)
        tracks = [""] if self.view == "side" else ["l", "r"]
        for track in tracks:
            y = {"": 0.0, "l": max(c.y for c in self.corners),
                 "r": min(c.y for c in self.corners)}[track]
            z = s * np.asarray(profile(track, x), dtype=float) if profile else np.zeros_like(x)
            if profile is None and road_z:
                # no profile: a flat line through the road heights under this track's wheels
                under = [c for c in self.corners if c.y == y]
                z = np.interp(x, sorted(c.x for c in under),
                              [road_z.get(c.name, 0.0) for c in sorted(under, key=lambda c: c.x)])
            X = x + (DEPTH[0] * y if self.view == "oblique" else 0.0)
            Y = z + (DEPTH[1] * y if self.view == "oblique" else 0.0)
            self.roads[track].set_data(X, Y)


def _rectangle(xc: float, y0: float, width: float, height: float) -> np.ndarray:
    return np.array([(xc - width / 2, y0), (xc + width / 2, y0), (xc + width / 2, y0 + height),
                     (xc - width / 2, y0 + height)])


def _default_scale(view: str) -> float:
    """Displacement exaggeration for animations: 5 cm of road shown as 15-20 cm."""
    return 3.0 if view == "side" else 4.0


def schematic(model: VehicleModel, ax: Any = None, *, labels: bool = True,
              arrows: bool = True, title: str | None = None,
              figsize: tuple[float, float] | None = None, scale: float | None = None,
              **overrides: float) -> Schematic:
    """Draw the ride model ``model`` at rest (see the module docstring for the views).

    ``labels``: parameter names next to masses, springs and dampers (``"masses"``: on the
    masses only, which the animations use: every text is rendered again in every frame);
    ``arrows``: the
    coordinates (z up, pitch nose down, roll left up, wheel and road heights) with their
    positive senses; ``scale``: displacement exaggeration used by :meth:`Schematic.set_pose`;
    ``overrides``: parameter values (wheelbase ``a``, ``b``, track ``t``...) for the geometry.

    >>> from bondgraph_teach.vehicles import full_car_7dof
    >>> s = schematic(full_car_7dof())
    >>> len(s.masses), len(s.springs), len(s.dampers)
    (5, 10, 4)
    """
    import matplotlib.pyplot as plt
    from matplotlib.patches import Polygon

    info = _info(model)
    view = view_of(model)
    values = model.parameters(**overrides)
    corners = _corners(model, values, view)
    if ax is None:
        size = {"side": (3.2, 3.0) if len(corners) == 1 else (7.0, 3.2), "rear": (5.6, 3.4),
                "oblique": (7.6, 4.0)}[view]
        fig, ax = plt.subplots(figsize=figsize or size, layout="constrained")
    else:
        fig = ax.figure
    ax.set_aspect("equal")
    ax.axis("off")
    s = Schematic(model, view, fig, ax, values, corners,
                  scale=_default_scale(view) if scale is None else scale)
    graph = model.graph.elements
    order = sorted(corners, key=lambda c: (not c.far, -c.Y0))  # far corners first

    def style(c: Corner) -> dict:
        return {"alpha": FAR_ALPHA} if c.far else {}

    # roads under everything
    if view == "rear":
        for c in corners:
            (s.roads[c.name],) = ax.plot([], [], color=ROAD_COLOR, lw=2.2, zorder=1)
    else:
        xs = [c.x for c in corners]
        road = 1.0 if len(corners) > 1 else 0.35  # road beyond the body, each side
        s.extent = (min(xs) - OVERHANG - road, max(xs) + OVERHANG + road)
        tracks = [""] if view == "side" else ["l", "r"]
        for track in tracks:
            (s.roads[track],) = ax.plot([], [], color=ROAD_COLOR, lw=1.8, zorder=1,
                                        alpha=FAR_ALPHA if track == "l" else 1.0)
    for c in order:
        z = 2 if c.far else 5
        st = style(c)
        if c.tyre:
            s.masses[c.ids["wheel"]] = ax.add_patch(Polygon(
                _rectangle(c.X, 0, 1, 1), closed=True, facecolor=WHEEL_COLOR,
                edgecolor="black", lw=1.0, zorder=z + 0.5, **st))
            (s.springs[c.ids["tyre"]],) = ax.plot([], [], color=SPRING_COLOR, lw=1.4,
                                                  zorder=z, **st)
            if c.ids["tyre_damper"] in graph:
                s.dampers[c.ids["tyre_damper"]] = tuple(
                    ax.plot([], [], color=DAMPER_COLOR, lw=1.4, zorder=z, **st)[0]
                    for _ in range(2))
        (s.springs[c.ids["spring"]],) = ax.plot([], [], color=SPRING_COLOR, lw=1.4, zorder=z,
                                                **st)
        s.dampers[c.ids["damper"]] = tuple(
            ax.plot([], [], color=DAMPER_COLOR, lw=1.4, zorder=z, **st)[0] for _ in range(2))
    body_id = info["body"]
    see_through = {"alpha": 0.75} if view == "oblique" else {}
    s.masses[body_id] = ax.add_patch(Polygon(np.zeros((4, 2)), closed=True,
                                             facecolor=BODY_COLOR, edgecolor=BODY_EDGE,
                                             lw=1.4, zorder=3, **see_through))
    if view == "oblique":
        for shade, alpha in (("#dbe5f2", 0.45), ("#aebfd8", 0.8)):
            s.faces.append(ax.add_patch(Polygon(np.zeros((4, 2)), closed=True, facecolor=shade,
                                                edgecolor=BODY_EDGE, lw=1.2, zorder=3,
                                                alpha=alpha)))
    _anti_roll_bars(s, graph, labels is True)
    s.body_top = max(_levels(c)["body_bottom"] for c in corners) + (
        BODY_HEIGHT if view != "oblique" else PLATE_HEIGHT)
    if labels:
        _labels(s, graph, masses_only=labels == "masses")
    s.set_pose()
    if arrows:
        _arrows(s)
    _frame(s, title)
    return s


def _anti_roll_bars(s: Schematic, graph, label: bool = True) -> None:
    """Anti-roll bars: a dashed U between the two wheels of an axle, drawn as the bar's
    spring (its stiffness is 0 by default: the model carries the element anyway)."""
    for el in graph.values():
        if el.type != "C" or not el.id.startswith("arb"):
            continue
        axle = el.id[len("arb"):]
        pair = [c for c in s.corners if c.name in (f"{axle}l", f"{axle}r")]
        if len(pair) != 2:
            continue
        left, right = sorted(pair, key=lambda c: -c.y)
        h = _levels(left)["wheel_top"] + 0.10
        xs, ys = [], []
        for c in (left, right):
            X, Y = c.X, c.Y0 + h
            xs.append(X)
            ys.append(Y)
        line = s.ax.plot([xs[0], xs[0], xs[1], xs[1]],
                         [ys[0] - 0.05, ys[0] + 0.05, ys[1] + 0.05, ys[1] - 0.05],
                         color="#2e7d32", lw=1.3, ls="--", zorder=2.5,
                         alpha=0.8 if s.view != "oblique" else 0.7)[0]
        s.springs[el.id] = line
        if not label:
            continue
        name = _param_name(el)
        if s.view == "oblique":  # beside the far wheel, clear of the near labels
            where, ha = (xs[0] + WHEEL_WIDTH / 2 + 0.05, ys[0] + 0.02), "left"
        else:
            where, ha = ((xs[0] + xs[1]) / 2, (ys[0] + ys[1]) / 2 + 0.09), "center"
        s.texts[el.id] = s.ax.text(*where, symbol_label(name), color="#2e7d32", fontsize=8,
                                   ha=ha, va="bottom", zorder=6)


def _labels(s: Schematic, graph, masses_only: bool = False) -> None:
    body = graph[s.model.info["body"]]
    names = [symbol_label(_param_name(body))]
    for key in ("pitch", "roll"):
        if key in graph:
            names.append(symbol_label(_param_name(graph[key])))
    s.texts["body"] = s.ax.text(0, 0, ", ".join(names), ha="center", va="center", fontsize=9,
                                zorder=8)
    if s.view == "oblique":
        s.texts["body"].set_fontsize(8)
    for c in s.corners:
        fs = 8
        alpha = FAR_ALPHA + 0.2 if c.far else 1.0
        spring = graph[c.ids["spring"]]
        damper = graph[c.ids["damper"]]
        if c.far:
            continue  # the near corners carry the labels; the far ones mirror them
        if masses_only:
            if c.tyre:
                t = s.ax.text(0, 0, symbol_label(_param_name(graph[c.ids["wheel"]])),
                              ha="center", va="center", fontsize=fs, color="white", zorder=8)
                s._moving_texts.append((t, "wheel", c.name, 0.0, 0.0))
                s.texts[f"wheel@{c.name}"] = t
            continue
        for key, text, dx, ha in (("susp", symbol_label(_param_name(spring)),
                                   -PAIR_GAP - 0.09, "right"),
                                  ("susp", symbol_label(_param_name(damper)),
                                   PAIR_GAP + 0.08, "left")):
            t = s.ax.text(0, 0, text, ha=ha, va="center", fontsize=fs, zorder=8, alpha=alpha)
            s._moving_texts.append((t, key, c.name, dx, 0.0))
            s.texts[f"{text}@{c.name}"] = t
        if c.tyre:
            wheel = graph[c.ids["wheel"]]
            t = s.ax.text(0, 0, symbol_label(_param_name(wheel)), ha="center", va="center",
                          fontsize=fs, color="white", zorder=8)
            s._moving_texts.append((t, "wheel", c.name, 0.0, 0.0))
            s.texts[f"wheel@{c.name}"] = t
            tyre = graph[c.ids["tyre"]]
            has_damper = c.ids["tyre_damper"] in graph
            dx = -PAIR_GAP * 0.7 - 0.08 if has_damper else -0.09
            t = s.ax.text(0, 0, symbol_label(_param_name(tyre)), ha="right", va="center",
                          fontsize=fs, zorder=8)
            s._moving_texts.append((t, "tyre", c.name, dx, 0.0))
            s.texts[f"tyre@{c.name}"] = t
            if has_damper:
                td = graph[c.ids["tyre_damper"]]
                t = s.ax.text(0, 0, symbol_label(_param_name(td)), ha="left", va="center",
                              fontsize=fs, zorder=8)
                s._moving_texts.append((t, "tyre", c.name, PAIR_GAP * 0.7 + 0.08, 0.0))
                s.texts[f"tyre_damper@{c.name}"] = t


def _curved_arrow(ax, centre, radius, label, clockwise=True, color=ARROW_COLOR):
    from matplotlib.patches import FancyArrowPatch

    x, y = centre
    start = (x - radius * 0.8, y + radius * 0.6)
    end = (x + radius * 0.8, y + radius * 0.6)
    if not clockwise:
        start, end = end, start
    arrow = FancyArrowPatch(start, end, connectionstyle="arc3,rad=-0.6" if clockwise
                            else "arc3,rad=0.6", arrowstyle="-|>", mutation_scale=10,
                            color=color, lw=1.3, zorder=9)
    ax.add_patch(arrow)
    text = ax.text(x, y + radius * 1.45, label, ha="center", va="bottom", fontsize=8,
                   color=color, zorder=9)
    return arrow, text


def _straight_arrow(ax, x, y, length, label, color=ARROW_COLOR, side="right"):
    arrow = ax.annotate("", xy=(x, y + length), xytext=(x, y),
                        arrowprops=dict(arrowstyle="-|>", color=color, lw=1.3), zorder=9)
    dx = 0.05 if side == "right" else -0.05
    text = ax.text(x + dx, y + length, label, ha="left" if side == "right" else "right",
                   va="top", fontsize=8, color=color, zorder=9)
    return arrow, text


def _arrows(s: Schematic) -> None:
    """Coordinate arrows at rest: z at the body, theta/phi curved, wheel and road heights
    at the first near corner, and the direction of travel."""
    ax, info = s.ax, s.model.info
    body = s.masses[info["body"]].get_xy()[:4]
    top = float(np.max(body[:, 1]))
    cx = float(np.mean(body[:, 0])) if s.view != "oblique" else s._screen(0, 0, 0)[0]
    cg = s._screen(0.0, 0.0, s.body_top)
    if s.view == "oblique":
        top = float(np.max(np.vstack([f.get_xy() for f in s.faces])[:, 1]))
        cx = cg[0]
    z_at = (cx - (0.55 if info["angular"] else 0.0), top + 0.05)
    s.arrows["z"] = _straight_arrow(ax, z_at[0], z_at[1], 0.30, "$z$ (up +)")
    centre = (cx + 0.45, top + 0.12)
    if "pitch" in info["angular"] and "roll" in info["angular"]:
        s.arrows["theta"] = _curved_arrow(ax, (cx + 0.35, top + 0.12), 0.22,
                                          "$\\theta$ nose down +")
        s.arrows["phi"] = _curved_arrow(ax, (cx + 1.35, top + 0.12), 0.22,
                                        "$\\varphi$ left up +")
    elif "pitch" in info["angular"]:
        s.arrows["theta"] = _curved_arrow(ax, centre, 0.22, "$\\theta$ nose down +")
    elif "roll" in info["angular"]:
        s.arrows["phi"] = _curved_arrow(ax, centre, 0.22, "$\\varphi$ left side up +")
    near = [c for c in s.corners if not c.far]
    c = max(near, key=lambda k: k.X)
    lv = _levels(c)
    right = c.X + WHEEL_WIDTH / 2 + 0.22
    if c.tyre:
        s.arrows["z_wheel"] = _straight_arrow(ax, right, c.Y0 + lv["wheel_bottom"], 0.2,
                                              "$z_u$")
    s.arrows["z_road"] = _straight_arrow(ax, right + (0.18 if c.tyre else 0.0), c.Y0 - 0.02,
                                         0.18, "$z_r$")
    if s.view in ("side", "oblique"):
        lo, hi = s.extent
        y0 = -0.22 + (DEPTH[1] * min(k.y for k in s.corners) if s.view == "oblique" else 0)
        x0 = hi - 1.0 + (DEPTH[0] * min(k.y for k in s.corners) if s.view == "oblique" else 0)
        s.arrows["travel"] = (ax.annotate("", xy=(x0 + 0.6, y0), xytext=(x0, y0),
                                          arrowprops=dict(arrowstyle="-|>", color="0.3")),
                              ax.text(x0 + 0.3, y0 - 0.04, "travel, $V$", ha="center",
                                      va="top", fontsize=8, color="0.3"))
    if s.view == "rear":
        w = max(abs(k.y) for k in s.corners)
        for label, X in (("left", -w), ("right", w)):
            s.texts[f"side_{label}"] = ax.text(X, -0.12, label, ha="center", va="top",
                                               fontsize=8, color="0.3")
        s.texts["view"] = ax.text(0, -0.12, "(seen from behind)", ha="center", va="top",
                                  fontsize=8, color="0.3")


def _frame(s: Schematic, title: str | None) -> None:
    """Axis limits with room for the arrows, labels and exaggerated motion."""
    ax = s.ax
    xs, ys = [], []
    for patch in list(s.masses.values()) + s.faces:
        xy = patch.get_xy()
        xs += list(xy[:, 0])
        ys += list(xy[:, 1])
    for line in s.roads.values():
        x, y = line.get_data()
        xs += list(np.asarray(x, float))
        ys += list(np.asarray(y, float))
    lo_x, hi_x = min(xs) - 0.5, max(xs) + 0.6
    if s.view == "oblique":
        lo_x, hi_x = min(xs) - 0.2, max(xs) + 1.2
    ax.set_xlim(lo_x, hi_x)
    ax.set_ylim(min(ys) - 0.35, max(ys) + 0.75)
    if title:
        ax.set_title(title, fontsize=10)
