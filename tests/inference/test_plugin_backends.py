"""A backend declared in an FGNL_PLUGINS module is seen by the CLI; a broken plugin is one line."""

from __future__ import annotations

import os
import subprocess
import sys

import pytest

PLUGIN = """
from dataclasses import dataclass
from factorgraph_nl.inference.enumerate import Enumerate
from factorgraph_nl.inference.registry import backend

@backend("mine")
@dataclass
class Mine(Enumerate):
    name: str = "mine"
"""


def _fgnl(args: list[str], plugin: str) -> subprocess.CompletedProcess:
    # A fresh process: plugins load once per process, when a registry is first asked.
    code = f"import sys; from factorgraph_nl.cli import main; sys.exit(main({args!r}))"
    env = {**os.environ, "FGNL_PLUGINS": plugin}
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)


def test_compare_runs_a_plugin_backend(tmp_path) -> None:
    plugin = tmp_path / "mine.py"
    plugin.write_text(PLUGIN)
    done = _fgnl(["compare", "Go to the kitchen.", "--backends", "enumerate,mine"], str(plugin))
    assert done.returncode == 0, done.stderr
    rows = {line.split()[0]: line.split()[1] for line in done.stdout.splitlines()[2:4]}
    assert rows["mine"] == rows["enumerate"]  # the same search under another name


@pytest.mark.parametrize(
    ("source", "said"),
    [
        ("def broken(:\n    pass\n", "SyntaxError (line 1)"),
        ("raise RuntimeError('oops')\n", "oops"),
    ],
)
def test_a_broken_plugin_is_a_one_line_error(tmp_path, source, said) -> None:
    plugin = tmp_path / "broken.py"
    plugin.write_text(source)
    done = _fgnl(["compare", "Go to the kitchen.", "--backends", "enumerate"], str(plugin))
    assert done.returncode == 2
    (line,) = done.stderr.strip().splitlines()
    assert "plugin failed while loading" in line and said in line and "Traceback" not in line
