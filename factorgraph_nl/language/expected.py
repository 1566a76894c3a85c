"""Test sets written as the SDCs a person expects, and exact-SDC scoring per category.

The annotated corpora (:mod:`factorgraph_nl.language.corpus`) mark fields inline and get
their gold SDCs through the parser's own segmentation rules, so they cannot test those
rules. A file read here writes each expected SDC out in full, independently of the code::

    #@ category=ellipsis
    Go to the bathroom and then the study.
      = go | to | the bathroom
      = go | to | the study

Each ``=`` line is ``VERB | RELATION | LANDMARK [| =REFERENT]``: ``VERB`` is the lemma, or
``lemma>name`` when the normalised verb differs (``escort>bring``); ``-`` is a missing
field; ``=REFERENT`` is what a pronoun, "here" or "there" refers to (``-`` for nothing).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from factorgraph_nl.errors import LanguageError
from factorgraph_nl.sdc import SDC

__all__ = [
    "EVERYDAY_TEST_FILE",
    "ExpectedCommand",
    "ExpectedSDC",
    "read_expected",
    "score_expected",
]

#: The held-out everyday-commands test set (never trained or tuned on).
EVERYDAY_TEST_FILE = "everyday_test.txt"
_FIX = "write '  = VERB | RELATION | LANDMARK [| =REFERENT]' under the command"


@dataclass(frozen=True)
class ExpectedSDC:
    """One expected clause: lemma, normalised verb, relation, landmark and maybe referent.

    ``refers_to`` is ``None`` when not scored, ``""`` when the pronoun refers to nothing.

    Examples
    --------
    >>> ExpectedSDC.parse("escort>bring | - | the guest").verb_name
    'bring'
    """

    verb_lemma: str | None
    verb_name: str | None
    relation: str | None
    landmark: str | None
    refers_to: str | None = None

    @classmethod
    def parse(cls, line: str) -> ExpectedSDC:
        """Read ``VERB | RELATION | LANDMARK [| =REFERENT]``.

        Examples
        --------
        >>> ExpectedSDC.parse("follow | - | her | =the courier").refers_to
        'the courier'
        >>> ExpectedSDC.parse("go | to")
        Traceback (most recent call last):
        ...
        factorgraph_nl.errors.LanguageError: expected SDC needs 3 or 4 fields 'go | to'; fix: ...
        """
        parts = [p.strip() for p in line.split("|")]
        if len(parts) not in (3, 4) or (len(parts) == 4 and not parts[3].startswith("=")):
            raise LanguageError("expected SDC needs 3 or 4 fields", value=line, fix=_FIX)

        def field(text: str) -> str | None:
            return None if text == "-" else text

        verb = field(parts[0])
        lemma, _, name = (verb or "").partition(">")
        refers = None
        if len(parts) == 4:
            refers = "" if parts[3] == "=-" else parts[3][1:].strip()
        return cls(lemma or None, (name or lemma) or None, field(parts[1]), field(parts[2]), refers)

    def matches(self, sdc: SDC) -> dict[str, bool]:
        """Which fields of a parsed SDC agree (figure must be the implicit "you").

        Examples
        --------
        >>> from factorgraph_nl.testing import sdc
        >>> ExpectedSDC.parse("go | to | the kitchen").matches(sdc("go", "to", "the kitchen"))
        {'figure': True, 'verb': True, 'verb_name': True, 'relation': True, 'landmark': True}
        """
        out = {
            "figure": sdc.to_json()["figure"] == "you",
            "verb": sdc.verb_lemma == self.verb_lemma,
            "verb_name": sdc.verb_name == self.verb_name,
            "relation": sdc.relation_name == self.relation,
            "landmark": sdc.landmark_text == self.landmark,
        }
        if self.refers_to is not None:
            out["refers_to"] = (sdc.landmark_refers_to or "") == self.refers_to
        return out


@dataclass(frozen=True)
class ExpectedCommand:
    """A command, its category and its expected SDCs.

    Examples
    --------
    >>> cmd = ExpectedCommand("Stop.", "new_verbs", (ExpectedSDC.parse("stop | - | -"),))
    >>> len(cmd.sdcs)
    1
    """

    text: str
    category: str
    sdcs: tuple[ExpectedSDC, ...]


def read_expected(path: str | Path) -> list[ExpectedCommand]:
    """The commands of an expected-SDC file, in file order.

    Examples
    --------
    >>> from factorgraph_nl.language.model import default_model_dir
    >>> commands = read_expected(default_model_dir() / EVERYDAY_TEST_FILE)
    >>> len(commands) >= 150
    True
    """
    path = Path(path)
    commands: list[tuple[str, str, list[ExpectedSDC]]] = []
    category = ""
    for number, raw in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
        line = raw.rstrip()
        if line.startswith("#@"):
            for item in line[2:].split():
                key, _, value = item.partition("=")
                if key == "category":
                    category = value
            continue
        if not line.strip() or line.startswith("#"):
            continue
        if line.lstrip().startswith("= ") and line[:1].isspace():
            if not commands:
                raise LanguageError(
                    "expected SDC before any command", value=line, fix=_FIX, source=f"{path}"
                )
            try:
                commands[-1][2].append(ExpectedSDC.parse(line.lstrip()[2:]))
            except LanguageError as err:
                raise LanguageError(
                    err.what, value=err.value, fix=err.fix, source=f"{path}:{number}"
                ) from None
            continue
        commands.append((line, category, []))
    return [ExpectedCommand(text, cat, tuple(sdcs)) for text, cat, sdcs in commands]


def score_expected(
    commands: Iterable[ExpectedCommand], model_dir: str | Path | None = None
) -> dict[str, Any]:
    """Exact-SDC and exact-command accuracy, overall and per category.

    Expected SDC ``i`` is compared with parsed SDC ``i``; a missing or extra SDC is wrong,
    and so is every SDC of a command the parser refuses.

    Examples
    --------
    >>> want = (ExpectedSDC.parse("go | to | the kitchen"),)
    >>> cmd = ExpectedCommand("Go to the kitchen.", "x", want)
    >>> score_expected([cmd])["categories"]["x"]["exact_sdc"]
    1.0
    """
    from factorgraph_nl.language.parser import parse_command

    per: dict[str, dict[str, Any]] = defaultdict(
        lambda: {"commands": 0, "sdcs": 0, "exact_sdc_count": 0, "exact_command_count": 0}
    )
    failures: list[dict[str, Any]] = []
    for command in commands:
        try:
            parsed: tuple[SDC, ...] = parse_command(command.text, model_dir=model_dir).sdcs
        except LanguageError:
            parsed = ()
        slot = per[command.category]
        slot["commands"] += 1
        # every expected SDC, plus each extra parsed one, is one SDC to get right
        slot["sdcs"] += max(len(command.sdcs), len(parsed))
        good = sum(
            i < len(parsed) and all(want.matches(parsed[i]).values())
            for i, want in enumerate(command.sdcs)
        )
        slot["exact_sdc_count"] += good
        whole = good == len(command.sdcs) == len(parsed)
        slot["exact_command_count"] += whole
        if not whole:
            failures.append(
                {
                    "category": command.category,
                    "command": command.text,
                    "parsed": [_compact(s) for s in parsed],
                }
            )
    categories = {
        name: {
            "commands": s["commands"],
            "sdcs": s["sdcs"],
            "exact_sdc": s["exact_sdc_count"] / max(s["sdcs"], 1),
            "exact_command": s["exact_command_count"] / max(s["commands"], 1),
        }
        for name, s in per.items()
    }
    n_sdcs = sum(s["sdcs"] for s in per.values())
    n_commands = sum(s["commands"] for s in per.values())
    return {
        "commands": n_commands,
        "sdcs": n_sdcs,
        "exact_sdc": sum(s["exact_sdc_count"] for s in per.values()) / max(n_sdcs, 1),
        "exact_command": sum(s["exact_command_count"] for s in per.values()) / max(n_commands, 1),
        "categories": categories,
        "failures": failures,
    }


def _compact(sdc: SDC) -> str:
    verb = sdc.verb_lemma or "-"
    if sdc.verb_name and sdc.verb_name != sdc.verb_lemma:
        verb += ">" + sdc.verb_name
    refers = f" | ={sdc.landmark_refers_to}" if sdc.landmark_refers_to else ""
    return f"{verb} | {sdc.relation_name or '-'} | {sdc.landmark_text or '-'}{refers}"
