"""The one reader of expression text: Python's ``ast`` parses it, an explicit whitelist builds it.

Nothing is ever evaluated: a string becomes a SymPy expression only through the node types
below (numbers, names, ``+ - * / **``, unary signs, calls of :data:`FUNCTIONS`), and every
limit (length, nesting, size of a constant power) is checked before any work is done.

>>> parse_expr("1/k_s")
1/k_s
>>> parse_expr("E*I")  # E and I are plain symbols, not Euler's number and sqrt(-1)
E*I
>>> parse_expr("c.subs(c, k)", "element spring, field param")  # doctest: +ELLIPSIS
Traceback (most recent call last):
...
bondgraph_teach.core.errors.ExpressionError: element spring, field param: 'c.subs(c, k)' is not ...
"""

from __future__ import annotations

import ast
import keyword
import math
import re
import reprlib
from collections.abc import Callable
from typing import Any

import sympy as sp
from mpmath import libmp as mlib
from sympy.printing.str import StrPrinter

from .errors import ExpressionError

MAX_LENGTH = 2_000  # characters of one expression
MAX_BRACKETS = 50  # brackets open at once (ast.parse itself fails near 200)
MAX_NODES = 1_000  # numbers, names and operations in one expression
MAX_NESTING = 50  # powers, functions and brackets inside one another
MAX_EXPONENT = 1_000  # |numerator| and denominator of a numeric exponent
# Decimal digits of any number met while reading (1e-308 as an exact decimal has 309), and of
# all numbers raised to a power together: SymPy factors a rational base under a root, 14 ms
# for a 400-digit number, so 2,000 characters of sqrt(10**399 + k) terms would take seconds.
MAX_DIGITS = 330
MAX_POWER_DIGITS = 10_000

NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
_SIMPLE = re.compile(r"^\s*(?P<inverse>1\s*/\s*)?(?P<name>[A-Za-z_][A-Za-z0-9_]*)\s*$")
_INTEGER = re.compile(r"^[0-9]+$")
_DECIMAL = re.compile(r"^(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE](?P<exp>[+-]?[0-9]+))?$")
_ALLOWED_TEXT = re.compile(r"^[\x20-\x7e]*$")

# name: (function, fewest arguments, most arguments). Every other name is a plain symbol.
FUNCTIONS: dict[str, tuple[Callable[..., sp.Expr], int, int]] = {
    **{name: (getattr(sp, name), 1, 1) for name in
       "sin cos tan atan exp sqrt Abs sign tanh sinh cosh asin acos".split()},
    "abs": (sp.Abs, 1, 1),
    "log": (sp.log, 1, 2),
    "atan2": (sp.atan2, 2, 2),
    "Min": (sp.Min, 1, 20),
    "Max": (sp.Max, 1, 20),
}

_REFUSED_SYNTAX = {
    ast.Attribute: "attribute access ('.') is not allowed",
    ast.Subscript: "subscripts ('[...]') are not allowed",
    ast.Lambda: "lambda is not allowed",
    ast.JoinedStr: "f-strings are not allowed",
    ast.Compare: "comparisons are not allowed",
    ast.BoolOp: "'and' / 'or' are not allowed",
    ast.IfExp: "'if ... else' is not allowed",
    ast.NamedExpr: "':=' is not allowed",
    ast.Starred: "'*' unpacking is not allowed",
    ast.Tuple: "a list of values (a comma) is not one expression",
    ast.List: "lists are not allowed",
    ast.Set: "sets are not allowed",
    ast.Dict: "dictionaries are not allowed",
    ast.ListComp: "comprehensions are not allowed",
    ast.SetComp: "comprehensions are not allowed",
    ast.DictComp: "comprehensions are not allowed",
    ast.GeneratorExp: "comprehensions are not allowed",
    ast.Await: "await is not allowed",
    ast.Yield: "yield is not allowed",
    ast.YieldFrom: "yield is not allowed",
    ast.Slice: "slices are not allowed",
    ast.FormattedValue: "f-strings are not allowed",
}
_OPERATORS: dict[type, Callable[[sp.Expr, sp.Expr], sp.Expr]] = {
    ast.Add: lambda a, b: a + b,
    ast.Sub: lambda a, b: a - b,
    ast.Mult: lambda a, b: a * b,
    ast.Div: lambda a, b: a / b,
}
_OPERATOR_HINTS = {
    ast.BitXor: "'^' is not a power here: write ** (k**2)",
    ast.FloorDiv: "'//' is not allowed: write /",
    ast.Mod: "'%' is not allowed",
    ast.MatMult: "'@' is not allowed",
}
_UNDEFINED = (sp.zoo, sp.nan, sp.oo, -sp.oo)

