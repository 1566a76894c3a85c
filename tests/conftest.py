"""Shared test set-up: every test leaves the model variant as it found it; a refusing backend."""

from __future__ import annotations

import pytest


@pytest.fixture(autouse=True)
def _restore_model_variant():
    # Some tests switch to the learned models (use_models); a test that forgets to switch
    # back would change what every later test scores with.
    from factorgraph_nl.models.learned import current_variant, use_models

    before = current_variant()
    yield
    if current_variant() != before:
        use_models(before)


@pytest.fixture
def refusing_backend():
    """A backend named "picky" that refuses every graph in which no SDC decomposes over
    pathlets (what max_product refused before it planned every graph), else enumerates:
    the fallback machinery is tested with it."""
    from dataclasses import dataclass

    from factorgraph_nl.inference._chain import decomposable_sdcs
    from factorgraph_nl.inference.enumerate import Enumerate
    from factorgraph_nl.inference.registry import backend, unregister

    @backend("picky")
    @dataclass
    class Picky(Enumerate):
        name: str = "picky"

        def can_run(self, graph):
            return True if decomposable_sdcs(graph) else "picky: no SDC decomposes over pathlets"

    yield "picky"
    unregister("picky")
