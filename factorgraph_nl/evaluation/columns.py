"""The columns of the results CSV of ``fgnl evaluate`` (one row per run), and the contact
columns every row gets from the judge's verdict."""

from __future__ import annotations

from typing import Any

__all__ = ["COLUMNS", "PERTURBED_COLUMNS", "approach_columns"]

COLUMNS: tuple[str, ...] = (
    "scenario", "command", "category", "verbs", "map", "condition", "backend", "success",
    "status", "reason", "verdict", "parse_matches", "sim_time", "wall_seconds", "cpu_seconds",
    "replans", "fallback_replans",
    "replan_mean_seconds", "demo_a_obeyed", "demo_b_obeyed", "edit_robot_a", "edit_robot_b",
    "edit_a_b", "objects", "detected_objects", "robot", "closest_person_m", "closest_person",
    "touched",
)  # fmt: skip
#: The rows of perturbed runs (``evaluate_entry(..., perturbation=k)``) add the copy's index.
PERTURBED_COLUMNS: tuple[str, ...] = (*COLUMNS, "variant")


def approach_columns(verdict: Any) -> dict[str, Any]:
    """The CSV's contact columns of a verdict: closest approach to anyone (m, NaN with nobody
    there), to whom, and whether that was a contact.

    Examples
    --------
    >>> from factorgraph_nl.sim.judge import Approach, Verdict
    >>> touch = Approach("bob", 0.2, 3, 0.3)
    >>> approach_columns(Verdict(False, (), "", touch, touch))
    {'closest_person_m': 0.2, 'closest_person': 'bob', 'touched': True}
    """
    closest = verdict.closest
    return {
        "closest_person_m": float("nan") if closest is None else round(closest.distance, 3),
        "closest_person": "" if closest is None else closest.person,
        "touched": verdict.contact is not None,
    }