_short = reprlib.Repr()
_short.maxstring, _short.maxother, _short.maxlevel = 80, 80, 3


def shown(value: Any) -> str:
    """A short, safe ``repr`` of any value for a message (long or deep values are cut).

    >>> shown("x" * 200)[:12], len(shown("x" * 200)) < 90
    ("'xxxxxxxxxxx", True)
    """
    try:
        return _short.repr(value)
    except Exception:  # a hostile __repr__ must not replace the message
        return f"<{type(value).__name__}>"


def is_name(text: object) -> bool:
    """True when ``text`` is an ASCII identifier that can name an element, bond or symbol."""
    return isinstance(text, str) and bool(NAME.match(text)) and not keyword.iskeyword(text)


def symbol(name: str) -> sp.Symbol:
    """The SymPy symbol of a parameter, state or input name (real-valued)."""
    return sp.Symbol(name, real=True)


class _Refused(Exception):
    """Why a text was refused; turned into an :class:`ExpressionError` naming the place."""


def parse_expr(text: str | sp.Expr | float | int, where: str = "expression") -> sp.Expr:
    """Read a parameter, law or answer: every name a plain real symbol, nothing evaluated.

    ``where`` names the place in the messages (``"element spring: parameter"``).

    >>> parse_expr("sqrt(k)*cos(theta) + 0.5")
    sqrt(k)*cos(theta) + 1/2
    >>> parse_expr("10**10**8")  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ExpressionError: expression: '10**10**8' is not ...
    """
    if isinstance(text, sp.Basic):
        return checked_expression(text, where)
    if isinstance(text, bool) or not isinstance(text, (str, int, float)):
        raise ExpressionError(f"{where}: expected a name or an expression string, "
                              f"got {shown(text)}")
    if isinstance(text, int):
        return sp.Integer(text)
    if isinstance(text, float):
        if not math.isfinite(text):
            raise ExpressionError(f"{where}: {text!r} is not a finite number")
        return sp.Float(text)
    simple = _SIMPLE.match(text) if len(text) <= MAX_LENGTH else None
    if simple and is_name(simple["name"]) and simple["name"] not in FUNCTIONS:
        name = symbol(simple["name"])  # a name or 1/name, by far the most common case
        return 1 / name if simple["inverse"] else name
    try:
        return _read(text)
    except _Refused as why:
        raise ExpressionError(f"{where}: {shown(text)} is not a valid name or expression: "
                              f"{why}") from None
    except (RecursionError, MemoryError):
        raise ExpressionError(f"{where}: {shown(text)} is too large or too deeply nested "
                              "to read") from None


def checked_expression(expr: sp.Basic, where: str = "expression") -> sp.Expr:
    """A SymPy object given directly: refused when it is not a finite real expression.

    >>> checked_expression(sp.Integer(1) / 0)  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ExpressionError: expression: zoo is infinite or undefined ...
    """
    if not isinstance(expr, sp.Expr):
        raise ExpressionError(f"{where}: {shown(expr)} is not an algebraic expression")
    if any(expr.has(bad) for bad in _UNDEFINED):
        raise ExpressionError(f"{where}: {shown(expr)} is infinite or undefined (a division "
                              "by zero, log(0), oo or nan); give a finite value")
    if expr.has(sp.I):
        raise ExpressionError(f"{where}: {shown(expr)} contains the imaginary unit; "
                              "parameters and laws are real")
    return expr


