"""The package's layers (sub-packages) import only from layers below them, and no cycles.

Read from the source with :mod:`ast`, so that a lazy import inside a function counts too.
"""

from __future__ import annotations

import ast
import graphlib
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "bondgraph_teach"

# A layer may import from the layers before it in this order; views and teaching are both
# on top (teaching may show drawings, views never import the checkers).
ORDER = ["core", "causality", "equations", "analysis", "inputs", "vehicles", "views", "teaching"]


def _module_name(path: Path, package: Path = PACKAGE) -> str:
    parts = list(path.relative_to(package.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def _imports(path: Path, package_root: Path = PACKAGE) -> set[str]:
    """Absolute names of the package's modules imported by the file at ``path``."""
    name = _module_name(path, package_root)
    package = name if path.name == "__init__.py" else name.rsplit(".", 1)[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                target = ".".join(base + ([node.module] if node.module else []))
            else:
                target = node.module or ""
            if target.startswith("bondgraph_teach"):
                found.add(target)
                found.update(f"{target}.{a.name}" for a in node.names)
        elif isinstance(node, ast.Import):
            found.update(a.name for a in node.names if a.name.startswith("bondgraph_teach"))
    return found


def _layer(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ORDER else None


def _edges(package: Path = PACKAGE) -> dict[str, set[str]]:
    edges: dict[str, set[str]] = {}
    for path in package.rglob("*.py"):
        source = _module_name(path, package)
        if source == "bondgraph_teach":
            continue  # the top level re-exports every layer
        edges[source] = {t for t in _imports(path, package) if _layer(t)}
    return edges


def _upward(edges: dict[str, set[str]]) -> list[str]:
    found = []
    for source, targets in edges.items():
        here = ORDER.index(_layer(source)) if _layer(source) else len(ORDER)
        for target in targets:
            there = ORDER.index(_layer(target))
            if there > here or (_layer(source), _layer(target)) == ("views", "teaching"):
                found.append(f"{source} imports {target}")
    return sorted(found)


def test_every_module_sits_in_a_layer_folder_or_is_the_top_level():
    loose = sorted(p.name for p in PACKAGE.glob("*.py") if p.name != "__init__.py")
    assert len(loose) <= 10, loose
    assert all(_layer(_module_name(p)) for p in PACKAGE.glob("*/*.py")), "a folder is not a layer"


def test_no_layer_imports_from_a_layer_above_it():
    upward = _upward(_edges())
    assert not upward, "\n".join(upward)


def test_the_layers_import_each_other_without_a_cycle():
    graph: dict[str, set[str]] = {}
    for source, targets in _edges().items():
        a = _layer(source)
        graph.setdefault(a, set()).update(_layer(t) for t in targets if _layer(t) != a)
    graphlib.TopologicalSorter(graph).prepare()  # raises CycleError naming the loop


def test_the_modules_import_each_other_without_a_cycle():
    modules = {_module_name(p) for p in PACKAGE.rglob("*.py")}
    graph = {}
    for source, targets in _edges().items():
        # ``from . import x`` names a package; the module is what counts
        graph[source] = {t for t in targets if t in modules and t != source
                         and not source.startswith(t + ".")}
    graphlib.TopologicalSorter(graph).prepare()


def test_the_checker_sees_an_upward_import_even_inside_a_function(tmp_path):
    fake = tmp_path / "bondgraph_teach"
    (fake / "core").mkdir(parents=True)
    (fake / "views").mkdir()
    (fake / "core" / "graph.py").write_text("def f():\n    from ..views.draw import draw\n")
    (fake / "views" / "draw.py").write_text("from ..core.graph import f\n")
    assert _upward(_edges(fake)) == ["bondgraph_teach.core.graph imports "
                                     "bondgraph_teach.views.draw",
                                     "bondgraph_teach.core.graph imports "
                                     "bondgraph_teach.views.draw.draw"]
