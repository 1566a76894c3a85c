"""Text tables, the scaling plot and the Markdown section of ``fgnl bench`` results.

The numbers come from :func:`factorgraph_nl.bench.run_benchmark`; this module only shows them.
"""

from __future__ import annotations

import math
from typing import Any

__all__ = ["MARKERS", "format_report", "plot", "update_markdown"]


def format_report(result: dict[str, Any]) -> str:
    """The benchmark as text tables (medians in ms, ratios).

    Examples
    --------
    >>> print(format_report({"latency": [], "deep": [], "targets": {},
    ...     "max_product_horizon_30": {}, "features": {}}).splitlines()[0])
    re-plan latency (median ms; the factor tables are computed inside the timed call)
    """

    def num(value: Any, digits: int = 1) -> str:
        if value is None:
            return "-"
        if isinstance(value, float) and math.isfinite(value):
            return f"{value:.{digits}f}"
        return str(value)

    lines = ["re-plan latency (median ms; the factor tables are computed inside the timed call)"]
    head = (
        "SDCs",
        "pairs",
        "enumerate",
        "tables",
        "search",
        "Alg.1 loop",
        "loop/enum",
        "pgmpy",
        "pgmpy/enum",
        "pg search",
        "pg/enum s",
        "peak MB",
    )
    lines.append("  ".join(f"{h:>10}" for h in head))
    for r in result["latency"]:
        cells = (
            r["sdcs"],
            r["pairs"],
            num(r["enumerate_ms"], 2),
            num(r.get("tables_ms"), 2),
            num(r["enumerate_search_ms"], 2),
            num(r.get("alg1_loop_ms")),
            num(r.get("loop_over_enumerate")),
            num(r.get("pgmpy_ms")) if "pgmpy_ms" in r else "refused",
            num(r.get("pgmpy_over_enumerate")),
            num(r.get("pgmpy_search_ms"), 2),
            num(r.get("pgmpy_search_over_enumerate_search")),
            num(r.get("enumerate_peak_mb")),
        )
        lines.append("  ".join(f"{c!s:>10}" for c in cells))
    lines.append("")
    lines.append("deeper search within the budget of 1000 pairs (cost vs enumerate's)")
    lines.append(
        "  ".join(
            f"{h:>11}" for h in ("SDCs", "backend", "depth", "ms", "cost", "enum cost", "pathlets")
        )
    )
    for r in result["deep"]:
        cells = (
            r["sdcs"],
            r["backend"],
            r["depth"],
            num(r["ms"]),
            num(r["cost"], 2),
            num(r["enumerate_cost"], 2),
            r["pathlets"],
        )
        lines.append("  ".join(f"{c!s:>11}" for c in cells))
    h30 = result["max_product_horizon_30"]
    if h30:
        lines.append("")
        lines.append(
            f"max_product, {h30['horizon_pathlets']}-pathlet horizon ({h30['command']}): chain "
            f"{num(h30['chain_ms'])} ms over {h30['chain_states']} states, plan with exact "
            f"re-scoring {num(h30['plan_ms'])} ms, path of {h30['plan_pathlets']} pathlets"
        )
    if result["features"]:
        lines.append("")
        lines.append(
            "feature extractors (median ms): "
            + ", ".join(f"{k} {num(v, 2)}" for k, v in result["features"].items())
        )
    t = result["targets"]
    if t:
        lines.append("")
        lines.append(
            f"targets: enumerate 1000 pairs {num(t['enumerate_1000_pairs_ms'], 2)} ms (<= 20); "
            f"max_product 30 pathlets {num(t['max_product_horizon_30_ms'])} ms (<= 100); "
            f"pgmpy/enumerate {num(t['pgmpy_over_enumerate_min'])}x re-plan, "
            f"{num(t.get('pgmpy_search_over_enumerate_search_min'))}x search alone (>= 50); "
            f"enumerate search alone at 1000 pairs "
            f"{num(t.get('enumerate_1000_pairs_search_ms'), 2)} ms"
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

    from factorgraph_nl._io import atomic_output

    fig, axes = plt.subplots(1, 3, figsize=(16, 6.4))
    rows = result["latency"]
    colours = {1: "tab:blue", 2: "tab:orange", 3: "tab:green"}
    methods = (
        ("enumerate_ms", "enumerate (re-plan)", "o-"),
        ("enumerate_search_ms", "enumerate (search only)", "x:"),
        ("alg1_loop_ms", "Alg. 1 loop", "s--"),
        ("pgmpy_ms", "pgmpy (re-plan)", "^-."),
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
    for pairs in sorted({r["pairs"] for r in rows}):
        mine = sorted((r for r in rows if r["pairs"] == pairs), key=lambda r: r["sdcs"])
        axes[2].plot(
            [r["sdcs"] for r in mine],
            [r["enumerate_ms"] for r in mine],
            "o-",
            label=f"enumerate, {pairs} pairs",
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
    with atomic_output(out_path) as tmp:
        fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


#: Markers of the generated section in a Markdown file (see :func:`update_markdown`).
MARKERS = ("<!-- fgnl bench: generated, do not edit -->", "<!-- fgnl bench: end -->")


def update_markdown(path: str, result: dict[str, Any], plot_name: str | None = None) -> None:
    r"""Replace the generated section of a Markdown file with the benchmark's tables.

    The section lies between the two :data:`MARKERS` lines; everything else is kept.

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
    from pathlib import Path

    from factorgraph_nl._io import atomic_output
    from factorgraph_nl.errors import FgnlError

    text = Path(path).read_text()
    if MARKERS[0] not in text or MARKERS[1] not in text:
        raise FgnlError(
            "no generated section in the Markdown file",
            value=path,
            fix=f"add the lines {MARKERS[0]} and {MARKERS[1]} where the tables go",
        )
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
    with atomic_output(path) as tmp:
        tmp.write_text(head + MARKERS[0] + "\n".join(body) + MARKERS[1] + tail)