def _read(text: str) -> sp.Expr:
    _check_text(text)
    try:
        tree = ast.parse(text.strip(), mode="eval")
    except SyntaxError as exc:
        raise _Refused(_syntax_hint(text, exc)) from None
    except ValueError as exc:  # e.g. a NUL byte
        raise _Refused(str(exc)) from None
    nodes = sum(1 for node in ast.walk(tree) if isinstance(node, ast.expr))
    if nodes > MAX_NODES:
        raise _Refused(f"it has {nodes} terms and operations; the limit is {MAX_NODES}")
    expr = _build(tree.body, text.strip())
    if not isinstance(expr, sp.Expr):
        raise _Refused("it is not an algebraic expression")
    if any(expr.has(bad) for bad in _UNDEFINED):
        raise _Refused("it is infinite or undefined (a division by zero, or log(0)?)")
    return expr


def _check_text(text: str) -> None:
    if not text.strip():
        raise _Refused("it is empty")
    if len(text) > MAX_LENGTH:
        raise _Refused(f"it is {len(text)} characters long; the limit is {MAX_LENGTH}")
    if not _ALLOWED_TEXT.match(text):
        bad = next(c for c in text if not _ALLOWED_TEXT.match(c))
        raise _Refused(f"the character {bad!r} is not allowed (names are ASCII letters, "
                       "digits and _; no tabs or line breaks)")
    depth = deepest = 0
    for char in text:
        depth += char in "([{"
        depth -= char in ")]}"
        deepest = max(deepest, depth)
    if deepest > MAX_BRACKETS:
        raise _Refused(f"brackets are nested {deepest} deep; the limit is {MAX_BRACKETS}")


def _syntax_hint(text: str, exc: SyntaxError) -> str:
    if re.search(r"[A-Za-z0-9_)]\s+[A-Za-z0-9_(]", text.strip()):
        return "two terms side by side (write * to multiply)"
    if text.count("(") != text.count(")"):
        return "the brackets do not match"
    return f"it is not valid syntax ({exc.msg})"


def _build(root: ast.expr, source: str) -> sp.Expr:
    """Build the expression bottom-up with an explicit stack (no recursion, any depth)."""
    done: dict[int, tuple[sp.Expr, int]] = {}
    budget = [MAX_POWER_DIGITS]  # digits of numbers raised to a power, left to spend
    stack: list[tuple[ast.AST, bool]] = [(root, False)]
    while stack:
        node, ready = stack.pop()
        children = _children(node)
        if not ready and children:
            stack.append((node, True))
            stack.extend((child, False) for child in reversed(children))
            continue
        built = [done.pop(id(c)) for c in children]
        depth = max((d + _adds_depth(node, c) for c, (_, d) in zip(children, built,
                                                                    strict=True)), default=0)
        if depth > MAX_NESTING:
            raise _Refused(f"powers and functions are nested more than {MAX_NESTING} deep")
        value = _node_value(node, [value for value, _ in built], source, budget)
        _check_digits(value)
        done[id(node)] = (value, depth)
    return done[id(root)][0]


def _check_digits(value: sp.Expr) -> None:
    if value.is_Rational and _digits(value) > MAX_DIGITS:
        raise _Refused(f"a number in it has about {_digits(value):.0f} digits (the limit is "
                       f"{MAX_DIGITS})")


def _digits(number: sp.Rational) -> float:
    return math.log10(max(abs(int(number.p)), int(number.q), 1)) + 1


def _adds_depth(node: ast.AST, child: ast.AST) -> int:
    """0 where SymPy flattens the child into its parent (sums, products, signs), else 1."""
    if isinstance(node, ast.UnaryOp) or isinstance(child, ast.UnaryOp):
        return 0
    group = {ast.Add: 1, ast.Sub: 1, ast.Mult: 2, ast.Div: 2}
    if isinstance(node, ast.BinOp) and isinstance(child, ast.BinOp):
        return int(group.get(type(node.op)) is None
                   or group.get(type(node.op)) != group.get(type(child.op)))
    return 1


def _children(node: ast.AST) -> list[ast.expr]:
    if isinstance(node, ast.BinOp):
        return [node.left, node.right]
    if isinstance(node, ast.UnaryOp):
        return [node.operand]
    if isinstance(node, ast.Call) and _call_is_allowed(node):
        return list(node.args)
    return []


