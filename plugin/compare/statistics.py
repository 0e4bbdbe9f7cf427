"""The statistics of ``roadload compare``: paired trips, replication means, t-intervals.

Paired trips
------------
A trip is one fleet vehicle: OD pair, departure and replication (the vehicle id
``fleet.<od>.<k>`` names the pair and the departure). It is *paired* when it completed
under every strategy of the comparison. Every mean, saving and time lost is taken over
the paired trips only, so the strategies are compared over the same trips; otherwise a
strategy that leaves its long, congested trips unfinished would look better for it.
A row whose paired trips are fewer than :data:`PAIRED_SHARE_MIN` of its trips is
flagged (``pairing_below_90pct``).

Replication means
-----------------
Per OD pair × demand × strategy, each replication gives the mean over its paired
trips; the report gives the mean of those over the replications with a 95 %
confidence interval from the t-distribution (n − 1 degrees of freedom). Savings
against ``shortest`` are paired by replication (same seed, same trips):
saving_r = 1 − E_r(strategy) / E_r(shortest), and their mean and t-interval; the same
for the time lost, T_r(strategy) / T_r(shortest) − 1. A saving is called significant
only when its interval excludes zero.
"""

from __future__ import annotations

import math

import numpy as np

from roadload.compare.fleet import STRATEGIES

#: A row is flagged when its paired trips are fewer than this share of its trips.
PAIRED_SHARE_MIN = 0.9
#: The columns that name one trip across strategies.
TRIP_KEY = ["demand", "replication", "vehicle"]


def t_interval(values) -> tuple[float, float, int]:
    """Mean and the half-width of its 95 % t-interval (NaN for fewer than 2 values)."""
    from scipy import stats

    v = np.asarray([x for x in values if np.isfinite(x)], dtype=float)
    n = len(v)
    if n == 0:
        return math.nan, math.nan, 0
    mean = float(v.mean())
    if n < 2:
        return mean, math.nan, n
    half = float(stats.t.ppf(0.975, n - 1) * v.std(ddof=1) / math.sqrt(n))
    return mean, half, n


def mark_paired(trips, strategies) -> np.ndarray:
    """Per trip row: the same vehicle (demand, replication, vehicle id) completed under
    every one of ``strategies``."""
    import pandas as pd

    done = trips[trips["completed"] & trips["strategy"].isin(strategies)]
    n = done.groupby(TRIP_KEY)["strategy"].nunique()
    full = n[n == len(set(strategies))].index
    return pd.MultiIndex.from_frame(trips[TRIP_KEY]).isin(full)


def trips_frame(result):
    """The trips of a :class:`roadload.compare.engine.CompareResult` as a DataFrame, with
    the ``paired`` column."""
    import pandas as pd

    trips = pd.DataFrame(result.trips)
    if not trips.empty:
        trips["paired"] = mark_paired(trips, result.plan.options.strategies)
    return trips


def summarize(result):
    """The report tables (pandas DataFrames): per OD × demand × strategy, and pooled.

    Returns
    -------
    summary, headline, routing : pandas.DataFrame
    """
    import pandas as pd

    trips = trips_frame(result)
    strategies = [s for s in STRATEGIES if s in set(result.plan.options.strategies)]
    rows, head_rows = [], []
    if trips.empty:
        return pd.DataFrame(), pd.DataFrame(), routing_table(result)
    ok = trips[trips["paired"]]
    means = dict(energy_wh=("energy_wh", "mean"), travel_time_s=("travel_time_s", "mean"),
                 distance_m=("distance_m", "mean"))
    # per replication means over the paired trips: the unit of the statistics
    per_rep = ok.groupby(["demand", "od", "strategy", "replication"]).agg(**means).reset_index()
    pooled_rep = ok.groupby(["demand", "strategy", "replication"]).agg(**means).reset_index()
    # routes: share of trips whose route equals the shortest strategy's route for the same vehicle
    base_routes = trips[trips["strategy"] == "shortest"].set_index(TRIP_KEY)["route"]

    def same_route_share(sub):
        if "shortest" not in strategies:
            return math.nan
        base = base_routes.reindex(list(zip(*(sub[k] for k in TRIP_KEY)))).to_numpy()
        return float(np.mean(sub["route"].to_numpy() == base)) if len(sub) else math.nan

    for demand in result.plan.demands:
        for od in [p.id for p in result.plan.pairs] + ["(all)"]:
            pr = per_rep if od != "(all)" else pooled_rep.assign(od="(all)")
            sel = pr[(pr["demand"] == demand) & (pr["od"] == od)]
            base = sel[sel["strategy"] == "shortest"].set_index("replication")
            for s in strategies:
                cur = sel[sel["strategy"] == s].set_index("replication")
                e_mean, e_ci, n = t_interval(cur["energy_wh"])
                t_mean, t_ci, _ = t_interval(cur["travel_time_s"])
                d_mean, _, _ = t_interval(cur["distance_m"])
                paired = cur.merge(base, left_index=True, right_index=True, how="inner",
                                   suffixes=("", "_base"))
                sav = 100.0 * (1.0 - paired["energy_wh"] / paired["energy_wh_base"])
                lost = 100.0 * (paired["travel_time_s"] / paired["travel_time_s_base"] - 1.0)
                s_mean, s_ci, _ = t_interval(sav) if s != "shortest" else (0.0, 0.0, n)
                l_mean, l_ci, _ = t_interval(lost) if s != "shortest" else (0.0, 0.0, n)
                sub = trips[(trips["demand"] == demand) & (trips["strategy"] == s)]
                if od != "(all)":
                    sub = sub[sub["od"] == od]
                n_trips, n_paired = int(len(sub)), int(sub["paired"].sum())
                share = n_paired / n_trips if n_trips else math.nan
                row = {
                    "demand": demand or "(config)", "od": od, "strategy": s,
                    "replications": n, "trips": n_trips,
                    "completed": int(sub["completed"].sum()),
                    "arrived_by_end": int(sub["arrived_by_end"].sum()),
                    "paired": n_paired, "paired_share": share,
                    "pairing_below_90pct": bool(not share >= PAIRED_SHARE_MIN),
                    "energy_wh": e_mean, "energy_ci95_wh": e_ci,
                    "wh_per_km": e_mean / (d_mean / 1000.0) if d_mean and d_mean > 0 else math.nan,
                    "travel_time_s": t_mean, "travel_time_ci95_s": t_ci, "distance_m": d_mean,
                    "energy_saved_pct": s_mean, "energy_saved_ci95_pct": s_ci,
                    "time_lost_pct": l_mean, "time_lost_ci95_pct": l_ci,
                    "same_route_as_shortest": same_route_share(sub),
                }
                row["saving_significant"] = bool(s != "shortest" and np.isfinite(s_ci) and abs(s_mean) > s_ci)
                # a difference on the very same route is not the route's doing: it comes
                # from the traffic that the other fleet vehicles' routes make
                same = row["same_route_as_shortest"]
                row["difference_from"] = ("" if s == "shortest" else
                                          "none" if not row["saving_significant"] else
                                          "traffic (same route)" if same == 1.0 else "route")
                (head_rows if od == "(all)" else rows).append(row)
    summary = pd.DataFrame(rows)
    headline = pd.DataFrame(head_rows).drop(columns=["od"])
    return summary, headline, routing_table(result)


