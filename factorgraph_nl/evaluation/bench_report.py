"""Text tables, the scaling plot and the Markdown section of ``fgnl bench`` results.

The numbers come from :func:`factorgraph_nl.evaluation.bench.run_benchmark`; this module only shows
them.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = ["MARKERS", "check_markdown", "format_report", "plot", "update_markdown"]

from factorgraph_nl.evaluation.bench_common import _num, _table


def _verdict(met: bool | None) -> str:
    return "not measured" if met is None else ("MET" if met else "NOT MET")


_METHOD = {"belief_propagation": "BP", "variable_elimination": "VE"}


def _latency_lines(rows: list[dict[str, Any]]) -> list[str]:
    lines = ["re-plan latency (median ms; the factor tables are computed inside the timed call)"]
    head = ("SDCs", "pairs", "enumerate", "tables", "search", "Alg.1 loop", "loop/enum", "peak MB")
    cells = [
        (
            r["sdcs"],
            r["pairs"],
            _num(r["enumerate_ms"], 2),
            _num(r.get("tables_ms"), 2),
            _num(r["enumerate_search_ms"], 3),
            _num(r.get("alg1_loop_ms")),
            _num(r.get("loop_over_enumerate")),
            _num(r.get("enumerate_peak_mb")),
        )
        for r in rows
    ]
    return lines + _table(head, cells)


def _target_lines(t: dict[str, Any]) -> list[str]:
    lines = ["targets:"]
    lines.append(
        f"  enumerate 1000 pairs <= {_num(t.get('enumerate_1000_pairs_target_ms'), 0)} ms: "
        f"{_num(t.get('enumerate_1000_pairs_ms'), 2)} ms (slowest command; search alone "
        f"{_num(t.get('enumerate_1000_pairs_search_ms'), 3)} ms): "
        f"{_verdict(t.get('enumerate_1000_pairs_met'))}"
    )
    lines.append(
        f"  max_product over 30 pathlets <= {_num(t.get('max_product_horizon_30_target_ms'), 0)}"
        f" ms: {_num(t.get('max_product_horizon_30_ms'))} ms: "
        f"{_verdict(t.get('max_product_horizon_30_met'))}"
    )
    pgmpy = t.get("pgmpy_inference") or {}
    if pgmpy:
        goal = _num(pgmpy.get("target"), 0)
        if pgmpy.get("met") is None:
            lines.append(f"  inference >= {goal}x pgmpy at 10^6 joint assignments: not measured")
        else:
            lines.append(
                f"  inference >= {goal}x pgmpy at 10^6 joint assignments, same optimum: "
                f"{_num(pgmpy['bp_min'], 0)}x BP, {_num(pgmpy['ve_min'], 0)}x VE: "
                f"{_verdict(pgmpy['met'])}"
            )
    return lines


def format_report(result: dict[str, Any]) -> str:
    """The benchmark as text tables (medians in ms, ratios) and the targets, met or not.

    Examples
    --------
    >>> print(format_report({"latency": [], "deep": [], "targets": {},
    ...     "max_product_horizon_30": {}, "features": {}}).splitlines()[0])
    re-plan latency (median ms; the factor tables are computed inside the timed call)
    """
    from factorgraph_nl.evaluation.bench_pgmpy import format_pgmpy

    rows = result["latency"]
    lines = _latency_lines(rows)
    if result.get("pgmpy"):
        lines += ["", *format_pgmpy(result["pgmpy"], None)]
    lines.append("")
    lines.append("deeper search within the budget of 1000 pairs (cost vs enumerate's)")
    lines += _table(
        ("SDCs", "backend", "depth", "ms", "cost", "enum cost", "pathlets"),
        [
            (
                r["sdcs"],
                r["backend"],
                r["depth"],
                _num(r["ms"]),
                _num(r["cost"], 2),
                _num(r["enumerate_cost"], 2),
                r["pathlets"],
            )
            for r in result["deep"]
        ],
        width=11,
    )
    h30 = result["max_product_horizon_30"]
    if h30:
        lines.append("")
        lines.append(
            f"max_product, {h30['horizon_pathlets']}-pathlet horizon ({h30['command']}): chain "
            f"{_num(h30['chain_ms'])} ms over {h30['chain_states']} states, plan with exact "
            f"re-scoring {_num(h30['plan_ms'])} ms, path of {h30['plan_pathlets']} pathlets"
        )
    if result["features"]:
        lines.append("")
        lines.append(
            "feature extractors (median ms): "
            + ", ".join(f"{k} {_num(v, 2)}" for k, v in result["features"].items())
        )
    if result.get("closed_loop"):
        from factorgraph_nl.evaluation.bench_closed_loop import format_closed_loop

        lines.append("")
        lines += format_closed_loop(result["closed_loop"])
    if result["targets"]:
        lines.append("")
        lines += _target_lines(result["targets"])
    env = result.get("environment", {})
    if env:
        lines.append("")
        lines.append(
            f"noise: median of {env.get('repeats', '?')} timed run(s) after a warm-up, one BLAS "
            "thread; other processes on the machine move single numbers by tens of per cent; "
            "the pgmpy ratios are steadier (each from calls made back to back)"
        )
    return "\n".join(lines)


def _at_least_a_decade(ax: Any) -> None:
    """Widen each log axis of ``ax`` to span a decade or more around its data.

    One pair count (``--quick``) would otherwise leave its points squeezed against an edge,
    and a small spread of latencies would be labelled in fractions of one power of ten.
    """

    for axis, getter, setter in (("x", "get_xdata", "set_xlim"), ("y", "get_ydata", "set_ylim")):
        if getattr(ax, f"get_{axis}scale")() != "log":
            continue
        values = [v for line in ax.lines for v in getattr(line, getter)() if v and v > 0]
        if not values:
            continue
        low, high = min(values), max(values)
        if high / low < 10:
            middle = math.sqrt(low * high)
            getattr(ax, setter)(middle / 10**0.6, middle * 10**0.6)


def plot(result: dict[str, Any], out_path: str) -> None:
    """The scaling plot: latency vs candidates, inference vs pgmpy, vs depth, vs SDCs.

    Examples
    --------
    >>> plot  # doctest: +ELLIPSIS
    <function plot at ...>
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from factorgraph_nl.evaluation.bench_pgmpy import plot_pgmpy
    from factorgraph_nl.fileio.outputs import atomic_output

    fig, grid = plt.subplots(2, 2, figsize=(13, 10))
    (candidates, pgmpy), (depth, sdcs) = grid
    rows = result["latency"]
    colours = {1: "tab:blue", 2: "tab:orange", 3: "tab:green"}
    methods = (
        ("enumerate_ms", "enumerate (re-plan)", "o-"),
        ("enumerate_search_ms", "enumerate (search only)", "x:"),
        ("alg1_loop_ms", "Alg. 1 loop", "s--"),
    )
    for k in sorted({r["sdcs"] for r in rows}):
        mine = [r for r in rows if r["sdcs"] == k]
        for key, label, style in methods:
            points = [(r["pairs"], r[key]) for r in mine if key in r]
            if points:
                candidates.plot(
                    *zip(*points, strict=True),
                    style,
                    color=colours.get(k),
                    label=f"{label}, {k} SDC",
                )
    candidates.set(xscale="log", yscale="log", xlabel="candidate path pairs", ylabel="ms")
    candidates.set_title("re-plan latency vs candidates")
    plot_pgmpy(pgmpy, result.get("pgmpy") or [])
    depths = sorted({r["depth"] for r in result["deep"]})
    for name, style in (("beam", "o-"), ("max_product", "s--")):
        for k in sorted({r["sdcs"] for r in result["deep"]}):
            mine = [r for r in result["deep"] if r["backend"] == name and r["sdcs"] == k]
            if mine:
                depth.plot(
                    [r["depth"] for r in mine],
                    [r["ms"] for r in mine],
                    style,
                    color=colours.get(k),
                    label=f"{name}, {k} SDC",
                )
    depth.set(xscale="log", yscale="log", ylabel="re-plan ms")
    depth.set_xlabel("beam depth / max_product horizon (pathlets)")
    if depths:
        depth.set_xticks(depths, [str(d) for d in depths])
        depth.minorticks_off()
    depth.set_title("latency vs depth (budget 1000 pairs)")

    def nominal(r: dict[str, Any]) -> int:  # 9009 and 9018 pairs are both "10,000"
        return r.get("pairs_target", r["pairs"])

    for pairs in sorted({nominal(r) for r in rows}):
        mine = sorted((r for r in rows if nominal(r) == pairs), key=lambda r: r["sdcs"])
        sdcs.plot(
            [r["sdcs"] for r in mine],
            [r["enumerate_ms"] for r in mine],
            "o-",
            label=f"enumerate, about {pairs} pairs",
        )
    sdcs.set(yscale="log", xlabel="SDCs in the command", ylabel="re-plan ms")
    sdcs.set_xticks(sorted({r["sdcs"] for r in rows}))
    sdcs.set_title("latency vs number of SDCs")
    for ax in grid.flat:
        _at_least_a_decade(ax)
        ax.grid(True, which="both", alpha=0.3)
        if ax.lines and ax.get_legend() is None:
            ax.legend(fontsize=7, ncol=2 if len(ax.lines) > 6 else 1, loc="best")
    fig.suptitle("fgnl bench: Willow, verb models, one core")
    fig.tight_layout()
    with atomic_output(out_path, option="--plot") as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


