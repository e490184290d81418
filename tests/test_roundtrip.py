"""Round trips through the file: floats repr-exact, SymPy numbers with their meaning, nothing
dropped silently; ``save`` atomic and never writing what ``load`` would refuse.
"""

from __future__ import annotations

import json
import math
import os
import stat

import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

import bondgraph_teach as bgt
from bondgraph_teach import examples
from bondgraph_teach.core.elements import symbol

finite_floats = st.floats(allow_nan=False, allow_infinity=False)


def resaved(g: bgt.BondGraph, tmp_path) -> bgt.BondGraph:
    path = tmp_path / "graph.json"
    bgt.save(g, path)
    h = bgt.load(path)
    assert h.to_dict() == g.to_dict() == json.loads(path.read_text(encoding="utf-8"))
    return h


def with_damper(param) -> bgt.BondGraph:
    g = examples.mass_spring_damper()
    g.add("R", param, id="extra")
    g.connect("J", "extra")
    return g


@settings(max_examples=200, deadline=None)
@given(x=finite_floats)
def test_a_float_parameter_comes_back_to_the_last_bit(x, tmp_path_factory):
    h = resaved(with_damper(x), tmp_path_factory.mktemp("float"))
    assert float(h["extra"].param) == x
    assert math.copysign(1, float(h["extra"].param)) == math.copysign(1, x) or x == 0


@settings(max_examples=100, deadline=None)
@given(x=finite_floats.filter(lambda v: v != 0), p=st.integers(-10**6, 10**6),
       q=st.integers(1, 10**6))
def test_floats_and_rationals_inside_an_expression_keep_their_values(x, p, q, tmp_path_factory):
    k, m = symbol("k"), symbol("m")
    param = sp.Float(x) * k + sp.Rational(p, q) * m
    h = resaved(with_damper(param), tmp_path_factory.mktemp("expr"))
    # independent of the writer: each float as its shortest repr, read as an exact decimal
    assert h["extra"].param == sp.Rational(repr(x)) * k + sp.Rational(p, q) * m


def test_one_third_as_a_float_keeps_every_digit(tmp_path):
    h = resaved(with_damper(1 / 3), tmp_path)
    assert h.to_dict()["elements"][-1]["param"] == "0.3333333333333333" == repr(1 / 3)
    assert float(h["extra"].param) == 1 / 3
    assert with_damper(0.1).to_dict()["elements"][-1]["param"] == "0.1"


def test_a_float_of_more_precision_keeps_its_digits(tmp_path):
    x = sp.Float("0.1", 40)
    h = resaved(with_damper(x * symbol("k")), tmp_path)
    value = h["extra"].param / symbol("k")
    assert abs(value - x) < sp.Float("1e-40", 50)


@pytest.mark.parametrize("number", [sp.E, sp.E * symbol("k"), sp.exp(2) / symbol("m"),
                                    sp.sqrt(2) * symbol("k"), sp.Rational(1, 3)])
def test_sympy_numbers_with_a_file_form_keep_their_meaning(number, tmp_path):
    h = resaved(with_damper(number), tmp_path)
    assert h["extra"].param == number  # Euler's number comes back as exp(1), not a symbol E


@pytest.mark.parametrize("number, name", [(2 * sp.pi * symbol("f"), "pi"),
                                          (sp.EulerGamma, "EulerGamma"),
                                          (sp.GoldenRatio * symbol("k"), "GoldenRatio")])
def test_constants_the_format_has_no_name_for_are_refused(number, name, tmp_path):
    g = with_damper(number)
    path = tmp_path / "graph.json"
    with pytest.raises(bgt.FormatError, match=f"element extra, field param: contains the number "
                                              f"{name}, which bg-neutral-1 has no name for"):
        bgt.save(g, path)
    assert not path.exists()


def test_names_e_and_pi_in_a_file_stay_plain_symbols(tmp_path):
    h = resaved(with_damper("E*pi"), tmp_path)
    assert h["extra"].param == symbol("E") * symbol("pi")


