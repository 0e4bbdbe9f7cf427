"""The report of ``roadload compare``: CSV tables, PNG figures and a one-page HTML summary.

Files written into the output directory, all at once through
:func:`roadload.io.outputs.staged_dir` with the marker ``compare.json``: a new report replaces
an earlier one as a whole, and a folder holding anything else is refused:

``trips.csv``
    Every fleet trip of every run: demand, replication, seed, strategy, OD pair,
    vehicle, departure, arrival, travel time, distance, battery energy and its parts,
    route; ``completed`` (arrived before the run stopped), ``arrived_by_end`` (arrived
    before the configured end) and ``paired`` (completed under every strategy: the
    trips the statistics use, :mod:`roadload.compare.statistics`).
``summary.csv``
    Per OD pair × demand × strategy: replications, trips, completed, arrived by the
    end, paired and their share (``pairing_below_90pct`` flags a share below 90 %),
    mean energy over the paired trips with its 95 % t-interval over replications,
    Wh/km, travel time, distance, energy saved and time lost against ``shortest``
    (paired by replication and trip) with their intervals, and the share of trips that
    drove the same route as under ``shortest``.
``headline.csv``
    The same, pooled over all OD pairs.
``routing.csv``
    Per demand × strategy: routings done, how many reduced arc costs were negative
    and clamped to zero (measured costs only; see :mod:`roadload.routing.router`),
    fleet vehicles that never departed, background vehicles kept out after the end,
    when the last run stopped.
``compare.json``
    The three tables, the completion warnings and the run settings, for scripts.
``sumo.log``
    SUMO's messages of every run.
``energy_vs_time.png``, ``savings_by_od.png``, ``routes_map.png``, ``index.html``
``PARTIAL.txt``
    Only after a Ctrl-C: the tables cover the runs that finished (``compare.json`` says
    ``"status": "partial"`` and ``runs_not_run``), paired as always over the strategies
    compared, so a replication with a strategy not run has no paired trips.
``store/``
    Every finished run (:mod:`roadload.study.store`), kept when a new report replaces
    the old one: the same command again runs only the runs not stored.

Nothing in these files but ``sumo.log`` (where SUMO may write its own timings)
depends on the wall clock, so runs with the same inputs and seed give byte-identical
reports.
"""

from __future__ import annotations

import html
import json
import logging
import math
from pathlib import Path

import numpy as np

from roadload.io.outputs import staged_dir
from roadload.study.store import STORE

log = logging.getLogger(__name__)

FLOAT_FORMAT = "%.6g"
#: The file that marks a folder as an earlier compare report (which a new report replaces).
REPORT_MARKER = "compare.json"
COLORS = {"shortest": "#444444", "fastest": "#1f77b4", "eco-static": "#2ca02c", "eco-dynamic": "#d62728"}
MARKERS = {"shortest": "o", "fastest": "s", "eco-static": "^", "eco-dynamic": "D"}


def _clean(value):
    if isinstance(value, (float, np.floating)):
        return None if not math.isfinite(value) else float(f"{float(value):.6g}")
    if isinstance(value, (np.integer,)):
        return int(value)
    if isinstance(value, (np.bool_,)):
        return bool(value)
    return value


def _records(df):
    return [{k: _clean(v) for k, v in row.items()} for row in df.to_dict(orient="records")]


def headline_text(headline, strategy: str | None = None) -> list[str]:
    """One sentence per demand level: saving of ``strategy`` (default: eco-dynamic, else
    the last strategy compared) against shortest, its time cost and the trips it rests on."""
    out = []
    if headline.empty:
        return out
    if strategy is None:
        present = list(dict.fromkeys(headline["strategy"]))
        strategy = "eco-dynamic" if "eco-dynamic" in present else present[-1]
    for _, row in headline[headline["strategy"] == strategy].iterrows():
        s, sc = row["energy_saved_pct"], row["energy_saved_ci95_pct"]
        t, tc = row["time_lost_pct"], row["time_lost_ci95_pct"]
        ci = (lambda c: f" ± {c:.1f}" if np.isfinite(c) else "")
        trips = (f"{int(row['paired'])} paired trips of {int(row['trips'])}"
                 + (" (fewer than 90 %)" if row["pairing_below_90pct"] else ""))
        if not np.isfinite(s):
            out.append(f"{row['demand']}: no saving of {strategy} against shortest can be given "
                       f"({trips}).")
            continue
        verdict = "" if row["saving_significant"] else " (not distinguishable from zero)"
        what = f"saves {s:.1f}{ci(sc)} % energy" if s >= 0 else f"uses {-s:.1f}{ci(sc)} % more energy"
        out.append(f"{row['demand']}: {strategy} {what} against shortest{verdict}; travel time "
                   f"{t:+.1f}{ci(tc)} % ({int(row['replications'])} replication"
                   f"{'' if int(row['replications']) == 1 else 's'}, {trips}, 95 % t-intervals).")
    return out