#: Markers of the generated section in a Markdown file (see :func:`update_markdown`).
MARKERS = ("<!-- fgnl bench: generated, do not edit -->", "<!-- fgnl bench: end -->")


def check_markdown(path: str) -> str:
    r"""The text of a Markdown file with a generated section; one-line FgnlError otherwise.

    Examples
    --------
    >>> check_markdown("no/such/file.md")
    Traceback (most recent call last):
    ...
    factorgraph_nl.errors.FgnlError: Markdown file not found 'no/such/file.md'; fix: ...
    """
    from pathlib import Path

    from factorgraph_nl.errors import FgnlError

    fix = f"give --markdown an existing file with the lines {MARKERS[0]} and {MARKERS[1]}"
    try:
        text = Path(path).read_text(encoding="utf-8")
    except FileNotFoundError:
        raise FgnlError("Markdown file not found", value=path, fix=fix) from None
    except (OSError, UnicodeDecodeError) as err:
        reason = getattr(err, "strerror", None) or type(err).__name__
        raise FgnlError(f"cannot read the Markdown file ({reason})", value=path, fix=fix) from None
    if MARKERS[0] not in text or MARKERS[1] not in text:
        raise FgnlError(
            "no generated section in the Markdown file",
            value=path,
            fix=f"add the lines {MARKERS[0]} and {MARKERS[1]} where the tables go",
        )
    return text


