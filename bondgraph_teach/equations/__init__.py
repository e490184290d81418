"""State equations: element laws, the derivation, loops, derivative causality, outputs and
the energy balance, with the linear fast path."""

from ..core import pipeline
from .derivation import (
    DerivationStep,
    EnergyBalance,
    StateEquations,
    bond_symbol,
    dot_latex,
    energy_balance,
    rate_symbol,
    state_equations,
)

pipeline.provide("state_equations", state_equations)

__all__ = ["DerivationStep", "EnergyBalance", "StateEquations", "bond_symbol", "dot_latex",
           "energy_balance", "rate_symbol", "state_equations"]