def _call_is_allowed(node: ast.Call) -> bool:
    return (isinstance(node.func, ast.Name) and node.func.id in FUNCTIONS and not node.keywords
            and not any(isinstance(a, ast.Starred) for a in node.args))


def _node_value(node: ast.AST, args: list[sp.Expr], source: str, budget: list[float]
                ) -> sp.Expr:
    if isinstance(node, ast.Constant):
        return _number(node, source)
    if isinstance(node, ast.Name):
        if node.id in FUNCTIONS:
            raise _Refused(f"{node.id} is a function: call it, e.g. {node.id}(x)")
        return symbol(node.id)
    if isinstance(node, ast.UnaryOp):
        if isinstance(node.op, ast.USub):
            return -args[0]
        if isinstance(node.op, ast.UAdd):
            return args[0]
        raise _Refused("'not' and '~' are not allowed")
    if isinstance(node, ast.BinOp):
        return _binary(node.op, *args, budget)
    if isinstance(node, ast.Call):
        for number in (a for a in args if a.is_Rational):
            _spend(budget, number)
        return _call(node, args)
    raise _Refused(_REFUSED_SYNTAX.get(type(node), f"{type(node).__name__} is not allowed"))


def _number(node: ast.Constant, source: str) -> sp.Expr:
    value = node.value
    written = ast.get_source_segment(source, node) or ""
    if isinstance(value, bool) or value is None or value is Ellipsis:
        raise _Refused(f"{written or value!r} is not a number")
    if isinstance(value, complex):
        raise _Refused(f"{written} is an imaginary number; I is a plain symbol, "
                       "and parameters are real")
    if isinstance(value, (str, bytes)):
        raise _Refused("text in quotes is not allowed")
    if isinstance(value, int):
        if not _INTEGER.match(written):
            raise _Refused(f"{written} is not a decimal number (no 0x, 0o, 0b or _)")
        return sp.Integer(value)
    decimal = _DECIMAL.match(written)
    if not decimal:
        raise _Refused(f"{written} is not a decimal number (no _ inside numbers)")
    if decimal["exp"] and abs(int(decimal["exp"])) > MAX_DIGITS:
        raise _Refused(f"{written} is too large or too small (the exponent after e is "
                       f"limited to {MAX_DIGITS})")
    return sp.Rational(written)  # the exact decimal, as written


def _binary(op: ast.operator, left: sp.Expr, right: sp.Expr, budget: list[float]) -> sp.Expr:
    if isinstance(op, ast.Pow):
        _check_power(left, right, budget)
        return left**right
    if type(op) not in _OPERATORS:
        raise _Refused(_OPERATOR_HINTS.get(type(op), f"the operator {type(op).__name__} is "
                                           "not allowed"))
    if isinstance(op, ast.Div) and right.is_zero:
        raise _Refused("it divides by zero")
    return _OPERATORS[type(op)](left, right)


def _check_power(base: sp.Expr, exponent: sp.Expr, budget: list[float]) -> None:
    """Refuse ``10**10**8`` and kin before SymPy starts computing them."""
    if not exponent.is_Rational:
        return
    p, q = int(exponent.p), int(exponent.q)
    if abs(p) > MAX_EXPONENT or q > MAX_EXPONENT:
        raise _Refused(f"the exponent {shown(exponent)} is too large (the limit is "
                       f"{MAX_EXPONENT})")
    if base.is_zero and p < 0:
        raise _Refused("it divides by zero (0 to a negative power)")
    if base.is_Rational:
        digits = (_digits(base) - 1) * abs(p) / q
        if digits > MAX_DIGITS:
            raise _Refused(f"the number {shown(base)}**{shown(exponent)} would have about "
                           f"{digits:.0f} digits (the limit is {MAX_DIGITS})")
        _spend(budget, base)


def _spend(budget: list[float], number: sp.Rational) -> None:
    budget[0] -= _digits(number)
    if budget[0] < 0:
        raise _Refused(f"it applies powers or functions to too many large numbers (more "
                       f"than {MAX_POWER_DIGITS} digits in all)")


