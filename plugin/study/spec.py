"""The sweep spec: a TOML file naming a scenario and the axes to vary (docs/sweep.md).

::

    scenario = "hilltown"            # a scenario name or a .sumocfg (relative to this file)
    end = 300                        # [s] (default: the configuration's end)
    vtypes = ["ev_car"]              # what the [vtype] axes change (default: every EV type)
    seeds = [1, 2, 3]                # SUMO's --seed
    zip = [["vtype.mass", "vtype.device.battery.capacity"]]

    [vtype]
    preset = ["sumo-default", "chapter-ev"]     # or FILE.xml[:VTYPE]
    mass = [1500, 1830, 2200]                   # any SUMO attribute or parameter
    roadload.cgHeight = 0.6                     # a single value: the same in every run

    [settings]
    wind_speed_mps = [0, 5, 10]
    temperature_c = [-10, 20]
    grade_source = ["lanes", "sumo"]
    surfaces = [true, false]

    [demand]
    routes = ["background_light.rou.xml", "background_heavy.rou.xml"]

A list is an axis, a single value is fixed. The runs are the product of the axes; the
axes of one ``zip`` group advance together (same length) and count as one. An axis is
named by its table and key (``vtype.mass``, ``wind_speed_mps``, ``routes``, ``seed``);
those names are the columns of the tables.

Everything that can be checked without simulating is checked by :func:`load`, and a
mistake is one :class:`roadload.errors.UserError` naming the file and the key. What only
a run can tell (a parameter value the vehicle model or SUMO refuses) fails that run.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path

from roadload.errors import UserError

TOP_KEYS = ("scenario", "end", "vtypes", "seeds", "zip", "vtype", "settings", "demand")

#: [settings] key -> (kind, allowed values); the names are ``roadload run``'s options.
SETTINGS = {
    "wind_speed_mps": ("number", None),
    "wind_from_deg": ("number", None),
    "temperature_c": ("number", None),
    "pressure_pa": ("number", None),
    "air_density_kgpm3": ("number", None),
    "altitude_m": ("number", None),
    "grade_source": ("text", ("lanes", "sumo")),
    "rule": ("text", ("midpoint", "sumo")),
    "surfaces": ("bool", None),
    "sumo_compat": ("bool", None),
}

#: [vtype] key of the preset (the other keys are SUMO attributes and parameters).
PRESET = "preset"

#: Version of the run key; change it when a run's meaning changes for the same parameters.
KEY_VERSION = 1


@dataclass(frozen=True)
class Run:
    """One simulation of the sweep (picklable: sent to a worker)."""

    index: int                        # position in the product, the tables' order
    key: str                          # hash of the canonical parameters
    axes: tuple                       # ((axis name, value), ...) in the spec's order
    config: str                       # the .sumocfg, absolute
    end_s: float | None
    seed: int | None
    vtypes: tuple                     # the vTypes the vType values change
    preset: str | None                # preset name or FILE.xml[:VTYPE]
    vtype_changes: tuple              # ((key, value), ...)
    settings: tuple                   # ((key, value), ...) [settings]
    routes: tuple                     # route files (absolute) replacing the config's; () none
    sumo_args: tuple = ()             # SUMO's own options (``roadload sweep SPEC -- ...``)

    @property
    def values(self) -> dict:
        return dict(self.axes)


@dataclass
class Sweep:
    """A checked spec: where it came from, its axes and the runs, in the product's order."""

    path: Path
    config: Path
    axes: dict                        # axis name -> list of values (spec order)
    zips: list                        # groups of axis names
    runs: list = field(default_factory=list)

    @property
    def numeric_axes(self) -> list[str]:
        return [a for a, vals in self.axes.items()
                if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in vals)]


# ------------------------------------------------------------------ reading
def load(path, sumo_args=()) -> Sweep:
    """Read and check a spec file and expand it into its runs; nothing is simulated.

    ``sumo_args``: SUMO's own options for every run (checked by SUMO here; part of each
    run's key, so a sweep with other SUMO options is another sweep)."""
    path = Path(path)
    if not path.is_file():
        raise UserError(f"sweep spec not found: {path}")
    try:
        doc = tomllib.loads(path.read_text(encoding="utf-8"))
    except tomllib.TOMLDecodeError as exc:
        raise UserError(f"not valid TOML: {exc}", where=str(path)) from None
    except (OSError, UnicodeDecodeError) as exc:
        raise UserError(f"cannot read the spec: {exc}", where=str(path)) from None
    return with_sumo_args(from_dict(doc, path), sumo_args)