def routing_table(result):
    """Per demand × strategy: routings, clamped reduced costs, measurements, vehicles
    that never departed, background vehicles kept out after the end."""
    import pandas as pd

    routing_df = pd.DataFrame(result.routing)
    if routing_df.empty:
        return routing_df
    # the configuration's vehicles routed and the re-plans (--penetration, --reroute-period)
    network = {c: (c, "sum") for c in ("network_routings", "routes_changed", "no_route_found",
                                       "searches") if c in routing_df.columns}
    routing_df = (routing_df.groupby(["demand", "strategy"])
                  .agg(runs=("routings", "size"), routings=("routings", "sum"),
                       routes_with_clamp=("routes_with_clamp", "sum"),
                       clamped_arcs=("clamped_arcs", "sum"), arcs_searched=("arcs_searched", "sum"),
                       not_departed=("not_departed", "sum"),
                       background_kept_out_after_end=("background_kept_out_after_end", "sum"),
                       last_run_end_s=("run_end_s", "max"),
                       measured_traversals=("measured_traversals", "sum"),
                       edges_measured_per_run=("edges_measured", "mean"), **network).reset_index())
    routing_df["clamped_share"] = np.where(routing_df["arcs_searched"] > 0,
                                           routing_df["clamped_arcs"] / routing_df["arcs_searched"].clip(lower=1),
                                           np.nan)
    order = {s: i for i, s in enumerate(STRATEGIES)}
    level = {d: i for i, d in enumerate(result.plan.demands)}
    routing_df = routing_df.sort_values(
        ["demand", "strategy"], key=lambda c: c.map(order) if c.name == "strategy" else c.map(level))
    routing_df["demand"] = routing_df["demand"].replace("", "(config)")
    return routing_df.reset_index(drop=True)


def completion_warnings(headline) -> list[str]:
    """One line per demand level whose pairing keeps fewer than 90 % of the trips, and
    one per strategy that completed no trip at all."""
    out = []
    if headline.empty:
        return out
    for demand, rows in headline.groupby("demand", sort=False):
        counts = ", ".join(f"{r.strategy} {r.completed}" for r in rows.itertuples())
        first = rows.iloc[0]
        if first["pairing_below_90pct"]:
            out.append(f"{demand}: the comparison uses {first['paired']} of {first['trips']} trips "
                       f"per strategy ({100 * first['paired_share']:.0f} %), those completed under "
                       f"every strategy; completed: {counts} (of {first['trips']})")
    return out


def strategies_without_trips(headline_rows, strategies, demands) -> list[tuple[str, str]]:
    """(demand, strategy) under which the fleet completed no trip; ``headline_rows`` are
    the pooled rows as dicts (``compare.json``'s ``headline``)."""
    done = {(r["demand"], r["strategy"]) for r in headline_rows if r["completed"]}
    levels = [d or "(config)" for d in demands]
    return [(d, s) for d in levels for s in strategies if (d, s) not in done]
