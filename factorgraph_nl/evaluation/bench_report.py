"""Text tables, the scaling plot and the Markdown section of ``fgnl bench`` results.

The numbers come from :func:`factorgraph_nl.evaluation.bench.run_benchmark`; this module only shows
them.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = ["MARKERS", "check_markdown", "format_report", "plot", "update_markdown"]


def _num(value: Any, digits: int = 1) -> str:
    if value is None:
        return "-"
    if isinstance(value, float) and math.isfinite(value):
        return f"{value:.{digits}f}"
    return str(value)


def _table(head: tuple[str, ...], rows: list[tuple], width: int = 10) -> list[str]:
    lines = ["  ".join(f"{h:>{width}}" for h in head)]
    lines += ["  ".join(f"{c!s:>{width}}" for c in cells) for cells in rows]
    return lines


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


def _pgmpy_lines(rows: list[dict[str, Any]]) -> list[str]:
    lines = [
        "pgmpy on the same factor tables (median ms; its faster MAP route, BP = belief",
        "propagation, VE = variable elimination; a ratio is the median of pgmpy / enumerate",
        "over 3x as many pairs of calls made back to back, in alternating order):",
        "  whole = re-plan with the tables computed in the call, for both;",
        "  infer = from the cached tables to the plan: pgmpy export + MAP vs enumerate's search;",
        "  map   = pgmpy's MAP call alone on a network already built vs enumerate's search",
    ]
    head = (
        "SDCs",
        "pairs",
        "route",
        "re-plan",
        "whole",
        "BP infer",
        "VE infer",
        "export",
        "MAP call",
        "infer",
        "map",
        "same opt",
    )
    cells = []
    for r in rows:
        if "pgmpy_ms" not in r:
            cells.append((r["sdcs"], r["pairs"], "refused", *(["-"] * 9)))
            continue
        route = _METHOD.get(r.get("pgmpy_method"), r.get("pgmpy_method", "BP"))
        cells.append(
            (
                r["sdcs"],
                r["pairs"],
                route + ("*" if "pgmpy_backend_refuses" in r else ""),
                _num(r["pgmpy_ms"], 2),
                _num(r.get("pgmpy_over_enumerate")),
                _num(r.get("pgmpy_belief_propagation_search_ms"), 2),
                _num(r.get("pgmpy_variable_elimination_search_ms"), 2),
                _num(r.get("pgmpy_export_ms"), 2),
                _num(r.get("pgmpy_map_ms"), 2),
                _num(r.get("pgmpy_search_over_enumerate_search")),
                _num(r.get("pgmpy_map_over_enumerate_search")),
                "yes" if r.get("same_optimum_pgmpy") else "NO",
            )
        )
    lines += _table(head, cells)
    if any("pgmpy_backend_refuses" in r for r in rows):
        lines.append(
            "  * beyond the registered pgmpy backend's limit (it refuses there); run here "
            "and checked against enumeration"
        )
    return lines


def _target_lines(t: dict[str, Any]) -> list[str]:
    lines = ["targets (issue #6):"]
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
    goal = _num(t.get("pgmpy_over_enumerate_target"), 0)
    same = t.get("pgmpy_same_optimum_everywhere")
    lines.append(
        f"  >= {goal}x faster than pgmpy with the same optimum "
        f"(same optimum on every instance: {'yes' if same else 'NO'}):"
    )
    for sense, key, words in (
        ("whole_replan", "pgmpy_over_enumerate", "whole re-plan"),
        ("inference", "pgmpy_search_over_enumerate_search", "inference only"),
        ("map_call", "pgmpy_map_over_enumerate_search", "pgmpy's MAP call alone"),
        (
            "registered_backend",
            "pgmpy_bp_over_enumerate_search",
            "inference only, the registered backend's route (belief propagation)",
        ),
    ):
        at = t.get(f"pgmpy_{sense}_met_at") or []
        where = ", ".join(f"{k} SDC/{p}" for k, p in at) if at else "no instance"
        lines.append(
            f"    {words}: {_num(t.get(key + '_min'))}x to {_num(t.get(key + '_max'))}x: "
            f"{_verdict(t.get(f'pgmpy_{sense}_met'))} (>= {goal}x at {where})"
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
    rows = result["latency"]
    lines = _latency_lines(rows)
    if any("pgmpy_ms" in r or "pgmpy_refused" in r for r in rows):
        lines += ["", *_pgmpy_lines(rows)]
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


def plot(result: dict[str, Any], out_path: str) -> None:
    """The scaling plot: latency vs candidates, vs depth, vs number of SDCs (log axes).

    Examples
    --------
    >>> plot  # doctest: +ELLIPSIS
    <function plot at ...>
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from factorgraph_nl.fileio.outputs import atomic_output

    fig, axes = plt.subplots(1, 3, figsize=(16, 6.4))
    rows = result["latency"]
    colours = {1: "tab:blue", 2: "tab:orange", 3: "tab:green"}
    methods = (
        ("enumerate_ms", "enumerate (re-plan)", "o-"),
        ("enumerate_search_ms", "enumerate (search only)", "x:"),
        ("alg1_loop_ms", "Alg. 1 loop", "s--"),
        ("pgmpy_ms", "pgmpy (re-plan)", "^-."),
        ("pgmpy_search_ms", "pgmpy (inference only)", "v:"),
    )
    for k in sorted({r["sdcs"] for r in rows}):
        mine = [r for r in rows if r["sdcs"] == k]
        for key, label, style in methods:
            points = [(r["pairs"], r[key]) for r in mine if key in r]
            if points:
                axes[0].plot(
                    *zip(*points, strict=True),
                    style,
                    color=colours.get(k),
                    label=f"{label}, {k} SDC",
                )
    axes[0].set(xscale="log", yscale="log", xlabel="candidate path pairs", ylabel="ms")
    axes[0].set_title("latency vs candidates")
    depths = sorted({r["depth"] for r in result["deep"]})
    for name, style in (("beam", "o-"), ("max_product", "s--")):
        for k in sorted({r["sdcs"] for r in result["deep"]}):
            mine = [r for r in result["deep"] if r["backend"] == name and r["sdcs"] == k]
            if mine:
                axes[1].plot(
                    [r["depth"] for r in mine],
                    [r["ms"] for r in mine],
                    style,
                    color=colours.get(k),
                    label=f"{name}, {k} SDC",
                )
    axes[1].set(xscale="log", yscale="log", ylabel="re-plan ms")
    axes[1].set_xlabel("beam depth / max_product horizon (pathlets)")
    if depths:
        axes[1].set_xticks(depths, [str(d) for d in depths])
        axes[1].minorticks_off()
    axes[1].set_title("latency vs depth (budget 1000 pairs)")

    def nominal(r: dict[str, Any]) -> int:  # 9009 and 9018 pairs are both "10,000"
        return r.get("pairs_target", r["pairs"])

    for pairs in sorted({nominal(r) for r in rows}):
        mine = sorted((r for r in rows if nominal(r) == pairs), key=lambda r: r["sdcs"])
        axes[2].plot(
            [r["sdcs"] for r in mine],
            [r["enumerate_ms"] for r in mine],
            "o-",
            label=f"enumerate, about {pairs} pairs",
        )
    axes[2].set(yscale="log", xlabel="SDCs in the command", ylabel="re-plan ms")
    axes[2].set_xticks(sorted({r["sdcs"] for r in rows}))
    axes[2].set_title("latency vs number of SDCs")
    for ax in axes:
        ax.grid(True, which="both", alpha=0.3)
    for ax, columns in zip(axes, (3, 2, 1), strict=True):  # legends below the plots
        ax.legend(fontsize=7, ncol=columns, loc="upper center", bbox_to_anchor=(0.5, -0.16))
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
