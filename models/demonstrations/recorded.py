"""Recorded demonstrations: what ``fgnl demonstrate`` saves, read back as training examples.

A demonstration file is a trace (the ``factorgraph_nl/trace@1`` fields: ``command``,
``map``, ``dt``, ``steps`` with the robot's and the people's positions) with the schema
``factorgraph_nl/demonstration@1`` and two more fields: ``verb`` (the verb shown, lower
case) and ``person`` (the name of the person the verb is about, or null). Each file becomes
one :class:`~factorgraph_nl.models.demonstrations.corpus.VerbExample` of family
``"recorded"``: a positive of its verb and a negative of the others
(:mod:`~factorgraph_nl.models.demonstrations.labels`); it is also spoiled into negatives of
its own verb
(played backwards, stopped early, shifted in time: :mod:`.corruptions`), seeded by the
file's contents.
"""

from __future__ import annotations

import json
import zlib
from pathlib import Path

import numpy as np

from factorgraph_nl.errors import FgnlError
from factorgraph_nl.models.demonstrations.corpus import VerbExample
from factorgraph_nl.models.demonstrations.corruptions import corrupt

__all__ = ["DEMONSTRATION_SCHEMA", "RECORDED_CORRUPTIONS", "read_demonstrations"]

DEMONSTRATION_SCHEMA = "factorgraph_nl/demonstration@1"
#: The corruptions every recorded demonstration is spoiled with (negatives of its verb).
RECORDED_CORRUPTIONS: tuple[str, ...] = ("mirrored", "stopped-early", "time-shifted")


def _bad(path: Path, what: str, value: object) -> FgnlError:
    return FgnlError(
        f"demonstration file {what}",
        value=value,
        fix=f"record it again with fgnl demonstrate, or remove {path.name} from the folder",
    )


def _example(path: Path) -> tuple[VerbExample, bytes]:
    raw = path.read_bytes()
    try:
        data = json.loads(raw)
    except (json.JSONDecodeError, UnicodeDecodeError):
        raise _bad(path, "is not JSON", str(path)) from None
    if not isinstance(data, dict) or data.get("schema") != DEMONSTRATION_SCHEMA:
        schema = data.get("schema") if isinstance(data, dict) else type(data).__name__
        raise _bad(path, f"has the wrong schema (want {DEMONSTRATION_SCHEMA})", schema)
    verb = data.get("verb")
    if not isinstance(verb, str) or not verb.strip():
        raise _bad(path, "names no verb", verb)
    steps = data.get("steps") or []
    if len(steps) < 2:
        raise _bad(path, "has fewer than two steps", len(steps))
    robot = np.array([s["robot"] for s in steps], dtype=np.float64)
    person = data.get("person")
    if person is not None:
        try:
            landmark = np.array([s["people"][person] for s in steps], dtype=np.float64)
        except KeyError:
            raise _bad(path, "lacks the person it names in some step", person) from None
    else:
        landmark = np.repeat(robot[-1:], len(robot), axis=0)
    example = VerbExample(
        verb.strip().lower(), robot, landmark, str(data.get("map")), float(data["dt"]), "recorded"
    )
    return example, raw


def read_demonstrations(folder: str | Path) -> tuple[VerbExample, ...]:
    """Every ``*.json`` demonstration in ``folder`` (sorted by name), with its spoiled copies.

    Examples
    --------
    >>> import json, tempfile
    >>> from pathlib import Path
    >>> folder = Path(tempfile.mkdtemp())
    >>> steps = [{"t": t * 0.5, "robot": [t * 0.5, 0.0], "people": {"ann": [-1.0, 0.0]}}
    ...          for t in range(30)]
    >>> record = {"schema": DEMONSTRATION_SCHEMA, "verb": "retreat", "person": "ann",
    ...           "map": "willow", "dt": 0.5, "command": "Retreat from Ann.", "steps": steps}
    >>> _ = (folder / "one.json").write_text(json.dumps(record))
    >>> examples = read_demonstrations(folder)  # Ann stands: shifting her changes nothing
    >>> [e.kind for e in examples], examples[0].family
    (['retreat', 'retreat~mirrored', 'retreat~stopped-early'], 'recorded')
    """
    folder = Path(folder)
    if not folder.is_dir():
        raise FgnlError(
            "--demonstrations is not a folder",
            value=str(folder),
            fix="pass the folder fgnl demonstrate --out wrote to",
        )
    out: list[VerbExample] = []
    for path in sorted(folder.glob("*.json")):
        example, raw = _example(path)
        out.append(example)
        rng = np.random.default_rng(zlib.crc32(raw))
        for name in RECORDED_CORRUPTIONS:
            spoiled = corrupt(rng, name, example.figure, example.landmark, example.dt, None)
            if spoiled is not None:
                kind = f"{example.kind}~{name}"
                out.append(VerbExample(kind, *spoiled, example.map, example.dt, "recorded"))
    if not out:
        raise FgnlError(
            "--demonstrations folder holds no demonstration files",
            value=str(folder),
            fix="record some with fgnl demonstrate SCENARIO --verb V --out FOLDER",
        )
    return tuple(out)
