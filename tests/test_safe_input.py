"""The one expression reader and the file reader: what they accept, what they refuse and how
the message names the place; the package's source reads text through that reader only.
"""

from __future__ import annotations

import ast
import codecs
import json
from pathlib import Path

import pytest
import sympy as sp

import bondgraph_teach as bgt
from bondgraph_teach import examples
from bondgraph_teach.core import expressions, format
from bondgraph_teach.core.elements import symbol
from bondgraph_teach.core.errors import ExpressionError
from bondgraph_teach.core.expressions import parse_expr

PACKAGE = Path(bgt.__file__).parent
k, m, a, b = (symbol(n) for n in ("k", "m", "a", "b"))


# -- what the reader builds -------------------------------------------------------------------
@pytest.mark.parametrize("text, expected", [
    ("1/k", 1 / k),
    ("k*m + a/b", k * m + a / b),
    ("-k**2", -(k**2)),
    ("+k", k),
    ("k**-1", 1 / k),
    ("0.1*k", sp.Rational(1, 10) * k),  # the exact decimal, as written
    ("1e3*k", 1000 * k),
    ("2.5E-2", sp.Rational(1, 40)),
    (".5", sp.Rational(1, 2)),
    ("sqrt(k/m)", sp.sqrt(k / m)),
    ("abs(k) + Abs(m)", sp.Abs(k) + sp.Abs(m)),
    ("atan2(a, b)", sp.atan2(a, b)),
    ("log(k, 2)", sp.log(k, 2)),
    ("Max(a, b, k)", sp.Max(a, b, k)),
    ("exp(1)", sp.E),
    ("E*I*S*N*pi", symbol("E") * symbol("I") * symbol("S") * symbol("N") * symbol("pi")),
    ("zoo + nan + oo", symbol("zoo") + symbol("nan") + symbol("oo")),  # names, not values
    ("__import__", symbol("__import__")),
    ("(((k)))", k),
])
def test_the_reader_builds_the_expression_a_hand_derivation_gives(text, expected):
    assert parse_expr(text) == expected
    assert all(s.is_real for s in parse_expr(text).free_symbols)


@pytest.mark.parametrize("text, reason", [
    ("2j", "imaginary number; I is a plain symbol"),
    ("0x10", "not a decimal number"),
    ("1_000", "not a decimal number"),
    ("c.evalf()", r"attribute access \('.'\)"),
    ("c.subs(c, k)", "attribute access"),
    ("a[0]", "subscripts"),
    ("sin(x=1)", "keyword arguments"),
    ("lambda: 1", "lambda"),
    ("f'{k}'", "f-strings"),
    ("a < b", "comparisons"),
    ("a and b", "'and' / 'or'"),
    ("True", "is not a number"),
    ("'k'", "text in quotes"),
    ("k^2", r"write \*\* \(k\*\*2\)"),
    ("a b", r"write \* to multiply"),
    ("1/(k", "the brackets do not match"),
    ("m(k)", r"m is not a known function .* to multiply write m\*\(...\)"),
    ("sin", r"sin is a function: call it, e.g. sin\(x\)"),
    ("sin(a, b)", r"sin takes 1 argument\(s\), not 2"),
    ("1/0", "it divides by zero"),
    ("k/(a - a)", "it divides by zero"),
    ("0**-1", "divides by zero"),
    ("log(0)", "infinite or undefined"),
    ("10**10**8", "the exponent 100000000 is too large"),
    ("9**9**9", "the exponent 387420489 is too large"),
    ("10**400", "would have about 400 digits"),
    ("1e999", "too large or too small"),
    ("é", "the character 'é' is not allowed"),
    ("k\tm", "not allowed"),
    ("", "it is empty"),
    ("k" * 2001, "2001 characters long; the limit is 2000"),
    ("(" * 51 + "k" + ")" * 51, "brackets are nested 51 deep; the limit is 50"),
    ("k**" * 60 + "k", "nested more than 50 deep"),
    ("+".join(["k"] * 600), "terms and operations; the limit is 1000"),
])
def test_the_reader_refuses_with_the_place_and_the_reason(text, reason):
    with pytest.raises(ExpressionError, match=f"^element spring, field param: .* is not a "
                                              f"valid name or expression: .*{reason}"):
        parse_expr(text, "element spring, field param")


