"""Table 3: success per verb, overall and compound, beside the paper's numbers."""

from __future__ import annotations

from typing import Any

__all__ = [
    "PAPER_TABLE3",
    "VERB_COLUMNS",
    "contact_note",
    "fallback_note",
    "format_robots",
    "format_table3",
    "table3",
]

VERB_COLUMNS: tuple[str, ...] = ("go", "follow", "avoid", "meet", "bring")

#: Kollar et al. (2010), Table 3, in percent (None: not reported).
PAPER_TABLE3: dict[str, dict[str, float | None]] = {
    "Hand": {"go": 90, "follow": 80, "avoid": 78, "meet": 70, "bring": 29, "overall": 69},
    "Auto": {"go": None, "follow": None, "avoid": None, "meet": None, "bring": None,
             "overall": 60},
    "Compound": {"go": None, "follow": None, "avoid": None, "meet": None, "bring": None,
                 "overall": 60},
}  # fmt: skip


def table3(frame: Any) -> dict[str, dict[str, float | None]]:
    """Success rates (percent) of a results frame: a row for the condition, one for compound.

    The condition's row covers the single-verb scenarios (per verb and overall), as in the
    paper; "Compound" covers the compound scenarios.

    Examples
    --------
    >>> import pandas as pd
    >>> frame = pd.DataFrame({"category": ["go", "go", "compound"], "condition": "hand",
    ...                       "success": [True, False, True]})
    >>> table3(frame)["Hand"]["go"], table3(frame)["Compound"]["overall"]
    (50.0, 100.0)
    """
    condition = str(frame["condition"].iloc[0]).capitalize() if len(frame) else "Hand"
    single = frame[frame["category"] != "compound"]
    row: dict[str, float | None] = {}
    for verb in VERB_COLUMNS:
        part = single[single["category"] == verb]["success"]
        row[verb] = round(100.0 * float(part.mean()), 1) if len(part) else None
    row["overall"] = round(100.0 * float(single["success"].mean()), 1) if len(single) else None
    compound = frame[frame["category"] == "compound"]["success"]
    empty = dict.fromkeys(VERB_COLUMNS)
    return {
        condition: row,
        "Compound": {
            **empty,
            "overall": round(100.0 * float(compound.mean()), 1) if len(compound) else None,
        },
    }


def format_table3(frame: Any, backend: str = "") -> str:
    """Table 3 as text: ours and the paper's, row by row.

    Examples
    --------
    >>> import pandas as pd
    >>> frame = pd.DataFrame({"category": ["go", "compound"], "condition": "hand",
    ...                       "success": [True, True]})
    >>> print(format_table3(frame).splitlines()[0])  # doctest: +NORMALIZE_WHITESPACE
    Table 3         Go  Follow  Avoid  Meet  Bring  Overall
    """

    def cell(value: float | None) -> str:
        return "-" if value is None else f"{value:.0f}%"

    ours = table3(frame)
    header = f"{'Table 3':<22}" + "".join(
        f"{name:>8}" for name in ("Go", "Follow", "Avoid", "Meet", "Bring", "Overall")
    )
    lines = [header]
    counts = frame.groupby("category")["success"].agg(["sum", "count"]) if len(frame) else None
    for name, row in ours.items():
        label = f"{name} ({backend})" if backend else name
        lines.append(
            f"{label:<22}" + "".join(f"{cell(row[k]):>8}" for k in (*VERB_COLUMNS, "overall"))
        )
        paper = PAPER_TABLE3.get(name, {})
        lines.append(
            f"{'  paper':<22}"
            + "".join(f"{cell(paper.get(k)):>8}" for k in (*VERB_COLUMNS, "overall"))
        )
    if counts is not None:
        detail = ", ".join(f"{c} {int(r['sum'])}/{int(r['count'])}" for c, r in counts.iterrows())
        lines.append(f"scenarios obeyed: {detail}")
    note = fallback_note(frame)
    if note:
        lines.append(note)
    return "\n".join(lines)


