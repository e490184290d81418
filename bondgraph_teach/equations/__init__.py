"""State equations: element laws, the derivation and its two readings, loops and derivative
causality, outputs, the energy balance, with the linear fast path."""

from ..core import pipeline
from .derivation import state_equations
from .energy import EnergyBalance, energy_balance
from .readings import DerivationStep
from .result import StateEquations
from .symbols import bond_symbol, dot_latex, rate_symbol

pipeline.provide("state_equations", state_equations)

__all__ = ["DerivationStep", "EnergyBalance", "StateEquations", "bond_symbol", "dot_latex",
           "energy_balance", "rate_symbol", "state_equations"]
