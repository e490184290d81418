"""Numeric analysis: the linear model (modes, frequency and time responses, mean squares),
the Pade delay, and simulation of the derived equations; one response class for both."""

from ..core import pipeline
from .delay import cascade, pade_delay
from .linear import LinearModel
from .mean_square import MeanSquare
from .modes import Mode
from .response import TimeResponse, magnitude, phase
from .simulation import CompiledEquations, SimulationError, compile_equations, simulate

pipeline.provide("linear_model", LinearModel)

__all__ = ["CompiledEquations", "LinearModel", "MeanSquare", "Mode", "SimulationError",
           "TimeResponse", "cascade", "compile_equations", "magnitude", "pade_delay", "phase",
           "simulate"]
