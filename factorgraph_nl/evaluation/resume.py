"""Resumable evaluations: every finished run is recorded as it ends, and skipped next time.

A run's record holds its row of the results table and the files it wrote (its trace and,
for a failed run, its picture). The record is named by a hash of everything the run
depends on (:func:`run_key`): the scenario file and the map and places files it names, the
gold clauses, the condition, the backend, the perturbed copy and its seed, and the code
version (:func:`code_version`, a hash of the installed package's files). Running the same
evaluation again finds the records of the runs already done and runs only the others, so a
killed evaluation, or a lost worker, costs only the runs that were in flight. A change to
the scenario, the models or the code changes the key, so a stale record is never used.

Records are written whole or not at all (a temporary file renamed into place), so an
evaluation killed while writing leaves no half record.
"""

from __future__ import annotations

import base64
import functools
import hashlib
import importlib.util
import json
import os
import tempfile
import zlib
from collections.abc import Mapping
from pathlib import Path
from typing import Any

__all__ = ["RECORD_SCHEMA", "RunStore", "code_version", "run_key"]

RECORD_SCHEMA = "factorgraph_nl/evaluation-record@1"
#: The folder, inside an evaluation's ``--runs`` folder, that holds the records.
RECORDS_FOLDER = ".records"


def _package_folders() -> list[Path]:
    folders = []
    for name in ("factorgraph_nl", "factorgraph_nl.models", "factorgraph_nl.inference"):
        spec = importlib.util.find_spec(name)
        if spec is not None and spec.submodule_search_locations:
            folders.extend(Path(p) for p in spec.submodule_search_locations)
    return folders


@functools.cache
def code_version() -> str:
    """A hash of the installed package's files (code, models, maps, corpora).

    Any edit to a source file, a trained parameter file or a shipped map changes it; the
    compiled ``__pycache__`` files do not count.

    Examples
    --------
    >>> version = code_version()
    >>> len(version), version == code_version()
    (16, True)
    """
    digest = hashlib.sha256()
    for folder in _package_folders():
        for path in sorted(folder.rglob("*")):
            if not path.is_file() or "__pycache__" in path.parts or path.suffix == ".pyc":
                continue
            digest.update(path.relative_to(folder).as_posix().encode())
            digest.update(hashlib.sha256(path.read_bytes()).digest())
    return digest.hexdigest()[:16]


