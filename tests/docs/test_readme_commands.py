"""Every ``fgnl ...`` command shown in README.md and docs/quickstart.md runs as written.

A new user copies these lines first. Each one is taken from the files themselves (code
blocks of the README; code blocks and ``{fgnl-cli}`` / ``{fgnl-file}`` blocks of the
quickstart, in page order), run in a fresh folder that sees the checkout's data as a clone's
root does, and must exit as the page says: 0, or what the block's ``:returncode:`` allows.
A command on a page whose scenario, map or option does not exist fails here.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
README = REPO / "README.md"
QUICKSTART = REPO / "docs" / "quickstart.md"


def _commands_in_code(text: str) -> list[str]:
    """``fgnl ...`` commands in indented or fenced code blocks (``a && fgnl demo`` too)."""
    found = []
    fence: str | None = None  # None outside a fence; "plain" or "directive" inside one
    for line in text.splitlines():
        stripped = line.strip()
        if stripped.startswith("```"):
            if fence is None:
                fence = "directive" if stripped.startswith("```{") else "plain"
            else:
                fence = None
            continue
        if fence == "directive" or not (fence == "plain" or line.startswith("    ")):
            continue
        for part in stripped.split("&&"):
            part = part.strip()
            if part.startswith("fgnl ") or part == "fgnl":
                found.append(part)
    return found


def readme_commands() -> list[str]:
    """The README's commands, in order."""
    return _commands_in_code(README.read_text())


_BLOCK = re.compile(r"^```\{(fgnl-cli|fgnl-file)\}\s*(.*?)\n(.*?)^```", re.S | re.M)


def quickstart_steps() -> list[tuple[str, str, str]]:
    """The quickstart's steps in page order: ("cli", args, options) or ("file", name, body)."""
    text = QUICKSTART.read_text()
    steps = [("cli", command[len("fgnl ") :], "") for command in _commands_in_code(text)]
    for kind, head, body in _BLOCK.findall(text):
        steps.append(("cli" if kind == "fgnl-cli" else "file", head.strip(), body))
    return steps


def test_the_pages_have_commands_to_check() -> None:
    # the extraction itself: the headline commands are found
    commands = readme_commands()
    assert "fgnl demo" in commands and "fgnl doctor" in commands
    assert any("willow_meet_tom" in c for c in commands)
    kinds = {kind for kind, _, _ in quickstart_steps()}
    assert kinds == {"cli", "file"}


def _fgnl(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    code = f"import sys; from factorgraph_nl.cli import main; sys.exit(main({args!r}))"
    env = {**os.environ, "MPLBACKEND": "Agg"}
    return subprocess.run(
        [sys.executable, "-c", code], cwd=cwd, env=env, capture_output=True, text=True
    )


@pytest.fixture()
def clone_root(tmp_path: Path) -> Path:
    # Paths on the pages are relative to a clone's root (factorgraph_nl/data/...).
    (tmp_path / "factorgraph_nl").symlink_to(REPO / "factorgraph_nl")
    (tmp_path / "docs").symlink_to(REPO / "docs")
    return tmp_path


@pytest.mark.parametrize("command", readme_commands())
def test_readme_command_runs(command: str, clone_root: Path) -> None:
    done = _fgnl(shlex.split(command)[1:], clone_root)
    assert done.returncode == 0, f"{command}: exit {done.returncode}\n{done.stderr[-800:]}"


def test_quickstart_commands_run(clone_root: Path) -> None:
    text = QUICKSTART.read_text()
    assert "```{fgnl-cli}" in text
    ran: set[str] = set()
    for kind, head, body in quickstart_steps():
        if kind == "cli" and head in ran:
            continue  # the same command shown twice (as typed, then as run by the build)
        ran.add(head)
        if kind == "file":
            (clone_root / head).write_text(body)
            continue
        allowed = {0}
        for option in re.findall(r"^:returncode:\s*(.+)$", body, re.M):
            allowed = {int(v) for v in option.split(",")}
        done = _fgnl(shlex.split(head), clone_root)
        assert done.returncode in allowed, (
            f"fgnl {head}: exit {done.returncode}\n{done.stderr[-800:]}"
        )