def with_sumo_args(sweep: Sweep, sumo_args) -> Sweep:
    """The sweep with SUMO's own options in every run, checked by SUMO first: an option
    that the spec sets itself (``seeds``, ``end``, ``demand.routes``) is refused."""
    from dataclasses import replace

    from roadload.io.sumo_tools import check_sumo_options

    sumo_args = tuple(str(a) for a in sumo_args)
    if not sumo_args:
        return sweep
    own = {}
    if any(r.seed is not None for r in sweep.runs):
        own["seed"] = "the spec's seeds set it"
    if any(r.end_s is not None for r in sweep.runs):
        own["end"] = "the spec's end sets it"
    if any(r.routes for r in sweep.runs):
        own["route-files"] = "the spec's demand.routes set them"
    check_sumo_options(sumo_args, own=own)
    sweep.runs = [replace(r, sumo_args=sumo_args, key=_key(r.key, sumo_args)) for r in sweep.runs]
    return sweep


def _key(key: str, sumo_args: tuple) -> str:
    """A run's key with SUMO's options (a run without them keeps its key)."""
    from roadload.study.store import run_key

    return run_key([key, list(sumo_args)])


def _fail(path: Path, key: str, message: str):
    raise UserError(f"'{key}': {message}", where=str(path))


def _flat(table: dict, prefix: str = "") -> dict:
    """``{"device": {"battery": {"capacity": 1}}}`` -> ``{"device.battery.capacity": 1}``
    (TOML reads an unquoted dotted key as nested tables)."""
    out = {}
    for k, v in table.items():
        if isinstance(v, dict):
            out.update(_flat(v, f"{prefix}{k}."))
        else:
            out[f"{prefix}{k}"] = v
    return out


def _values(path, key, raw, kind, allowed=None) -> list:
    """The values of one key as a list (one value: a list of one), each checked."""
    values = list(raw) if isinstance(raw, list) else [raw]
    if isinstance(raw, list) and not values:
        _fail(path, key, "an empty list (give at least one value)")
    out = []
    for v in values:
        if kind == "number":
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
                _fail(path, key, f"{v!r} is not a finite number")
        elif kind == "int":
            if isinstance(v, bool) or not isinstance(v, int):
                _fail(path, key, f"{v!r} is not an integer")
        elif kind == "bool":
            if not isinstance(v, bool):
                _fail(path, key, f"{v!r} is not true or false")
        elif kind == "text":
            if not isinstance(v, str) or not v.strip():
                _fail(path, key, f"{v!r} is not a name")
            if allowed and v not in allowed:
                _fail(path, key, f"'{v}' is not one of {', '.join(allowed)}")
        elif kind == "scalar":
            if not isinstance(v, (bool, int, float, str)) or (
                    isinstance(v, float) and not math.isfinite(v)):
                _fail(path, key, f"{v!r} is not a number, a boolean or a string")
        out.append(v)
    kinds = {"bool" if isinstance(v, bool) else "number" if isinstance(v, (int, float)) else "text"
             for v in out}
    if len(kinds) > 1:
        _fail(path, key, "mixes numbers, booleans and strings (one column of the tables)")
    return out


