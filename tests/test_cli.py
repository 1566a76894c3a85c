"""The CLI's contract: exit statuses and one-line errors (docs/formats.md)."""

from __future__ import annotations

import subprocess
import sys

from factorgraph_nl.cli import COMMANDS, main


def test_unknown_command_lists_the_valid_ones(capsys) -> None:
    assert main(["frobnicate"]) == 2
    err = capsys.readouterr().err.strip()
    assert "\n" not in err
    assert "frobnicate" in err
    for name in COMMANDS:
        assert name in err


def test_help_lists_every_command(capsys) -> None:
    assert main(["--help"]) == 0
    out = capsys.readouterr().out
    for name in COMMANDS:
        assert name in out


def test_console_script_runs_as_a_module() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "factorgraph_nl.cli", "--version"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "0.1.0" in done.stdout
