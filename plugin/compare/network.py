"""The whole network's answer of ``roadload compare --penetration``: every EV, paired.

Each run of a penetration p gives one row per EV of the configuration that departed
(``vehicles.csv``, :func:`roadload.compare.engine._network_vehicles`): routed by the
strategy or not, its energy, travel time, distance, teleports and whether it arrived.

Pairing
-------
A vehicle is *paired* in a case (demand level, penetration, reroute period) and
replication when it completed under every strategy of the comparison there **and**
under every strategy at p = 0 with the same reroute period (the configuration
unchanged, the baseline): every sum below is over the same vehicles in every
strategy and in the baseline. A case whose paired vehicles are fewer than 90 % of
its vehicles is flagged (``pairing_below_90pct``), as in the fleet's statistics
(:mod:`roadload.compare.statistics`). Without p = 0 among the penetrations there is no
baseline: the pairing is across the strategies only and the savings are left empty.

Per replication, over the paired vehicles: the energy and the travel time summed over
all of them, over the routed ones and over the rest (the spill-over: vehicles that kept
their routes and drive in the traffic the routed ones make), the vehicle-km; the
savings 1 − E/E₀ against the same vehicles' sum at p = 0 (all, routed, rest; the routed
set is that of the penetration, the same for every strategy), and the change of travel
time T/T₀ − 1. The table gives their means over replications with 95 % t-intervals
(:func:`roadload.compare.statistics.t_interval`), and the teleports and completion of
all the case's EVs.
"""

from __future__ import annotations

import math

import numpy as np

from roadload.compare.fleet import STRATEGIES
from roadload.compare.statistics import PAIRED_SHARE_MIN, t_interval

CASE = ["demand", "penetration", "reroute_period_s"]
KEY = CASE + ["replication", "vehicle"]
GROUPS = ("all", "routed", "rest")


def vehicles_frame(result):
    """The configuration's EVs of every run (DataFrame), with ``paired`` and the
    baseline's (p = 0) energy and travel time of the same vehicle."""
    import pandas as pd

    v = pd.DataFrame(result.vehicles)
    if v.empty:
        return v
    strategies = list(result.plan.options.strategies)
    done = v[v["completed"]]
    n = done.groupby(KEY)["strategy"].nunique()
    full = n[n == len(set(strategies))].index
    v["complete_all"] = pd.MultiIndex.from_frame(v[KEY]).isin(full)
    base = v[v["penetration"] == 0]
    on = ["demand", "reroute_period_s", "replication", "vehicle", "strategy"]
    if base.empty:
        v["paired"] = v["complete_all"]
        v["energy_base_wh"] = math.nan
        v["travel_time_base_s"] = math.nan
        return v
    base = base[on + ["complete_all", "energy_wh", "travel_time_s"]].rename(
        columns={"complete_all": "_base_ok", "energy_wh": "energy_base_wh",
                 "travel_time_s": "travel_time_base_s"})
    v = v.merge(base, on=on, how="left")
    v["paired"] = v["complete_all"] & v["_base_ok"].fillna(False).astype(bool)
    return v.drop(columns=["_base_ok"])


def _sums(rows) -> dict:
    out = {}
    for g in GROUPS:
        sub = rows if g == "all" else rows[rows["routed"] == (g == "routed")]
        e, e0 = sub["energy_wh"].sum(), sub["energy_base_wh"].sum()
        t, t0 = sub["travel_time_s"].sum(), sub["travel_time_base_s"].sum()
        out[f"energy_{g}_kwh"] = e / 1000.0
        out[f"travel_time_{g}_h"] = t / 3600.0
        out[f"energy_saved_{g}_pct"] = 100.0 * (1.0 - e / e0) if len(sub) and e0 > 0 else math.nan
        out[f"time_change_{g}_pct"] = 100.0 * (t / t0 - 1.0) if len(sub) and t0 > 0 else math.nan
    out["vehicle_km"] = rows["distance_m"].sum() / 1000.0
    return out


