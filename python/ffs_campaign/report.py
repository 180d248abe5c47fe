"""Results of a campaign: the table (Parquet and CSV), the Markdown summary, the plots.

Written into the output folder:
  results.parquet, results.csv  one row per case, sorted by case id: `case`, the case's inputs (the
                                varied parameters' values, factors where `relative`, and the
                                explicit cases' columns), the metrics, `status` (ok / failed),
                                `error` (the FMU's message), `t_end` (simulated time reached),
                                `wall_time_s` and `worker`
  summary.md                    counts, failures by message, percentiles (p5 / p50 / p95, min / max)
                                of every metric over the ok cases, overall and per grid point
  plots/hist_<metric>.png       histogram of each metric (per grid point where there is a grid)
  plots/<metric>_vs_inputs.png  each metric against each varied input (failed cases marked ×)
  plots/failure_rate.png        failure rate against each varied input
"""

from __future__ import annotations

import collections
import csv
import math
import re

import numpy as np

FIXED_TAIL = ["status", "error", "t_end", "wall_time_s", "worker"]


def columns(campaign) -> list[str]:
    return ["case"] + campaign.input_columns + [m.name for m in campaign.metrics] + FIXED_TAIL


def write_table(campaign, rows, out):
    import pyarrow as pa
    import pyarrow.parquet as pq

    cols = columns(campaign)
    data = {c: [r.get(c) for r in rows] for c in cols}
    schema = []
    for c in cols:
        vals = [v for v in data[c] if v is not None]
        if c in ("case",):
            t = pa.int64()
        elif c in ("status", "error", "worker"):
            t = pa.string()
        elif vals and all(isinstance(v, bool) for v in vals):
            t = pa.bool_()
        elif vals and all(isinstance(v, int) and not isinstance(v, bool) for v in vals):
            t = pa.int64()
        elif all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals):
            t = pa.float64()
            data[c] = [None if v is None else float(v) for v in data[c]]
        else:
            t = pa.string()
            data[c] = [None if v is None else str(v) for v in data[c]]
        schema.append(pa.field(c, t))
    table = pa.table(data, schema=pa.schema(schema))
    pq.write_table(table, out / "results.parquet")
    with open(out / "results.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow(["" if r.get(c) is None else repr(r[c]) if isinstance(r.get(c), float) else r[c] for c in cols])
    return table


def _varied(campaign, rows) -> list[str]:
    """Inputs worth plotting against: numeric, and taking more than one value."""
    out = []
    for c in campaign.input_columns:
        vals = {r.get(c) for r in rows}
        if len(vals) > 1 and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals if v is not None):
            out.append(c)
    return out


def _groups(campaign, rows, exclude=None):
    """Rows split by grid point (the grid parameters' values), excluding one column."""
    keys = [p.name for p in campaign.grid if p.name != exclude]
    if not keys:
        return {"": rows}, keys
    g = collections.OrderedDict()
    for r in rows:
        g.setdefault(", ".join(f"{k} = {r.get(k)}" for k in keys), []).append(r)
    return g, keys


def _pct(vals):
    a = np.asarray(vals, float)
    return dict(n=len(a), min=a.min(), p5=np.percentile(a, 5), p50=np.percentile(a, 50), p95=np.percentile(a, 95), max=a.max())


def _md(text: str) -> str:
    """Text for a Markdown table cell (a norm's bars would end the cell)."""
    return str(text).replace("|", "\\|")


def _f(x):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.4g}"


def metric_definition(m) -> str:
    d = f"{m.reduce} of {m.signal.text}"
    if m.reduce == "crossing":
        d = f"time of the {m.occurrence} {m.direction}-crossing of {m.threshold:g} by {m.signal.text} (s)"
    if m.window_text:
        d += f" over t ∈ [{m.window_text[0]}, {m.window_text[1]}]"
    if m.scale != 1.0 and m.reduce != "crossing":
        d += f", × {m.scale:g}"
    return d


