"""The chapter's trip figures from a traced vehicle: Figs 4.14-4.17 (PNG, Agg backend).

- Fig 4.14: normal force under one rear wheel along the trip;
- Fig 4.15: normal force under one front wheel;
- Fig 4.16: both together;
- Fig 4.17: power along the trip (wheel power and battery power).

The chapter plots them against "specified instances along a trip"; here the x axis is
the distance driven [m], with the road grade shown on a second axis of Figs 4.14-4.16
so that the load transfer can be read against the grade. The inputs are the per-step
trace rows of :meth:`roadload.sim.listener.RoadLoadListener.traces` (or of the FCD reader).
"""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np

log = logging.getLogger(__name__)

def _plt():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _grade_axis(ax, x, grade_rad):
    ax2 = ax.twinx()
    ax2.plot(x, np.rad2deg(grade_rad), color="0.6", lw=0.8, ls="--", label="road grade")
    ax2.set_ylabel("road grade [deg]")
    return ax2


def _legend(ax, ax2):
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, loc="best", fontsize=8)


def chapter_figures(traces, vehicle_id: str, out_dir) -> list[Path]:
    """Draw Figs 4.14-4.17 for one traced vehicle; returns the PNG paths.

    Parameters
    ----------
    traces : pandas.DataFrame
        Trace rows (``vehicle_id``, ``distance_m``, ``rear_left_n``, ``front_left_n``,
        ``grade_rad``, ``wheel_power_w``, ``battery_w``, ...).
    vehicle_id : str
        The vehicle to draw.
    out_dir : path
        Directory for ``fig4_14_rear_wheel.png`` ... ``fig4_17_power.png``.
    """
    plt = _plt()
    out = Path(out_dir)
    t = traces[traces["vehicle_id"] == vehicle_id].sort_values("time_s")
    if t.empty:
        return []
    x = t["distance_m"].to_numpy()
    grade = t["grade_rad"].to_numpy()
    rear = t["rear_left_n"].to_numpy()
    front = t["front_left_n"].to_numpy()
    paths = []

    def save(fig, name):
        p = out / name
        fig.tight_layout()
        fig.savefig(p, dpi=120)
        plt.close(fig)
        paths.append(p)

    for name, y, label, colour, title in (
            ("fig4_14_rear_wheel.png", rear, "rear-left wheel", "tab:red",
             "Fig 4.14: normal force under one rear wheel"),
            ("fig4_15_front_wheel.png", front, "front-left wheel", "tab:blue",
             "Fig 4.15: normal force under one front wheel")):
        fig, ax = plt.subplots(figsize=(8, 4))
        ax.plot(x, y, color=colour, lw=1.2, label=label)
        ax.set_xlabel("distance along the trip [m]")
        ax.set_ylabel("normal force [N]")
        ax.set_title(f"{title} ({vehicle_id})")
        ax.grid(alpha=0.3)
        _legend(ax, _grade_axis(ax, x, grade))
        save(fig, name)

    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(x, rear, color="tab:red", lw=1.2, label="rear-left wheel")
    ax.plot(x, front, color="tab:blue", lw=1.2, label="front-left wheel")
    ax.set_xlabel("distance along the trip [m]")
    ax.set_ylabel("normal force [N]")
    ax.set_title(f"Fig 4.16: front and rear wheel normal forces ({vehicle_id})")
    ax.grid(alpha=0.3)
    _legend(ax, _grade_axis(ax, x, grade))
    save(fig, "fig4_16_front_rear.png")

    fig, ax = plt.subplots(figsize=(8, 4))
    pw = t["wheel_power_w"].to_numpy() / 1000.0
    pb = t["battery_w"].to_numpy() / 1000.0
    ax.plot(x, pw, color="tab:green", lw=1.2, label="power at the wheels")
    ax.plot(x, pb, color="tab:purple", lw=0.9, alpha=0.8, label="battery power")
    mean_w = float(np.mean(t["battery_w"]))
    ax.axhline(mean_w / 1000.0, color="k", lw=0.8, ls=":",
               label=f"mean battery power {mean_w / 1000.0:.2f} kW")
    ax.set_xlabel("distance along the trip [m]")
    ax.set_ylabel("power [kW]")
    ax.set_title(f"Fig 4.17: power along the trip ({vehicle_id})")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    save(fig, "fig4_17_power.png")
    return paths


def figure_numbers(traces, vehicle_id: str) -> dict:
    """The figures' headline numbers: peak wheel loads, mean and peak power."""
    t = traces[traces["vehicle_id"] == vehicle_id]
    if t.empty:
        return {}
    return {
        "vehicle_id": vehicle_id,
        "distance_m": float(t["distance_m"].max()),
        "front_wheel_peak_n": float(t[["front_left_n", "front_right_n"]].to_numpy().max()),
        "rear_wheel_peak_n": float(t[["rear_left_n", "rear_right_n"]].to_numpy().max()),
        "wheel_power_mean_w": float(t["wheel_power_w"].mean()),
        "battery_power_mean_w": float(t["battery_w"].mean()),
        "wheel_power_peak_w": float(t["wheel_power_w"].max()),
    }