#: The per-replication values whose mean and 95 % interval the table gives.
MEASURES = ([f"energy_{g}_kwh" for g in GROUPS] + [f"travel_time_{g}_h" for g in GROUPS]
            + [f"energy_saved_{g}_pct" for g in GROUPS] + [f"time_change_{g}_pct" for g in GROUPS]
            + ["vehicle_km"])


def ci_name(measure: str) -> str:
    """The column of a measure's 95 % half-width: ``energy_all_kwh`` -> ``energy_all_ci95_kwh``."""
    base, unit = measure.rsplit("_", 1)
    return f"{base}_ci95_{unit}"


def network_summary(result, vehicles=None):
    """Per demand level × penetration × reroute period × strategy: the whole network
    (DataFrame; see the module notes)."""
    import pandas as pd

    v = vehicles_frame(result) if vehicles is None else vehicles
    if v.empty:
        return pd.DataFrame()
    rows = []
    order = {s: i for i, s in enumerate(STRATEGIES)}
    for (demand, share, period, strategy), sub in v.groupby(CASE + ["strategy"], sort=False):
        per_rep = [_sums(r[r["paired"]]) for _, r in sub.groupby("replication")]
        n_veh, n_paired = len(sub), int(sub["paired"].sum())
        ratio = n_paired / n_veh if n_veh else math.nan
        row = {"demand": demand, "penetration": share, "reroute_period_s": period,
               "strategy": strategy, "replications": sub["replication"].nunique(),
               "vehicles": n_veh, "routed": int(sub["routed"].sum()),
               "completed": int(sub["completed"].sum()),
               "arrived_by_end": int(sub["arrived_by_end"].sum()),
               "paired": n_paired, "paired_share": ratio,
               "pairing_below_90pct": bool(not ratio >= PAIRED_SHARE_MIN),
               "paired_routed": int((sub["paired"] & sub["routed"]).sum()),
               "teleports": int(sub["teleports"].sum()),
               "reroutes": int(sub["reroutes"].sum())}
        for m in MEASURES:
            mean, half, _ = t_interval([r[m] for r in per_rep])
            row[m] = mean
            row[ci_name(m)] = half
        rows.append(row)
    out = pd.DataFrame(rows)
    out["_o"] = out["strategy"].map(order)
    return out.sort_values(["demand", "reroute_period_s", "_o", "penetration"]).drop(columns="_o") \
        .reset_index(drop=True)


def figure_saving_vs_penetration(summary, path, colors, plt, save) -> None:
    """Energy saved against p = 0 over penetration, with the 95 % band, per strategy
    (line style: reroute period); panels: all EVs, routed, rest; one row per demand.
    ``plt`` and ``save`` are the report's (:mod:`roadload.compare.report`)."""
    demands = list(dict.fromkeys(summary["demand"]))
    periods = sorted(set(summary["reroute_period_s"]))
    styles = ["-", "--", ":", "-."]
    fig, axes = plt.subplots(len(demands), 3, figsize=(13.5, 3.8 * len(demands)), squeeze=False)
    for i, demand in enumerate(demands):
        for j, g in enumerate(GROUPS):
            ax = axes[i, j]
            sub = summary[summary["demand"] == demand]
            for s in [s for s in colors if s in set(sub["strategy"])]:
                for k, period in enumerate(periods):
                    d = sub[(sub["strategy"] == s) & (sub["reroute_period_s"] == period)] \
                        .sort_values("penetration")
                    if d.empty:
                        continue
                    x = 100 * d["penetration"].to_numpy(float)
                    y = d[f"energy_saved_{g}_pct"].to_numpy(float)
                    ci = d[ci_name(f"energy_saved_{g}_pct")].to_numpy(float)
                    label = s + (f", reroute {period:g} s" if period else ", at departure")
                    ax.plot(x, y, styles[k % len(styles)], marker="o", ms=3, color=colors[s],
                            label=label)
                    ok = np.isfinite(ci)
                    if ok.any():
                        ax.fill_between(x[ok], (y - ci)[ok], (y + ci)[ok], color=colors[s], alpha=0.15)
            ax.axhline(0, color="black", lw=0.8)
            ax.set_xlabel("penetration: EV trips routed [%]")
            ax.set_ylabel("energy saved vs p = 0 [%]")
            what = {"all": "all EVs", "routed": "routed EVs", "rest": "the rest (spill-over)"}[g]
            ax.set_title(f"{demand}: {what}", fontsize=10)
            ax.grid(alpha=0.3)
            if i == 0 and j == 0:
                ax.legend(fontsize=7)
    fig.suptitle("whole-network energy saved against the configuration unchanged "
                 "(paired vehicles; band: 95 % CI over replications)", fontsize=10)
    fig.tight_layout()
    save(fig, path)


