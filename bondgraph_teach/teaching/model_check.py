"""``check_model``: is a student's bond graph a model of the same system as the reference?

It compares what matters, in order: the graph is complete, it has the same parameters and
inputs, causality can be assigned, it has as many states, and its dynamics are the same
(eigenvalues and transfer functions from each input to the velocity of every mass and the
force of every spring, on random parameter draws). An equivalent graph drawn another way is
accepted. When the dynamics differ, one-edit repairs are tried (a junction of the other
kind, a two-port's ports the other way round) so that the answer can name what is wrong.

A bond's direction alone never changes the dynamics: turning a bond round only changes the
sign of its effort and flow (the package reads every element's law relative to its bond's
direction). It does change which port of a two-port a bond is, and the checker notes bonds
that point against the usual convention (power into I, C and R, out of sources).

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> feedback = check_model(mass_spring_damper(), mass_spring_damper())
>>> bool(feedback), feedback.message[:45]
(True, 'Your bond graph has the same causality, 2 sta')
"""

from __future__ import annotations

from collections import Counter
from typing import Any

import numpy as np
import sympy as sp

from ..core import BondGraph, BondGraphError, CausalityConflict
from .feedback import Feedback, never_raise, right, wrong

__all__ = ["check_model"]

_TOLERANCE = 1e-6  # relative: the two models are derived exactly, only rounding differs


def _describe(element) -> str:
    if element.is_junction:
        return f"{element.type}-junction {element.id}"
    param = sp.sstr(element.param) if element.param is not None else ""
    return f"{element.type} element {element.id} ({element.type}: {param})"


def _inventory(graph: BondGraph) -> Counter:
    return Counter((e.type, sp.sstr(e.param)) for e in graph.elements.values()
                   if not e.is_junction)


def _draws(reference: BondGraph, count: int, seed: int) -> list[dict[str, float]]:
    rng = np.random.default_rng(seed)
    names = [s.name for s in reference.parameters()]
    return [{n: float(np.exp(rng.uniform(np.log(0.5), np.log(2.0)))) for n in names}
            for _ in range(count)]


def _outputs(graph: BondGraph, reference: BondGraph) -> dict[str, tuple[str, str]]:
    """Velocity of every I and force of every C of ``graph`` that the reference also has,
    keyed by (type, parameter) so that ids may differ."""
    wanted = {(e.type, sp.sstr(e.param)) for e in reference.elements.values()
              if e.type in ("I", "C")}
    out = {}
    for e in graph.elements.values():
        key = (e.type, sp.sstr(e.param))
        if e.type in ("I", "C") and key in wanted and str(key) not in out:
            out[str(key)] = ("flow" if e.type == "I" else "effort", e.id)
    return out


def _signature(graph: BondGraph, reference: BondGraph, draws: list[dict]) -> list[Any]:
    """Eigenvalues and frequency responses on each draw (raises BondGraphError)."""
    eq = graph.state_equations(outputs=_outputs(graph, reference))
    found = []
    for values in draws:
        lm = eq.linear({p.name: values[p.name] for p in eq.parameters})
        lam = np.sort_complex(lm.eigenvalues())
        size = max(float(np.abs(lam).max()) if lam.size else 1.0, 1e-9)
        # off the imaginary axis: an undamped model has its poles on it
        s = np.array([0.2 + 0.3j, 0.3 + 1.1j, 0.5 + 2.5j, 0.7 + 1.3j]) * size
        responses = {}
        for i, u in enumerate(lm.inputs):
            for k, y in enumerate(lm.outputs):
                H = [complex(lm.D[k, i] + lm.C[k] @ np.linalg.solve(z * np.eye(lm.n_states)
                                                                    - lm.A, lm.B[:, i]))
                     for z in s] if lm.n_states else [complex(lm.D[k, i])] * len(s)
                responses[(u, y)] = np.array(H)
        found.append((lam, responses))
    return found


def _same(a: list, b: list) -> bool:
    for (lam_a, h_a), (lam_b, h_b) in zip(a, b, strict=True):
        if lam_a.shape != lam_b.shape:
            return False
        scale = max(float(np.abs(lam_b).max()) if lam_b.size else 1.0, 1e-300)
        if lam_a.size and np.abs(lam_a - lam_b).max() > _TOLERANCE * scale:
            return False
        for key, H in h_b.items():
            if key not in h_a:
                continue
            if np.abs(h_a[key] - H).max() > _TOLERANCE * max(np.abs(H).max(), 1e-12):
                return False
    return True


def _edited(graph: BondGraph, edit: tuple[str, str]) -> BondGraph | None:
    doc = graph.to_dict()
    kind, target = edit
    for e in doc["elements"]:
        if e["id"] == target and kind == "junction":
            e["type"] = "1" if e["type"] == "0" else "0"
        elif e["id"] == target and kind == "ports":
            e["port1"], e["port2"] = e["port2"], e["port1"]
    try:
        return BondGraph.from_dict(doc)
    except BondGraphError:
        return None


def _repair(student: BondGraph, reference: BondGraph, draws: list, goal: list) -> str | None:
    """The one edit that makes the student's dynamics the reference's, said in words."""
    edits = [("junction", e.id) for e in student.elements.values() if e.is_junction]
    edits += [("ports", e.id) for e in student.elements.values() if e.is_two_port]
    for edit in edits:
        candidate = _edited(student, edit)
        if candidate is None:
            continue
        try:
            if _same(_signature(candidate, reference, draws), goal):
                return _say(student, edit)
        except BondGraphError:
            continue
    return None


