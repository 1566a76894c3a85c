"""The evaluation corpus: an index (``corpus.yaml``) of scenario@1 files with gold clauses.

::

    schema: factorgraph_nl/evaluation-corpus@1
    scenarios:
      - id: bring_maria_kitchen            # unique
        file: bring/bring_maria_kitchen.yaml   # relative to the index
        category: bring                    # go | follow | meet | avoid | bring | compound
        verbs: [bring]                     # the verbs of the command, in order
        map: willow
        expected:                          # gold SDCs: what the command means
          - {verb: bring, relation: null, landmark: maria}
          - {verb: null, relation: to, landmark: the kitchen}

The robot plans from the *parsed* command; the judge judges the run against ``expected``, so
a parser error is a failure, not a lucky pass.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from factorgraph_nl.errors import ScenarioError

__all__ = ["CATEGORIES", "CORPUS_SCHEMA", "CorpusEntry", "builtin_corpus_dir", "load_corpus"]

CORPUS_SCHEMA = "factorgraph_nl/evaluation-corpus@1"
#: Table 3's columns, in the paper's order, then the compound row.
CATEGORIES: tuple[str, ...] = ("go", "follow", "avoid", "meet", "bring", "compound")


@dataclass(frozen=True)
class CorpusEntry:
    """One scenario of the corpus (see the module docstring).

    Examples
    --------
    >>> entry = load_corpus()[0]
    >>> entry.category in CATEGORIES, entry.path.is_file()
    (True, True)
    """

    id: str
    path: Path
    category: str
    verbs: tuple[str, ...]
    map: str
    expected: tuple[Mapping[str, Any], ...]

    def load(self) -> Any:
        """The scenario (validated against its world).

        Examples
        --------
        >>> load_corpus()[0].load().command is not None
        True
        """
        from factorgraph_nl.sim.scenario import load_scenario

        return load_scenario(self.path)


def builtin_corpus_dir() -> Path:
    """The shipped corpus folder.

    Examples
    --------
    >>> (builtin_corpus_dir() / "corpus.yaml").is_file()
    True
    """
    return Path(__file__).resolve().parent.parent / "data" / "evaluation"


def _fail(what: str, source: str, **kw: Any) -> ScenarioError:
    return ScenarioError(what, source=source, **kw)


def load_corpus(directory: str | Path | None = None) -> list[CorpusEntry]:
    """Read a corpus folder's ``corpus.yaml`` (default: the shipped corpus).

    Raises ScenarioError (one line) for a missing folder or index, a bad schema, an unknown
    category, a duplicate id or a missing scenario file.

    Examples
    --------
    >>> len(load_corpus()) >= 60
    True
    >>> load_corpus("/no/such/dir")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.ScenarioError: corpus folder not found ...
    """
    folder = Path(directory) if directory is not None else builtin_corpus_dir()
    if not folder.is_dir():
        raise ScenarioError(
            "corpus folder not found", value=str(folder), fix="give --corpus an existing folder"
        )
    index = folder / "corpus.yaml"
    source = str(index)
    if not index.is_file():
        raise _fail("corpus folder has no corpus.yaml", source, fix="add the index file")
    try:
        data = yaml.safe_load(index.read_text(encoding="utf-8"))
    except yaml.YAMLError as err:
        mark = getattr(err, "problem_mark", None)
        where = f" at line {mark.line + 1}" if mark is not None else ""
        problem = " ".join(str(getattr(err, "problem", None) or err).split())
        raise _fail(
            f"corpus.yaml is not valid YAML{where}",
            source,
            value=problem,
            fix="fix the YAML syntax",
        ) from None
    if not isinstance(data, dict) or data.get("schema") != CORPUS_SCHEMA:
        found = data.get("schema") if isinstance(data, dict) else None
        raise _fail(
            "unknown corpus schema",
            source,
            value=found,
            choices=[CORPUS_SCHEMA],
            fix=f"start corpus.yaml with schema: {CORPUS_SCHEMA}",
        )
    entries: list[CorpusEntry] = []
    seen: set[str] = set()
    for row in data.get("scenarios") or []:
        if not isinstance(row, dict) or not {"id", "file", "category", "expected"} <= set(row):
            raise _fail(
                "corpus entry needs id, file, category and expected",
                source,
                value=str(row)[:60],
                fix="give every entry under scenarios: the keys id, file, category and expected",
            )
        if row["category"] not in CATEGORIES:
            raise _fail(
                "unknown category",
                source,
                value=row["category"],
                choices=list(CATEGORIES),
                fix=f"give scenario {row['id']!r} one of the valid categories",
            )
        if row["id"] in seen:
            raise _fail("duplicate scenario id", source, value=row["id"], fix="rename one")
        seen.add(row["id"])
        path = folder / row["file"]
        if not path.is_file():
            raise _fail(
                "scenario file not found",
                source,
                value=row["file"],
                fix=f"give scenario {row['id']!r} a file: path relative to {folder}",
            )
        expected = tuple(dict(e) for e in row["expected"])
        verbs = tuple(row.get("verbs") or [e["verb"] for e in expected if e.get("verb")])
        entries.append(
            CorpusEntry(
                str(row["id"]), path, row["category"], verbs, str(row.get("map", "")), expected
            )
        )
    if not entries:
        raise _fail("corpus has no scenarios", source, fix="list scenarios under 'scenarios:'")
    return entries
