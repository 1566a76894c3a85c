"""Shared set-up of the evaluation tests: running ``fgnl evaluate`` with its output kept."""

from __future__ import annotations

import pytest


@pytest.fixture(scope="session")
def run_evaluate():
    """A function: ``run_evaluate(args) -> (exit status, printed text)`` of ``fgnl evaluate``."""
    from factorgraph_nl.cli import main

    def run(args: list[str]) -> tuple[int, str]:
        capture = pytest.MonkeyPatch()
        lines: list[str] = []
        capture.setattr("click.echo", lambda message="", **kw: lines.append(str(message)))
        try:
            status = main(["evaluate", *args])
        finally:
            capture.undo()
        return status, "\n".join(lines)

    return run