def _say(student: BondGraph, edit: tuple[str, str]) -> str:
    kind, target = edit
    if kind == "junction":
        now = student[target].type
        should = "1" if now == "0" else "0"
        shared = "flow (a velocity or current)" if should == "1" else "effort (a force or voltage)"
        return (f"junction {target} should be a {should}-junction: the bonds on it share one "
                f"{shared}, they do not share one "
                f"{'effort' if should == '1' else 'flow'}")
    el = student[target]
    return (f"the ports of {_describe(el)} are the wrong way round: bond {el.port2} should be "
            f"its port 1 (power in) and bond {el.port1} its port 2, which inverts its ratio")


def _convention_notes(graph: BondGraph) -> list[str]:
    """Bonds against the usual power direction (allowed: they only flip signs)."""
    notes = []
    for bond in graph.bonds.values():
        into = graph[bond.target]
        out_of = graph[bond.source]
        if out_of.type in ("I", "C", "R"):
            notes.append(f"bond {bond.id} points out of {_describe(out_of)}; the usual "
                         "convention is power into I, C and R (allowed: it only flips the "
                         "signs of that bond's effort and flow)")
        if into.is_source:
            notes.append(f"bond {bond.id} points into the source {into.id}; the usual "
                         "convention is power out of a source")
    return notes


def _inventory_hints(student: BondGraph, reference: BondGraph) -> list[str]:
    mine, theirs = _inventory(student), _inventory(reference)
    hints = [f"the model has {theirs[k] - mine[k]} more {k[0]} element(s) with parameter {k[1]}"
             for k in theirs if theirs[k] > mine[k]]
    hints += [f"your graph has {mine[k] - theirs[k]} {k[0]} element(s) with parameter {k[1]} "
              "that the model does not have" for k in mine if mine[k] > theirs[k]]
    return hints


@never_raise
def check_model(student: Any, reference: BondGraph, *, draws: int = 3,
                seed: int = 2026) -> Feedback:
    """Compare the student's bond graph with the reference model (see the module docstring).

    Parameters are matched by name and drawn at random (log-uniform between 0.5 and 2), so
    the student must use the parameter names the exercise gives.
    """
    if student is None:
        return Feedback(False, "No answer yet: build your bond graph and pass it in.",
                        pending=True)
    if not isinstance(student, BondGraph):
        return wrong("This is not a bond graph.", "build one with bgt.BondGraph(...), add "
                     "elements with g.add and bonds with g.connect, then pass the graph")
    try:
        student.validate()
    except BondGraphError as exc:
        return wrong(f"Your graph is not complete yet: {exc}.")
    inventory = _inventory_hints(student, reference)
    mine = {s.name for s in student.parameters()}
    theirs = {s.name for s in reference.parameters()}
    if mine != theirs:
        missing, extra = sorted(theirs - mine), sorted(mine - theirs)
        text = "Your graph does not use the model's parameters"
        if missing:
            text += f": {', '.join(missing)} {'is' if len(missing) == 1 else 'are'} missing"
        if extra:
            text += f"{';' if missing else ':'} {', '.join(extra)} "
            text += f"{'is' if len(extra) == 1 else 'are'} not in the model"
        return wrong(text + ".", "use the parameter names the exercise gives", inventory)
    if {u.name for u in student.inputs()} != {u.name for u in reference.inputs()}:
        return wrong(f"Your graph's inputs are {', '.join(u.name for u in student.inputs())}; "
                     f"the model's are {', '.join(u.name for u in reference.inputs())}.",
                     "each source's parameter is its input")
    try:
        mine_c = student.assign_causality()
    except CausalityConflict as exc:
        return wrong(f"Causality cannot be assigned to your graph: {exc}.",
                     "two sources are fighting over one junction variable")
    theirs_c = reference.assign_causality()
    values = _draws(reference, draws, seed)
    goal = _signature(reference, reference, values)
    if len(mine_c.integral) != len(theirs_c.integral):
        details = [f"{_describe(student[i])} is in derivative causality"
                   for i in mine_c.derivative]
        repair = _repair(student, reference, values, goal)
        return wrong(f"Your graph has {len(mine_c.integral)} states; the model has "
                     f"{len(theirs_c.integral)}.",
                     repair or "a storage element in derivative causality is not a state: "
                     "check what it is joined to", details + inventory)
    try:
        found = _signature(student, reference, values)
    except BondGraphError as exc:
        return wrong(f"The package cannot derive equations from your graph: {exc}.")
    if _same(found, goal):
        return right(f"Your bond graph has the same causality, {len(mine_c.integral)} states "
                     f"and the same dynamics as the model (checked on {draws} random "
                     "parameter sets).", _convention_notes(student))
    repair = _repair(student, reference, values, goal)
    if repair:
        return wrong("Your graph has the right elements and states, but not the same "
                     "dynamics.", repair, inventory)
    return wrong("Your graph's dynamics differ from the model's (its eigenvalues or its "
                 "responses are not the same).",
                 "check which elements share a junction and the direction of each bond",
                 inventory)
