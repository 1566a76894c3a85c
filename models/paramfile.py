"""Trained parameter files: JSON with a schema version and a SHA-256 checksum, never pickle.

A file is ``{"schema": "factorgraph_nl/model-params@1", "kind": KIND, "sha256": HEX,
"payload": {...}}``; the checksum is over the canonical JSON of the payload (sorted keys,
no spaces), so any edit, truncation or bit flip is caught on load. Arrays are nested lists
of floats, written with Python's shortest round-trip ``repr``: the same parameters always
give the same bytes.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from factorgraph_nl.errors import ModelFileError
from factorgraph_nl.fileio.outputs import atomic_output

__all__ = ["SCHEMA", "checksum", "params_dir", "read_params", "write_params"]

SCHEMA = "factorgraph_nl/model-params@1"
_FIX = "run fgnl train (or reinstall factorgraph_nl) to regenerate the parameter files"


def params_dir() -> Path:
    """The folder of the shipped parameter files.

    Examples
    --------
    >>> params_dir().name
    'params'
    """
    return Path(__file__).resolve().parent / "params"


def _canonical(payload: Any) -> bytes:
    return json.dumps(payload, sort_keys=True, separators=(",", ":"), allow_nan=False).encode()


def checksum(payload: Any) -> str:
    """SHA-256 (hex) of the canonical JSON of ``payload``.

    Examples
    --------
    >>> checksum({"b": 1, "a": [0.5]}) == checksum({"a": [0.5], "b": 1})
    True
    >>> checksum({"a": 1})[:12]
    '015abd7f5cc5'
    """
    return hashlib.sha256(_canonical(payload)).hexdigest()


def write_params(path: str | Path, kind: str, payload: dict) -> Path:
    """Write ``payload`` as a ``kind`` parameter file (atomically); returns the path.

    Examples
    --------
    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "demo.json"
    >>> _ = write_params(target, "demo", {"weights": [1.0, 2.5]})
    >>> read_params(target, "demo")
    {'weights': [1.0, 2.5]}
    """
    document = {"schema": SCHEMA, "kind": kind, "sha256": checksum(payload), "payload": payload}
    text = json.dumps(document, sort_keys=True, indent=1, allow_nan=False) + "\n"
    with atomic_output(path) as tmp:
        Path(tmp).write_text(text, encoding="utf-8")
    return Path(path)


def read_params(path: str | Path, kind: str) -> dict:
    """The payload of a ``kind`` parameter file; ModelFileError if it is missing or bad.

    Examples
    --------
    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "demo.json"
    >>> _ = target.write_text('{"schema": "factorgraph_nl/model-params@1"')
    >>> read_params(target, "demo")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ModelFileError: parameter file is not valid JSON ...
    """
    source = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ModelFileError("parameter file is missing", value=source, fix=_FIX) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise ModelFileError(
            "parameter file cannot be read", value=type(exc).__name__, fix=_FIX, source=source
        ) from None
    try:
        document = json.loads(text)
    except json.JSONDecodeError as exc:
        raise ModelFileError(
            "parameter file is not valid JSON", value=str(exc), fix=_FIX, source=source
        ) from None
    if not isinstance(document, dict) or document.get("schema") != SCHEMA:
        found = document.get("schema") if isinstance(document, dict) else type(document).__name__
        raise ModelFileError(
            "parameter file has the wrong schema",
            value=found,
            choices=[SCHEMA],
            fix=_FIX,
            source=source,
        )
    if document.get("kind") != kind:
        raise ModelFileError(
            "parameter file holds the wrong kind of model",
            value=document.get("kind"),
            choices=[kind],
            fix=_FIX,
            source=source,
        )
    payload = document.get("payload")
    if not isinstance(payload, dict) or document.get("sha256") != checksum(payload):
        raise ModelFileError(
            "parameter file checksum does not match (corrupt or edited)", value=source, fix=_FIX
        )
    return payload