def test_a_symbol_without_assumptions_becomes_the_real_symbol_the_file_gives_back(tmp_path):
    h = resaved(with_damper(sp.Symbol("b2") * 2), tmp_path)
    assert h["extra"].param == 2 * symbol("b2")
    assert with_damper(sp.Symbol("b2"))["extra"].param == symbol("b2")


def test_an_edited_parameter_is_saved_with_its_new_value(tmp_path):
    g = examples.mass_spring_damper()
    g["damper"].param = sp.Float(0.25) * symbol("c")
    assert resaved(g, tmp_path)["damper"].param == symbol("c") / 4


@pytest.mark.parametrize("field, hint", [("lable", "did you mean 'label'"),
                                         ("Param", "did you mean 'param'"),
                                         ("colour", "bg-neutral-1 knows id, type")])
def test_unknown_fields_are_refused_with_a_hint(field, hint):
    doc = examples.mass_spring_damper().to_dict()
    doc["elements"][0][field] = "x"
    with pytest.raises(bgt.FormatError, match=f"element force: unknown field '{field}'.*{hint}"):
        bgt.BondGraph.from_dict(doc)
    doc = examples.mass_spring_damper().to_dict()
    doc["bonds"][0]["weight"] = 1
    with pytest.raises(bgt.FormatError, match="bond b1: unknown field 'weight'"):
        bgt.BondGraph.from_dict(doc)


# -- atomic saves -----------------------------------------------------------------------------
def test_a_failed_write_leaves_the_old_file_intact(tmp_path, monkeypatch):
    path = tmp_path / "graph.json"
    bgt.save(examples.series_rlc(), path)
    before = path.read_bytes()

    def disk_full(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", disk_full)
    with pytest.raises(bgt.FormatError, match="graph.json: not written .No space left on "
                                              "device.; the old file, if any, is unchanged"):
        bgt.save(examples.quarter_car_2dof(), path)
    assert path.read_bytes() == before
    assert [p.name for p in tmp_path.iterdir()] == ["graph.json"]  # no temporary file left


def test_a_graph_load_would_refuse_is_not_written(tmp_path):
    path = tmp_path / "graph.json"
    bgt.save(examples.series_rlc(), path)
    before = path.read_bytes()
    g = examples.series_rlc()
    g.add("R", "r2", id="loose")  # a one-port with no bond
    with pytest.raises(bgt.FormatError, match="not written, because it could not be loaded "
                                              "back: element loose: an R is a one-port"):
        bgt.save(g, path)
    g = examples.series_rlc()
    g.add("R", "r2", id="odd", label=7)
    g.connect("J", "odd")
    with pytest.raises(bgt.FormatError, match="element odd: label must be a string"):
        bgt.save(g, path)
    assert path.read_bytes() == before


def test_saving_keeps_the_file_mode_and_writes_through_a_link(tmp_path):
    path = tmp_path / "graph.json"
    bgt.save(examples.series_rlc(), path)
    os.chmod(path, 0o640)
    link = tmp_path / "link.json"
    link.symlink_to(path)
    bgt.save(examples.two_tanks(), link)
    assert link.is_symlink() and stat.S_IMODE(path.stat().st_mode) == 0o640
    assert bgt.load(path).to_dict() == examples.two_tanks().to_dict()


def test_saving_into_a_missing_folder_names_the_path(tmp_path):
    with pytest.raises(bgt.FormatError, match="cannot be written .* check that the folder"):
        bgt.save(examples.series_rlc(), tmp_path / "missing" / "graph.json")


def test_declared_inputs_are_not_silently_dropped(tmp_path):
    g = examples.mass_spring_damper()
    g.elements["force"].param = symbol("u") * symbol("F")
    g.declare_inputs("F")
    with pytest.raises(bgt.FormatError, match=r"declares its inputs \(F\), which bg-neutral-1 "
                                              "cannot store"):
        bgt.save(g, tmp_path / "graph.json")
