"""The layout's rules, read from the code's own imports (factorgraph_nl.testing.layout).

- no import circles between modules (imports under ``if TYPE_CHECKING:`` never run and
  are left out; imports inside functions count);
- the core (language, world, candidates, graph, models, inference, control) never imports
  a driver (sim, evaluation, render, _cli, cli, testing);
- folders import one way: the folder graph has no cycle, and graph/ never imports
  candidates/ (the graph receives its candidate paths as data);
- no module is over 500 lines;
- at the top level of the package only sdc.py, errors.py, cli.py and testing/.
"""

from __future__ import annotations

import networkx as nx
import pytest

from factorgraph_nl.testing.layout import (
    CORE,
    DRIVERS,
    folder_graph,
    module_graph,
    read_modules,
)

#: Import circles known when the layout moved, each waiting on the open work that removes
#: it. This list may only shrink: a circle that is gone must be taken off it.
KNOWN_MODULE_CIRCLES: set[frozenset[str]] = set()
#: Folder cycles known when the layout moved: models/demonstrations call the planner's own
#: candidate generators (the learned-verbs work removes that). May only shrink.
KNOWN_FOLDER_CIRCLES: set[frozenset[str]] = set()

#: Modules over the limit when the layout moved, which the learned-verbs work rewrites
#: (its demonstrators). May only shrink.
KNOWN_LONG: set[str] = set()
TOP_LEVEL = {"__init__", "sdc", "errors", "cli", "testing"}
MAX_LINES = 500


@pytest.fixture(scope="module")
def modules():
    return read_modules()


@pytest.fixture(scope="module")
def imports(modules):
    return module_graph(modules)


@pytest.fixture(scope="module")
def folders(modules):
    return folder_graph(modules)


def _circles(graph: nx.DiGraph) -> set[frozenset[str]]:
    return {frozenset(c) for c in nx.strongly_connected_components(graph) if len(c) > 1}


def test_the_import_graph_sees_the_package(imports):
    # A reader that found nothing would pass every rule below.
    assert imports.number_of_nodes() > 150
    assert imports.has_edge(
        "factorgraph_nl.control.graph_building", "factorgraph_nl.graph.grounding_graph"
    )


def test_no_new_import_circles(imports):
    circles = _circles(imports)
    assert circles - KNOWN_MODULE_CIRCLES == set()


def test_known_circles_are_still_there(imports):
    # Take a circle off KNOWN_MODULE_CIRCLES once it is gone.
    assert KNOWN_MODULE_CIRCLES - _circles(imports) == set()


def test_the_core_never_imports_a_driver(imports):
    bad = [
        (a, b)
        for a, b in imports.edges
        if imports.nodes[a]["folder"] in CORE and imports.nodes[b]["folder"] in DRIVERS
    ]
    assert bad == []


def test_folders_import_one_way(folders):
    cycles = _circles(folders)
    assert cycles - KNOWN_FOLDER_CIRCLES == set()
    assert KNOWN_FOLDER_CIRCLES - cycles == set()


def test_the_graph_never_imports_candidate_generation(folders):
    assert folders.has_edge("control", "candidates")  # the reader sees folder edges
    assert not folders.has_edge("graph", "candidates")


def test_backends_never_know_candidate_names(modules):
    # Trails and yields are a flag on the path set (PathSet.retimed), not a label prefix.
    for module in modules:
        if module.folder == "inference":
            text = module.path.read_text(encoding="utf-8")
            assert "TRAIL_PREFIX" not in text and "YIELD_PREFIX" not in text, module.name


def test_no_module_is_over_500_lines(modules):
    big = {m.name for m in modules if m.lines > MAX_LINES}
    assert big - KNOWN_LONG == set()
    assert KNOWN_LONG - big == set()  # take a module off KNOWN_LONG once it is split


def test_the_top_level_holds_only_the_shared_modules(modules):
    top = {
        m.name.split(".")[1]
        for m in modules
        if m.name.count(".") == 1 and "models" not in m.name and "inference" not in m.name
    }
    top |= {"__init__"}
    assert top <= TOP_LEVEL | set(CORE) | set(DRIVERS) | {"fileio"}
    loose = {m.path.name for m in modules if m.path.parent.name == "factorgraph_nl"}
    assert loose == {"__init__.py", "sdc.py", "errors.py", "cli.py"}
