"""Run every docstring example of every installed module as a doctest."""

from __future__ import annotations

import doctest
import importlib
import pkgutil

import pytest


def _module_names() -> list[str]:
    # An editable install maps models/ and inference/ without putting them under
    # factorgraph_nl/ on disk, so walk each of the three roots.
    names = set()
    for root in ("factorgraph_nl", "factorgraph_nl.models", "factorgraph_nl.inference"):
        package = importlib.import_module(root)
        names.add(root)
        for info in pkgutil.walk_packages(package.__path__, prefix=root + "."):
            names.add(info.name)
    return sorted(names)


MODULES = _module_names()
FLAGS = doctest.NORMALIZE_WHITESPACE | doctest.ELLIPSIS


def _has_examples(name: str) -> bool:
    module = importlib.import_module(name)
    return any(t.examples for t in doctest.DocTestFinder().find(module, name))


WITH_EXAMPLES = [name for name in MODULES if _has_examples(name)]


def test_models_and_inference_are_subpackages() -> None:
    assert "factorgraph_nl.models" in MODULES
    assert "factorgraph_nl.inference" in MODULES


@pytest.mark.parametrize("name", WITH_EXAMPLES)
def test_docstring_examples(name: str) -> None:
    module = importlib.import_module(name)
    finder = doctest.DocTestFinder(exclude_empty=True)
    runner = doctest.DocTestRunner(optionflags=FLAGS)
    for test in finder.find(module, name):
        runner.run(test)
    result = runner.summarize(verbose=False)
    assert result.failed == 0, f"{result.failed} docstring example(s) failed in {name}"
