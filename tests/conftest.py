"""Shared test set-up: every test leaves the model variant as it found it."""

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