# ------------------------------------------------------------------ figures
def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, path: Path) -> None:
    # no timestamps or software versions in the file: byte-identical reruns
    fig.savefig(path, dpi=110, metadata={"Software": None})
    _plt().close(fig)


def figure_energy_vs_time(summary, path: Path) -> None:
    plt = _plt()
    demands = list(dict.fromkeys(summary["demand"]))
    fig, axes = plt.subplots(1, len(demands), figsize=(5.2 * len(demands), 4.4), squeeze=False)
    for ax, demand in zip(axes[0], demands):
        sub = summary[summary["demand"] == demand]
        for s in [s for s in COLORS if s in set(sub["strategy"])]:
            d = sub[sub["strategy"] == s]
            ax.errorbar(d["travel_time_s"], d["energy_wh"], yerr=d["energy_ci95_wh"].fillna(0),
                        xerr=d["travel_time_ci95_s"].fillna(0), fmt=MARKERS[s], color=COLORS[s],
                        label=s, capsize=2, alpha=0.85)
        ax.set_xlabel("mean travel time per trip [s]")
        ax.set_ylabel("mean battery energy per trip [Wh]")
        ax.set_title(f"demand: {demand} (one point per OD pair)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    _save(fig, path)


def figure_savings(summary, path: Path) -> None:
    plt = _plt()
    demands = list(dict.fromkeys(summary["demand"]))
    others = [s for s in COLORS if s != "shortest" and s in set(summary["strategy"])]
    fig, axes = plt.subplots(len(demands), 1, figsize=(9, 3.2 * len(demands)), squeeze=False)
    for ax, demand in zip(axes[:, 0], demands):
        sub = summary[summary["demand"] == demand]
        ods = list(dict.fromkeys(sub["od"]))
        x = np.arange(len(ods))
        width = 0.8 / max(len(others), 1)
        for k, s in enumerate(others):
            d = sub[sub["strategy"] == s].set_index("od").reindex(ods)
            ax.bar(x + (k - (len(others) - 1) / 2) * width, d["energy_saved_pct"], width,
                   yerr=d["energy_saved_ci95_pct"].fillna(0), color=COLORS[s], label=s, capsize=2)
        ax.axhline(0, color="black", lw=0.8)
        ax.set_xticks(x)
        ax.set_xticklabels(ods, rotation=20, ha="right", fontsize=8)
        ax.set_ylabel("energy saved vs shortest [%]")
        ax.set_title(f"demand: {demand} (bars: mean over replications, whiskers: 95 % CI)")
        ax.grid(axis="y", alpha=0.3)
        if others:
            ax.legend(fontsize=8)
    fig.tight_layout()
    _save(fig, path)


#: The width that index.html gives a figure: the page's max-width less its padding (STYLE). [px]
HTML_IMAGE_WIDTH_PX = 1200 - 2 * 13
#: Text of the routes map [pt]: at the figures' 110 dpi, 9 pt are 14 px high (the map
#: is at most HTML_IMAGE_WIDTH_PX wide, so index.html shows it unscaled).
ROUTE_MAP_FONT_PT = 9
#: Panels side by side in the routes map (more go into further rows).
ROUTE_MAP_COLUMNS = 2


def figure_routes(graph, routes: dict, pair_ids: list, path: Path) -> None:
    """The network coloured by elevation, with each OD pair's shortest and eco routes."""
    plt = _plt()
    from matplotlib.collections import LineCollection

    n = len(pair_ids)
    cols = min(n, ROUTE_MAP_COLUMNS)
    rows = int(math.ceil(n / cols))
    # panels in the network's aspect ratio (equal axes), so that none is squeezed
    xy = np.vstack(graph.edge_xy)
    span = np.ptp(xy, axis=0)
    aspect = float(np.clip(span[1] / span[0], 0.3, 3.0)) if span[0] > 0 else 1.0
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols + 1.4, (4.6 * aspect + 0.6) * rows + 0.6),
                             squeeze=False, layout="constrained")
    z = 0.5 * (graph.z_start_m + graph.z_end_m)
    norm = plt.Normalize(float(z.min()), float(z.max()) if z.max() > z.min() else float(z.min()) + 1)
    segs = [xy for xy in graph.edge_xy]
    style = {"shortest": ("#000000", 3.2, "-"), "eco-static": ("#2ca02c", 2.2, "--"),
             "eco-dynamic": ("#d62728", 1.6, ":"), "fastest": ("#1f77b4", 1.4, "-.")}
    lc = None
    for k, od in enumerate(pair_ids):
        ax = axes[k // cols, k % cols]
        lc = LineCollection(segs, cmap="terrain", norm=norm, linewidths=1.2)
        lc.set_array(z)
        ax.add_collection(lc)
        for s, (color, width, ls) in style.items():
            edges = routes.get((od, s))
            if not edges:
                continue
            pts = np.vstack([graph.edge_xy[graph.code_of[e]] for e in edges])
            ax.plot(pts[:, 0], pts[:, 1], color=color, lw=width, ls=ls, label=s)
        _mark_ends(ax, graph, routes, od)
        ax.set_title(od, fontsize=ROUTE_MAP_FONT_PT + 1)
        ax.set_aspect("equal", adjustable="box")
        ax.autoscale_view()
        ax.set_xlabel("x [m]", fontsize=ROUTE_MAP_FONT_PT)
        ax.set_ylabel("y [m]", fontsize=ROUTE_MAP_FONT_PT)
        ax.tick_params(labelsize=ROUTE_MAP_FONT_PT)
    for k in range(n, rows * cols):
        axes[k // cols, k % cols].axis("off")
    if lc is not None:
        cbar = fig.colorbar(lc, ax=axes.ravel().tolist(), shrink=0.7)
        cbar.set_label("road elevation [m]", fontsize=ROUTE_MAP_FONT_PT)
        cbar.ax.tick_params(labelsize=ROUTE_MAP_FONT_PT)
    handles, labels = axes[0, 0].get_legend_handles_labels()
    # one legend for every panel, above them, where it hides no route
    fig.legend(handles, labels, loc="outside upper center", ncol=max(len(handles), 1),
               fontsize=ROUTE_MAP_FONT_PT, frameon=False,
               title="most frequent route per strategy", title_fontsize=ROUTE_MAP_FONT_PT + 2)
    _save(fig, path)


def _mark_ends(ax, graph, routes: dict, od: str) -> None:
    """The origin (circle, the start of its edge) and the destination (square, the end
    of its edge) of an OD pair."""
    for key, end, marker, label in (("_from", 0, "o", "origin"), ("_to", -1, "s", "destination")):
        edge = routes.get((od, key))
        if edge is not None:
            x, y = graph.edge_xy[graph.code_of[edge]][end]
            ax.plot([x], [y], marker, color="black", mfc="white" if key == "_to" else "black",
                    mew=1.5, ms=8, ls="none", label=label, zorder=5)


def _mode_routes(trips, pairs) -> dict:
    routes = {}
    if trips.empty:
        return routes
    for p in pairs:
        routes[(p.id, "_from")] = p.from_edge
        routes[(p.id, "_to")] = p.to_edge
        for s, sub in trips[trips["od"] == p.id].groupby("strategy"):
            counts = sub["route"].value_counts()
            best = sorted(counts[counts == counts.max()].index)[0]
            routes[(p.id, s)] = best.split()
    return routes


# ------------------------------------------------------------------ HTML
def _fmt(v, spec: str) -> str:
    if isinstance(v, (bool, np.bool_)):
        return "yes" if v else "no"
    if isinstance(v, (float, np.floating)):
        return "–" if not np.isfinite(v) else spec.format(v)
    return str(v)


def _pm(mean_col: str, ci_col: str, spec: str):
    """A cell "mean ± half-width"."""
    def cell(row):
        m, c = row.get(mean_col), row.get(ci_col)
        text = _fmt(m, spec)
        return text + (f" ± {_fmt(c, spec.replace('+', ''))}"
                       if isinstance(c, (float, np.floating)) and np.isfinite(c) else "")
    return cell


def _vs_shortest(cell):
    """A cell against shortest: "baseline" in shortest's own row."""
    return lambda row: "baseline" if row.get("strategy") == "shortest" else cell(row)


def _col(name: str, spec: str = "{}"):
    return lambda row: _fmt(row.get(name), spec)


def _done(row) -> str:
    return f"{row['completed']} of {row['trips']}"


def _paired(row) -> str:
    share = row.get("paired_share")
    text = f"{row['paired']} ({_fmt(100 * share, '{:.0f}')} %)" if np.isfinite(share) else str(row["paired"])
    return text + (" ⚠" if row.get("pairing_below_90pct") else "")


#: (header, cell) of the HTML tables; the CSV files keep every column.
HTML_COLUMNS = [
    ("demand", _col("demand")),
    ("OD pair", _col("od")),
    ("strategy", _col("strategy")),
    ("replications", _col("replications")),
    ("trips completed", _done),
    ("paired trips (share)", _paired),
    ("energy per trip [Wh]", _pm("energy_wh", "energy_ci95_wh", "{:.1f}")),
    ("energy per km [Wh/km]", _col("wh_per_km", "{:.1f}")),
    ("travel time [s]", _pm("travel_time_s", "travel_time_ci95_s", "{:.0f}")),
    ("distance [m]", _col("distance_m", "{:.0f}")),
    ("energy saved vs shortest [%]", _vs_shortest(_pm("energy_saved_pct", "energy_saved_ci95_pct", "{:.1f}"))),
    ("time lost vs shortest [%]", _vs_shortest(_pm("time_lost_pct", "time_lost_ci95_pct", "{:+.1f}"))),
    ("same route as shortest [share]", _col("same_route_as_shortest", "{:.2f}")),
    ("saving significant", _vs_shortest(_col("saving_significant"))),
    ("difference from", _col("difference_from")),
]
ROUTING_COLUMNS = [
    ("demand", _col("demand")),
    ("strategy", _col("strategy")),
    ("runs", _col("runs")),
    ("routings", _col("routings")),
    ("routes with a clamped cost", _col("routes_with_clamp")),
    ("reduced costs clamped", _col("clamped_arcs")),
    ("arcs searched", _col("arcs_searched")),
    ("clamped share", _col("clamped_share", "{:.2e}")),
    ("fleet vehicles never departed", _col("not_departed")),
    ("background vehicles kept out after the end", _col("background_kept_out_after_end")),
    ("last run ended at [s]", _col("last_run_end_s", "{:.0f}")),
    ("edge traversals measured", _col("measured_traversals")),
    ("edges measured per run", _col("edges_measured_per_run", "{:.0f}")),
    ("routes computed for the configuration's EVs and re-plans", _col("network_routings")),
    ("... that changed a route", _col("routes_changed")),
    ("... searches (one serves a destination)", _col("searches")),
]


def _table(df, columns) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h, _ in columns)
    body = []
    for _, row in df.iterrows():
        flag = " class='flag'" if row.get("pairing_below_90pct") else ""
        body.append(f"<tr{flag}>" + "".join(f"<td>{html.escape(cell(row))}</td>" for _, cell in columns)
                    + "</tr>")
    return f"<table><thead><tr>{head}</tr></thead><tbody>{''.join(body)}</tbody></table>"


STYLE = ("body{font-family:sans-serif;max-width:1200px;margin:1em auto;padding:0 1em;font-size:13px}"
         "table{border-collapse:collapse;margin:0.5em 0;width:100%;table-layout:auto}"
         "td,th{border:1px solid #ccc;padding:2px 4px;text-align:right}"
         "th{background:#eee;font-weight:600;vertical-align:bottom;white-space:normal}"
         "td{white-space:nowrap}tr.flag td{background:#fff3cd}"
         ".warn{background:#fff3cd;border:1px solid #e0c36c;padding:0.5em 1em}"
         "img{max-width:100%}")


#: The strategies that route on costs measured in the running simulation.
MEASURED_STRATEGIES = ("fastest", "eco-dynamic")


def _routing_section(routing) -> list[str]:
    """The "Routing on measured costs" part of index.html; none when no strategy that
    routes on measured costs ran (its counts would all be zeros)."""
    if routing.empty or not routing["strategy"].isin(MEASURED_STRATEGIES).any():
        return []
    return ["<h2>Routing on measured costs</h2>",
            "<p>Reduced arc costs c − (φ(to) − φ(from)) below zero were clamped to zero; the "
            "static costs never need it (see roadload.routing.router).</p>",
            _table(routing, ROUTING_COLUMNS)]


def write_html(path: Path, title: str, settings: dict, summary, headline, routing, notes,
               warnings=(), network_html: str = "", map_section: str = "") -> None:
    head_cols = [c for c in HTML_COLUMNS if c[0] != "OD pair"]
    pair_cols = [c for c in HTML_COLUMNS if c[0] != "demand" or summary["demand"].nunique() > 1] \
        if not summary.empty else HTML_COLUMNS
    parts = [f"<!DOCTYPE html><html><head><meta charset='utf-8'><title>{html.escape(title)}</title>",
             f"<meta name='viewport' content='width=device-width'><style>{STYLE}</style></head><body>",
             f"<h1>{html.escape(title)}</h1>",
             "<p>" + "<br>".join(html.escape(f"{k}: {v}") for k, v in settings.items()) + "</p>"]
    if warnings:
        parts.append("<div class='warn'><b>Completion</b><ul>"
                     + "".join(f"<li>{html.escape(w)}</li>" for w in warnings) + "</ul></div>")
    parts += [
             "<h2>Headline: all OD pairs pooled</h2><ul>"
             + "".join(f"<li>{html.escape(n)}</li>" for n in notes) + "</ul>",
             _table(headline, head_cols) if not headline.empty else "<p>no trips</p>",
             "<p>Means are over the <i>paired</i> trips: the fleet vehicles (OD pair, departure, "
             "replication) that completed under every strategy, so that every strategy is "
             "measured on the same trips; rows where they are fewer than 90 % of the trips "
             "are marked ⚠. Energy is the battery energy per trip; intervals are 95 % "
             "t-intervals over replications; savings and time lost are paired by "
             "replication (same seed) against <i>shortest</i>. A saving is marked significant "
             "only when its interval excludes zero. <i>difference from</i> says where a "
             "significant difference comes from: <i>route</i> when the strategy drove other "
             "routes, <i>traffic (same route)</i> when every trip drove the shortest route "
             "anyway and the difference comes from the traffic that the rest of the fleet "
             "makes on its routes.</p>",
             *(["<h2>Map: energy per edge and the strategies' routes</h2>", map_section]
               if map_section else []),
             network_html,
             *(["<h2>Figures</h2>",
                "<p><img src='energy_vs_time.png' alt='energy against travel time'></p>",
                "<p><img src='savings_by_od.png' alt='savings per OD pair'></p>",
                "<p><img src='routes_map.png' alt='routes over the network, coloured by elevation'></p>"]
               if not summary.empty else []),
             "<h2>Per OD pair</h2>", _table(summary, pair_cols) if not summary.empty else "<p>none</p>",
             *_routing_section(routing),
             "<h2>Tables</h2><ul>" + "".join(
                 f"<li><a href='{n}'>{n}</a></li>" for n in
                 ("summary.csv", "headline.csv", "routing.csv", "trips.csv", "compare.json",
                  "sumo.log")) + "</ul>",
             "</body></html>"]
    path.write_text("\n".join(parts) + "\n", encoding="utf-8")


# ------------------------------------------------------------------ all of it
def sumo_log_text(result) -> str:
    """SUMO's messages of every run, each under a line naming the run."""
    parts = []
    for task, text in result.sumo_logs:
        parts.append(f"==== run {task.index}: demand {task.demand or '(config)'}, replication "
                     f"{task.replication} (seed {task.seed}), strategy {task.strategy} ====\n")
        parts.append(text if not text or text.endswith("\n") else text + "\n")
    return "".join(parts)


def completion_status(result) -> dict:
    """``status`` (complete or partial: interrupted) and ``runs_not_run`` of compare.json."""
    return {"status": "partial" if getattr(result, "interrupted", False) else "complete",
            "runs_not_run": int(getattr(result, "runs_not_run", 0))}


def partial_warning(result) -> list[str]:
    """The line that marks a report over an interrupted comparison (none otherwise)."""
    if not getattr(result, "interrupted", False):
        return []
    n = len(result.plan.tasks)
    return [f"PARTIAL REPORT: interrupted with {n - result.runs_not_run} of {n} runs finished. "
            "The tables cover those runs only; a trip is paired only when it completed under "
            "every strategy of its replication, so a replication with a strategy not run "
            "has no paired trips. The same command again runs the others (the finished ones "
            "are kept in store/) and writes the whole report."]


def write_report(result, out_dir: Path) -> dict:
    """Write every report file for a :class:`roadload.compare.engine.CompareResult`; returns the summary dict."""
    from roadload.compare import network as whole
    from roadload.compare.statistics import completion_warnings, summarize, trips_frame
    from roadload.io.net import read_net, road_graph

    out_dir = Path(out_dir)
    summary, headline, routing = summarize(result)
    trips = trips_frame(result)
    p = result.plan
    opts = p.options
    end = p.tasks[0].end_s if p.tasks else None
    settings = {
        "configuration": p.config.name,
        "strategies": ",".join(opts.strategies),
        "demand levels": ",".join(d or "(config)" for d in p.demands),
        "replications": opts.replications,
        "seeds": f"{opts.seed}..{opts.seed + opts.replications - 1}",
        "OD pairs": len(p.pairs),
        "fleet trips per run": sum(len(q.departures()) for q in p.pairs),
        "end": "none" if end is None else f"{end:g} s (no background vehicle enters after it)",
        "runs stop at the latest": ("" if not p.tasks else "when every vehicle has arrived"
                                    if p.tasks[0].max_end_s is None else f"{p.tasks[0].max_end_s:g} s"),
        "adaptation": (f"interval {opts.adaptation_interval_s} s, "
                       + (f"moving average of {opts.adaptation_steps} samples" if opts.adaptation_steps
                          else f"exponential, weight {opts.adaptation_weight}")),
        "runs that did not complete": result.partial_runs,
        "drivetrain limits": getattr(opts, "limits", "off"),
    }
    if p.multi:
        settings["OD fleet"] = "yes" if p.pairs else "none"
        settings["penetration"] = ("none" if opts.penetrations is None else
                                   ",".join(f"{x:g}" for x in opts.penetrations)
                                   + f" of {', '.join(str(n) for n in p.routed_trips.values())} EV trips")
        settings["reroute period"] = ",".join(f"{x:g} s" for x in opts.reroute_periods_s)
    vehicles = whole.vehicles_frame(result) if result.vehicles else None
    network = whole.network_summary(result, vehicles) if vehicles is not None else None
    notes = headline_text(headline)
    warnings = partial_warning(result) + completion_warnings(headline)
    with staged_dir(out_dir, marker=REPORT_MARKER, flag="--out", keep=(STORE,)) as tmp:
        trips.to_csv(tmp / "trips.csv", index=False, float_format=FLOAT_FORMAT)
        summary.to_csv(tmp / "summary.csv", index=False, float_format=FLOAT_FORMAT)
        headline.to_csv(tmp / "headline.csv", index=False, float_format=FLOAT_FORMAT)
        routing.to_csv(tmp / "routing.csv", index=False, float_format=FLOAT_FORMAT)
        (tmp / "sumo.log").write_text(sumo_log_text(result), encoding="utf-8")
        doc = {"settings": {k: _clean(v) for k, v in settings.items()}, "headline_notes": notes,
               "completion_warnings": warnings,
               "headline": _records(headline), "summary": _records(summary), "routing": _records(routing)}
        doc.update(completion_status(result))
        if doc["status"] == "partial":
            (tmp / "PARTIAL.txt").write_text(warnings[0] + "\n")
        if network is not None:
            doc["network"] = _records(network)
        (tmp / REPORT_MARKER).write_text(json.dumps(doc, indent=1, sort_keys=True) + "\n")
        if network is not None:
            vehicles.to_csv(tmp / "vehicles.csv", index=False, float_format=FLOAT_FORMAT)
            network.to_csv(tmp / "network.csv", index=False, float_format=FLOAT_FORMAT)
            if not network.empty:
                whole.figure_saving_vs_penetration(network, tmp / "saving_vs_penetration.png", COLORS,
                                                  _plt(), _save)
        net = read_net(p.net_file)  # one read for the routes' figure and the map
        if not summary.empty:
            figure_energy_vs_time(summary, tmp / "energy_vs_time.png")
            figure_savings(summary, tmp / "savings_by_od.png")
            graph = road_graph(p.net_file, net=net)
            figure_routes(graph, _mode_routes(trips, p.pairs), [q.id for q in p.pairs], tmp / "routes_map.png")
        from roadload.io.webmap import compare_map

        section = compare_map(p.net_file, result.edges, trips, p.pairs, COLORS, net=net)
        write_html(tmp / "index.html", f"roadload compare: {p.config.name}", settings, summary,
                   headline, routing, notes, warnings,
                   whole.html_section(network) if network is not None else "",
                   map_section=section)
    return doc
