"""JavaScript for page-computed figures: a linear model's matrices as a function of its
parameters, generated from the derived state equations with SymPy's JavaScript printer.

The browser then computes modes, frequency, time and random responses itself
(``views/js/linear_kernel.js``) at every slider move, with no kernel and no network.

>>> import bondgraph_teach as bgt
>>> eq = bgt.vehicles.quarter_car_1dof().equations()
>>> code = model_javascript(eq)
>>> code.startswith("(function (p) {") and '"m"' in code
True
"""

from __future__ import annotations

import json
from collections.abc import Mapping, Sequence
from typing import Any

import sympy as sp
from sympy.printing.jscode import JavascriptCodePrinter

from ..core.errors import ParameterError

__all__ = ["model_javascript", "model_spec"]


class _Printer(JavascriptCodePrinter):
    """SymPy's JavaScript printer with parameters read from the object ``p`` by name."""

    def __init__(self, parameters: Mapping[sp.Symbol, str]):
        super().__init__({"strict": False})
        self._parameters = parameters

    def _print_Symbol(self, expr: sp.Symbol) -> str:
        if expr in self._parameters:
            return self._parameters[expr]
        return super()._print_Symbol(expr)


def _matrices(eq: Any) -> dict[str, sp.Matrix]:
    return {"A": eq.A, "B": eq.B, "C": eq.C, "D": eq.D}


def _with_integrals(mats: dict[str, sp.Matrix], names: list[str], inputs: list[str],
                    integrals: Mapping[str, str]) -> tuple[dict[str, sp.Matrix], list[str]]:
    """Append one integrator state per entry ``new name -> output or input name``: the
    integral is then an output like any other (a displacement from a velocity, exactly)."""
    A, B, C, D = mats["A"], mats["B"], mats["C"], mats["D"]
    n, k = A.rows, len(integrals)
    rows_c, rows_d = [], []
    for new, source in integrals.items():
        if source in names:
            i = names.index(source)
            rows_c.append(C.row(i))
            rows_d.append(D.row(i))
        elif source in inputs:
            rows_c.append(sp.zeros(1, n))
            rows_d.append(sp.Matrix([[1 if u == source else 0 for u in inputs]]))
        else:
            raise ParameterError(f"model_javascript: cannot integrate {source!r} (for {new!r}): "
                                 f"it is neither an output ({', '.join(names)}) nor an input")
    A2 = sp.Matrix(sp.BlockMatrix([[A, sp.zeros(n, k)],
                                   [sp.Matrix.vstack(*rows_c), sp.zeros(k, k)]]))
    B2 = sp.Matrix.vstack(B, *rows_d)
    C2 = sp.Matrix.vstack(C.row_join(sp.zeros(C.rows, k)),
                          sp.zeros(k, n).row_join(sp.eye(k)))
    D2 = sp.Matrix.vstack(D, sp.zeros(k, D.cols))
    return {"A": A2, "B": B2, "C": C2, "D": D2}, names + list(integrals)


def model_javascript(eq: Any, outputs: Sequence[str] | None = None,
                     integrals: Mapping[str, str] | None = None) -> str:
    """A JavaScript function expression ``p -> {n, m, q, A, B, C, D}`` (row-major arrays).

    ``p`` maps every parameter name of ``eq`` to a number. Common subexpressions are computed
    once (``sympy.cse``); ``integrals`` adds outputs that integrate an output or an input
    (``{"z_body": "v_body", "z_road": "v_r"}``), as extra states after the model's own;
    ``outputs`` (names) then selects rows of ``C`` and ``D`` (default all).
    """
    mats = _matrices(eq)
    names = list(eq.output_names) if hasattr(eq, "output_names") else list(eq.outputs)
    if integrals:
        mats, names = _with_integrals(mats, names, [u.name for u in eq.inputs], integrals)
    if outputs is not None:
        missing = [o for o in outputs if o not in names]
        if missing:
            raise ParameterError(f"model_javascript: unknown output {missing[0]!r}; the outputs "
                                 f"are {', '.join(names)}")
        rows = [names.index(o) for o in outputs]
        mats["C"], mats["D"] = mats["C"].extract(rows, list(range(mats["C"].cols))), \
            mats["D"].extract(rows, list(range(mats["D"].cols)))
    parameters = {s: f"p[{json.dumps(s.name)}]" for s in eq.parameters}
    printer = _Printer(parameters)
    entries = [e for M in mats.values() for e in M]
    replacements, reduced = sp.cse(entries, symbols=sp.numbered_symbols("t_"))
    lines = ["(function (p) {"]
    for sym, expr in replacements:
        lines.append(f"  const {sym} = {printer.doprint(expr)};")
    k = 0
    shapes = {}
    for key, M in mats.items():
        values = [printer.doprint(sp.Float(0) if v == 0 else v) for v in reduced[k:k + len(M)]]
        k += len(M)
        shapes[key] = M.shape
        lines.append(f"  const {key} = [{', '.join(values)}];")
    n, m = mats["B"].shape
    q = mats["C"].shape[0]
    lines.append(f"  return {{n: {n}, m: {m}, q: {q}, A: A, B: B, C: C, D: D}};")
    lines.append("})")
    return "\n".join(lines)


def model_spec(eq: Any, outputs: Sequence[str] | None = None) -> dict[str, Any]:
    """What a page figure needs besides the code: state, input, output and parameter names.

    >>> import bondgraph_teach as bgt
    >>> spec = model_spec(bgt.vehicles.quarter_car_1dof().equations())
    >>> spec["states"], spec["parameters"]
    (['q_s', 'p_z'], ['c', 'k', 'm'])
    """
    names = list(eq.output_names) if hasattr(eq, "output_names") else list(eq.outputs)
    return {
        "states": [s.name for s in eq.states],
        "inputs": [u.name for u in eq.inputs],
        "outputs": list(outputs) if outputs is not None else names,
        "parameters": [s.name for s in eq.parameters],
    }