def test_a_reader_error_is_a_graph_error_and_a_package_error():
    with pytest.raises(bgt.GraphError):
        parse_expr("1/0")
    assert issubclass(ExpressionError, bgt.BondGraphError)


@pytest.mark.parametrize("value, words", [(sp.zoo, "infinite or undefined"),
                                          (sp.nan * k, "infinite or undefined"),
                                          (sp.oo, "infinite or undefined"),
                                          (sp.I * k, "imaginary unit"),
                                          (sp.Eq(k, 1), "not an algebraic expression"),
                                          (float("inf"), "not a finite number"),
                                          (True, "expected a name or an expression string"),
                                          (b"k", "expected a name")])
def test_objects_given_directly_are_checked_too(value, words):
    with pytest.raises(ExpressionError, match=words):
        parse_expr(value, "element spring, field param")


def test_a_zero_where_the_law_divides_is_refused_naming_element_and_field():
    g = bgt.BondGraph()
    with pytest.raises(bgt.GraphError, match=r"element spring, field param: is zero, and the "
                                             r"law of a C divides by it \(e = q/param\)"):
        g.add("C", "0", id="spring")
    with pytest.raises(bgt.GraphError, match=r"element mass, field param: is zero.*f = p/param"):
        g.add("I", "k - k", id="mass")
    with pytest.raises(bgt.GraphError, match="element d, field law: .* divides by zero"):
        g.add("R", "c", id="d", law="f_d/0")
    assert g.add("R", "0", id="short") == "short"  # an R of 0 is a short circuit: allowed


def test_a_file_with_a_zero_compliance_names_the_element_and_field():
    doc = examples.mass_spring_damper().to_dict()
    doc["elements"][3]["param"] = "1/0"
    with pytest.raises(bgt.FormatError, match="element spring, field param: '1/0' is not"):
        bgt.BondGraph.from_dict(doc)


def test_limits_hold_up_against_costly_numbers():
    with pytest.raises(ExpressionError, match="too many large numbers"):
        parse_expr("+".join(f"sqrt(10**329+{i})" for i in range(105)))
    with pytest.raises(ExpressionError, match="a number in it has about"):
        parse_expr("9" * 400)


# -- file problems: FormatError naming the path and what to do ---------------------------------
def test_file_problems_name_the_path_and_what_to_do(tmp_path, monkeypatch):
    doc = json.dumps(examples.series_rlc().to_dict())
    cases = {
        "utf16.json": (doc.encode("utf-16"), "is UTF-16 text; save it as UTF-8"),
        "latin.json": (doc.replace("series", "séries").encode("latin-1"),
                       r"is not UTF-8 text \(byte 0xe9 at position \d+\); save it as UTF-8"),
        "deep.json": (b"[" * 100_000 + b"]" * 100_000, "is nested too deeply"),
        "nan.json": (doc.replace('"id": "J"', '"id": "J", "pos": [NaN, 1]').encode(),
                     "NaN is not a JSON number"),
        "twice.json": (doc.replace('"id": "J"', '"id": "J", "id": "K"').encode(),
                       "the field 'id' is given twice"),
        "digits.json": (b'{"format": "bg-neutral-1", "id": ' + b"9" * 5000 + b"}",
                        "not valid JSON"),
    }
    for name, (data, words) in cases.items():
        (tmp_path / name).write_bytes(data)
        with pytest.raises(bgt.FormatError, match=f"{name}: {words}"):
            bgt.load(tmp_path / name)
    with pytest.raises(bgt.FormatError, match="none.json: no such file; check the name"):
        bgt.load(tmp_path / "none.json")
    with pytest.raises(bgt.FormatError, match="is a folder, not a file"):
        bgt.load(tmp_path)
    with pytest.raises(bgt.FormatError, match="is not a file path"):
        bgt.load(3)
    monkeypatch.setattr(format, "MAX_FILE_BYTES", 100)
    (tmp_path / "big.json").write_text(doc)
    with pytest.raises(bgt.FormatError, match="big.json: is 0 MB; bond-graph files are limited"):
        bgt.load(tmp_path / "big.json")


