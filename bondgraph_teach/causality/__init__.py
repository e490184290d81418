"""Causality: the Karnopp–Rosenberg sequential causality assignment procedure and its rules.

* :mod:`.rules`: where each element puts its strokes, and which strokes break a rule;
* :mod:`.propagation`: the junction and two-port rules applied after each decision;
* :mod:`.procedure`: the procedure's steps (source ... causal loop check), with backtracking;
* :mod:`.loops`: who computes what, and the search for causal loops;
* :mod:`.trace`, :mod:`.result`: the steps as a table, and the result.
"""

from ..core import pipeline
from .loops import Variable, computed_variables, find_causal_loops
from .procedure import assign_causality
from .result import CausalityResult
from .rules import (
    Violation,
    integral_end,
    rule_violations,
    source_end,
    storage_split,
)
from .trace import RULES, Step, Trace

pipeline.provide("assign_causality", assign_causality)

__all__ = ["RULES", "CausalityResult", "Step", "Trace", "Variable", "Violation",
           "assign_causality", "computed_variables", "find_causal_loops", "integral_end",
           "rule_violations", "source_end", "storage_split"]