def _call(node: ast.Call, args: list[sp.Expr]) -> sp.Expr:
    if not isinstance(node.func, ast.Name):
        if isinstance(node.func, ast.Attribute):
            raise _Refused(_REFUSED_SYNTAX[ast.Attribute])
        raise _Refused("only named functions may be called ("
                       + ", ".join(sorted(FUNCTIONS)) + ")")
    name = node.func.id
    if name not in FUNCTIONS:
        raise _Refused(f"{name} is not a known function (known: {', '.join(sorted(FUNCTIONS))}); "
                       f"to multiply write {name}*(...)")
    if node.keywords:
        raise _Refused(f"{name}: keyword arguments are not allowed")
    if any(isinstance(a, ast.Starred) for a in node.args):
        raise _Refused(f"{name}: '*' unpacking is not allowed")
    function, fewest, most = FUNCTIONS[name]
    if not fewest <= len(args) <= most:
        wanted = str(fewest) if fewest == most else f"{fewest} to {most}"
        raise _Refused(f"{name} takes {wanted} argument(s), not {len(args)}")
    try:
        return function(*args)
    except (TypeError, ValueError, ArithmeticError) as exc:
        raise _Refused(f"{name}: {type(exc).__name__}") from None


class _FileText(StrPrinter):
    """SymPy's text form, with floats written repr-exact and Euler's number as exp(1)."""

    def _print_Float(self, expr: sp.Float) -> str:
        if expr._prec <= 53:
            return repr(float(expr))
        return mlib.to_str(expr._mpf_, mlib.prec_to_dps(expr._prec) + 2)

    def _print_Exp1(self, expr: sp.Expr) -> str:
        return "exp(1)"


_FUNCTION_CLASSES = tuple({f for f, _, _ in FUNCTIONS.values() if isinstance(f, type)})


def expression_text(expr: sp.Expr, where: str = "expression") -> str:
    """The text of ``expr`` that :func:`parse_expr` reads back with the same meaning.

    >>> expression_text(sp.Float(0.1) * symbol("k") + sp.E)
    '0.1*k + exp(1)'
    >>> expression_text(2 * sp.pi * symbol("f"))  # doctest: +ELLIPSIS
    Traceback (most recent call last):
    ...
    bondgraph_teach.core.errors.ExpressionError: expression: contains the number pi, ...
    """
    for node in sp.preorder_traversal(checked_expression(expr, where)):
        _check_writable(node, where)
    text = _FileText({"order": None}).doprint(expr)
    exact = expr.xreplace({f: sp.Rational(_FileText()._print_Float(f))
                           for f in expr.atoms(sp.Float)})
    exact = exact.xreplace({s: symbol(s.name) for s in exact.free_symbols})
    if parse_expr(text, where) != exact:
        raise ExpressionError(f"{where}: {shown(expr)} cannot be written as text that reads "
                              "back the same; give it as a string")
    return text


def _check_writable(node: sp.Basic, where: str) -> None:
    if isinstance(node, sp.Symbol):
        if not is_name(node.name) or node.name in FUNCTIONS:
            raise ExpressionError(f"{where}: the symbol {shown(node.name)} cannot be written "
                                  "(a name is ASCII letters, digits and _, not a function name)")
    elif isinstance(node, sp.NumberSymbol) and not isinstance(node, type(sp.E)):
        raise ExpressionError(
            f"{where}: contains the number {node}, which bg-neutral-1 has no name for (a name "
            f"{str(node)!r} in a file is a plain symbol); give its value as a number or make it "
            "a parameter")
    elif isinstance(node, _FUNCTION_CLASSES):
        return
    elif isinstance(node, sp.Function):
        raise ExpressionError(f"{where}: the function {type(node).__name__} cannot be written "
                              f"(known: {', '.join(sorted(FUNCTIONS))})")
    elif not isinstance(node, (sp.Add, sp.Mul, sp.Pow, sp.Number, sp.Symbol, type(sp.E))):
        raise ExpressionError(f"{where}: {type(node).__name__} cannot be written in "
                              "bg-neutral-1")


__all__ = ["FUNCTIONS", "MAX_LENGTH", "checked_expression", "expression_text", "is_name",
           "parse_expr", "shown", "symbol"]
