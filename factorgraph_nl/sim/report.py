"""How a run is told to its user: one numbering of clauses, and words that cannot mislead.

Everything a user reads about a run (``fgnl run``'s summary, the run picture and GIF)
names the parts of a command by their SDC numbers, from 1, as ``fgnl parse`` and
``fgnl graph`` do and as the paper does. A clause the judge reads as one ("follow the
person | to the lounge") is named by the SDCs it covers: "SDCs 2-3". Internally, and in the
trace file, an SDC is its index in the list, from 0: these functions add the 1.

The controller's own status (``completed``, ``timeout``, ``failed``) says why the run
*stopped*, not whether it obeyed: a controller can finish its last clause and still be
judged "not obeyed". :func:`stop_words` therefore never says "completed"; the verdict,
from the judge, is printed on its own line with its own words.
"""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import Any

__all__ = [
    "clause_number",
    "clause_span",
    "failure_point",
    "failure_points",
    "sdc_label",
    "stop_words",
    "switch_words",
    "verdict_lines",
]

_CLAUSE = re.compile(r"\bclause (\d+)\b")
_AT_TIME = re.compile(r"\bat t=(-?\d+(?:\.\d+)?) s\b")

#: The controller's status -> what it means for the user (never a word for success).
STOP_WORDS: dict[str, str] = {
    "completed": "the planner finished its last clause",
    "timeout": "the time limit was reached",
    "failed": "the planner gave up",
}


def clause_number(index: int) -> str:
    """The number a user sees for the SDC at ``index`` (from 0) of a command: from 1.

    Examples
    --------
    >>> clause_number(0)
    '1'
    """
    return str(int(index) + 1)


def sdc_label(indices: Sequence[int]) -> str:
    """How a user sees the SDCs at ``indices`` (from 0): ``SDC 2`` or ``SDCs 2-3``.

    Examples
    --------
    >>> sdc_label([1]), sdc_label((1, 2))
    ('SDC 2', 'SDCs 2-3')
    """
    numbers = sorted(int(k) + 1 for k in indices)
    if len(numbers) == 1:
        return f"SDC {numbers[0]}"
    return f"SDCs {numbers[0]}-{numbers[-1]}"


def clause_span(sdcs: Sequence[Any], k: int) -> list[int]:
    """The SDC indices (from 0) of the judged clause that holds SDC ``k`` (``[k]`` if unknown).

    Examples
    --------
    >>> follow = [{"verb": "follow", "relation": None, "landmark": "the nurse"},
    ...           {"verb": None, "relation": "to", "landmark": "the kitchen"}]
    >>> clause_span(follow, 1)
    [0, 1]
    """
    if not sdcs or not all(isinstance(sdc, dict) for sdc in sdcs):
        return [k]
    from factorgraph_nl.sim.clauses import group_clauses

    for clause in group_clauses(sdcs):
        if k in clause.sdcs:
            return list(clause.sdcs)
    return [k]


def _renumber(text: str) -> str:
    """Rewrite the controller's ``clause K`` (from 0) as the user's clause number (from 1).

    Examples
    --------
    >>> _renumber("clause 0 not done at max_time")
    'SDC 1 not done at max_time'
    """
    return _CLAUSE.sub(lambda m: f"SDC {clause_number(int(m.group(1)))}", text)


def stop_words(status: str, reason: str = "") -> str:
    """Why the run stopped, in words that do not claim success (the verdict does that).

    Parameters
    ----------
    status : str
        The controller's status: ``completed``, ``timeout`` or ``failed``.
    reason : str, optional
        The controller's reason, clauses numbered from 0 (they are renumbered from 1).

    Examples
    --------
    >>> stop_words("completed", "clause 2 arrived")
    'the planner finished its last clause (SDC 3 arrived)'
    >>> stop_words("timeout", "clause 0 not done at max_time")
    'the time limit was reached (SDC 1 not done at max_time)'
    """
    words = STOP_WORDS.get(status, f"stopped: {status}")
    return f"{words} ({_renumber(reason)})" if reason else words


def _is_standing_order(sdc: Any) -> bool:
    get = sdc.get if isinstance(sdc, dict) else lambda key: getattr(sdc, key, None)
    verb = get("verb") or getattr(sdc, "verb_name", None)
    relation = get("relation") if isinstance(sdc, dict) else getattr(sdc, "relation_name", None)
    return (verb or "") == "avoid" and not relation


def switch_words(switch: Any, sdcs: Sequence[Any]) -> str:
    """One line for the moment the planner moved on from a clause.

    An ``avoid`` clause without a destination is a standing order: the planner moves on at
    once and the order holds to the end of the run, so it is never reported as arrived.

    Parameters
    ----------
    switch : Switch
        Anything with ``t``, ``sdc`` (index from 0) and ``reason``.
    sdcs : sequence
        The command's SDCs, as dicts (the trace's) or :class:`~factorgraph_nl.sdc.SDC`.

    Examples
    --------
    >>> from types import SimpleNamespace as S
    >>> avoid = {"verb": "avoid", "relation": None, "landmark": "the man"}
    >>> print(switch_words(S(t=1.0, sdc=0, reason="arrived"), [avoid]))
    t=  1.0 s: SDC 1 is a standing order (avoid): the planner moves on, it holds to the end
    >>> print(switch_words(S(t=8.0, sdc=0, reason="arrived"), [{"verb": "go"}]))
    t=  8.0 s: planner finished SDC 1 (arrived)
    """
    k = int(switch.sdc)
    label = sdc_label([k])
    if 0 <= k < len(sdcs) and _is_standing_order(sdcs[k]):
        return (
            f"t={switch.t:5.1f} s: {label} is a standing order (avoid): "
            "the planner moves on, it holds to the end"
        )
    return f"t={switch.t:5.1f} s: planner finished {label} ({switch.reason})"


