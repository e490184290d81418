"""What callers hand an analysis (``analysis.arguments``), mode records and the edge cases of
the linear model: shapes, names, indices, grids, callables, initial states, empty models."""

from __future__ import annotations

import numpy as np
import pytest

from bondgraph_teach.analysis import LinearModel, Mode
from bondgraph_teach.analysis.arguments import (
    as_keys,
    index_of,
    initial_state,
    names,
    sample_callable,
    shaped,
    time_grid,
)
from bondgraph_teach.core.errors import ParameterError


def test_shaped_accepts_scalars_and_flat_vectors_where_unambiguous():
    assert shaped(2.0, "D", 1, 1, "outputs x inputs").tolist() == [[2.0]]
    assert shaped([1.0, 2.0, 3.0, 4.0], "C", 2, 2, "outputs x states").tolist() == [
        [1.0, 2.0], [3.0, 4.0]]
    assert shaped(np.zeros((0,)), "B", 0, None, "states x inputs").shape == (0, 1)
    assert shaped(np.zeros((0, 3)), "B", 0, None, "states x inputs").shape == (0, 3)
    with pytest.raises(ParameterError, match="matrix B must be 2 x m"):
        shaped([[1.0, 2.0, 3.0]], "B", 2, None, "states x inputs")


def test_names_indices_and_keys():
    assert names(["a", "b"], 2, "x", "state") == ("a", "b")
    with pytest.raises(ParameterError, match="2 state names expected, got 1"):
        names(["a"], 2, "x", "state")
    with pytest.raises(ParameterError, match=r"repeated output names: \['y'\]"):
        names(["y", "y"], 2, "y", "output")
    assert index_of(("a", "b", "c"), -3, "input") == 0
    for bad in (3, -4, True, 1.0):
        with pytest.raises(ParameterError, match="input index"):
            index_of(("a", "b", "c"), bad, "input")
    assert as_keys("z") == ["z"] and as_keys(2) == [2] and as_keys(("a", 1)) == ["a", 1]


def test_time_grids_must_be_finite_non_empty_and_increasing():
    with pytest.raises(ParameterError, match="empty"):
        time_grid([])
    with pytest.raises(ParameterError, match="increasing"):
        time_grid([0.0, 0.0])
    with pytest.raises(ParameterError, match="time grid t must be finite"):
        time_grid([0.0, np.inf])


def test_callables_are_sampled_vectorised_or_point_by_point():
    t = np.array([0.0, 1.0, 2.0])
    calls = []

    def scalar_only(tk):
        calls.append(tk)
        return float(tk) ** 2  # float() of an array raises: sampled point by point

    assert sample_callable(scalar_only, t, 1).ravel().tolist() == [0.0, 1.0, 4.0]
    assert calls[-3:] == [0.0, 1.0, 2.0]
    with pytest.raises(ParameterError, match="must return 2 value"):
        sample_callable(lambda tk: [1.0, 2.0, 3.0], t, 2)


def test_initial_states_by_name_or_array():
    assert initial_state(("p", "q"), None).tolist() == [0.0, 0.0]
    assert initial_state(("p", "q"), [1, 2]).tolist() == [1.0, 2.0]
    with pytest.raises(ParameterError, match="x0 must have 2 values"):
        initial_state(("p", "q"), [1.0])
    with pytest.raises(ParameterError, match=r"x0\[q\] must be a number"):
        initial_state(("p", "q"), {"q": "1"})


def test_mode_repr_says_kind_frequency_and_label():
    mode = Mode(-1 + 2j, 0.356, 0.318, 0.447, True, np.array([1, 0.5j]), "bounce", "p_z")
    text = repr(mode)
    assert text.startswith("Mode(oscillatory, f = 0.356 Hz, zeta = 0.447")
    assert "dominant p_z" in text and "'bounce'" in text
    assert repr(Mode(-3.0, 0.48, 0.0, 1.0, False, np.ones(1))).startswith("Mode(real pole")


def test_a_model_without_states_is_a_pure_gain():
    gain = LinearModel(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[3.0]])
    assert gain.modes() == [] and gain.natural_frequencies().size == 0
    assert gain.mode_shapes().shape == (0, 0)
    assert gain.frequency_response([0.0, 10.0]).tolist() == [3.0, 3.0]
    response = gain.time_response([0.0, 1.0], [1.0, 2.0])
    assert response.y.ravel().tolist() == [3.0, 6.0]
    assert gain.mean_square_response(1.0)["y0"] == np.inf


def test_scalar_matrices_constant_inputs_and_wrong_input_shapes():
    model = LinearModel(-1.0, 1.0, states=["x"])
    steady = model.time_response(np.linspace(0.0, 30.0, 301), 2.0)
    assert steady["x"][-1] == pytest.approx(2.0, rel=1e-12)
    with pytest.raises(ParameterError, match=r"= \(3, 1\), got \(3, 2\)"):
        model.time_response([0.0, 1.0, 2.0], np.ones((3, 2)))
    with pytest.raises(ParameterError, match="matrix A must be square"):
        LinearModel([1.0, 2.0], [[1.0], [1.0]])


def test_an_undamped_mode_the_output_sees_is_inf_at_its_frequency_only():
    model = LinearModel([[0.0, 1.0], [-4 * np.pi**2, 0.0]], [[0.0], [1.0]])  # 1 Hz, undamped
    H = model.frequency_response([1.0, 2.0], 0, 0)
    assert H[0] == np.inf
    assert H[1] == pytest.approx(1.0 / (4 * np.pi**2 - 16 * np.pi**2))


def test_the_road_filter_corner_is_validated_by_the_shared_validator():
    from bondgraph_teach.vehicles import quarter_car_2dof
    from bondgraph_teach.vehicles.ride_random import random_road_model

    with pytest.raises(ParameterError, match="n_min must be positive, got -1.0 cycles/m"):
        random_road_model(quarter_car_2dof(), 20.0, n_min=-1)