def _referenced_files(scenario_path: Path) -> list[Path]:
    """The scenario file, and the map and places files it names by path (with the image)."""
    import yaml

    files = [scenario_path]
    try:
        data = yaml.safe_load(scenario_path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return files
    if not isinstance(data, dict):
        return files
    for field in ("map", "places"):
        value = data.get(field)
        if not isinstance(value, str):
            continue
        candidate = scenario_path.parent / value
        if candidate.is_file():
            files.append(candidate)
            if field == "map":
                files.extend(_map_image(candidate))
                beside = candidate.with_name(candidate.stem + ".places.yaml")
                if beside.is_file():
                    files.append(beside)
    return files


def _map_image(map_yaml: Path) -> list[Path]:
    import yaml

    try:
        meta = yaml.safe_load(map_yaml.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError):
        return []
    image = meta.get("image") if isinstance(meta, dict) else None
    if isinstance(image, str) and (map_yaml.parent / image).is_file():
        return [map_yaml.parent / image]
    return []


def run_key(entry: Any, settings: Mapping[str, Any]) -> str:
    """The record name of one run: a hash of its inputs and of the code version.

    Parameters
    ----------
    entry : CorpusEntry
        The corpus entry run.
    settings : mapping
        Everything else the run depends on (condition, backend, perturbed copy, ...), as
        JSON-serialisable values.

    Examples
    --------
    >>> from factorgraph_nl.evaluation.corpus import load_corpus
    >>> entry = load_corpus()[0]
    >>> key = run_key(entry, {"condition": "hand", "backend": None})
    >>> key == run_key(entry, {"condition": "hand", "backend": None})
    True
    >>> key == run_key(entry, {"condition": "auto", "backend": None})
    False
    """
    digest = hashlib.sha256()
    described = {
        "id": entry.id,
        "category": entry.category,
        "verbs": list(entry.verbs),
        "map": entry.map,
        "expected": [dict(e) for e in entry.expected],
        "settings": dict(settings),
        "code": code_version(),
    }
    digest.update(json.dumps(described, sort_keys=True).encode())
    for path in _referenced_files(Path(entry.path)):
        digest.update(path.name.encode())
        digest.update(hashlib.sha256(path.read_bytes()).digest())
    return digest.hexdigest()[:24]


def _plain(value: Any) -> Any:
    """numpy scalars as the Python values they hold (for JSON)."""
    item = getattr(value, "item", None)
    if callable(item):
        return item()
    raise TypeError(f"cannot record a {type(value).__name__}")


class RunStore:
    """The records of the finished runs of an evaluation, in ``<folder>/.records/``.

    Parameters
    ----------
    folder : path
        The evaluation's ``--runs`` folder; each run's files are restored there when its
        record is used.

    Examples
    --------
    >>> import tempfile
    >>> store = RunStore(tempfile.mkdtemp())
    >>> store.put("abc", {"scenario": "go_x", "success": True}, {"go_x.json": b"{}"})
    >>> store.get("abc")["row"], store.get("missing")
    ({'scenario': 'go_x', 'success': True}, None)
    >>> store.restore_files(store.get("abc"))
    ['go_x.json']
    """

    def __init__(self, folder: str | os.PathLike[str]) -> None:
        self.folder = Path(folder)
        self.records = self.folder / RECORDS_FOLDER

    def get(self, key: str) -> dict[str, Any] | None:
        """The record of run ``key``, or None when it has not finished (or is unreadable).

        Examples
        --------
        >>> import tempfile
        >>> RunStore(tempfile.mkdtemp()).get("nothing") is None
        True
        """
        path = self.records / f"{key}.json"
        try:
            record = json.loads(path.read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None
        if not isinstance(record, dict) or record.get("schema") != RECORD_SCHEMA:
            return None
        return record

    def put(self, key: str, row: Mapping[str, Any], files: Mapping[str, bytes]) -> None:
        """Record a finished run (its row and files), whole or not at all.

        Examples
        --------
        >>> import tempfile
        >>> store = RunStore(tempfile.mkdtemp())
        >>> store.put("k", {"replans": 3}, {})
        >>> store.get("k")["row"]["replans"]
        3
        """
        self.records.mkdir(parents=True, exist_ok=True)
        record = {
            "schema": RECORD_SCHEMA,
            "key": key,
            "row": dict(row),
            # zlib, then base64: a trace shrinks about tenfold.
            "files": {
                name: base64.b64encode(zlib.compress(data, 6)).decode("ascii")
                for name, data in files.items()
            },
        }
        text = json.dumps(record, default=_plain)
        handle, tmp = tempfile.mkstemp(dir=self.records, prefix=f".{key}.", suffix=".tmp")
        try:
            with os.fdopen(handle, "w", encoding="utf-8") as out:
                out.write(text)
            os.chmod(tmp, 0o644)
            os.replace(tmp, self.records / f"{key}.json")
        except BaseException:
            Path(tmp).unlink(missing_ok=True)
            raise

    def write_files(self, files: Mapping[str, bytes]) -> None:
        """Write a run's files (trace, picture) into the runs folder.

        Examples
        --------
        >>> import tempfile
        >>> store = RunStore(tempfile.mkdtemp())
        >>> store.write_files({"a.json": b"{}"})
        >>> (store.folder / "a.json").read_bytes()
        b'{}'
        """
        for name, data in files.items():
            parts = [p for p in Path(name).parts if p not in ("", ".", "..", "/")]
            target = self.folder.joinpath(*parts)  # never outside the runs folder
            if not target.is_file() or target.read_bytes() != data:
                target.parent.mkdir(parents=True, exist_ok=True)
                target.write_bytes(data)

    def restore_files(self, record: Mapping[str, Any]) -> list[str]:
        """Write a recorded run's files back into the runs folder; their names.

        Examples
        --------
        >>> import tempfile
        >>> RunStore(tempfile.mkdtemp()).restore_files({"files": {}})
        []
        """
        files = {
            name: zlib.decompress(base64.b64decode(text)) for name, text in record["files"].items()
        }
        self.write_files(files)
        return sorted(files)
