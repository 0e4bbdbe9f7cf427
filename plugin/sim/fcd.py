"""The road-load model over SUMO floating-car data (FCD): the same reports, no Python
in the simulation loop.

A plain ``sumo`` run writes the FCD; this module replays it through the same
bookkeeping as the step listener (:class:`roadload.sim.book.EnergyBook`), one vectorised
call per time step. The ``sumo`` options it needs::

    sumo -c scenario.sumocfg --fcd-output fcd.xml --fcd-output.acceleration \\
         --precision 6

- ``--fcd-output.acceleration`` adds the acceleration (required: the model needs a);
- ``--precision 6`` (the default is 2 decimals): speeds and accelerations rounded to
  0.01 shift the kinetic-energy terms, by about 0.05 % per vehicle on the test road;
- the default attributes already hold what is needed: ``id``, ``type``, ``speed``,
  ``lane``, ``pos``, ``angle`` (for wind), ``slope`` (for ``--grade-source sumo``),
  ``x``/``y`` (for teleport jumps). With ``--fcd-output.attributes`` keep at least
  ``type,speed,acceleration,lane,pos`` plus ``angle,slope,x,y`` as needed;
- not ``--fcd-output.geo``: x and y must be network coordinates (for the jump test);
- the FCD period must be the simulation step (no ``--device.fcd.period``).

Parquet: SUMO writes FCD as Parquet when the file name ends in ``.parquet``
(``--fcd-output fcd.parquet``); its columns are named like SUMO's ``xml2csv`` output
(``timestep_time``, ``vehicle_speed``, ...). Tables with the plain attribute names
(``time``, ``id``, ``speed``, ...) are read too, and so is CSV from ``xml2csv.py``.
:func:`read_fcd_columns` (what ``roadload fcd`` reads with) takes a Parquet file as SUMO
writes it straight into arrays, without pandas; :func:`read_fcd` gives a frame.

Which rows count, as in the listener: a vehicle's first row (its insertion step) is
not charged; a row after a gap in its rows (it was teleporting) or a row whose position
jumped farther than its speed allows (a teleport that began and ended within one step,
as SUMO does for short jumps) counts as a teleport and is charged at rest where the
vehicle is put back, as SUMO's battery device charges the step a teleport ends in. A vehicle arrives in
the step after its last row; one still present in the FCD's last time step (SUMO writes
that step even when it is empty) is ``running``.
"""

from __future__ import annotations

import logging
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from roadload.physics.constants import DEFAULT_SETTINGS, ModelSettings
from roadload.errors import UserError
from roadload.sim.book import EnergyBook

log = logging.getLogger(__name__)

#: Source column -> standard name (SUMO's xml2csv/Parquet names and the XML attributes).
VARIABLE_MAP = {
    "timestep_time": "time_s", "time": "time_s",
    "vehicle_id": "vehicle_id", "id": "vehicle_id",
    "vehicle_type": "vtype", "type": "vtype",
    "vehicle_speed": "speed_mps", "speed": "speed_mps",
    "vehicle_acceleration": "accel_mps2", "acceleration": "accel_mps2",
    "vehicle_lane": "lane_id", "lane": "lane_id",
    "vehicle_pos": "pos_m", "pos": "pos_m",
    "vehicle_angle": "angle_deg", "angle": "angle_deg",
    "vehicle_slope": "slope_deg", "slope": "slope_deg",
    "vehicle_x": "x_m", "x": "x_m",
    "vehicle_y": "y_m", "y": "y_m",
}
REQUIRED = ("time_s", "vehicle_id", "vtype", "speed_mps", "accel_mps2", "lane_id", "pos_m")
_NUMERIC = ("time_s", "speed_mps", "accel_mps2", "pos_m", "angle_deg", "slope_deg", "x_m", "y_m")
_TEXT = ("vehicle_id", "vtype", "lane_id")
_XML_ATTRS = ("id", "type", "speed", "acceleration", "lane", "pos", "angle", "slope", "x", "y")

