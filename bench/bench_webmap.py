"""The reports' map on a real city: page size, time to build it, time to open it.

    python bench/bench_webmap.py REPORT_DIR [--rounds 5] [--screenshot docs/img/x.png]

REPORT_DIR is a ``roadload run`` report (its ``summary.json`` names the network and
its ``edges.csv`` has the energies). Printed:

- the size of the map page, with the edges simplified (Douglas-Peucker, 0.5 m) and
  without (every point of every edge's first lane), and their ratio;
- the time to build it in Python (read the network, the geometry, the data, the page),
  median and range of ``--rounds``;
- the time to open it in headless Chromium from disk with the network off, from the
  navigation's start to the map's script having drawn every edge (``readyMs``,
  performance.now() at its end) and to playwright's ``load`` event, each in a fresh
  browser context: median and range;
- with ``--screenshot``, the page at 1280 px width.

The host is shared: give ``uptime`` with the numbers.
"""

from __future__ import annotations

import argparse
import csv
import json
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from roadload.io import webmap
from roadload.io.net import read_net

ARGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--no-first-run"]


def edges_table(path: Path) -> dict:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    num = lambda c: np.array([float(r[c]) if r[c] else np.nan for r in rows])  # noqa: E731
    return {"edge_id": [r["edge_id"] for r in rows],
            "traversals": np.array([int(r["traversals"]) for r in rows]),
            "wh_per_traversal": num("wh_per_traversal"), "wh_per_km": num("wh_per_km")}


def build(net_file, edges, tolerance_m=webmap.TOLERANCE_M) -> str:
    data = webmap.map_data(webmap.edge_geometry(read_net(net_file), tolerance_m), edges)
    return webmap.page("roadload run: map", webmap.map_html(data))


def spread(xs) -> str:
    return f"median {statistics.median(xs):.3f} (range {min(xs):.3f}-{max(xs):.3f})"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("report")
    ap.add_argument("--rounds", type=int, default=5)
    ap.add_argument("--screenshot", default=None)
    o = ap.parse_args(argv)
    report = Path(o.report)
    net_file = json.loads((report / "summary.json").read_text())["net_file"]
    edges = edges_table(report / "edges.csv")

    builds = []
    for _ in range(o.rounds):
        t0 = time.perf_counter()
        html = build(net_file, edges)
        builds.append(time.perf_counter() - t0)
    full = build(net_file, edges, tolerance_m=0.0)
    n_edges = 0
    work = Path(tempfile.mkdtemp(prefix="bench-webmap-"))
    page = work / "index.html"
    page.write_text(html, encoding="utf-8")
    (work / "full.html").write_text(full, encoding="utf-8")
    print(f"network {net_file}")
    print(f"page {len(html.encode()) / 1e6:.2f} MB simplified, "
          f"{len(full.encode()) / 1e6:.2f} MB with every shape point: "
          f"ratio {len(full.encode()) / len(html.encode()):.2f}")
    print(f"build in Python (read, geometry, data, page) [s]: {spread(builds)}")

    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)
        for name in ("index.html", "full.html"):
            ready, loaded = [], []
            for _ in range(o.rounds):
                ctx = browser.new_context(viewport={"width": 1280, "height": 900})
                pg = ctx.new_page()
                pg.route("**/*", lambda r: r.continue_() if r.request.url.startswith("file:")
                         else r.abort())
                t0 = time.perf_counter()
                pg.goto((work / name).as_uri(), wait_until="load")
                pg.wait_for_function("window.roadloadMap !== undefined", timeout=60000)
                loaded.append(time.perf_counter() - t0)
                ready.append(pg.evaluate("window.roadloadMap.readyMs") / 1000.0)
                n_edges = pg.evaluate("window.roadloadMap.edges")
                if name == "index.html" and o.screenshot and len(ready) == 1:
                    pg.screenshot(path=o.screenshot, full_page=True)
                ctx.close()
            print(f"{name}: {n_edges} edges; map drawn after [s] {spread(ready)}; "
                  f"page loaded (playwright) [s] {spread(loaded)}")
        browser.close()
    return 0


if __name__ == "__main__":
    sys.exit(main())