def test_a_utf8_byte_order_mark_is_accepted(tmp_path):
    g = examples.series_rlc()
    (tmp_path / "bom.json").write_bytes(codecs.BOM_UTF8 + json.dumps(g.to_dict()).encode())
    assert bgt.load(tmp_path / "bom.json").to_dict() == g.to_dict()


def test_errors_inside_a_file_name_the_file(tmp_path):
    doc = examples.series_rlc().to_dict()
    doc["elements"][0]["param"] = "__import__('os').system('echo hi')"
    (tmp_path / "bad.json").write_text(json.dumps(doc))
    with pytest.raises(bgt.FormatError, match=r"bad.json: element \w+, field param: "):
        bgt.load(tmp_path / "bad.json")


def test_a_long_or_deep_value_in_a_message_is_cut_short():
    nested: list = []
    for _ in range(100_000):
        nested = [nested]
    doc = examples.series_rlc().to_dict()
    doc["elements"][0]["param"] = nested
    with pytest.raises(bgt.FormatError) as info:
        bgt.BondGraph.from_dict(doc)
    assert len(str(info.value)) < 200
    assert len(expressions.shown("x" * 10**6)) < 100


# -- the source reads text through the one reader only --------------------------------------
def _calls_that_evaluate_text(tree: ast.AST) -> list[tuple[int, str]]:
    found = []
    for node in ast.walk(tree):
        if isinstance(node, (ast.Import, ast.ImportFrom)):
            module = getattr(node, "module", None) or ""
            names = [alias.name for alias in node.names]
            if "sympy.parsing" in module or any("sympy.parsing" in n for n in names) \
                    or (module.startswith("sympy") and {"sympify", "parse_expr"} & set(names)):
                found.append((node.lineno, f"import from {module or names}"))
        if not isinstance(node, ast.Call):
            continue
        func = node.func
        name = func.id if isinstance(func, ast.Name) else \
            func.attr if isinstance(func, ast.Attribute) else ""
        numeric = all(isinstance(arg, ast.Constant) and isinstance(arg.value, (int, float))
                      for arg in node.args)
        text_argument = any(isinstance(arg, ast.Constant) and isinstance(arg.value, str)
                            for arg in node.args)
        if name in ("eval", "exec", "compile", "__import__") and isinstance(func, ast.Name):
            found.append((node.lineno, f"{name}("))
        elif name in ("sympify", "parse_expr") and isinstance(func, ast.Attribute):
            found.append((node.lineno, f"{ast.unparse(func)}("))
        elif name == "sympify":
            found.append((node.lineno, "sympify("))
        elif name == "S" and isinstance(func, ast.Attribute) and not numeric:
            found.append((node.lineno, f"{ast.unparse(func)}( of a non-number"))
        elif name in ("subs", "xreplace", "nsimplify", "Symbol", "Matrix") and text_argument \
                and name != "Symbol":
            found.append((node.lineno, f"{name}( with a text argument"))
    return found


def package_places_that_evaluate_text() -> list[str]:
    places = []
    for path in sorted(PACKAGE.rglob("*.py")):
        if path == PACKAGE / "core" / "expressions.py":
            continue  # the one reader
        tree = ast.parse(path.read_text(encoding="utf-8"))
        places += [f"{path.relative_to(PACKAGE.parent)}:{line}: {what}"
                   for line, what in _calls_that_evaluate_text(tree)]
    return places


def test_the_scan_finds_what_it_looks_for():
    sample = ast.parse("import sympy as sp\nfrom sympy.parsing.sympy_parser import parse_expr\n"
                       "sp.sympify(t)\neval(t)\nsp.S(t)\nsp.S(1)\nx.subs(a, 'b')\n"
                       "sp.parse_expr(t)\n")
    assert [line for line, _ in _calls_that_evaluate_text(sample)] == [2, 3, 4, 5, 7, 8]


def test_no_text_is_evaluated_outside_the_one_reader():
    assert package_places_that_evaluate_text() == []
