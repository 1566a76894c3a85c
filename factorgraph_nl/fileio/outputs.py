"""Output helpers: check destinations before the work; never leave a half-written file behind.

:func:`check_output_path` is called by the CLI before any slow work, for every output
option, so a bad destination fails at once and names the option at fault.
:func:`atomic_output` writes one file through a temporary beside it;
:func:`atomic_outputs` writes several so that either all of them appear or none does.
Every failure is a one-line :class:`~factorgraph_nl.errors.FgnlError`, never an OSError.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Iterable, Iterator, Mapping
from pathlib import Path

from factorgraph_nl.errors import FgnlError

__all__ = [
    "atomic_output",
    "atomic_outputs",
    "check_distinct",
    "check_output_folder",
    "check_output_path",
]


def _option_text(option: str | None) -> str:
    return f"{option} path" if option else "output path"


def _unwritable(target: Path, option: str | None, err: OSError) -> FgnlError:
    return FgnlError(
        "cannot write output file",
        value=str(target),
        fix=f"choose a writable {_option_text(option)} ({err.strerror or type(err).__name__})",
    )


def _probe(folder: Path) -> OSError | None:
    """Whether a file can be created in ``folder``: None, or the OSError that says why not."""
    try:
        fd, probe = tempfile.mkstemp(prefix=".fgnl-probe.", dir=folder)
    except OSError as err:
        return err
    os.close(fd)
    os.unlink(probe)
    return None


def _check_folder(target: Path, option: str | None) -> None:
    if target.is_dir():
        raise FgnlError(
            "cannot write output file: the path is a folder",
            value=str(target),
            fix=f"give {option or 'the output'} a file name, not a folder",
        )
    folder = target.parent
    if not folder.exists():
        raise FgnlError(
            "output folder does not exist",
            value=str(folder),
            fix=f"create the folder first or choose another {_option_text(option)}",
        )
    if not folder.is_dir():
        raise FgnlError(
            "output folder is a file, not a folder",
            value=str(folder),
            fix=f"choose another {_option_text(option)}",
        )


def check_output_path(
    path: str | os.PathLike[str],
    *,
    option: str = "--out",
    suffixes: Iterable[str] | None = None,
) -> Path:
    """Check, before the work, that ``path`` can be written; FgnlError naming ``option`` if not.

    Checks that the name is a file name (not a folder, not only a suffix such as ``.svg``),
    that its suffix is one of ``suffixes`` (when given, case-insensitive), and that its
    folder exists and can be written to (by creating and removing a temporary file there).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> check_output_path(folder / "run.json", option="--trace").name
    'run.json'
    >>> check_output_path(folder, option="--trace")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: cannot write output file: the path is a folder ...
    >>> check_output_path(folder / "r.txt", option="--json", suffixes=[".json"])
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: unsupported output suffix '.txt'; valid choices: .json; ...
    >>> check_output_path(folder / "nodir" / "x.png")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: output folder does not exist ...; fix: create the folder \
