"""Partitioning: one-way coupled parts are found and simulated one after the other; a
strongly coupled model does not split; the idle roll of a full car on identical tracks
separates exactly."""

from __future__ import annotations

import numpy as np
import pytest

from bondgraph_teach.analysis.activity import Scenario
from bondgraph_teach.analysis.partition import partition
from bondgraph_teach.core.graph import BondGraph
from bondgraph_teach.vehicles import full_car_7dof, quarter_car_2dof, scenarios


def charged_capacitor_with_load() -> BondGraph:
    """A current source charging Ca through its leak Ra; the voltage across Ca also drives
    a load Rb in series with Cb (a 1-junction hung on Ca's 0-junction)."""
    g = BondGraph("source and load")
    for kind, param, eid in [("Sf", "I", "I"), ("0", None, "A"), ("C", "Ca", "Ca"),
                             ("R", "Ra", "Ra"), ("1", None, "B"), ("R", "Rb", "Rb"),
                             ("C", "Cb", "Cb")]:
        g.add(kind, param, eid)
    for a, b in [("I", "A"), ("A", "Ca"), ("A", "Ra"), ("A", "B"), ("B", "Rb"), ("B", "Cb")]:
        g.connect(a, b)
    return g


def scenario(rb: float, cb: float = 1e-2) -> Scenario:
    t = np.linspace(0, 10, 2001)
    return Scenario(t, {"I": np.sin(2 * t)}, {"Ca": 1.0, "Ra": 1.0, "Rb": rb, "Cb": cb})


def test_light_load_is_driven_one_way():
    """With Rb = 1e6 the load draws 1e-6 of the source's current: A drives B."""
    p = partition(charged_capacitor_with_load(), scenario(1e6), 0.01)
    assert p.splits and p.order == ["subsystem_1", "subsystem_2"]
    first, second = (p.subsystems[n] for n in p.order)
    assert set(first.graph.elements) == {"I", "A", "Ca", "Ra"}
    assert set(second.graph.elements) == {"B", "Rb", "Cb", "MSe_b4"}
    assert first.signals_out == ["e_A"] and second.signals_in == ["e_A"]
    # by hand: B sees the voltage of Ca; its charge q_Cb' = (e_A - q_Cb/Cb)/Rb
    traj = p.trajectories["subsystem_2"]
    full = p.activity.trajectory
    assert np.allclose(traj["q_Cb"], full["q_Cb"], rtol=1e-4, atol=1e-12)
    assert np.max(np.abs(traj["q_Cb"])) > 0
    assert p.validation is not None


def test_heavy_load_is_not_split():
    p = partition(charged_capacitor_with_load(), scenario(1.0, 1.0), 0.01)  # a load like Ca
    assert not p.splits and len(p.subsystems) == 1
    assert not p.one_way


def test_quarter_car_on_a_random_road_does_not_split():
    model = quarter_car_2dof()
    p = partition(model, scenarios.iso_road(model, "C", 20.0, 5.0), 0.01)
    assert not p.splits
    shares = p.activity.junction_table()["J1_body"]
    assert all(v == pytest.approx(0.5) for v in shares.values())  # the body's two bonds


def test_full_car_roll_separates_exactly_on_identical_tracks():
    model = full_car_7dof()
    p = partition(model, scenarios.iso_road(model, "C", 20.0, 2.0), 0.01)
    assert p.splits
    roll = next(s for s in p.subsystems.values() if "roll" in s.graph.elements)
    assert roll.signals_in == ["e_J0_susp_fl", "e_J0_susp_fr", "e_J0_susp_rl",
                               "e_J0_susp_rr"]
    assert p.order[-1] == roll.name
    assert p.validation.worst < 1e-9
    assert p.speedup > 0
    assert "speed-up" in str(p)


def test_one_sided_bump_couples_roll():
    model = full_car_7dof()
    p = partition(model, scenarios.bump(model, sides="left"), 0.01)
    assert not any("roll" in s.graph.elements for s in p.subsystems.values()
                   if len(s.graph.elements) < 10)
