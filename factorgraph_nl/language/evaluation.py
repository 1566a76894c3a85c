"""Measure the extractor: held-out field accuracy, HuRIC agreement, SAIL robustness, speed."""

from __future__ import annotations

import json
import time
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from factorgraph_nl.errors import LanguageError
from factorgraph_nl.language.corpus import AnnotatedCommand
from factorgraph_nl.language.parser import parse_command
from factorgraph_nl.language.segment import build_sdcs
from factorgraph_nl.sdc import SDC

__all__ = ["FIELD_NAMES", "field_accuracy", "run_texts", "sail_sentences"]

FIELD_NAMES = ("figure", "verb", "relation", "landmark", "verb_name")


def _fields(sdc: SDC) -> dict[str, Any]:
    return {**sdc.to_json(), "verb_name": sdc.verb_name}


def field_accuracy(
    commands: Iterable[AnnotatedCommand], model_dir: str | Path | None = None
) -> dict[str, Any]:
    """Per-field, exact-SDC and exact-command accuracy of the parser against gold tags.

    Gold SDCs come from the hand (or grammar) annotation through the same segmentation
    rules; predicted SDC ``i`` is compared with gold SDC ``i`` (a missing one is wrong in
    every field). A parse that raises counts as wrong everywhere.

    Examples
    --------
    >>> from factorgraph_nl.language.corpus import parse_annotated
    >>> field_accuracy([parse_annotated("[V Go] [R to] [L the kitchen]")])["exact_sdc"]
    1.0
    """
    totals = dict.fromkeys(FIELD_NAMES, 0)
    exact_sdc = exact_command = n_sdcs = n_commands = 0
    failures: list[str] = []
    for command in commands:
        gold = build_sdcs(command.text, list(command.tokens), list(command.tags))
        try:
            predicted: tuple[SDC, ...] = parse_command(command.text, model_dir=model_dir).sdcs
        except LanguageError:
            predicted = ()
        n_commands += 1
        same = len(gold) == len(predicted)
        for i, want in enumerate(gold):
            n_sdcs += 1
            got = _fields(predicted[i]) if i < len(predicted) else None
            wanted = _fields(want)
            matches = {k: got is not None and got[k] == wanted[k] for k in FIELD_NAMES}
            for k, ok in matches.items():
                totals[k] += ok
            exact_sdc += all(matches.values())
            same = same and all(matches.values())
        exact_command += same
        if not same:
            failures.append(command.text)
    return {
        "commands": n_commands,
        "sdcs": n_sdcs,
        "fields": {k: v / max(n_sdcs, 1) for k, v in totals.items()},
        "exact_sdc": exact_sdc / max(n_sdcs, 1),
        "exact_command": exact_command / max(n_commands, 1),
        "failures": failures,
    }


def run_texts(texts: list[str]) -> dict[str, Any]:
    """Parse every text; count parses, documented errors and SDCs; time it.

    Any exception other than LanguageError propagates (that would be a bug).

    Examples
    --------
    >>> run_texts(["go to the kitchen", ""])["errors"]
    1
    """
    parsed = errors = sdcs = unknown = 0
    start = time.perf_counter()
    for text in texts:
        try:
            result = parse_command(text)
        except LanguageError:
            errors += 1
            continue
        parsed += 1
        sdcs += len(result.sdcs)
        unknown += bool(result.unknown_words)
    seconds = time.perf_counter() - start
    return {
        "texts": len(texts),
        "parsed": parsed,
        "errors": errors,
        "sdcs": sdcs,
        "with_unknown_words": unknown,
        "seconds": seconds,
        "per_second": len(texts) / seconds if seconds > 0 else float("inf"),
    }


def sail_sentences(root: str | Path) -> list[str]:
    """Every SAIL instruction text (single sentences, then paragraphs), stripped.

    Examples
    --------
    >>> sail_sentences("/nonexistent")
    []
    """
    out: list[str] = []
    for name in ("SingleSentence.json", "ParagraphRandom.json"):
        path = Path(root, "instructions", name)
        if not path.exists():
            continue
        data = json.loads(path.read_text(encoding="utf-8"))
        for example in data["examples"]["example"]:
            text = example["instruction"]["__text"]
            out.append(" ".join(text.split()))
    return out


def report(
    huric_root: str | Path | None = None, sail_root: str | Path | None = None
) -> dict[str, Any]:
    """Every number of docs/language.md: held-out accuracy, HuRIC agreement, SAIL, speed.

    Examples
    --------
    >>> sorted(report("/nonexistent", "/nonexistent"))  # doctest: +SKIP
    ['heldout', 'huric', 'sail', 'speed']
    """
    from factorgraph_nl.language import huric
    from factorgraph_nl.language.training import TEST_FILES, load_split

    shared = Path(__file__).resolve().parents[3] / "shared" / "data"
    huric_root = Path(huric_root or shared / "huric")
    sail_root = Path(sail_root or shared / "sail-macmahon")
    out: dict[str, Any] = {"heldout": {}}
    for name in (*TEST_FILES, "huric_test.txt"):
        result = field_accuracy(load_split((name,)))
        result.pop("failures")
        out["heldout"][name] = result
    combined = field_accuracy(load_split(TEST_FILES))
    combined.pop("failures")
    out["heldout"]["all hand + grammar"] = combined
    if (huric_root / "en").is_dir():
        commands = huric.read_huric(huric_root)
        trained = {c.text.lower().strip() for c in load_split(("huric_train.txt",))}
        held = [
            c
            for c in commands
            if c.subset in huric.HELD_OUT_SUBSETS and c.sentence.lower().strip() not in trained
        ]
        out["huric"] = {
            "held_out_commands": len(held),
            "agreement": huric.agreement(held, parse_command),
            "all_656": run_texts([c.sentence for c in commands]),
        }
    sentences = sail_sentences(sail_root)
    if sentences:
        out["sail"] = run_texts(sentences)
    texts = [c.text for c in load_split(TEST_FILES)]
    run_texts(texts[:20])  # warm the model cache
    out["speed"] = run_texts(texts * 4)
    return out


if __name__ == "__main__":  # pragma: no cover
    print(json.dumps(report(), indent=1))