first or choose another --out path
    """
    target = Path(path)
    if not str(path).strip() or target.name in ("", ".", ".."):
        raise FgnlError(
            "output path names no file", value=str(path), fix=f"give {option} a file name"
        )
    _check_folder(target, option)
    if target.name.startswith(".") and not target.suffix:
        # Path(".svg").suffix is "": the name is all suffix, nothing before it.
        raise FgnlError(
            "output file name has nothing before its suffix",
            value=target.name,
            fix=f"give {option} a name such as FILE{target.name}",
        )
    if suffixes is not None:
        allowed = [s.lower() for s in suffixes]
        if target.suffix.lower() not in allowed:
            raise FgnlError(
                "unsupported output suffix",
                value=target.suffix or target.name,
                choices=allowed,
                fix=f"end the {option} file name with {' or '.join(allowed)}",
            )
    err = _probe(target.parent)
    if err is not None:
        raise _unwritable(target, option, err)
    return target


def check_output_folder(folder: str | os.PathLike[str], *, option: str) -> Path:
    """Check, before the work, that files can be written into ``folder``; create it if missing.

    A folder that does not exist yet is created (with its parents), as ``mkdir -p`` would;
    a path that is a file, or a folder that cannot be created or written, is bad input.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> check_output_folder(tempfile.mkdtemp(), option="--runs").is_dir()
    True
    >>> new = pathlib.Path(tempfile.mkdtemp()) / "runs" / "today"
    >>> check_output_folder(new, option="--runs").is_dir()
    True
    >>> check_output_folder(__file__, option="--runs")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: --runs folder is a file, not a folder ...
    """
    target = Path(folder)
    if target.exists() and not target.is_dir():
        raise FgnlError(
            f"{option} folder is a file, not a folder",
            value=str(target),
            fix=f"give {option} a folder (an existing one, or a new name to create)",
        )
    if not target.exists():
        try:
            target.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise FgnlError(
                f"cannot create the {option} folder",
                value=str(target),
                fix=f"give {option} a folder you can create ({err.strerror or type(err).__name__})",
            ) from None
    err = _probe(target)
    if err is not None:
        raise FgnlError(
            f"cannot write into the {option} folder",
            value=str(target),
            fix=f"give {option} a writable folder ({err.strerror or type(err).__name__})",
        )
    return target


def check_distinct(paths: Mapping[str, str | os.PathLike[str] | None]) -> dict[str, Path]:
    """``{option: path}`` without the None paths; FgnlError when two options name one file.

    Examples
    --------
    >>> check_distinct({"--trace": "a.json", "--out": None})
    {'--trace': PosixPath('a.json')}
    >>> check_distinct({"--trace": "a.json", "--json": "./a.json"})
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: --trace and --json name the same file 'a.json'; ...
    """
    targets = {option: Path(path) for option, path in paths.items() if path is not None}
    seen: dict[Path, str] = {}
    for option, target in targets.items():
        key = target.resolve()
        if key in seen:
            raise FgnlError(
                f"{seen[key]} and {option} name the same file",
                value=str(target),
                fix=f"give {option} another file name",
            )
        seen[key] = option
    return targets


def _temp_beside(target: Path, option: str | None) -> Path:
    _check_folder(target, option)
    try:
        fd, name = tempfile.mkstemp(
            prefix=f".{target.name}.", suffix=target.suffix, dir=target.parent
        )
    except OSError as err:
        raise _unwritable(target, option, err) from None
    os.close(fd)
    return Path(name)


def _move_into_place(tmp: Path, target: Path, option: str | None) -> None:
    # mkstemp creates 0600 files; give the result the usual umask-based mode.
    umask = os.umask(0)
    os.umask(umask)
    try:
        os.chmod(tmp, 0o666 & ~umask)
        os.replace(tmp, target)
    except OSError as err:
        raise _unwritable(target, option, err) from None


@contextlib.contextmanager
def atomic_output(path: str | os.PathLike[str], *, option: str | None = None) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; move it into place only on success.

    ``option`` (such as ``"--trace"``) is named in the fix of an error. A destination that
    cannot be written raises FgnlError, never OSError.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> target = pathlib.Path(tempfile.mkdtemp()) / "out.txt"
    >>> with atomic_output(target) as tmp:
    ...     _ = tmp.write_text("hello")
    >>> target.read_text()
    'hello'
    >>> oct(target.stat().st_mode & 0o044)  # readable by others, as files usually are
    '0o44'
    >>> with atomic_output(target.parent, option="--out") as tmp:
    ...     pass
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: cannot write output file: the path is a folder ...
    """
    with atomic_outputs({option: path}) as temps:
        yield temps[option]


@contextlib.contextmanager
def atomic_outputs(
    paths: Mapping[str, str | os.PathLike[str] | None],
) -> Iterator[dict[str, Path]]:
    """Several outputs at once: ``{option: path}`` in, ``{option: temporary path}`` out.

    Options whose path is None are skipped. The files are moved into place only when the
    block succeeds; if one cannot be, those already moved are removed, so no failure leaves
    some outputs written and others not. Two options naming one file is an error.

    Examples
    --------
    >>> import pathlib, tempfile
    >>> folder = pathlib.Path(tempfile.mkdtemp())
    >>> with atomic_outputs({"--trace": folder / "t.json", "--out": None}) as tmp:
    ...     _ = tmp["--trace"].write_text("{}")
    >>> sorted(p.name for p in folder.iterdir())
    ['t.json']
    >>> with atomic_outputs({"--trace": folder / "a.json", "--out": folder}) as tmp:
    ...     pass
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: cannot write output file: the path is a folder ...
    >>> sorted(p.name for p in folder.iterdir())
    ['t.json']
    """
    targets = check_distinct(paths)
    temps: dict[str, Path] = {}
    try:
        for option, target in targets.items():
            temps[option] = _temp_beside(target, option)
        yield dict(temps)
        placed: list[Path] = []
        try:
            for option, target in targets.items():
                _move_into_place(temps[option], target, option)
                placed.append(target)
        except BaseException:
            for target in placed:
                target.unlink(missing_ok=True)
            raise
    finally:
        for tmp in temps.values():
            if tmp.exists():
                tmp.unlink()