def fallback_note(frame: Any) -> str:
    """One line on how many re-plans the chosen backend refused (the fallback planned them).

    Empty when it refused none, or the frame has no ``fallback_replans`` column.

    Examples
    --------
    >>> import pandas as pd
    >>> frame = pd.DataFrame({"backend": "pgmpy", "replans": [10, 30],
    ...                       "fallback_replans": [10, 5]})
    >>> fallback_note(frame)
    'pgmpy refused 15 of 40 re-plans (38%) in 2 of 2 runs; enumerate planned those'
    """
    from factorgraph_nl.control.planning import FALLBACK_BACKEND

    if "fallback_replans" not in frame or not len(frame) or not frame["fallback_replans"].sum():
        return ""
    refused, total = int(frame["fallback_replans"].sum()), int(frame["replans"].sum())
    runs = int((frame["fallback_replans"] > 0).sum())
    backend = (
        ", ".join(str(b) for b in dict.fromkeys(frame["backend"]))
        if "backend" in frame
        else "the backend"
    )
    return (
        f"{backend} refused {refused} of {total} re-plans ({100 * refused / max(total, 1):.0f}%) "
        f"in {runs} of {len(frame)} runs; {FALLBACK_BACKEND} planned those"
    )


def format_robots(frame: Any) -> str:
    """Table 3 with one row per robot (the planner and each null robot), all scenarios of a
    category counted (compound in its own column), and the null robots' unfair passes.

    Examples
    --------
    >>> import pandas as pd
    >>> frame = pd.DataFrame({"robot": ["planner", "stay"], "scenario": "go_lab",
    ...                       "category": "go", "verbs": "go",
    ...                       "success": [True, True], "touched": False,
    ...                       "closest_person_m": float("nan")})
    >>> print(format_robots(frame))  # doctest: +NORMALIZE_WHITESPACE
    Table 3 by robot      Go  Follow  Avoid  Meet  Bring  Overall  Compound
    planner             100%       -      -     -      -     100%         -
    stay                100%       -      -     -      -     100%         -
    null robots passing scenarios they must fail: 1 (stay: go_lab)
    """
    from factorgraph_nl.evaluation.baselines import unfair_rows

    def cell(part: Any) -> str:
        return "-" if not len(part) else f"{100.0 * float(part.mean()):.0f}%"

    names = ("Go", "Follow", "Avoid", "Meet", "Bring", "Overall", "Compound")
    widths = (6, 8, 7, 6, 7, 9, 10)
    lines = [
        f"{'Table 3 by robot':<18}"
        + "".join(f"{n:>{w}}" for n, w in zip(names, widths, strict=True))
    ]
    for robot, rows in frame.groupby("robot", sort=False):
        single = rows[rows["category"] != "compound"]
        cells = [cell(single[single["category"] == v]["success"]) for v in VERB_COLUMNS]
        cells += [cell(single["success"]), cell(rows[rows["category"] == "compound"]["success"])]
        lines.append(
            f"{robot:<18}" + "".join(f"{c:>{w}}" for c, w in zip(cells, widths, strict=True))
        )
    unfair = unfair_rows(frame)
    detail = ", ".join(
        f"{r}: {s}" for r, s in zip(unfair["robot"], unfair["scenario"], strict=True)
    )
    lines.append(
        f"null robots passing scenarios they must fail: {len(unfair)}"
        + (f" ({detail})" if detail else "")
    )
    return "\n".join(lines)


def contact_note(frame: Any) -> str:
    """How many runs touched someone, and the closest approach to anyone, per robot.

    Examples
    --------
    >>> import pandas as pd
    >>> frame = pd.DataFrame({"robot": "planner", "touched": [True, False],
    ...                       "closest_person_m": [0.2, 1.5]})
    >>> contact_note(frame)
    'contacts: planner 1/2 runs touched someone (closest approach 0.20 m)'
    """
    if "touched" not in frame or not len(frame):
        return ""
    parts = []
    for robot, rows in frame.groupby("robot", sort=False):
        closest = rows["closest_person_m"].min()
        near = "nobody present" if closest != closest else f"closest approach {closest:.2f} m"
        touched = int(rows["touched"].astype(bool).sum())
        parts.append(f"{robot} {touched}/{len(rows)} runs touched someone ({near})")
    return "contacts: " + "; ".join(parts)
