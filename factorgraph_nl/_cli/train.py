"""``fgnl train [--only PART ...]``: regenerate the trained files, deterministically.

Each trainable part registers ONE line in :data:`TRAINERS`: its name and
``"module:function"``. The function takes keyword arguments only, all optional; it may
accept ``out_dir`` (``--out-dir``) and ``rebuild_corpus`` (``--rebuild-corpus``), and
returns the path (or paths) it wrote.
"""

from __future__ import annotations

import importlib
import inspect

import click

from factorgraph_nl.errors import FgnlError

# part name -> "module:function". Adding a trainable part is one line.
TRAINERS: dict[str, str] = {
    "language": "factorgraph_nl.language.training:train",
    "models": "factorgraph_nl.models.training:train",
}


def load_trainer(name: str):  # type: ignore[no-untyped-def]
    """The training function of a part.

    Examples
    --------
    >>> load_trainer("language").__name__
    'train'
    >>> load_trainer("nope")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: unknown training part 'nope'; valid choices: ...
    """
    if name not in TRAINERS:
        raise FgnlError(
            "unknown training part",
            value=name,
            choices=TRAINERS,
            fix="pass one of the valid choices to --only",
        )
    module_name, _, function = TRAINERS[name].partition(":")
    return getattr(importlib.import_module(module_name), function)


def check_out_dir(out_dir: str) -> None:
    """``--out-dir`` must be a folder, or a new one inside a folder that can be written to.

    The trainers create it (with its parents) when they write.

    Examples
    --------
    >>> import tempfile
    >>> check_out_dir(tempfile.mkdtemp() + "/new/params")
    >>> check_out_dir(__file__)
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: --out-dir folder is a file, not a folder ...
    """
    from pathlib import Path

    from factorgraph_nl.fileio.outputs import check_output_folder

    existing = Path(out_dir).absolute()
    while not existing.exists() and existing != existing.parent:
        existing = existing.parent  # the trainers create the missing folders below it
    if existing != Path(out_dir).absolute() and existing.is_file():
        raise FgnlError(
            "--out-dir lies inside a file",
            value=out_dir,
            fix=f"{existing} is a file: give --out-dir a folder path",
        )
    check_output_folder(existing, option="--out-dir")


@click.command("train")
@click.option(
    "--only",
    "only",
    multiple=True,
    metavar="PART",
    help=f"Train only these parts (repeatable): {', '.join(TRAINERS)}.",
)
@click.option(
    "--out-dir", default=None, help="Write the trained files here instead of the package."
)
@click.option(
    "--rebuild-corpus",
    is_flag=True,
    help="Also regenerate generated corpus files (language: grammar and HuRIC).",
)
def command(only: tuple[str, ...], out_dir: str | None, rebuild_corpus: bool) -> None:
    """Regenerate the trained parameter files, deterministically."""
    names = list(only) or list(TRAINERS)
    trainers = [(name, load_trainer(name)) for name in names]
    if out_dir is not None:
        check_out_dir(out_dir)  # before training, which takes minutes
    for name, trainer in trainers:
        accepted = inspect.signature(trainer).parameters
        kwargs: dict[str, object] = {}
        if out_dir is not None and "out_dir" in accepted:
            kwargs["out_dir"] = out_dir
        if rebuild_corpus and "rebuild_corpus" in accepted:
            kwargs["rebuild_corpus"] = True
        written = trainer(**kwargs)
        paths = written if isinstance(written, list | tuple) else [written]
        for path in paths:
            click.echo(f"{name}: wrote {path}")
