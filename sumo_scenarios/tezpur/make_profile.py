"""Make the RECONSTRUCTED Tezpur test-route profile (see README.md: what is real, what is not).

    python -m roadload.scenarios.tezpur.make_profile      # rewrites tezpur.profile.csv/.json

The chapter's surveyed elevations are not published. What it says about them (section
4.6, Figs 4.10/4.11): a test route of about 500 m in Tezpur, Assam; elevations from a
DEM (Google Elevation) between about 72 m and 74.5 m above sea level; sampled every
about 2 m; "flat to the eye" but with a varying grade, "various dips and crests".

This script makes a profile with exactly those properties from a documented smooth
function — nothing random, so there is no seed; running it again gives the same file:

* alignment: 251 points 2 m apart (500 m), starting at START_LAT/START_LON, the heading
  (clockwise from north) turning smoothly as HEADING_DEG(s) = 78° + 14°·sin(π s / 500 m)
  (a gentle bend). Positions come from the heading through the WGS84 radii of curvature
  at the start latitude (the local tangent plane; ample for 500 m);
* elevation: f(s) = 0.002·s + Σ A_k·exp(−((s − c_k)/w_k)²) with the five BUMPS below
  (three crests, two dips on a gentle rise), mapped linearly onto [72.0 m, 74.5 m] and
  rounded to the millimetre.

The result has grades within ±3.6 % (±2°), crests and dips with vertical radii of
several hundred metres, and an overall rise of about 1.3 m from west to east.
"""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent

#: Start of the route [deg], near the Tezpur University campus (Napaam), west end.
START_LAT = 26.69890
START_LON = 92.82760
LENGTH_M = 500.0
SPACING_M = 2.0
#: (centre c_k [m], amplitude A_k [-, before scaling], width w_k [m])
BUMPS = ((60.0, 0.9, 32.0), (165.0, -0.7, 28.0), (260.0, 1.1, 38.0),
         (360.0, -0.9, 30.0), (440.0, 0.5, 26.0))
Z_MIN_M, Z_MAX_M = 72.0, 74.5

_A = 6378137.0                     # WGS84 semi-major axis [m]
_F = 1.0 / 298.257223563           # WGS84 flattening
_E2 = _F * (2.0 - _F)


def heading_deg(s):
    return 78.0 + 14.0 * np.sin(np.pi * np.asarray(s) / LENGTH_M)


def elevation_m(s):
    s = np.asarray(s, dtype=float)
    f = 0.002 * s + sum(a * np.exp(-((s - c) / w) ** 2) for c, a, w in BUMPS)
    grid = np.arange(0.0, LENGTH_M + 1e-9, 0.01)   # the range of f, on a fine grid
    fg = 0.002 * grid + sum(a * np.exp(-((grid - c) / w) ** 2) for c, a, w in BUMPS)
    return Z_MIN_M + (Z_MAX_M - Z_MIN_M) * (f - fg.min()) / (fg.max() - fg.min())


def make():
    s = np.arange(0.0, LENGTH_M + 1e-9, SPACING_M)
    # positions: integrate the heading with the midpoint rule
    mid = 0.5 * (s[:-1] + s[1:])
    h = np.radians(heading_deg(mid))
    east = np.concatenate([[0.0], np.cumsum(SPACING_M * np.sin(h))])
    north = np.concatenate([[0.0], np.cumsum(SPACING_M * np.cos(h))])
    phi = math.radians(START_LAT)
    w = 1.0 - _E2 * math.sin(phi) ** 2
    m_radius = _A * (1.0 - _E2) / w ** 1.5
    n_radius = _A / math.sqrt(w)
    lat = START_LAT + np.degrees(north / m_radius)
    lon = START_LON + np.degrees(east / (n_radius * math.cos(phi)))
    z = np.round(elevation_m(s), 3)
    return np.round(lat, 8), np.round(lon, 8), z


def write(directory: Path = HERE) -> None:
    lat, lon, z = make()
    lines = ["lat,lon,elevation_m"] + [f"{a:.8f},{o:.8f},{e:.3f}" for a, o, e in zip(lat, lon, z)]
    (directory / "tezpur.profile.csv").write_text("\n".join(lines) + "\n")
    doc = {"results": [{"elevation": float(e), "location": {"lat": float(a), "lng": float(o)}}
                       for a, o, e in zip(lat, lon, z)],
           "status": "OK",
           "note": "RECONSTRUCTED profile (sumo_scenarios/tezpur/make_profile.py), in the shape "
                   "of a Google Elevation API response; not data from Google"}
    (directory / "tezpur.profile.json").write_text(json.dumps(doc, indent=1) + "\n")


if __name__ == "__main__":
    write()
