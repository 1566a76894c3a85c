"""The package's own import graph, read with ``ast``: what imports what, by module and folder.

``tests/test_layout.py`` checks the rules of the layout on it (no import circles, the core
never importing the drivers, folders importing one way) and the docs draw the flow from it
(docs/architecture.md). Imports inside ``if TYPE_CHECKING:`` are left out (they never run);
imports inside functions count (they run, only later).
"""

from __future__ import annotations

import ast
from dataclasses import dataclass
from pathlib import Path

import networkx as nx

__all__ = ["CORE", "DRIVERS", "Module", "folder_graph", "module_graph", "read_modules"]

#: Folders of the core: what plans. They never import a driver.
CORE = ("language", "world", "candidates", "graph", "models", "inference", "control")
#: What drives, shows or tests the core.
DRIVERS = ("sim", "ros", "evaluation", "render", "_cli", "testing", "cli")

_ROOT = Path(__file__).resolve().parents[2]
_SOURCES = {"factorgraph_nl": "factorgraph_nl", "factorgraph_nl.models": "models",
            "factorgraph_nl.inference": "inference"}  # fmt: skip


@dataclass(frozen=True)
class Module:
    """One source file: its dotted name, path, folder and line count.

    Examples
    --------
    >>> m = next(m for m in read_modules() if m.name == "factorgraph_nl.sdc")
    >>> m.folder, m.path.name
    ('sdc', 'sdc.py')
    """

    name: str
    path: Path
    folder: str
    lines: int
    is_package: bool


def _folder(name: str) -> str:
    parts = name.split(".")
    return parts[1] if len(parts) > 1 else "__init__"


def read_modules(root: Path | None = None) -> list[Module]:
    """Every module of the package, models/ and inference/ (data folders left out).

    Examples
    --------
    >>> names = {m.name for m in read_modules()}
    >>> {"factorgraph_nl.graph.grounding_graph", "factorgraph_nl.inference.beam"} <= names
    True
    """
    root = root or _ROOT
    found = []
    for package, folder in _SOURCES.items():
        base = root / folder
        for path in sorted(base.rglob("*.py")):
            relative = path.relative_to(base)
            if package == "factorgraph_nl" and relative.parts[0] in ("models", "inference"):
                continue
            if "data" in relative.parts[:-1] or "params" in relative.parts[:-1]:
                continue
            parts = list(relative.with_suffix("").parts)
            is_package = parts[-1] == "__init__"
            if is_package:
                parts = parts[:-1]
            name = ".".join([package, *parts])
            lines = len(path.read_text(encoding="utf-8").splitlines())
            found.append(Module(name, path, _folder(name), lines, is_package))
    return found


def _type_checking(node: ast.AST) -> bool:
    test = getattr(node, "test", None)
    return isinstance(node, ast.If) and (
        (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING")
        or (isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING")
    )


def _imports(tree: ast.AST, module: Module) -> list[str]:
    found: list[str] = []

    def visit(node: ast.AST) -> None:
        if _type_checking(node):
            for child in getattr(node, "orelse", []):
                visit(child)
            return
        if isinstance(node, ast.Import):
            found.extend(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = module.name.split(".")
                anchor = anchor if module.is_package else anchor[:-1]
                anchor = anchor[: len(anchor) - (node.level - 1)]
                base = ".".join([*anchor, *([base] if base else [])])
            found.extend(f"{base}.{alias.name}" for alias in node.names)
            found.append(base)
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return found


def module_graph(modules: list[Module] | None = None) -> nx.DiGraph:
    """Module -> module imports within the package (an edge per importing statement target).

    Examples
    --------
    >>> g = module_graph()
    >>> g.has_edge("factorgraph_nl.control.controller", "factorgraph_nl.graph.grounding_graph")
    True
    """
    modules = modules if modules is not None else read_modules()
    names = {m.name: m for m in modules}
    graph = nx.DiGraph()
    for module in modules:
        graph.add_node(module.name, folder=module.folder, lines=module.lines)
    for module in modules:
        tree = ast.parse(module.path.read_text(encoding="utf-8"))
        for target in _imports(tree, module):
            while target and target not in names:
                target = target.rpartition(".")[0]
            # a package's __init__ is not imported by naming one of its submodules
            if target and target != module.name and not module.name.startswith(target + "."):
                graph.add_edge(module.name, target)
    return graph


def folder_graph(modules: list[Module] | None = None) -> nx.DiGraph:
    """Folder -> folder imports, each edge weighted by the module imports behind it.

    Examples
    --------
    >>> g = folder_graph()
    >>> g.has_edge("control", "graph"), g.has_edge("graph", "control")
    (True, False)
    """
    modules_graph = module_graph(modules)
    graph = nx.DiGraph()
    for _name, data in modules_graph.nodes(data=True):
        graph.add_node(data["folder"])
    for a, b in modules_graph.edges:
        fa, fb = modules_graph.nodes[a]["folder"], modules_graph.nodes[b]["folder"]
        if fa != fb and fb != "__init__":
            weight = graph.edges[fa, fb]["weight"] + 1 if graph.has_edge(fa, fb) else 1
            graph.add_edge(fa, fb, weight=weight)
    return graph