def from_dict(doc: dict, path) -> Sweep:
    """Check a parsed spec (``path`` names it in errors) and expand it into runs."""
    from roadload.io import vtypes as vt
    from roadload.sim.runner import VTypeCatalog, read_sumocfg, resolve_scenario

    path = Path(path)
    for key in doc:
        if key not in TOP_KEYS:
            _fail(path, key, f"unknown key (known: {', '.join(TOP_KEYS)})")
    for key in ("vtype", "settings", "demand"):
        if key in doc and not isinstance(doc[key], dict):
            _fail(path, key, "must be a table ([" + key + "])")

    # the scenario
    if "scenario" not in doc:
        _fail(path, "scenario", "missing: name a scenario or a .sumocfg")
    scen = doc["scenario"]
    if not isinstance(scen, str) or not scen.strip():
        _fail(path, "scenario", f"{scen!r} is not a scenario name or a file")
    local = path.parent / scen
    try:
        config = resolve_scenario(str(local) if local.is_file() else scen).resolve()
    except UserError as exc:
        _fail(path, "scenario", str(exc))
    try:
        files = read_sumocfg(config)
        catalog = VTypeCatalog(files.route_files + files.additional_files)
    except UserError as exc:
        _fail(path, "scenario", str(exc))
    end_s = None
    if "end" in doc:
        end_s = _values(path, "end", doc["end"], "number")
        if len(end_s) != 1 or isinstance(doc["end"], list) or not end_s[0] > 0:
            _fail(path, "end", f"must be one positive number of seconds, got {doc['end']!r}")
        end_s = float(end_s[0])

    axes: dict[str, list] = {}
    fixed: dict[str, object] = {}

    def put(name, raw, values):
        (axes if isinstance(raw, list) else fixed)[name] = values if isinstance(raw, list) else values[0]

    # [vtype]
    vtable = _flat(doc.get("vtype", {}))
    for key, raw in vtable.items():
        name = f"vtype.{key}"
        if key == PRESET:
            values = _values(path, name, raw, "text")
            values = [preset_spec(v, path) for v in values]
            for v in values:
                try:
                    vt.vtype_def(v)
                except UserError as exc:
                    _fail(path, name, str(exc))
        else:
            try:
                vt.vtype_key_kind(key)
            except UserError as exc:
                _fail(path, name, str(exc))
            if key in ("id", "vClass"):
                _fail(path, name, "the vType's id and vClass cannot be varied")
            values = _values(path, name, raw, "scalar")
        put(name, raw, values)
    electric = [i for i, d in catalog.defs.items() if d.electric]
    if "vtypes" in doc:
        targets = doc["vtypes"] if isinstance(doc["vtypes"], list) else [doc["vtypes"]]
        targets = _values(path, "vtypes", targets, "text")
        for t in targets:
            if t not in catalog.defs:
                _fail(path, "vtypes", f"no vType '{t}' in the scenario's files (they define: "
                                      f"{', '.join(catalog.defs) or 'none'})")
    else:
        targets = electric
    if vtable and not targets:
        _fail(path, "vtype", "the scenario's files define no electric vType to change; "
                             "name the vTypes with 'vtypes'")

    # [settings]
    for key, raw in doc.get("settings", {}).items():
        if key not in SETTINGS:
            _fail(path, f"settings.{key}", f"unknown setting (known: {', '.join(SETTINGS)})")
        kind, allowed = SETTINGS[key]
        put(key, raw, _values(path, f"settings.{key}", raw, kind, allowed))

    # [demand]
    for key, raw in doc.get("demand", {}).items():
        if key != "routes":
            _fail(path, f"demand.{key}", "unknown key (known: routes)")
        entries = raw if isinstance(raw, list) else [raw]
        if not entries:
            _fail(path, "demand.routes", "an empty list (give at least one route file)")
        values = []
        for entry in entries:
            names = entry if isinstance(entry, list) else [entry]
            if not names or not all(isinstance(n, str) and n.strip() for n in names):
                _fail(path, "demand.routes", f"{entry!r} is not a route file or a list of them")
            for n in names:
                if not _route_path(n, path, config).is_file():
                    _fail(path, "demand.routes", f"route file not found: {n} (looked next to "
                                                 f"the spec and next to {config.name})")
            values.append(",".join(names))
        put("routes", raw, values)

    # seeds
    if "seeds" in doc:
        put("seed", doc["seeds"], _values(path, "seeds", doc["seeds"], "int"))

    # zip groups
    zips = []
    if "zip" in doc:
        groups = doc["zip"]
        if not isinstance(groups, list) or not all(isinstance(g, list) for g in groups):
            _fail(path, "zip", "must be a list of lists of axis names, e.g. "
                               "[[\"vtype.mass\", \"vtype.device.battery.capacity\"]]")
        used = set()
        for g in groups:
            if len(g) < 2:
                _fail(path, "zip", f"{g!r}: a group zips at least two axes")
            for a in g:
                if a not in axes:
                    _fail(path, "zip", f"'{a}' is not an axis (the axes: {', '.join(axes) or 'none'})")
                if a in used:
                    _fail(path, "zip", f"'{a}' is in two groups")
                used.add(a)
            lengths = {a: len(axes[a]) for a in g}
            if len(set(lengths.values())) != 1:
                _fail(path, "zip", "the axes of a group need as many values each: "
                                   + ", ".join(f"{a} has {n}" for a, n in lengths.items()))
            zips.append(list(g))

    # a value twice on an axis (a combination twice in a zip group) would run twice
    spec_key = {"routes": "demand.routes", "seed": "seeds",
                **{k: f"settings.{k}" for k in SETTINGS}}
    for a, vals in axes.items():
        group = next((g for g in zips if a in g), None)
        if group is not None and a != group[0]:
            continue
        rows = list(zip(*(axes[n] for n in group))) if group else vals
        if len({json.dumps(v) for v in rows}) != len(rows):
            _fail(path, "zip" if group else spec_key.get(a, a),
                  f"a combination of {', '.join(group)} is listed twice" if group
                  else "a value is listed twice")

    sweep = Sweep(path, config, axes, zips)
    sweep.runs = _expand(sweep, fixed, end_s, targets, path)
    return sweep


