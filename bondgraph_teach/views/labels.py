"""The text of a bond-graph element's label, typeset as matplotlib mathtext, and its size.

>>> from bondgraph_teach.core.elements import Element, parse_expr
>>> element_label(Element("mass", "I", parse_expr("m_s")))
'I : $m_{s}$'
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from functools import lru_cache

import sympy as sp
from sympy.printing.conventions import split_super_sub

from ..core.elements import Element

__all__ = ["element_label", "expr_math", "label_sizes", "measure", "symbol_math"]

_GREEK = set("alpha beta gamma delta epsilon zeta eta theta iota kappa lambda mu nu xi pi rho "
             "sigma tau upsilon phi chi psi omega Gamma Delta Theta Lambda Xi Pi Sigma Upsilon "
             "Phi Psi Omega".split())


def symbol_math(name: str) -> str:
    """Mathtext for a symbol name: ``k_s`` -> ``k_{s}``, ``m_body`` -> upright subscript.

    >>> symbol_math("m_s"), symbol_math("omega_p"), symbol_math("m_body_front")
    ('m_{s}', '\\\\omega_{p}', 'm_{\\\\mathrm{body,front}}')
    """
    base, sup, sub = split_super_sub(name)
    text = "\\" + base if base in _GREEK else (base if len(base) == 1 else f"\\mathit{{{base}}}")
    for parts, mark in ((sub, "_"), (sup, "^")):
        if parts:
            inner = ",".join(("\\" + p if p in _GREEK else p) for p in parts)
            if any(len(p) > 1 and not p.isdigit() and p not in _GREEK for p in parts):
                inner = f"\\mathrm{{{inner}}}"
            text += f"{mark}{{{inner}}}"
    return text


def expr_math(expr: sp.Expr) -> str:
    """Inline mathtext (without ``$``) for a parameter: ``1/k_s`` -> ``1/k_{s}``.

    >>> from bondgraph_teach.core.elements import parse_expr
    >>> expr_math(parse_expr("1/k_s")), expr_math(parse_expr("a*b"))
    ('1/k_{s}', 'a b')
    """
    names = {s: symbol_math(s.name) for s in expr.free_symbols}
    text = sp.latex(expr, fold_short_frac=True, symbol_names=names)
    text = re.sub(r"\s*/\s*", "/", text)
    return text.replace("\\left(", "(").replace("\\right)", ")")


def element_label(el: Element) -> str:
    """The text drawn for an element: ``I : $m_{s}$``, ``0``, or its ``label``.

    Falls back to plain text when the mathtext would not parse.

    >>> from bondgraph_teach.core.elements import Element, parse_expr
    >>> element_label(Element("spring", "C", parse_expr("1/k_s")))
    'C : $1/k_{s}$'
    """
    if el.label:
        return el.label if _measurable(el.label) else _plain(el.label)
    if el.is_junction:
        return el.type
    text = f"{el.type} : ${expr_math(el.param)}$"
    return text if _measurable(text) else _plain(el.text())


def _plain(text: str) -> str:
    return text.replace("\\$", "$").replace("$", r"\$")


def _measurable(text: str) -> bool:
    """True when matplotlib can lay the text out (its mathtext parses)."""
    try:
        measure(text)
    except Exception:  # any mathtext error: the text is drawn plainly
        return False
    return True


@lru_cache(maxsize=4096)
def measure(text: str) -> tuple[float, float]:
    """Width and height of ``text`` in em (multiples of the font size).

    >>> w, h = measure("0"); 0.4 < w < 0.8 and 0.6 < h < 1.2
    True
    """
    from matplotlib.font_manager import FontProperties
    from matplotlib.textpath import TextToPath

    size = 100.0
    ismath = "$" in text.replace(r"\$", "")
    width, height, _ = TextToPath().get_text_width_height_descent(
        text, FontProperties(size=size), ismath=ismath)
    return (float(width) / size, float(height) / size)


def label_sizes(texts: Mapping[str, str]) -> dict[str, tuple[float, float]]:
    """The box of each label in em: the text's width plus a margin, and at least the font's
    line height (what matplotlib reports as the text's extent)."""
    return {e: (w + 0.3, max(h, 1.05) + 0.1)
            for e, (w, h) in ((e, measure(t)) for e, t in texts.items())}