#: A step whose straight-line displacement exceeds (max speed)·Δt·1.05 + this is a
#: teleport jump; the slack covers a lane change (3.2 m sideways in one step). [m]
JUMP_SLACK_M = 5.0


def _read_xml(path: Path):
    import pandas as pd

    cols = {a: [] for a in _XML_ATTRS}
    times = []
    last = None
    try:
        t = None
        for event, el in ET.iterparse(path, events=("start", "end")):
            if event == "start":
                if el.tag == "timestep":
                    t = last = el.get("time")
                continue
            if el.tag == "vehicle":
                times.append(t)
                get = el.attrib.get
                for a in _XML_ATTRS:
                    cols[a].append(get(a))
            elif el.tag == "timestep":
                el.clear()
    except ET.ParseError as exc:
        raise UserError(f"malformed FCD XML: {exc}", where=str(path)) from None
    df = pd.DataFrame({"time": times, **cols})
    df = df.dropna(axis=1, how="all")
    if last is not None:  # SUMO writes the final (often empty) time step too
        df.attrs["end_time_s"] = float(last)
    return df


def _read_parquet(path: Path, skip=()):
    """The model's columns of a Parquet FCD as a :class:`pyarrow.Table`: only the columns
    the model reads (SUMO also writes z, edge, ...) and not those named (standard names)
    in ``skip``, the text columns as dictionaries (no Python string a row). Through
    :class:`pyarrow.parquet.ParquetFile`: ``read_table`` goes through
    ``pyarrow.dataset``, whose first use costs 0.25 s."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    schema = pq.read_schema(path)
    columns = [c for c in schema.names if c in VARIABLE_MAP and VARIABLE_MAP[c] not in skip]
    text = [c for c in columns if VARIABLE_MAP[c] in _TEXT
            and (pa.types.is_string(schema.field(c).type)
                 or pa.types.is_large_string(schema.field(c).type))]
    return pq.ParquetFile(path, read_dictionary=text).read(columns=columns)


def _categorical_text(col, missing_as: str):
    """A text column as a categorical of str, a missing value as ``missing_as``."""
    import pandas as pd

    if not isinstance(col.dtype, pd.CategoricalDtype):
        if missing_as == "":
            col = col.fillna("")
        return col.astype(str).astype("category")
    if col.isna().any():
        if missing_as not in col.cat.categories:
            col = col.cat.add_categories([missing_as])
        col = col.fillna(missing_as)
    return col


def read_fcd(path):
    """Read SUMO FCD (XML, Parquet or CSV) into the standard columns.

    Returns
    -------
    pandas.DataFrame
        :data:`REQUIRED` plus whatever of ``angle_deg``, ``slope_deg``, ``x_m``,
        ``y_m`` the file has, sorted by time (stable). Units SI, angles in degrees; the
        text columns (``vehicle_id``, ``vtype``, ``lane_id``) categoricals of str.

    Raises
    ------
    UserError
        A missing file, a format it cannot read, or a missing required column (the
        message names the SUMO option that adds it).
    """
    import pandas as pd

    path = Path(path)
    if not path.is_file():
        raise UserError(f"FCD file not found: {path}")
    name = path.name.lower()
    try:
        if name.endswith(".parquet"):
            raw = _read_parquet(path).to_pandas()
        elif name.endswith((".csv", ".csv.gz")):
            raw = pd.read_csv(path, sep=None, engine="python")
        else:
            raw = _read_xml(path)
    except UserError:
        raise
    except Exception as exc:  # pyarrow / pandas raise many kinds
        raise UserError(f"cannot read the FCD file: {_one_line(exc)}", where=str(path)) from None
    end_time = raw.attrs.get("end_time_s")
    df = raw.rename(columns={c: VARIABLE_MAP[c] for c in raw.columns if c in VARIABLE_MAP})
    df = df[[c for c in dict.fromkeys(VARIABLE_MAP.values()) if c in df.columns]]
    missing = [c for c in REQUIRED if c not in df.columns]
    if "accel_mps2" in missing:
        raise UserError("the FCD has no acceleration: run sumo with --fcd-output.acceleration",
                        where=str(path))
    if missing:
        raise UserError(f"the FCD lacks {', '.join(missing)} (keep them in "
                        "--fcd-output.attributes)", where=str(path))
    for c in _NUMERIC:
        if c in df.columns:
            df[c] = pd.to_numeric(df[c], errors="coerce").astype(float)
    if end_time is None and df["time_s"].notna().any():
        end_time = float(df["time_s"].max())  # Parquet/CSV: the empty last step is a row
    present = df["vehicle_id"].notna()
    if not present.all():  # (the selections above made ``df`` a frame of its own)
        df = df[present].copy()
    for c in _REQUIRED_NUMBERS:
        if df[c].isna().any():
            raise UserError(f"the FCD has a row without a number for '{c}'", where=str(path))
    for c, missing_as in (("vehicle_id", "nan"), ("vtype", "nan"), ("lane_id", "")):
        df[c] = _categorical_text(df[c], missing_as)
    times = df["time_s"].to_numpy()
    if not (times[1:] >= times[:-1]).all():  # SUMO writes its FCD in time order
        df = df.sort_values("time_s", kind="stable")
    df = df.reset_index(drop=True)
    df.attrs["end_time_s"] = end_time
    return df


_REQUIRED_NUMBERS = ("time_s", "speed_mps", "accel_mps2", "pos_m")


@dataclass
class FcdColumns:
    """FCD rows as arrays, what :func:`replay` reads: one entry a row, rows in time order.

    The numbers are float64 in SI units (angles in degrees), the optional ones None when
    the FCD lacks them (or they were not read). Each text column is a code a row (an
    integer array) and the values (``*_names``, object arrays of str) that the codes
    index; the vehicles are numbered in the order of first appearance (as
    :func:`pandas.factorize` numbers them), the vTypes and lanes in any order.
    """

    time_s: np.ndarray        # [s]
    speed_mps: np.ndarray     # [m/s]
    accel_mps2: np.ndarray    # [m/s²]
    pos_m: np.ndarray         # lane position [m]
    vehicle_code: np.ndarray
    vehicle_names: np.ndarray
    vtype_code: np.ndarray
    vtype_names: np.ndarray
    lane_code: np.ndarray
    lane_names: np.ndarray
    angle_deg: np.ndarray | None = None   # heading [deg]
    slope_deg: np.ndarray | None = None   # [deg]
    x_m: np.ndarray | None = None
    y_m: np.ndarray | None = None
    end_time_s: float | None = None       # the FCD's last time step [s]

    def __len__(self) -> int:
        return len(self.time_s)

    @classmethod
    def from_frame(cls, df) -> "FcdColumns":
        """From a frame in the standard columns (:func:`read_fcd`)."""
        import pandas as pd

        def numbers(c):
            return df[c].to_numpy(dtype=float) if c in df.columns else None

        def codes(c, **kw):
            code, names = pd.factorize(df[c], sort=False, **kw)
            return code.astype(np.int64, copy=False), np.asarray(names, dtype=object)

        vehicle, vehicle_names = codes("vehicle_id")
        vtype, vtype_names = codes("vtype", use_na_sentinel=False)
        lane, lane_names = codes("lane_id", use_na_sentinel=False)
        return cls(numbers("time_s"), numbers("speed_mps"), numbers("accel_mps2"),
                   numbers("pos_m"), vehicle, vehicle_names, vtype, vtype_names, lane,
                   lane_names, numbers("angle_deg"), numbers("slope_deg"), numbers("x_m"),
                   numbers("y_m"), df.attrs.get("end_time_s"))


def read_fcd_columns(path, skip=()) -> FcdColumns:
    """Read SUMO FCD as :class:`FcdColumns`: the rows of :func:`read_fcd`, as arrays.

    A Parquet file as SUMO writes it (numbers, text as dictionaries, rows in time order)
    is read into the arrays directly, without pandas (the codes are the dictionaries'
    indices, the vehicles' renumbered); any other file, and a Parquet file that is not
    like that, is read by :func:`read_fcd`, with its checks and messages.

    ``skip``: optional columns (``angle_deg``, ``slope_deg``) not to read, left None:
    the replay needs the heading only for wind and the slope only for
    ``grade_source="sumo"``.
    """
    path = Path(path)
    skip = set(skip)
    if skip - {"angle_deg", "slope_deg"}:
        raise ValueError(f"only the heading and the slope can be skipped, not {sorted(skip)}")
    if path.name.lower().endswith(".parquet") and path.is_file():
        try:
            cols = _parquet_columns(_read_parquet(path, skip))
        except Exception:  # read_fcd reads it again and says what is wrong
            cols = None
        if cols is not None:
            return cols
    cols = FcdColumns.from_frame(read_fcd(path))
    for c in skip:
        setattr(cols, c, None)
    return cols


def _arrow_numbers(arr) -> np.ndarray | None:
    """A fixed-width numeric Arrow array as a NumPy view of its values buffer (None for
    another type). Not ``Array.to_numpy``: pyarrow imports pandas there (0.3 s). Missing
    values are not marked (see :func:`_arrow_valid`)."""
    import pyarrow as pa

    t = arr.type
    if pa.types.is_floating(t) and t.bit_width in (32, 64):
        kind = "f"
    elif pa.types.is_signed_integer(t):
        kind = "i"
    elif pa.types.is_unsigned_integer(t):
        kind = "u"
    else:
        return None
    dtype = np.dtype(f"<{kind}{t.bit_width // 8}")
    return np.frombuffer(arr.buffers()[1], dtype=dtype, count=len(arr) + arr.offset)[arr.offset:]


def _arrow_valid(arr) -> np.ndarray:
    """Which entries of an Arrow array have a value (bool)."""
    bitmap = arr.buffers()[0]
    if arr.null_count == 0 or bitmap is None:
        return np.ones(len(arr), dtype=bool)
    bits = np.unpackbits(np.frombuffer(bitmap, dtype=np.uint8), bitorder="little")
    return bits[arr.offset:arr.offset + len(arr)].astype(bool)


def _chunked(col, fn) -> np.ndarray:
    """``fn`` over a chunked Arrow column's chunks, concatenated."""
    parts = [fn(c) for c in col.chunks]
    return np.concatenate(parts) if parts else np.zeros(0)


def _float64(col) -> np.ndarray | None:
    """A chunked numeric Arrow column as one float64 array, converted chunk by chunk into
    it (no concatenated copy first); None for a column that is not numeric."""
    views = [_arrow_numbers(c) for c in col.chunks]
    if any(v is None for v in views):
        return None
    out = np.empty(sum(len(v) for v in views))
    at = 0
    for v in views:
        out[at:at + len(v)] = v
        at += len(v)
    return out


def _dictionary_codes(col, keep, rows=None):
    """A dictionary column's rows as codes and the values they index; None when the
    column is not text in dictionaries or has a missing value in ``keep``'s rows (None:
    all rows). With ``rows`` (``arange`` of the rows kept) the codes are int64 and number
    the distinct values in the order of first appearance; without, they are the
    dictionary's indices."""
    import pyarrow as pa

    if not (pa.types.is_dictionary(col.type) and (pa.types.is_string(col.type.value_type)
                                                  or pa.types.is_large_string(
                                                      col.type.value_type))):
        return None
    col = col.unify_dictionaries()
    if col.num_chunks == 0:
        return None
    idx = _chunked(col, lambda c: _arrow_numbers(c.indices))
    if col.null_count:
        valid = _chunked(col, lambda c: _arrow_valid(c.indices))
        if keep is None or not valid[keep].all():
            return None
    if keep is not None:
        idx = idx[keep]
    names = np.asarray(col.chunk(0).dictionary.to_pylist(), dtype=object)
    if rows is None:
        return idx, names
    n = idx.size
    first = np.full(len(names), n, dtype=np.int64)
    np.minimum.at(first, idx, rows)
    used = np.flatnonzero(first < n)
    used = used[np.argsort(first[used], kind="stable")]
    rank = np.full(len(names), -1, dtype=np.int64)
    rank[used] = np.arange(used.size)
    return rank[idx], names[used]


def _parquet_columns(table) -> FcdColumns | None:
    """:class:`FcdColumns` from a Parquet FCD's table (:func:`_read_parquet`); None when
    the table is not as SUMO writes it (:func:`read_fcd` then reads the file)."""
    std = {}
    for c in table.column_names:
        if VARIABLE_MAP[c] in std:  # two source columns for one name
            return None
        std[VARIABLE_MAP[c]] = table.column(c)
    if table.num_rows == 0 or any(c not in std for c in REQUIRED):
        return None
    vid = std["vehicle_id"]
    keep = None
    if vid.null_count:  # SUMO's empty last time step: a row without a vehicle
        keep = _chunked(vid, _arrow_valid)
    numbers = {}
    for c in _NUMERIC:
        if c not in std:
            continue
        col = std[c]
        a = _float64(col)
        if a is None:
            return None
        if col.null_count:
            a[~_chunked(col, _arrow_valid)] = np.nan
        if c == "time_s":
            end_time = float(np.nanmax(a)) if not np.isnan(a).all() else None
        numbers[c] = a[keep] if keep is not None else a
    if any(np.isnan(numbers[c]).any() for c in _REQUIRED_NUMBERS):
        return None
    t = numbers["time_s"]
    if t.size == 0 or not (t[1:] >= t[:-1]).all():
        return None
    rows = np.arange(t.size)
    text = {c: _dictionary_codes(std[c], keep, rows if c == "vehicle_id" else None)
            for c in _TEXT}
    if any(v is None for v in text.values()):
        return None
    return FcdColumns(t, numbers["speed_mps"], numbers["accel_mps2"], numbers["pos_m"],
                      *text["vehicle_id"], *text["vtype"], *text["lane_id"],
                      numbers.get("angle_deg"), numbers.get("slope_deg"), numbers.get("x_m"),
                      numbers.get("y_m"), end_time)


def _one_line(exc) -> str:
    """A reader's message on one line: pyarrow's say "Couldn't deserialize thrift: ...",
    a newline, then "Deserializing page header failed.", and may quote the file's bytes."""
    text = "".join(c if c.isprintable() else " " for c in str(exc))
    return " ".join(text.split()) or type(exc).__name__


def step_length(times: np.ndarray) -> float:
    """The step length of an FCD: the smallest positive difference between its times. [s]"""
    u = np.sort(np.asarray(times, dtype=float))
    u = u[np.r_[True, u[1:] != u[:-1]]] if u.size else u  # (np.unique imports numpy.ma)
    d = np.diff(u)
    d = d[d > 1e-9]
    if d.size == 0:
        raise UserError("the FCD has a single time step: the step length is unknown "
                        "(give --step-length)")
    dt = float(d.min())
    if np.any(np.abs(d / dt - np.round(d / dt)) > 1e-6):
        raise UserError(f"the FCD's time steps are not multiples of {dt:.6g} s: was it written "
                        "with --device.fcd.period? (the model needs every simulation step)")
    return dt


@dataclass
class FcdResult:
    book: EnergyBook
    status: str
    end_time_s: float
    dt_s: float
    rows: int
    teleports: int


def row_flags(data, dt_s: float, code: np.ndarray | None = None, kernels=None):
    """Per row: first row of its vehicle, teleport (gap or jump), counted.

    ``data``: :class:`FcdColumns`, or a frame in the standard columns (:func:`read_fcd`;
    rows in any order). ``code``: the rows' vehicle codes when known (by default
    ``data.vehicle_code``). ``kernels``: the compiled loops
    (:func:`roadload.sim.loops.load`), for rows in time order (what :func:`read_fcd`
    returns): one pass of :func:`roadload.sim.loops.fcd_row_flags` instead of the
    array operations on the rows sorted by vehicle, with the same flags.

    Returns
    -------
    first, teleport, counted : numpy.ndarray of bool
    """
    cols = data if isinstance(data, FcdColumns) else FcdColumns.from_frame(data)
    if code is None:
        code = cols.vehicle_code
    n = len(cols)
    t = cols.time_s
    in_time_order = bool(n) and bool((t[1:] >= t[:-1]).all())
    have_xy = cols.x_m is not None and cols.y_m is not None
    if kernels is not None and in_time_order and code.min() >= 0:
        first, tele = np.empty(n, bool), np.empty(n, bool)
        none = np.zeros(0)
        x, y = (cols.x_m, cols.y_m) if have_xy else (none, none)
        kernels.fcd_row_flags(
            np.ascontiguousarray(code, dtype=np.int64), np.ascontiguousarray(t, dtype=float),
            x, y, cols.speed_mps, cols.accel_mps2, have_xy, float(dt_s), JUMP_SLACK_M,
            int(code.max()) + 1, first, tele)
        return first, tele, ~first & ~tele
    if in_time_order:  # a stable sort by vehicle is lexsort's order, in a tenth of the time
        order = np.argsort(code, kind="stable")
    else:
        order = np.lexsort((t, code))  # by vehicle, then time
    c_o, t_o = code[order], t[order]
    first_o = np.r_[True, c_o[1:] != c_o[:-1]] if n else np.zeros(0, bool)
    prev_t = np.r_[np.nan, t_o[:-1]] if n else np.zeros(0)
    gap_o = ~first_o & (t_o - prev_t > 1.5 * dt_s)
    jump_o = np.zeros(n, dtype=bool)
    if have_xy and n:
        x, y = cols.x_m[order], cols.y_m[order]
        v, a = cols.speed_mps[order], cols.accel_mps2[order]
        disp = np.hypot(np.r_[0.0, np.diff(x)], np.r_[0.0, np.diff(y)])
        vmax = np.maximum(v, v - a * dt_s)
        jump_o = ~first_o & ~gap_o & (disp > vmax * dt_s * 1.05 + JUMP_SLACK_M)
    first = np.empty(n, bool)
    tele = np.empty(n, bool)
    first[order] = first_o
    tele[order] = gap_o | jump_o
    return first, tele, ~first & ~tele


def _bounds(rows: np.ndarray, starts: np.ndarray, ends: np.ndarray):
    """Where each time step's rows begin and end in ``rows`` (sorted row numbers)."""
    return np.searchsorted(rows, starts), np.searchsorted(rows, ends)


def replay(data, lanes, vtype_params, *, dt_s: float | None = None,
           settings: ModelSettings = DEFAULT_SETTINGS, wind_speed_mps: float = 0.0,
           wind_from_deg: float = 0.0, grade_source: str = "lanes", rolling_factor=None,
           trace=(), route_of=None, exact_climb: bool | None = None,
           compiled: bool = True) -> FcdResult:
    """Run the road-load model over FCD rows.

    Parameters
    ----------
    data : FcdColumns or pandas.DataFrame
        FCD rows (:func:`read_fcd_columns`, or :func:`read_fcd`'s frame in the standard
        columns), sorted by time.
    lanes : roadload.elevation.lane_index.LaneIndex
        The network the FCD was recorded on.
    vtype_params : callable
        As for :class:`roadload.sim.book.EnergyBook`.
    dt_s : float, optional
        Step length; by default inferred from the times (:func:`step_length`). [s]
    route_of : dict, optional
        Vehicle id -> route key; by default the vehicle's origin and destination edges
        as seen in the FCD (``"from->to"``).
    exact_climb : bool, optional
        As for :class:`roadload.sim.book.EnergyBook`; the climb of a step starts from the
        vehicle's previous row (its insertion row, the row where a teleport ended).
    compiled : bool
        Book each time step with the compiled loop
        (:meth:`roadload.sim.book.EnergyBook.account_compiled`, what the step listener
        runs; default) or with the NumPy step
        (:meth:`~roadload.sim.book.EnergyBook.account`); the two give the same reports.
    """
    cols = data if isinstance(data, FcdColumns) else FcdColumns.from_frame(data)
    if cols.x_m is None:
        log.warning("the FCD has no x/y: teleport jumps within one step cannot be detected")
    times = cols.time_s
    n = len(cols)
    starts = np.flatnonzero(np.r_[True, times[1:] != times[:-1]]) if n else np.zeros(0, int)
    ends = np.r_[starts[1:], n]
    dt = float(dt_s) if dt_s else step_length(times[starts])  # (the distinct times)
    book = EnergyBook(lanes, vtype_params, dt, settings=settings,
                      wind_speed_mps=wind_speed_mps, wind_from_deg=wind_from_deg,
                      grade_source=grade_source, rolling_factor=rolling_factor, trace=trace,
                      exact_climb=exact_climb)
    if book.sumo_slope and cols.slope_deg is None:
        raise UserError("--grade-source sumo needs the FCD's 'slope' attribute")
    if book.windy and cols.angle_deg is None:
        raise UserError("wind needs the FCD's 'angle' attribute (the vehicle heading)")
    if n == 0:
        return FcdResult(book, "complete", 0.0, dt, 0, 0)
    compiled = compiled and book.load_compiled()
    code, ids = cols.vehicle_code, cols.vehicle_names
    first, tele, counted = row_flags(cols, dt, code, book._kernels if compiled else None)
    # lanes and vTypes as a code per row and their few distinct values: no Python
    # object and no dictionary lookup per row
    lane_of_row, lane_names = cols.lane_code, cols.lane_names
    lane_code = book.lane_codes(list(lane_names))[lane_of_row]
    speed, accel, pos = cols.speed_mps, cols.accel_mps2, cols.pos_m
    angle, slope = cols.angle_deg, cols.slope_deg
    vtype_of_row, vtype_names = cols.vtype_code, cols.vtype_names
    # per vehicle: first and last row, OD
    f_rows = np.flatnonzero(first)  # one a vehicle, in the order of departure
    first_row = np.empty(len(ids), dtype=np.int64)
    first_row[code[f_rows]] = f_rows
    last_row = np.zeros(len(ids), dtype=np.int64)
    last_row[code] = np.arange(n)                       # rows are time-sorted: last wins
    edge_of = [lid.rsplit("_", 1)[0] if lid else ""
               for lid in lane_names[lane_of_row[[*first_row, *last_row]]]]
    k = len(ids)
    if route_of is None:
        routes = [f"{edge_of[i]}->{edge_of[k + i]}" for i in range(k)]
    else:
        routes = [route_of.get(v, f"{edge_of[i]}->{edge_of[k + i]}") for i, v in enumerate(ids)]
    t_end = max(float(times[-1]), float(cols.end_time_s or times[-1]))
    trace_set = set(trace)
    is_traced = np.array([v in trace_set for v in ids], dtype=bool) if trace_set else None
    # Every vehicle's slot is opened before the first step (with its departure time)
    # and closed after the last (with its arrival time): a slot is booked only by its
    # own vehicle's rows, which lie between the two, so this books what opening it at
    # the vehicle's first row and closing it in the step after its last row books, and
    # the steps are left with the rows to count (no Python call a step for the
    # departures and arrivals). The first rows are where the first climbs start.
    vcodes = code[f_rows]
    vids = list(ids[vcodes])
    book.depart(vids, list(vtype_names[vtype_of_row[f_rows]]), [routes[i] for i in vcodes],
                times[f_rows])
    slot_of_code = np.full(len(ids), -1, dtype=np.int64)
    slot_of_code[vcodes] = book.slots_of(vids)
    ok = slot_of_code[vcodes] >= 0
    book.seen_at(slot_of_code[vcodes][ok], lane_code[f_rows][ok], pos[f_rows][ok])
    # each step's counted and teleport rows of vehicles with a slot: slices of these
    c_rows = np.flatnonzero(counted)
    c_slots = slot_of_code[code[c_rows]]
    if c_slots.size and c_slots.min() < 0:  # rows of vehicles not modelled (their vType)
        keep = c_slots >= 0
        c_rows, c_slots = c_rows[keep], c_slots[keep]
    c_vtype = book.slot_types[c_slots]
    t_rows = np.flatnonzero(tele)
    t_slots = slot_of_code[code[t_rows]]
    t_rows, t_slots = t_rows[t_slots >= 0], t_slots[t_slots >= 0]
    step_times = times[starts].tolist()
    c_from, c_to = (b.tolist() for b in _bounds(c_rows, starts, ends))
    t_from, t_to = (b.tolist() for b in _bounds(t_rows, starts, ends))
    account = book.account_compiled if compiled else None
    for j, t in enumerate(step_times):
        book.time_s = t
        if t_to[j] > t_from[j]:
            tp, ts = t_rows[t_from[j]:t_to[j]], t_slots[t_from[j]:t_to[j]]
            np.add.at(book.table.teleports, ts, 1)
            # the step the teleport ends in is charged at rest where the vehicle is put
            # back, as the listener and SUMO's battery device charge it (not the jump:
            # its climb is not followed)
            book.lost(ts)
            rest = np.zeros(len(ts))
            book.account(t, ts, book.gather(ts), rest, rest, lane_code[tp], pos[tp],
                         angle_deg=None if angle is None else angle[tp],
                         slope_deg=None if slope is None else slope[tp])
            # back on the road: the next step's climb starts here (as in the listener)
            book.seen_at(ts, lane_code[tp], pos[tp])
        a, b = c_from[j], c_to[j]
        if b > a:
            cr, slots = c_rows[a:b], c_slots[a:b]
            if is_traced is None:
                mask = kw_ids = kw_lanes = None
            else:
                vc = code[cr]
                mask = is_traced[vc]
                kw_ids, kw_lanes = list(ids[vc]), list(lane_names[lane_of_row[cr]])
            ang = None if angle is None else angle[cr]
            slo = None if slope is None else slope[cr]
            if account is not None:
                account(t, slots, c_vtype[a:b], speed[cr], accel[cr], lane_code[cr], pos[cr],
                        trace_idx=None if mask is None else np.flatnonzero(mask),
                        angle_deg=ang, slope_deg=slo, ids=kw_ids, lane_ids=kw_lanes)
            else:
                book.account(t, slots, book.gather(slots), speed[cr], accel[cr],
                             lane_code[cr], pos[cr], trace_mask=mask, angle_deg=ang,
                             slope_deg=slo, ids=kw_ids, lane_ids=kw_lanes)
        book.steps += 1
    n_tele = int(t_rows.size)
    # arrivals: in the step after a vehicle's last row (at that step's time when it is in
    # the FCD)
    arrival_t = times[last_row] + dt
    arrive_at: dict[float, list[int]] = {}
    for i in np.flatnonzero(arrival_t <= t_end + 1e-9).tolist():
        arrive_at.setdefault(round(float(arrival_t[i]), 6), []).append(i)
    at_step = {round(t, 6): t for t in step_times}
    for key in sorted(arrive_at):
        book.close([ids[i] for i in arrive_at[key]], at_step.get(key, key), "arrived")
    book.time_s = t_end
    book.finish()
    return FcdResult(book, "complete", t_end, dt, n, n_tele)