def _route_path(name: str, spec: Path, config: Path) -> Path:
    p = Path(name)
    if p.is_absolute():
        return p
    here = spec.parent / p
    return here if here.is_file() else config.parent / p


def run_settings(settings: dict):
    """The :class:`roadload.physics.constants.ModelSettings` of a run's [settings], with
    the checks of ``roadload run`` (pressure without temperature, wind with sumo_compat)."""
    from types import SimpleNamespace

    from roadload.settings import settings_from_options

    s = settings
    return settings_from_options(SimpleNamespace(
        sumo_compat=s.get("sumo_compat", False), rule=s.get("rule"),
        pressure_pa=s.get("pressure_pa"), temperature_c=s.get("temperature_c"),
        air_density_kgpm3=s.get("air_density_kgpm3"), altitude_m=s.get("altitude_m"),
        wind_speed_mps=float(s.get("wind_speed_mps", 0.0)),
        wind_from_deg=float(s.get("wind_from_deg", 0.0))))


def _expand(sweep: Sweep, fixed: dict, end_s, targets, path: Path) -> list[Run]:
    # the dimensions: a zip group is one, at the place of its first axis
    dims, seen = [], set()
    for a in sweep.axes:
        if a in seen:
            continue
        group = next((g for g in sweep.zips if a in g), [a])
        seen.update(group)
        dims.append([tuple((n, sweep.axes[n][i]) for n in group) for i in range(len(sweep.axes[group[0]]))])
    order = list(sweep.axes)
    runs, checked = [], set()
    for index, combo in enumerate(itertools.product(*dims) if dims else [()]):
        values = dict(pair for part in combo for pair in part)
        axes = tuple((a, values[a]) for a in order)
        every = {**fixed, **values}
        settings = tuple(sorted((k, every[k]) for k in SETTINGS if k in every))
        s = dict(settings)
        # the same checks as `roadload run` (pressure without temperature, wind with
        # --sumo-compat, ...), once for each combination of the settings
        if settings not in checked:
            checked.add(settings)
            given = [k for k in ("air_density_kgpm3", "temperature_c", "altitude_m") if k in s]
            if len(given) > 1:
                _fail(path, "settings", f"give one of {', '.join(given)} (they all set the air density)")
            try:
                run_settings(s)
            except UserError as exc:
                # name the spec's keys, not the command's options
                _fail(path, "settings", re.sub(r"--([a-z0-9-]+)",
                                               lambda m: m.group(1).replace("-", "_"), str(exc)))
        changes = tuple((k[len("vtype."):], v) for k, v in every.items()
                        if k.startswith("vtype.") and k != f"vtype.{PRESET}")
        preset = every.get(f"vtype.{PRESET}")
        routes = tuple(str(_route_path(n, path, sweep.config).resolve())
                       for n in every["routes"].split(",")) if "routes" in every else ()
        seed = every.get("seed")
        canonical = {"v": KEY_VERSION, "config": str(sweep.config), "end_s": end_s, "seed": seed,
                     "vtypes": sorted(targets) if changes or preset else [],
                     "preset": preset, "vtype": sorted(changes), "settings": list(settings),
                     "routes": list(routes)}
        key = hashlib.sha256(json.dumps(canonical, sort_keys=True).encode()).hexdigest()[:20]
        runs.append(Run(index, key, axes, str(sweep.config), end_s, seed, tuple(targets),
                        preset, changes, settings, routes))
    return runs


def preset_spec(value: str, spec: Path) -> str:
    """A preset name as it is; ``FILE.xml[:VTYPE]`` with the file relative to the spec."""
    from roadload.io.vtypes import split_spec

    if split_spec(value) is None or Path(value).is_absolute():
        return value
    return str(spec.parent / value)
