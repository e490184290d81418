"""Reduction: inert elements leave the response as it was; a grounded body gives the wheel
on a fixed body worked out by hand; energy balances on every reduced graph."""

from __future__ import annotations

import numpy as np
import pytest

from bondgraph_teach.analysis import reduction
from bondgraph_teach.analysis.activity import Scenario, activity
from bondgraph_teach.analysis.reduction import reduce, without
from bondgraph_teach.core.errors import ParameterError
from bondgraph_teach.teaching.examples import mass_spring_damper
from bondgraph_teach.vehicles import full_car_7dof, quarter_car_2dof, scenarios


def msd_with_idle_spring():
    """The mass-spring-damper with a second spring of zero stiffness on its junction."""
    g = mass_spring_damper()
    g.add("C", "1/k0", id="idle")
    g.connect("J", "idle")
    return g


def test_zero_stiffness_spring_is_cut_and_nothing_changes():
    g = msd_with_idle_spring()
    s = Scenario(np.linspace(0, 10, 2001), {"F": 1.0}, {"m": 1.0, "k": 40.0, "c": 2.0,
                                                        "k0": 0.0})
    r = reduce(g, s, threshold=1e-6)
    assert [x.element for x in r.removed] == ["idle"]
    assert r.removed[0].how == "cut"
    assert "infinitely compliant" in r.removed[0].meaning
    assert [x.name for x in r.equations.states] == ["p_mass", "q_spring"]
    assert r.validation.worst < 1e-12


def test_tiny_tyre_damper_is_removed_within_tolerance():
    model = quarter_car_2dof(ct=1e-3)
    r = reduce(model, scenarios.bump(model), threshold=1e-6)
    assert [x.element for x in r.removed] == ["tyre_damper"]
    assert r.removed[0].index > 0
    assert r.validation.worst < 1e-6
    assert "tyre_damper" not in r.graph.elements


def test_grounded_body_is_the_wheel_on_a_fixed_body():
    """Body held still: mu x'' + cs x' + (ks + kt) x = kt z_r + ..., roots by hand."""
    model = quarter_car_2dof()
    r = reduce(model, scenarios.bump(model), remove=["body"])
    assert r.removed[0].how == "ground" and "held still" in r.removed[0].meaning
    v = model.parameters()
    expected = np.roots([v["mu"], v["cs"], v["ks"] + v["kt"]])
    eig = r.reduced.linear().eigenvalues()
    moving = np.sort_complex(eig[np.abs(eig) > 1e-6])
    assert np.allclose(moving, np.sort_complex(expected), rtol=1e-9)
    # road holding survives, comfort does not: the tyre force within 6 %, the body gone
    assert r.validation.error("Ft") < 0.06
    assert r.validation.error("a_body") == pytest.approx(1.0)


def test_energy_balance_holds_on_reduced_graphs():
    model = quarter_car_2dof(ct=50.0)
    s = scenarios.bump(model)
    for remove in (["tyre_damper"], ["body"], ["spring", "tyre_damper"]):
        r = reduce(model, s, remove=remove)
        assert r.energy_holds(), remove


def test_idle_roll_is_held_still_on_identical_tracks():
    model = full_car_7dof()
    r = reduce(model, scenarios.iso_road(model, "C", 20.0, 2.0), threshold=1e-9)
    removed = {x.element: x.how for x in r.removed}
    assert removed["roll"] == "ground" and removed["arbf"] == "ground"
    assert len(r.equations.states) == 14
    for name in ("a_body", "a_pitch", "Ft_fl", "susp_rr"):
        assert r.validation.error(name) < 1e-9


def test_keep_rule_and_errors():
    g = msd_with_idle_spring()
    s = Scenario(np.linspace(0, 10, 2001), {"F": 1.0}, {"m": 1.0, "k": 40.0, "c": 2.0,
                                                        "k0": 0.0})
    act = activity(g, s)
    assert act.removable(keep=1.0) == ["idle"]
    assert act.removable(keep=0.01) == ["idle", "damper", "mass"]  # the spring stays
    with pytest.raises(ParameterError, match="only I, C and R"):
        reduce(g, s, remove=["force"])
    with pytest.raises(ParameterError, match="needs a scenario"):
        reduce(g)
    with pytest.raises(Exception, match="nope"):
        without(g, ["nope"])
    text = str(reduce(g, s, threshold=1e-6))
    assert "2 states" in text or "3 -> 2" in text


def test_one_source_holds_a_junction():
    """Grounding spring and damper of one suspension: the second is cut, no conflict."""
    model = quarter_car_2dof()
    r = reduce(model, scenarios.bump(model), remove=["spring", "damper"], how="ground")
    assert [x.how for x in r.removed] == ["ground", "cut"]
    assert "q_s" not in [s.name for s in r.equations.states]


def test_groundings_that_overdetermine_the_graph_become_cuts():
    """A 5 cm bump at 20 m/s with threshold 0.3 grounds the wheel, the damper and the body;
    held body and locked damper would fix the wheel a second time (a causality conflict), so
    the least active of the colliding groundings is cut instead and the rest stand."""
    model = quarter_car_2dof()
    scenario = scenarios.bump(model, height=0.05, length=0.5, speed=20.0)
    r = reduce(model, scenario, threshold=0.3)
    how = {x.element: x.how for x in r.removed}
    assert set(how) == {"wheel", "damper", "spring", "body", "tyre_damper"}
    switched = [e for e, h in how.items() if h == "cut"
                and reduction.how_to_remove(r.activity, e)[0] == "ground"]
    assert switched, "a grounding had to become a cut"
    for e in switched:  # each switched one is the least active of the groundings it met
        assert "cut" in next(x.meaning for x in r.removed if x.element == e)
    assert r.energy_holds()
    r.graph.assign_causality()  # causal