def _result_label(result: Any) -> str:
    sdcs = getattr(result, "sdcs", None)
    return sdc_label(sdcs) if sdcs else f"SDC {clause_number(result.index)}"


def failure_points(verdict: Any, times: Sequence[float]) -> list[tuple[int, str]]:
    """Every step at which a judge's rule broke, with the rule's words; empty if none did.

    A contact (the robot within reach of someone) comes first; then each clause that
    failed: at its ``failed_step`` when the judge gives one, else at the time its reason
    names ("came within 1.2 m at t=14.0 s"), else at the end of the run (a clause whose end
    condition never held broke when the run ended).

    Parameters
    ----------
    verdict : Verdict
        The judge's verdict.
    times : sequence of float
        The time of each step of the run.

    Examples
    --------
    >>> from types import SimpleNamespace as S
    >>> bad = S(index=1, sdcs=(1,), ok=False, reason="came within 1.2 m at t=1.0 s",
    ...         start_step=0, satisfied_step=None, describe=lambda: "avoid 'bob'")
    >>> failure_points(S(ok=False, clauses=(bad,)), [0.0, 0.5, 1.0, 1.5])
    [(2, "SDC 2 avoid 'bob': came within 1.2 m at t=1.0 s")]
    """
    if verdict is None or verdict.ok is not False or not len(times):
        return []
    last = len(times) - 1
    found = []
    contact = getattr(verdict, "contact", None)  # the judge's contact verdict
    if contact is not None:
        found.append(
            (min(int(contact.step), last), f"touched {contact.person} ({contact.distance:.2f} m)")
        )
    for result in verdict.clauses:
        if result.ok is not False:
            continue
        words = f"{_result_label(result)} {result.describe()}: {result.reason}"
        step = getattr(result, "failed_step", None)  # older judges have no failed_step
        if step is None:
            named = _AT_TIME.search(result.reason or "")
            if named is not None:
                t = float(named.group(1))
                step = min(range(len(times)), key=lambda k: abs(times[k] - t))
        found.append(((last if step is None else min(int(step), last)), words))
    return found


def failure_point(verdict: Any, times: Sequence[float]) -> tuple[int, str] | None:
    """The first of :func:`failure_points` (the contact, else the first failed clause).

    Examples
    --------
    >>> from types import SimpleNamespace as S
    >>> failure_point(S(ok=True, clauses=()), [0.0]) is None
    True
    """
    found = failure_points(verdict, times)
    return found[0] if found else None


def verdict_lines(verdict: Any, times: Sequence[float]) -> list[str]:
    """The judge's verdict as lines: the word first, then each clause, numbered from 1.

    Parameters
    ----------
    verdict : Verdict
        The judge's verdict (``ok``, ``clauses``).
    times : sequence of float
        The time of each step of the run (to say when a clause held or broke).

    Examples
    --------
    >>> from types import SimpleNamespace as S
    >>> held = S(index=0, sdcs=(0,), ok=True, reason="robot inside 'kitchen'", start_step=0,
    ...          satisfied_step=2, describe=lambda: "go to 'the kitchen'")
    >>> for line in verdict_lines(S(ok=True, clauses=(held,)), [0.0, 0.5, 1.0]):
    ...     print(line)
    verdict: obeyed
      SDC 1 go to 'the kitchen': held from t=1.0 s (robot inside 'kitchen')
    """
    ok = verdict.ok
    word = "obeyed" if ok else ("not judged" if ok is None else "NOT OBEYED")
    lines = [f"verdict: {word}"]
    contact = getattr(verdict, "contact", None)
    if contact is not None:
        lines.append(f"  {contact.describe()}: nobody may be touched")

    def at(step: int | None) -> str:
        return "" if step is None or not 0 <= step < len(times) else f" t={times[step]:.1f} s"

    for r in verdict.clauses:
        head = f"  {_result_label(r)} {r.describe()}"
        if r.ok:
            lines.append(f"{head}: held from{at(r.satisfied_step)} ({r.reason})")
        elif r.ok is None:
            lines.append(f"{head}: not judged ({r.reason})")
        else:
            step = getattr(r, "failed_step", None)
            when = f" at{at(step)}" if step is not None else ""
            lines.append(f"{head}: not obeyed{when}: {r.reason}")
    if not verdict.clauses and not ok:
        lines.append(f"  {getattr(verdict, 'summary', 'no clauses to judge')}")
    return lines
