"""check_model: right graphs, a swapped junction, a reversed bond, a missing element, and a
different but equivalent graph."""

from __future__ import annotations

import bondgraph_teach as bgt
from bondgraph_teach.teaching.examples import lever, mass_spring_damper, quarter_car_2dof
from bondgraph_teach.teaching.model_check import check_model


def _rebuilt(edit=None) -> bgt.BondGraph:
    """The quarter car as a student might type it, ids of their own, with one edit."""
    g = bgt.BondGraph("my quarter car")
    g.add("Sf", "v_r", id="ground")
    g.add("0", id="A")
    g.add("1", id="B")
    g.add("C", "1/k_t", id="kt")
    g.add("1", id="C1")
    g.add("I", "m_u", id="mu")
    g.add("0" if edit != "junction" else "1", id="D")
    g.add("1", id="E")
    if edit != "missing":
        g.add("C", "1/k_s", id="ks")
    g.add("R", "c_s", id="cs")
    g.add("1", id="F")
    g.add("I", "m_s", id="ms")
    g.chain("ground", "A", "B", "kt")
    g.chain("A", "C1", "mu")
    g.chain("C1", "D", "E")
    if edit != "missing":
        g.connect("E", "ks")
    if edit == "reversed":
        g.connect("cs", "E")
    else:
        g.connect("E", "cs")
    g.chain("D", "F", "ms")
    return g


def test_the_same_graph_and_the_same_model_with_other_ids_are_right():
    assert check_model(quarter_car_2dof(), quarter_car_2dof())
    feedback = check_model(_rebuilt(), quarter_car_2dof())
    assert feedback, str(feedback)
    assert "4 states" in str(feedback)


def test_a_junction_of_the_wrong_kind_is_named():
    feedback = check_model(_rebuilt("junction"), quarter_car_2dof())
    assert not feedback
    assert "junction D should be a 0-junction" in str(feedback), str(feedback)


def test_a_reversed_bond_on_a_one_port_is_accepted_with_a_note_on_the_convention():
    feedback = check_model(_rebuilt("reversed"), quarter_car_2dof())
    assert feedback, str(feedback)
    assert "points out of R element cs" in str(feedback), str(feedback)


def test_a_two_port_with_its_ports_the_wrong_way_round_is_named():
    # Built with connect: the bond out of the lever toward J1 makes J1's side its port 2.
    g = bgt.BondGraph("lever, drawn backwards")
    g.add("Se", "F", id="force")
    g.add("1", id="J1")
    g.add("I", "m1", id="mass1")
    g.add("TF", "n", id="lever")
    g.add("1", id="J2")
    g.add("I", "m2", id="mass2")
    g.add("C", "1/k", id="spring")
    g.chain("force", "J1", "mass1")
    g.chain("J2", "lever", "J1")
    g.connect("J2", "mass2")
    g.connect("J2", "spring")
    feedback = check_model(g, lever())
    assert not feedback
    assert "ports of TF element lever (TF: n) are the wrong way round" in str(feedback), \
        str(feedback)


def test_a_missing_element_is_named():
    feedback = check_model(_rebuilt("missing"), quarter_car_2dof())
    assert not feedback
    assert "k_s is missing" in str(feedback), str(feedback)


def test_an_equivalent_graph_drawn_another_way_is_accepted():
    # The mass-spring-damper with the spring and damper on their own 1-junction joined to
    # the mass's junction through a 0-junction-free chain: a 1-junction inside a 1-junction
    # is the same junction (same flow), so the dynamics are the same.
    g = bgt.BondGraph("split junction")
    g.add("Se", "F", id="force")
    g.add("1", id="J1")
    g.add("1", id="J2")
    g.add("I", "m", id="mass")
    g.add("C", "1/k", id="spring")
    g.add("R", "c", id="damper")
    g.chain("force", "J1", "mass")
    g.chain("J1", "J2", "spring")
    g.connect("J2", "damper")
    feedback = check_model(g, mass_spring_damper())
    assert feedback, str(feedback)


def test_a_wheel_rigidly_on_the_body_loses_a_state_and_the_answer_says_why():
    g = bgt.BondGraph("wheel bolted to the body")
    g.add("Sf", "v_r", id="road")
    g.add("0", id="A")
    g.add("1", id="B")
    g.add("C", "1/k_t", id="tyre")
    g.add("1", id="body_J")
    g.add("I", "m_u", id="wheel")
    g.add("I", "m_s", id="body")
    g.add("C", "1/k_s", id="spring")
    g.add("R", "c_s", id="damper")
    g.add("1", id="S")
    g.chain("road", "A", "B", "tyre")
    g.chain("A", "body_J", "body")
    g.connect("body_J", "wheel")
    g.chain("body_J", "S", "spring")  # the suspension now has nothing to act on
    g.connect("S", "damper")
    feedback = check_model(g, quarter_car_2dof())
    assert not feedback and "derivative causality" in str(feedback), str(feedback)


def test_unreadable_answers_are_said_in_words():
    assert check_model(None, mass_spring_damper()).pending
    assert "not a bond graph" in str(check_model("a graph", mass_spring_damper()))
    incomplete = bgt.BondGraph("lonely")
    incomplete.add("I", "m", id="mass")
    assert "not complete" in str(check_model(incomplete, mass_spring_damper()))
