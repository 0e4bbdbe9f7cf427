"""The report tables and their writers (:mod:`roadload.io.reports`), built without pandas:
held to what pandas computes and writes, which they replaced (issue 14: pandas cost a
`roadload fcd` a quarter of its time). The references are pandas' own ``groupby`` and
``to_csv`` and the standard library's ``xml.sax.saxutils.quoteattr``; the inputs are
random or chosen for the edge cases (NaN, −0, quotes, commas, line breaks)."""

from __future__ import annotations

import subprocess
import sys
import textwrap
from xml.sax.saxutils import quoteattr as sax_quoteattr

import numpy as np
import pandas as pd
import pytest

from roadload.io import reports


def test_group_mean_and_std_are_pandas_groupby_to_the_bit():
    """Kahan mean and Welford deviation, row order within each group, as pandas: random
    groups of 1 to 60 rows, values over six orders of magnitude, 3 % NaN."""
    rng = np.random.default_rng(7)
    n = 20_000
    labels = rng.integers(0, 1_500, n)
    labels[:60] = 1_500  # one large group
    values = rng.normal(50.0, 30.0, (n, 3)) * rng.choice([1e-3, 1.0, 1e3], (n, 3))
    values[rng.random((n, 3)) < 0.03] = np.nan
    keys, inverse = np.unique(labels, return_inverse=True)
    means, stds = reports._group_mean_std(inverse.ravel(), len(keys), values)
    df = pd.DataFrame(values, columns=["a", "b", "c"]).assign(g=labels)
    g = df.groupby("g", sort=True)
    np.testing.assert_array_equal(means, g[["a", "b", "c"]].mean().to_numpy())
    np.testing.assert_array_equal(stds, g[["a", "b", "c"]].std(ddof=1).to_numpy())


def test_route_table_is_pandas_route_summary():
    """Per route: count, mean and standard deviation (NaN for one vehicle) and depleted
    vehicles, routes sorted; the table as pandas' groupby gives it."""
    rng = np.random.default_rng(3)
    n = 400
    vehicles = {"route": np.array([f"r{i}" for i in rng.integers(0, 40, n)], dtype=object)}
    for c in reports.ROUTE_STATS:
        vehicles[c] = rng.normal(100.0, 20.0, n)
    vehicles["wh_per_km"][::17] = np.nan  # vehicles that did not move
    vehicles["depleted"] = rng.random(n) < 0.1
    got = reports.route_table(vehicles)
    g = pd.DataFrame(vehicles).groupby("route", sort=True)
    assert list(got["route"]) == list(g.size().index)
    np.testing.assert_array_equal(got["vehicles"], g.size().to_numpy())
    for c in reports.ROUTE_STATS:
        np.testing.assert_array_equal(got[f"{c}_mean"], g[c].mean().to_numpy())
        np.testing.assert_array_equal(got[f"{c}_std"], g[c].std(ddof=1).to_numpy())
    np.testing.assert_array_equal(got["depleted"], g["depleted"].sum().to_numpy())


@pytest.mark.parametrize("rows", [0, 13])
def test_write_csv_writes_what_pandas_to_csv_writes(tmp_path, rows):
    values = np.array([-0.0, 0.0, 1e-300, 1e20, 123456789012.5, np.inf, -np.inf, np.nan,
                       1 / 3, 2.5, 1e-5, 5e-324, 0.1 + 0.2])[:rows]
    text = np.array(["a,b", 'q"x', "", "z", "x y", " lead", "n\nl", "ok", "é", "a;b",
                     "t\tb", "c", "d"], dtype=object)[:rows]
    table = {"f": values, "i": np.arange(rows, dtype=np.int64), "b": values > 1, "s": text,
             "o": np.array([None, "x", np.nan, "y", "z", "w", "v", "u", "t", "s", "r", "q",
                            "p"], dtype=object)[:rows]}
    reports.write_csv(tmp_path / "ours.csv", table)
    frame = pd.DataFrame(table) if rows else pd.DataFrame(columns=list(table))
    frame.to_csv(tmp_path / "pandas.csv", index=False, float_format="%.10g")
    assert (tmp_path / "ours.csv").read_bytes() == (tmp_path / "pandas.csv").read_bytes()


@pytest.mark.parametrize("text", ["bg_0", "a&b<c>d", 'x"y', "x\"y'z", "it's", "n\nl\tt\rr",
                                  "", "&amp;", "-52081075#10"])
def test_quoteattr_is_the_standard_librarys(text):
    assert reports.quoteattr(text) == sax_quoteattr(text)


def test_the_reports_module_does_not_import_pandas():
    """pandas is imported only by the frames' functions (trace_frame, vehicle_frame)."""
    code = textwrap.dedent("""
        import sys
        import roadload.io.reports
        print("pandas" in sys.modules)
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         check=True)
    assert out.stdout.strip() == "False"


@pytest.mark.parametrize("t, text", [
    (1031.3999999999999, "1031.4 s (17 min 11 s)"),   # what PARTIAL.txt printed (issue 27)
    (12.0, "12 s"), (0.2, "0.2 s"), (59.999, "59.999 s"),
    (3725.5, "3725.5 s (1 h 2 min 6 s)"),            # 3725.5 rounds to 3726 s = 1 h 2 min 6 s
    (None, "an unknown time"),
])
def test_times_for_people(t, text):
    assert reports.time_text(t) == text


def test_partial_txt_gives_the_time_for_people():
    text = reports.partial_text(1031.3999999999999)
    assert "t = 1031.4 s (17 min 11 s)." in text and "999" not in text
