"""Energy balance dH/dt = P_sources - P_dissipated on every test model.

The stored energy H is built from the storage elements, the powers from the sources and the
R elements; along the derived equations the residual must vanish. A wrong equation breaks it.
"""

from __future__ import annotations

import pytest
import sympy as sp
from test_equations import cubic_spring_graph

import bondgraph_teach as bgt
from bondgraph_teach import examples as ex
from bondgraph_teach.core.elements import symbol
from bondgraph_teach.equations import energy_balance, state_equations


def syms(names: str):
    return [symbol(n) for n in names.split()]


def mgy_graph() -> bgt.BondGraph:
    g = bgt.BondGraph("MGY")
    g.add("Se", "V", id="supply")
    g.add("1", id="E")
    g.add("I", "L", id="coil")
    g.add("R", "R", id="winding")
    g.add("MGY", "K*cos(q_x)", id="motor")
    g.add("1", id="M")
    g.add("I", "m", id="mass")
    g.add("C", "1/k", id="spring", state="q_x")
    g.chain("supply", "E", "coil")
    g.connect("E", "winding")
    g.chain("E", "motor", "M", "mass")
    g.connect("M", "spring")
    return g


def quadratic_damper_graph() -> bgt.BondGraph:
    g = ex.quarter_car_2dof()
    g.elements.pop("damper")
    g.bonds.pop("b9")
    g["J_susp_rel"].bonds.remove("b9")
    g.add("R", "c_s", id="damper", law="c_s*f_damper + c_2*f_damper*Abs(f_damper)")
    g.connect("J_susp_rel", "damper", "b9")
    return g


MODELS = {
    "series RLC": ex.series_rlc,
    "parallel RLC": ex.parallel_rlc,
    "mass-spring-damper": ex.mass_spring_damper,
    "quarter car 1 DOF": ex.quarter_car_1dof,
    "quarter car 2 DOF": ex.quarter_car_2dof,
    "DC motor and gear": ex.dc_motor_gear,
    "two tanks": ex.two_tanks,
    "two-mass chain": lambda: ex.msd_chain(2),
    "rigid masses": ex.rigid_masses,
    "lever": ex.lever,
    "gear train": ex.gear_train,
    "capacitor across a source": ex.capacitor_on_source,
    "resistor ladder": ex.resistor_ladder,
    "ladder with a capacitor": lambda: ex.resistor_ladder(capacitor=True),
    "cubic spring": cubic_spring_graph,
    "quadratic damper": quadratic_damper_graph,
    "MTF": ex.modulated_lever,
    "MGY": mgy_graph,
}


@pytest.mark.parametrize("build", MODELS.values(), ids=MODELS.keys())
def test_energy_balance_holds(build):
    eq = state_equations(build())
    balance = eq.energy_balance()
    assert balance.holds, balance.residual
    assert set(balance.source_power) == {e.id for e in eq.graph.elements_of("Se", "Sf")}
    assert set(balance.dissipated_power) == {e.id for e in eq.graph.elements_of("R")}
    assert "holds=True" in repr(balance)


def test_quarter_car_energy_by_hand():
    k_t, k_s, c_s, m_u, m_s, v_r = syms("k_t k_s c_s m_u m_s v_r")
    q_t, p_u, q_s, p_s = syms("q_tyre p_wheel q_spring p_body")
    balance = state_equations(ex.quarter_car_2dof()).energy_balance()
    H = k_t * q_t**2 / 2 + k_s * q_s**2 / 2 + p_u**2 / (2 * m_u) + p_s**2 / (2 * m_s)
    assert sp.cancel(balance.H - H) == 0
    relative = p_u / m_u - p_s / m_s
    assert sp.cancel(balance.dissipated_power["damper"] - c_s * relative**2) == 0
    assert sp.cancel(balance.source_power["road"] - k_t * q_t * v_r) == 0  # tyre force x v_r


def test_derivative_storage_counts_its_energy():
    # The second mass moves with the first: H holds m2 v**2 / 2 with v = p_mass1 / m1.
    m1, m2, k, p, q = syms("m1 m2 k p_mass1 q_spring")
    balance = state_equations(ex.rigid_masses()).energy_balance()
    v = p / m1
    assert sp.cancel(balance.H - (p**2 / (2 * m1) + m2 * v**2 / 2 + k * q**2 / 2)) == 0


def test_capacitor_on_a_source_stores_energy_from_the_input():
    V, Cap, dV = syms("V Cap dV")
    balance = state_equations(ex.capacitor_on_source()).energy_balance()
    assert balance.H == Cap * V**2 / 2
    assert balance.dHdt == Cap * V * dV
    assert balance.holds


def test_a_wrong_equation_breaks_the_balance():
    eq = state_equations(ex.mass_spring_damper())
    c, p, m = syms("c p_mass m")
    eq.rhs = eq.rhs + sp.Matrix([c * p / (2 * m), 0])  # half the damping forgotten
    balance = energy_balance(eq)
    assert not balance.holds
    assert sp.cancel(balance.residual - c * p**2 / (2 * m**2)) == 0


def test_cubic_spring_energy_is_the_integral_of_its_force():
    k, k3, q = syms("k k3 q_spring")
    balance = state_equations(cubic_spring_graph()).energy_balance()
    spring_energy = balance.H - symbol("p_mass")**2 / (2 * symbol("m"))
    assert sp.expand(spring_energy - (k * q**2 / 2 + k3 * q**4 / 4)) == 0
