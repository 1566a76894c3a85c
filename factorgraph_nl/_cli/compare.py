"""``fgnl compare``: every backend on the same first planning step, in one table.

For each backend: the plan's cost, the grounding chosen for each SDC (landmark, and the
piece of the path that grounds its relation), the candidate path pairs it scored and
the time it took. Each backend plans on a fresh copy of the graph (its ``can_run`` is
asked on another), so every time includes computing the factor tables and no one
profits from another's. pgmpy's one-off import (about 2 s) is done before timing. A
backend whose ``can_run`` refuses the graph shows its reason instead of a cost.
"""

from __future__ import annotations

import time
from typing import Any

import click


def _groundings(plan: Any, sdc_count: int) -> str:
    parts = []
    for k in range(sdc_count):
        landmark = plan.assignment.get(f"landmark[{k}]")
        segment = plan.assignment.get(f"segment[{k}]")
        words = [w for w in (landmark, segment) if w]
        parts.append(f"{k + 1}:" + ("/".join(words) if words else "-"))  # SDCs from 1
    return " ".join(parts)


def _import_pgmpy() -> None:
    import warnings

    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import pgmpy.inference  # noqa: F401


def compare_rows(graph: Any, names: list[str], budget: Any) -> list[dict[str, Any]]:
    """Run each backend on a fresh copy of ``graph``: one row (a dict) per backend.

    Examples
    --------
    >>> from factorgraph_nl.testing import example_graph
    >>> from factorgraph_nl.inference.registry import Budget
    >>> rows = compare_rows(example_graph(), ["enumerate"], Budget())
    >>> rows[0]["backend"], rows[0]["groundings"].startswith("1:person 2:kitchen/")
    ('enumerate', True)
    """
    from factorgraph_nl.inference.registry import can_run, collect_stats, get_backend, run_backend

    rows = []
    for name in names:
        chosen = get_backend(name)
        ok, reason = can_run(chosen, graph.with_candidates(robot=graph.paths("robot_path")))
        if not ok:
            rows.append({"backend": name, "refused": reason})
            continue
        if type(chosen).__module__.endswith("inference.pgmpy"):
            _import_pgmpy()
        fresh = graph.with_candidates(robot=graph.paths("robot_path"))
        with collect_stats() as stats:
            started = time.perf_counter()
            plan = run_backend(chosen, fresh, budget)
            seconds = time.perf_counter() - started
        rows.append(
            {
                "backend": name,
                "cost": plan.cost,
                "groundings": _groundings(plan, len(graph.sdcs)),
                "robot_path": plan.assignment.get("robot_path", ""),
                "candidates": stats.candidates,
                "ms": 1000.0 * seconds,
                "notes": "; ".join(stats.notes),
            }
        )
    return rows


def format_table(rows: list[dict[str, Any]]) -> str:
    """The rows as an aligned text table (refusals show their reason).

    Examples
    --------
    >>> print(format_table([{"backend": "x", "refused": "too big"}]))
    backend  cost  groundings  candidates  ms
    x        refused: too big
    """
    header = ("backend", "cost", "groundings", "candidates", "ms")
    body = []
    for row in rows:
        if "refused" in row:
            body.append((row["backend"], f"refused: {row['refused']}"))
            continue
        candidates = "-" if row["candidates"] is None else str(row["candidates"])
        body.append(
            (
                row["backend"],
                f"{row['cost']:.3f}",
                row["groundings"],
                candidates,
                f"{row['ms']:.1f}",
            )
        )
    full = [r for r in body if len(r) == 5]
    widths = [max(len(r[i]) for r in [header, *full]) for i in range(5)]
    widths[0] = max(len(r[0]) for r in [header, *body])
    lines = ["  ".join(h.ljust(w) for h, w in zip(header, widths, strict=True)).rstrip()]
    for row in body:
        if len(row) == 2:
            lines.append(f"{row[0].ljust(widths[0])}  {row[1]}")
        else:
            lines.append("  ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)).rstrip())
    return "\n".join(lines)


#: Printed under the table: what its columns mean and how to read the costs.
COLUMNS_EXPLAINED = """\
cost: the plan's total cost in nats, the sum of its factors' costs (lower is better).
groundings: per SDC, numbered from 1: what grounds its landmark / which piece of the path
  grounds its relation.
candidates: the candidate path pairs the backend scored; ms: its wall-clock time.
A lower cost from beam or max_product than from enumerate is not a bug: enumerate scores a
fixed set of candidate paths exactly, while beam and max_product grow their own, longer
paths from the roadmap and can find a better one outside that set."""


def _check_positive(option: str, value: float | None, example: str) -> None:
    """A budget option must be positive; the error shows the value as it was given.

    Examples
    --------
    >>> _check_positive("--max-ms", -5.0, "a number")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.BackendError: --max-ms must be positive '-5'; fix: give --max-ms a number
    """
    from factorgraph_nl.errors import BackendError

    if value is not None and not value > 0:
        raise BackendError(
            f"{option} must be positive",
            value=format(value, "g"),
            fix=f"give {option} {example}",
        )


@click.command("compare")
@click.argument("command_text", metavar="COMMAND")
@click.option(
    "--backends",
    default=None,
    help="Comma-separated backend names (default: every registered backend).",
)
@click.option("--scenario", "scenario_path", default=None, help="A scenario@1 YAML file.")
@click.option("--max-ms", type=float, default=None, help="Time budget per backend (ms).")
@click.option("--max-candidates", type=int, default=None, help="Candidate path pairs per backend.")
@click.option("--paths", is_flag=True, help="Also print each backend's robot path.")
def command(
    command_text: str,
    backends: str | None,
    scenario_path: str | None,
    max_ms: float | None,
    max_candidates: int | None,
    paths: bool,
) -> None:
    """Plan COMMAND's first step with several backends and compare them in one table."""
    from factorgraph_nl.inference.registry import Budget, backend_names, get_backend
    from factorgraph_nl.sim.first_step import first_step_graph

    _check_positive("--max-ms", max_ms, "a number of milliseconds, e.g. --max-ms 200")
    _check_positive("--max-candidates", max_candidates, "a count, e.g. --max-candidates 1000")
    names = backend_names() if not backends else [n.strip() for n in backends.split(",")]
    for name in names:
        get_backend(name)  # unknown names fail before the world loads (exit 2)
    budget = Budget(
        max_seconds=None if max_ms is None else max_ms / 1000.0, max_candidates=max_candidates
    )
    graph = first_step_graph(command_text, scenario_path)
    rows = compare_rows(graph, names, budget)
    click.echo(f"command: {command_text}")
    click.echo(format_table(rows))
    click.echo(COLUMNS_EXPLAINED)
    if paths:
        for row in rows:
            if "robot_path" in row:
                click.echo(f"{row['backend']}: robot path {row['robot_path']} ({row['notes']})")