def write_summary(campaign, outcome, path, plots=True):
    rows = outcome.rows
    ok = [r for r in rows if r["status"] == "ok"]
    failed = [r for r in rows if r["status"] != "ok"]
    lines = [f"# Campaign `{campaign.name}`", ""]
    if campaign.description:
        lines += [campaign.description.strip(), ""]
    fmus = ", ".join(f"`{f.path.name}` ({f.model_name}, FMI {f.fmi}.0, sha256 {f.sha256[:12]}…)" for f in campaign.fmus.values())
    shape = [f"{campaign.runs} run(s)"]
    if campaign.grid:
        shape.append(f"{len(campaign.grid_points)} grid point(s)")
    if campaign.cases:
        shape.append(f"{len(campaign.cases)} explicit case(s)")
    lines += [
        f"- FMU(s): {fmus}" + ("; target outputs drive the servicer's inputs (" + str(len(campaign.connections)) + " connections)" if len(campaign.fmus) > 1 else ""),
        f"- {outcome.total} cases = {' × '.join(shape)}; seed {campaign.seed}; stop time {campaign.stop_time:g} s; communication step {campaign.step:g} s",
        f"- varied: " + (", ".join(_param_text(p) for p in campaign.parameters) or "explicit cases only"),
        f"- **{len(ok)} ok, {len(failed)} failed** ({100.0 * len(failed) / max(1, len(rows)):.1f} % of {len(rows)} finished)"
        + (f"; **{outcome.missing} not finished** — run again to resume" if outcome.missing else ""),
    ]
    if outcome.ran:
        lines.append(
            f"- this run: {outcome.ran} cases in {outcome.seconds:.1f} s on {outcome.workers} worker thread(s), "
            f"{outcome.cases_per_minute:.1f} cases/min (cluster start-up not counted)"
            + (f"; {outcome.resumed} cases were already journaled" if outcome.resumed else "")
        )
    elif outcome.resumed:
        lines.append(f"- this run: nothing to do, all {outcome.resumed} finished cases were already journaled")
    lines += ["", "## Metrics (ok cases)", "", "| metric | definition | n | min | p5 | p50 | p95 | max |", "|---|---|---|---|---|---|---|---|"]
    for m in campaign.metrics:
        vals = [r[m.name] for r in ok if isinstance(r.get(m.name), (int, float)) and math.isfinite(r[m.name])]
        if vals:
            p = _pct(vals)
            lines.append(f"| {m.name} | {_md(metric_definition(m))} | {p['n']} | {_f(p['min'])} | {_f(p['p5'])} | {_f(p['p50'])} | {_f(p['p95'])} | {_f(p['max'])} |")
        else:
            lines.append(f"| {m.name} | {_md(metric_definition(m))} | 0 | — | — | — | — | — |")
    groups, keys = _groups(campaign, rows)
    if keys and len(groups) > 1:
        lines += ["", "## Per grid point", "", f"| {' , '.join(keys)} | metric | ok | failed | min | p5 | p50 | p95 | max |", "|---|---|---|---|---|---|---|---|---|"]
        for g, grow in groups.items():
            gok = [r for r in grow if r["status"] == "ok"]
            for m in campaign.metrics:
                vals = [r[m.name] for r in gok if isinstance(r.get(m.name), (int, float)) and math.isfinite(r[m.name])]
                p = _pct(vals) if vals else dict(min=None, p5=None, p50=None, p95=None, max=None)
                lines.append(f"| {g} | {m.name} | {len(gok)} | {len(grow) - len(gok)} | {_f(p['min'])} | {_f(p['p5'])} | {_f(p['p50'])} | {_f(p['p95'])} | {_f(p['max'])} |")
    if failed:
        lines += ["", "## Failures, by message", "", "| cases | message (numbers shown as #) | first case |", "|---|---|---|"]
        by = collections.OrderedDict()
        for r in failed:
            key = re.sub(r"(?<![A-Za-z_\d.])[-+]?\d+(\.\d+)?([eE][-+]?\d+)?(?![A-Za-z_\d])", "#", r.get("error") or "")
            by.setdefault(key, []).append(r)
        for key, rs in sorted(by.items(), key=lambda kv: -len(kv[1])):
            text = _md(key)
            if len(text) > 300:
                text = text[:300] + "…"
            lines.append(f"| {len(rs)} | {text} | {rs[0]['case']} |")
    lines += [
        "",
        "Files: `results.parquet` / `results.csv` (one row per case), "
        + ("`plots/` (histograms, metrics against the varied inputs, failure rate), " if plots else "")
        + "`journal.jsonl` (the finished cases, read by a resumed run).",
        "",
    ]
    path.write_text("\n".join(lines))


def _param_text(p) -> str:
    rel = " × start value" if p.relative else ""
    tgt = ", ".join(sorted({v if i == "servicer" else f"{i}:{v}" for i, v in p.variables}))
    if len(p.variables) > 3:
        tgt = ", ".join(_fold([v if i == "servicer" else f"{i}:{v}" for i, v in p.variables]))
    if p.distribution == "grid":
        d = f"grid {p.values}"
    elif p.distribution == "normal":
        d = f"normal(mean {p.mean:g}, std {p.std:g})" + (f" in [{p.low}, {p.high}]" if p.low is not None or p.high is not None else "")
    else:
        d = f"{p.distribution}({p.low:g}, {p.high:g})"
    return f"`{p.name}` {d}{rel} → {tgt}"


def _fold(names):
    from .fmu import fold_names

    return fold_names(names)


# ----------------------------------------------------------------------------- plots


def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _logscale(vals) -> bool:
    v = np.asarray([x for x in vals if math.isfinite(x)], float)
    return len(v) > 1 and v.min() > 0 and v.max() / v.min() > 50


def _log_input(campaign, c, rows) -> bool:
    """Log axis for a log-uniform parameter, or for positive values spanning more than 50×."""
    if any(p.name == c and p.distribution == "log-uniform" for p in campaign.parameters):
        return True
    return _logscale([r[c] for r in rows if r.get(c) is not None])


def _safe(name: str) -> str:
    return re.sub(r"[^\w.+-]+", "_", name)