def _pm(row, m: str, spec: str) -> str:
    mean = row.get(m)
    ci = row.get(ci_name(m))
    if mean is None or not np.isfinite(mean):
        return "–"
    text = spec.format(mean)
    return text + (f" ± {spec.replace('+', '').format(ci)}" if ci is not None and np.isfinite(ci) else "")


def html_section(summary) -> str:
    """The section of ``index.html``: the figure and the table."""
    import html

    if summary.empty:
        return ""
    cols = [("demand", lambda r: str(r["demand"])),
            ("penetration", lambda r: f"{100 * r['penetration']:g} %"),
            ("reroute period [s]", lambda r: f"{r['reroute_period_s']:g}"),
            ("strategy", lambda r: str(r["strategy"])),
            ("EV trips routed / all (all replications)", lambda r: f"{r['routed']} / {r['vehicles']}"),
            ("completed (all replications)", lambda r: str(r["completed"])),
            ("paired (share)", lambda r: f"{r['paired']} ({100 * r['paired_share']:.0f} %)"
             + (" ⚠" if r["pairing_below_90pct"] else "")),
            ("energy, all, per run [kWh]", lambda r: _pm(r, "energy_all_kwh", "{:.1f}")),
            ("saved, all [%]", lambda r: _pm(r, "energy_saved_all_pct", "{:.2f}")),
            ("saved, routed [%]", lambda r: _pm(r, "energy_saved_routed_pct", "{:.2f}")),
            ("saved, rest [%]", lambda r: _pm(r, "energy_saved_rest_pct", "{:.2f}")),
            ("travel time, all, per run [h]", lambda r: _pm(r, "travel_time_all_h", "{:.1f}")),
            ("time change, all [%]", lambda r: _pm(r, "time_change_all_pct", "{:+.2f}")),
            ("vehicle-km per run", lambda r: f"{r['vehicle_km']:.0f}"),
            ("teleports (all replications)", lambda r: str(r["teleports"])),
            ("re-plans that changed a route (all replications)", lambda r: str(r["reroutes"]))]
    head = "".join(f"<th>{html.escape(h)}</th>" for h, _ in cols)
    body = "".join(
        ("<tr class='flag'>" if r["pairing_below_90pct"] else "<tr>")
        + "".join(f"<td>{html.escape(c(r))}</td>" for _, c in cols) + "</tr>"
        for r in summary.to_dict(orient="records"))
    return ("<h2>The whole network: penetration and rerouting</h2>"
            "<p><img src='saving_vs_penetration.png' alt='energy saved against penetration'></p>"
            "<p>Every EV of the configuration, summed over the vehicles that completed under "
            "every strategy and at p = 0 (the configuration unchanged) in the same "
            "replication; savings against the same vehicles at p = 0; <i>routed</i>: the "
            "vehicles routed by the strategy at that penetration (the same for every "
            "strategy), <i>rest</i>: the others (the spill-over). 95 % t-intervals over "
            "replications. Files: <a href='network.csv'>network.csv</a>, "
            "<a href='vehicles.csv'>vehicles.csv</a>.</p>"
            f"<table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>")
