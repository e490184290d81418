"""Causality: the Karnopp–Rosenberg sequential causality assignment procedure and its rules."""

from ..core import pipeline
from .procedure import (
    RULES,
    CausalityResult,
    Step,
    Trace,
    Variable,
    assign_causality,
    computed_variables,
    find_causal_loops,
)

pipeline.provide("assign_causality", assign_causality)

__all__ = ["RULES", "CausalityResult", "Step", "Trace", "Variable", "assign_causality",
           "computed_variables", "find_causal_loops"]
