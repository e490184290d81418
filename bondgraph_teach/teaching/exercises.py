"""Checkers for classroom exercises: compare a student's answer with what the package derives.

Each checker returns a :class:`Feedback`: one or two sentences saying that the answer is right,
or what is wrong and a hint. It is ``True`` when the answer is right, prints as text and renders
as a green or red box in a notebook. A checker never raises on a student's answer: a missing,
malformed or misspelt answer gets a message that says what to give instead.

* :func:`check_causality` -- causal strokes (any valid assignment is accepted);
* :func:`check_states` -- which energy variables are the states;
* :func:`check_state_equations` -- the right-hand sides d(states)/dt, row by row;
* :func:`check_expression` -- one symbolic expression;
* :func:`check_number` -- a number, with a relative tolerance;
* :func:`check_matrix` -- a symbolic or numeric matrix (A, B, ...), entry by entry.

The checkers live in :mod:`.causal`, :mod:`.symbolic` and :mod:`.numeric`; the answers are
read by :mod:`.answers` and the result is a :mod:`.feedback`. This module gathers them under
the name the chapters import.

>>> from bondgraph_teach.teaching.examples import mass_spring_damper
>>> g = mass_spring_damper()
>>> bool(check_state_equations(g, ["F - k*q_spring - c*p_mass/m", "p_mass/m"]))
True
>>> print(check_number(1.2, 1.0))
Not yet. Too high by 20 % (you gave 1.2; the tolerance is 1 %).
"""

from __future__ import annotations

from .causal import check_causality, check_states
from .feedback import Feedback
from .numeric import check_matrix, check_number
from .symbolic import check_expression, check_state_equations

__all__ = [
    "Feedback",
    "check_causality",
    "check_expression",
    "check_matrix",
    "check_number",
    "check_state_equations",
    "check_states",
]