def update_markdown(
    path: str,
    result: dict[str, Any],
    plot_name: str | None = None,
    *,
    out_path: str | None = None,
) -> None:
    r"""Replace the generated section of a Markdown file with the benchmark's tables.

    The section lies between the two :data:`MARKERS` lines; everything else is kept. The
    result goes to ``out_path`` when given (default: back to ``path``).

    Examples
    --------
    >>> import pathlib, tempfile
    >>> doc = pathlib.Path(tempfile.mkdtemp()) / "x.md"
    >>> _ = doc.write_text("intro\n" + MARKERS[0] + "\nold\n" + MARKERS[1] + "\nend\n")
    >>> update_markdown(str(doc), {"latency": [], "deep": [], "targets": {},
    ...     "max_product_horizon_30": {}, "features": {}, "environment": {}})
    >>> text = doc.read_text(); "old" in text, text.startswith("intro"), text.endswith("end\n")
    (False, True, True)
    """
    from factorgraph_nl.fileio.outputs import atomic_output

    text = check_markdown(path)
    head, rest = text.split(MARKERS[0], 1)
    _, tail = rest.split(MARKERS[1], 1)
    env = result.get("environment", {})
    body = [
        "",
        f"Measured by `fgnl bench` (Python {env.get('python', '?')}, numpy "
        f"{env.get('numpy', '?')}, one BLAS thread, median of {env.get('repeats', '?')}).",
        "",
        "```text",
        format_report(result),
        "```",
        "",
    ]
    if plot_name:
        body += [f"![scaling of the backends]({plot_name})", ""]
    else:
        body += ["The scaling plot is drawn by `fgnl bench --plot FILE.png`.", ""]
    with atomic_output(out_path or path, option="--markdown") as tmp:
        tmp.write_text(head + MARKERS[0] + "\n".join(body) + MARKERS[1] + tail)
