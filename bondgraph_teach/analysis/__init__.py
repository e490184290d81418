"""Numeric analysis: the linear model (modes, frequency and time responses, mean squares)
and simulation of the derived equations."""

from ..core import pipeline
from .linear import LinearModel, MeanSquare, Mode, TimeResponse, magnitude, phase
from .simulation import (
    CompiledEquations,
    SimulationError,
    SimulationResult,
    compile_equations,
    simulate,
)

pipeline.provide("linear_model", LinearModel)

__all__ = ["CompiledEquations", "LinearModel", "MeanSquare", "Mode", "SimulationError",
           "SimulationResult", "TimeResponse", "compile_equations", "magnitude", "phase",
           "simulate"]