def _save(plt, fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return path


def write_plots(campaign, outcome, folder):
    plt = _plt()
    folder.mkdir(exist_ok=True)
    rows = outcome.rows
    ok = [r for r in rows if r["status"] == "ok"]
    varied = _varied(campaign, rows)
    written = []
    for m in campaign.metrics:
        groups, keys = _groups(campaign, ok)
        fig, ax = plt.subplots(figsize=(6.4, 4.2))
        allv = [r[m.name] for r in ok if math.isfinite(r[m.name])]
        if allv:
            log = _logscale(allv)
            lo, hi = min(allv), max(allv)
            if lo == hi:
                lo, hi = lo - 0.5 * abs(lo or 1), hi + 0.5 * abs(hi or 1)
                log = False
            bins = np.geomspace(lo, hi, 25) if log else np.linspace(lo, hi, 25)
            for g, grow in groups.items():
                v = [r[m.name] for r in grow if math.isfinite(r[m.name])]
                ax.hist(v, bins=bins, alpha=0.6 if len(groups) > 1 else 0.9, label=g or None)
            if log:
                ax.set_xscale("log")
            if len(groups) > 1:
                ax.legend(fontsize=8)
        else:
            ax.text(0.5, 0.5, "no finite value", ha="center", transform=ax.transAxes)
        ax.set_xlabel(f"{m.name}: {metric_definition(m)}", fontsize=8)
        ax.set_ylabel("cases")
        ax.set_title(f"{campaign.name}: {m.name} ({len(allv)} ok cases, {len(rows) - len(ok)} failed)", fontsize=9)
        written.append(_save(plt, fig, folder / f"hist_{_safe(m.name)}.png"))

        if varied:
            fig, axes = plt.subplots(1, len(varied), figsize=(4.6 * len(varied), 3.9), squeeze=False)
            for ax, c in zip(axes[0], varied):
                groups, keys = _groups(campaign, rows, exclude=c)
                ymin = [r[m.name] for r in ok if math.isfinite(r[m.name])]
                for j, (g, grow) in enumerate(groups.items()):
                    col = f"C{j % 10}"
                    good = [r for r in grow if r["status"] == "ok" and math.isfinite(r[m.name]) and r.get(c) is not None]
                    ax.scatter([r[c] for r in good], [r[m.name] for r in good], s=14, color=col, label=g or "ok")
                    bad = [r for r in grow if r["status"] != "ok" and r.get(c) is not None]
                    if bad:
                        y = min(ymin) if ymin else 0.0
                        ax.scatter([r[c] for r in bad], [y] * len(bad), marker="x", s=40, color=col, label=(g + ": " if g else "") + "failed (drawn at the lowest value)")
                if _log_input(campaign, c, rows):
                    ax.set_xscale("log")
                if _logscale(ymin):
                    ax.set_yscale("log")
                ax.set_xlabel(c)
                ax.set_ylabel(m.name)
                ax.grid(True, alpha=0.3, which="both")
                ax.legend(fontsize=7)
            fig.suptitle(f"{campaign.name}: {m.name} = {metric_definition(m)}", fontsize=9)
            written.append(_save(plt, fig, folder / f"{_safe(m.name)}_vs_inputs.png"))

    if varied:
        fig, axes = plt.subplots(1, len(varied), figsize=(4.6 * len(varied), 3.6), squeeze=False)
        for ax, c in zip(axes[0], varied):
            vals = sorted({r[c] for r in rows if r.get(c) is not None})
            if len(vals) <= 12:
                centers = vals
                bins = [[r for r in rows if r.get(c) == v] for v in vals]
                labels = [f"{v:g}" for v in vals]
                x = np.arange(len(vals))
            else:
                log = _log_input(campaign, c, rows)
                edges = np.geomspace(vals[0], vals[-1], 11) if log else np.linspace(vals[0], vals[-1], 11)
                idx = np.clip(np.searchsorted(edges, [r[c] for r in rows], side="right") - 1, 0, 9)
                bins = [[r for r, k in zip(rows, idx) if k == b] for b in range(10)]
                centers = np.sqrt(edges[:-1] * edges[1:]) if log else 0.5 * (edges[:-1] + edges[1:])
                labels = [f"{v:.3g}" for v in centers]
                x = np.arange(10)
            rate = [100.0 * sum(r["status"] != "ok" for r in b) / len(b) if b else 0.0 for b in bins]
            ax.bar(x, rate, color="C3")
            ax.set_xticks(x, labels, rotation=45, fontsize=7)
            ax.set_ylim(0, 100)
            ax.set_xlabel(c)
            ax.set_ylabel("failed cases (%)")
            ax.grid(True, axis="y", alpha=0.3)
        fig.suptitle(f"{campaign.name}: failure rate ({sum(r['status'] != 'ok' for r in rows)} of {len(rows)} cases failed)", fontsize=9)
        written.append(_save(plt, fig, folder / "failure_rate.png"))
    return written


def write_all(campaign, outcome, plots=True):
    out = outcome.out
    write_table(campaign, outcome.rows, out)
    write_summary(campaign, outcome, out / "summary.md", plots=plots and bool(outcome.rows))
    if plots and outcome.rows:
        write_plots(campaign, outcome, out / "plots")
