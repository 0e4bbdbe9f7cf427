"""Read vehicle definitions the SUMO way: ``<vType>`` elements in a SUMO XML file.

A vehicle is a SUMO vType. Where SUMO already has a name for a quantity, that name is
used with SUMO's meaning and SUMO's default, so that a user's existing SUMO EV type means
the same thing here as in SUMO's own ``Energy`` model. The quantities SUMO has no name for
are vType ``<param>`` s under the prefix ``roadload.``. :data:`PARAMETERS` is the table
(docs/vehicles.md prints it); all values are SI (kg, m, m², W, Wh).

SUMO facts this module relies on, checked against SUMO 1.28 (the sumo and
emissionsDrivingCycle binaries of the eclipse-sumo 1.28 wheel, and the SUMO
documentation pages ``Models/Electric`` and ``Models/MMPEVEM``):

* ``mass`` is a vType *attribute*. The older ``vehicleMass`` param is deprecated but still
  read when the attribute is absent; when both are given the attribute wins (sumo warns
  "The 'mass' attribute will take precedence"). With neither, the Energy model uses
  1830 kg (``Vehicle mass ... 1830 (kg)``; ``vehicletype.getMass`` returns 1830 for an
  ``emissionClass="Energy"`` vType without a mass).
* The param ``loading`` is added to the mass by the Energy model (checked: mass 1830 +
  loading 3170 consumes exactly what mass 5000 does). It is read here too.
* ``rotatingMass`` (called ``internalMomentOfInertia`` before SUMO 1.20; the old name is
  still read, the new one wins), default 40 kg.
* ``device.battery.capacity`` (old: ``maximumBatteryCapacity``), default 35000 Wh, and
  the charge at departure ``device.battery.chargeLevel`` (old: ``actualBatteryCapacity``),
  default half the capacity. Both may be vType params. SUMO 1.28 still reads the old
  names and, when a vType gives both, uses the *old* one (observed in battery-output);
  this reader does the same and logs a warning.
* ``wheelRadius`` is an MMPEVEM param, default 0.3588 m.
* SUMO itself accepts a zero mass or an efficiency above 1 and computes nonsense; this
  reader refuses them.
* A vType with ``emissionClass="MMPEVEM"`` also gets the drivetrain of SUMO's MMPEVEM
  model (:data:`MMPEVEM_PARAMETERS`, with the defaults of SUMO 1.28's code, which differ
  from its documentation's table), and its ``internalMomentOfInertia`` is a moment of
  inertia in kg·m², not the old name of ``rotatingMass``. ``mmpevem:<vType>`` names one of
  the MMPEVEM files SUMO ships (:func:`mmpevem_vtype`).
"""

from __future__ import annotations

import functools
import gzip
import logging
import math
import xml.parsers.expat
from dataclasses import dataclass, field
from pathlib import Path

from roadload.errors import UserError
from roadload.physics.drivetrain import DEFAULT_POWER_LOSS_MAP, MMPEVEMDrivetrain, PowerLossMapError
from roadload.physics.drivetrain import SUMO_NAMES as DRIVETRAIN_SUMO_NAMES
from roadload.physics.drivetrain import parse_power_loss_map
from roadload.physics.forces import DEFAULT_YAW_DRAG_K
from roadload.physics.vehicle import DRIVE_CODES, VehicleParams

logger = logging.getLogger(__name__)

#: Directory of the shipped presets (one SUMO additional file per preset).
PRESET_DIR = Path(__file__).resolve().parent.parent / "presets"

#: Prefix of the parameters that SUMO has no name for.
PREFIX = "roadload."

#: The default initial charge, as a share of the capacity (SUMO's battery device).
DEFAULT_CHARGE_SHARE = 0.5


@dataclass(frozen=True)
class ParamSpec:
    """One vehicle quantity: where it is read from, its unit, its default and why."""

    field: str            # VehicleParams field
    key: str              # SUMO attribute / param key
    unit: str
    default: object       # number, string, or a description for derived defaults
    source: str
    kind: str = "param"   # "attr" (vType attribute) or "param" (<param key=...>)
    old_keys: tuple = ()  # deprecated SUMO names that are still read
    old_wins: bool = False  # SUMO uses the old name when both are given


_KIA = "SUMO Energy-model default (Models/Electric, the Kia Soul EV values)"

#: The parameter table: SUMO names first, then the ``roadload.`` ones.
PARAMETERS: tuple[ParamSpec, ...] = (
    ParamSpec("mass_kg", "mass", "kg", 1830.0, _KIA,
              kind="attr", old_keys=("vehicleMass",)),
    ParamSpec("rotating_mass_kg", "rotatingMass", "kg", 40.0, _KIA,
              old_keys=("internalMomentOfInertia",)),
    ParamSpec("front_area_m2", "frontSurfaceArea", "m²", 2.6, _KIA),
    ParamSpec("drag_coefficient", "airDragCoefficient", "-", 0.35, _KIA),
    ParamSpec("roll_coefficient", "rollDragCoefficient", "-", 0.01, _KIA),
    ParamSpec("propulsion_efficiency", "propulsionEfficiency", "-", 0.98, _KIA),
    ParamSpec("recuperation_efficiency", "recuperationEfficiency", "-", 0.96, _KIA),
    ParamSpec("aux_power_w", "constantPowerIntake", "W", 100.0, _KIA),
    ParamSpec("wheel_radius_m", "wheelRadius", "m", 0.3588,
              "SUMO MMPEVEM default (Models/MMPEVEM)"),
    ParamSpec("battery_capacity_wh", "device.battery.capacity", "Wh", 35000.0,
              "SUMO battery-device default (Models/Electric)",
              old_keys=("maximumBatteryCapacity",), old_wins=True),
    ParamSpec("initial_charge_wh", "device.battery.chargeLevel", "Wh",
              "0.5 × capacity", "SUMO battery-device default (Models/Electric)",
              old_keys=("actualBatteryCapacity",), old_wins=True),
    ParamSpec("wheelbase_m", PREFIX + "wheelbase", "m", 2.6,
              "Kia Soul EV 2020 wheelbase 2.6 m (Kia via dpa, carsifu.my 2019-04-02); "
              "a1 + a2 if both are given"),
    ParamSpec("cg_to_front_m", PREFIX + "cgToFrontAxle", "m", "wheelbase / 2",
              "assumption: CG at mid-wheelbase (MODEL-NOTES); or wheelbase − "
              "roadload.cgToRearAxle"),
    ParamSpec("cg_height_m", PREFIX + "cgHeight", "m", 0.55,
              "assumption: passenger-car CG heights measured by NHTSA lie at about "
              "0.5–0.6 m (Heydinger et al. 1999, SAE 1999-01-1336)"),
    ParamSpec("track_m", PREFIX + "track", "m", 1.55,
              "assumption: track of a compact car (1.5–1.6 m); not from a Kia data sheet"),
    ParamSpec("cg_to_left_m", PREFIX + "cgToLeftWheels", "m", "track / 2",
              "assumption: CG on the centre line; or track − roadload.cgToRightWheels"),
    ParamSpec("drive_axle", PREFIX + "driveAxle", "rear|front|all", "front",
              "Kia Soul EV: motor on the front axle (Kia via dpa, carsifu.my 2019-04-02)"),
    ParamSpec("mu_peak", PREFIX + "muPeak", "-", 0.9,
              "dry asphalt/concrete peak adhesion 0.8–0.9 (Wong, Theory of Ground "
              "Vehicles, table 1.3); upper end for a passenger-car tyre"),
    ParamSpec("max_regen_power_w", PREFIX + "maxRegenPower", "W", math.inf,
              "no cap, as SUMO's Energy model (it has no regeneration limit)"),
    ParamSpec("yaw_drag_k", PREFIX + "yawDragCoefficient", "1/rad²", DEFAULT_YAW_DRAG_K,
              "roadload.physics.forces.DEFAULT_YAW_DRAG_K (C_d(ψ) = C_d0·(1 + k·ψ²), see there)"),
)

_BY_FIELD = {p.field: p for p in PARAMETERS}

#: Optional keys that complete a pair (a2, b2); not fields of their own.
_CG_TO_REAR = PREFIX + "cgToRearAxle"
_CG_TO_RIGHT = PREFIX + "cgToRightWheels"
_LOADING = "loading"

#: Every ``roadload.`` key this reader knows (a misspelt one is an error).
KNOWN_ROADLOAD_KEYS = frozenset(
    [p.key for p in PARAMETERS if p.key.startswith(PREFIX)] + [_CG_TO_REAR, _CG_TO_RIGHT])

_GEOMETRY_TOL_M = 1e-6

# --------------------------------------------------------------------------------------
# MMPEVEM

#: The emission class of SUMO's MMPEVEM model (compared case-insensitively, as
#: :func:`is_electric` does).
MMPEVEM_CLASS = "MMPEVEM"

_MMP = ("SUMO 1.28 MMPEVEM default: HelpersMMPEVEM::compute() getDoubleOptional(), "
        "'default values taken from the VW_ID3'")

#: The MMPEVEM drivetrain parameters (``<param>`` s), field of
#: :class:`~roadload.physics.drivetrain.MMPEVEMDrivetrain`, unit, SUMO 1.28's default
#: (the dataclass's defaults, which are SUMO's; tests/test_mmpevem.py states them).
#: The defaults are those of SUMO's code; the table on SUMO's documentation page
#: (Models/MMPEVEM) differs for internalMomentOfInertia (0.01) and constantPowerIntake
#: (100), old Energy-model values that the code no longer uses.
MMPEVEM_PARAMETERS: tuple[ParamSpec, ...] = tuple(
    ParamSpec(f, key, unit, getattr(MMPEVEMDrivetrain, f), _MMP)
    for f, key, unit, _ in DRIVETRAIN_SUMO_NAMES) + (
    ParamSpec("power_loss_map", "powerLossMap", "rpm;N·m|W", "no loss",
              "SUMO 1.28 default (EnergyParams.cpp): '" + DEFAULT_POWER_LOSS_MAP + "', 0 W everywhere"),
)

#: Road-load defaults that differ for an MMPEVEM vType (SUMO's code, not its docs table).
_MMPEVEM_ROAD_DEFAULTS = {
    "mass_kg": (1794.0, "SUMO 1.28 MMPEVEM default: HelpersMMPEVEM::getWeight() = 1794 kg "
                        "(the docs table says vehicleMass 1000)"),
    "roll_coefficient": (0.007, _MMP + " (docs table: 0.01)"),
    "drag_coefficient": (0.26, _MMP + " (docs table: 0.6)"),
    "front_area_m2": (2.36, _MMP + " (docs table: 5)"),
    "aux_power_w": (360.0, _MMP + " (docs table: 100)"),
}


def is_mmpevem(attrs: dict) -> bool:
    """Whether a vType uses SUMO's MMPEVEM model (``emissionClass="MMPEVEM"``)."""
    return (attrs.get("emissionClass") or "").strip().lower() == MMPEVEM_CLASS.lower()


def _drivetrain_from_sumo(params: dict, where: str, defaults: list) -> MMPEVEMDrivetrain:
    """The MMPEVEM drivetrain of a vType's params; defaulted specs are appended to
    ``defaults``. A malformed ``powerLossMap`` is a UserError naming the position."""
    values = {}
    for spec in MMPEVEM_PARAMETERS:
        raw = params.get(spec.key)
        if raw is None:
            defaults.append((spec, spec.default))
            continue
        if spec.field == "power_loss_map":
            try:
                values[spec.field] = parse_power_loss_map(str(raw))
            except PowerLossMapError as exc:
                raise UserError(f"parameter 'powerLossMap': {exc}", where=where) from None
        else:
            values[spec.field] = _number(raw, spec.key, where)
    return MMPEVEMDrivetrain(**values)


# (vType id, defaulted keys) already reported in this process (log each once)
_defaults_logged: set[tuple[str, frozenset[str]]] = set()


def reset_default_log() -> None:
    """Forget which defaults have been reported, so that each is logged once again."""
    _defaults_logged.clear()


def _describe_default(spec: ParamSpec, value) -> str:
    unit = f" {spec.unit}" if spec.unit not in ("-", "rear|front|all") else ""
    if isinstance(value, float):
        value = f"{value:g}"
    return f"'{spec.key}' = {value}{unit} [{spec.source}]"


def _log_defaults(vtype_id: str, defaults: list[tuple[ParamSpec, object]]) -> None:
    """One INFO line per vType naming the parameters that took defaults; each value and
    its source at DEBUG. Once per process for a vType and the same set of parameters."""
    if not defaults:
        return
    seen = (vtype_id, frozenset(spec.key for spec, _ in defaults))
    if seen in _defaults_logged:
        return
    _defaults_logged.add(seen)
    logger.info("vType '%s': %d parameter%s not given, using the defaults for %s "
                "(values and sources with -v/--verbose)", vtype_id, len(defaults),
                "" if len(defaults) == 1 else "s", ", ".join(spec.key for spec, _ in defaults))
    for spec, value in defaults:
        logger.debug("vType '%s': default %s", vtype_id, _describe_default(spec, value))


# --------------------------------------------------------------------------------------
# is it an EV?

_TRUE = {"true", "1", "yes", "on", "x"}  # SUMO's StringUtils::toBool


def is_electric(attrs: dict, params: dict) -> bool:
    """Whether SUMO treats a vType as an electric vehicle.

    SUMO computes electric energy with the ``Energy`` model (emission classes
    ``Energy``, ``Energy/unknown``, ``Energy/default``) or with ``MMPEVEM``. A vType
    without an ``emissionClass`` that has a battery device (param
    ``has.battery.device`` true, or ``device.battery.probability`` > 0) gets
    ``Energy/default`` (checked with SUMO 1.28: ``vehicletype.getEmissionClass``). Any
    other emission class (HBEFA, PHEMlight, ``Zero``, which is also what
    ``vClass="evehicle"`` alone gives) is not an EV here, battery device or not.

    Parameters
    ----------
    attrs : dict[str, str]
        vType attributes (``emissionClass`` is the one used).
    params : dict[str, str]
        vType ``<param>`` s.
    """
    emission_class = (attrs.get("emissionClass") or "").strip()
    if emission_class:
        ec = emission_class.lower()
        return ec == "energy" or ec.startswith("energy/") or ec == "mmpevem"
    if str(params.get("has.battery.device", "")).strip().lower() in _TRUE:
        return True
    try:
        return float(params.get("device.battery.probability", "0")) > 0
    except ValueError:
        return False


# --------------------------------------------------------------------------------------
# the mapping

def _number(raw, key: str, where: str, allow_inf: bool = False) -> float:
    try:
        val = float(str(raw).strip())
    except ValueError:
        raise UserError(f"parameter '{key}': '{raw}' is not a number", where=where) from None
    if math.isnan(val) or (math.isinf(val) and not allow_inf):
        raise UserError(f"parameter '{key}': '{raw}' is not a finite number", where=where)
    return val


def _lookup(spec: ParamSpec, attrs: dict, params: dict, where: str):
    """The raw value of one quantity and the key it came from (None if absent)."""
    source = attrs if spec.kind == "attr" else params
    new = source.get(spec.key)
    old = next(((k, params[k]) for k in spec.old_keys if k in params), None)
    if new is not None and old is not None:
        differ = str(new).strip() != str(old[1]).strip()
        if spec.old_wins:
            if differ:
                logger.warning("%s: both '%s' and the deprecated '%s' are given; using "
                               "'%s' as SUMO 1.28 does", where, spec.key, old[0], old[0])
            return old[1], old[0]
        if differ:
            logger.warning("%s: both '%s' and the deprecated '%s' are given; '%s' takes "
                           "precedence, as in SUMO", where, spec.key, old[0], spec.key)
        return new, spec.key
    if new is not None:
        return new, spec.key
    if old is not None:
        logger.debug("%s: deprecated SUMO name '%s' read as '%s'", where, old[0], spec.key)
        return old[1], old[0]
    return None, spec.key


def params_from_sumo(vtype_id: str, attrs: dict, params: dict,
                     where: str | None = None) -> VehicleParams:
    """Map a SUMO vType's attributes and params onto :class:`VehicleParams`.

    Parameters
    ----------
    vtype_id : str
        The vType id (becomes ``VehicleParams.name``).
    attrs : dict[str, str]
        vType attributes, e.g. ``{"mass": "1830", "emissionClass": "Energy/unknown"}``.
    params : dict[str, str]
        vType ``<param key=... value=...>`` pairs. Values may also be numbers; an empty
        string counts as absent (libsumo returns "" for a parameter that is not set).
    where : str, optional
        Where the definition comes from, for error messages (file and line, or
        "simulation"); ``vType '<id>'`` when not given.

    Returns
    -------
    VehicleParams
        SI units. Missing quantities take the defaults of :data:`PARAMETERS`, named in
        one INFO line per vType (values and sources at DEBUG), once per process for a
        vType and the same set of missing parameters.

    Raises
    ------
    UserError
        Naming ``where``, the vType and the parameter, for a non-numeric value, a zero
        or negative mass, an efficiency outside (0, 1], a CG outside the wheelbase or
        the track, a1 + a2 ≠ wheelbase, an unknown drive axle or an unknown
        ``roadload.`` key.
    """
    # an empty value counts as absent: libsumo's getParameter returns "" for unset keys
    attrs = {k: v for k, v in (attrs or {}).items() if v is not None and str(v).strip() != ""}
    params = {k: v for k, v in (params or {}).items() if v is not None and str(v).strip() != ""}
    where = where or f"vType '{vtype_id}'"
    if f"'{vtype_id}'" not in where:
        where = f"{where}: vType '{vtype_id}'"

    for k in sorted(params):
        try:
            check_param_key(k)
        except UserError as exc:
            raise UserError(f"parameter {exc}", where=where) from None
    for k in sorted(attrs):
        try:
            check_attribute_key(k)
        except UserError as exc:
            raise UserError(f"attribute {exc}", where=where) from None

    values: dict[str, object] = {}
    given: dict[str, str] = {}  # field -> key it was read from
    mmpevem = is_mmpevem(attrs)
    for spec in PARAMETERS:
        if mmpevem and spec.field == "rotating_mass_kg":
            # MMPEVEM reads internalMomentOfInertia as a moment of inertia [kg·m²], not as
            # the old name of rotatingMass, and ignores rotatingMass (HelpersMMPEVEM.cpp)
            if spec.key in params:
                logger.warning("%s: '%s' is not used by MMPEVEM (its rotating parts are "
                               "internalMomentOfInertia); ignored", where, spec.key)
            continue
        raw, key = _lookup(spec, attrs, params, where)
        if raw is None:
            continue
        given[spec.field] = key
        if spec.field == "drive_axle":
            axle = str(raw).strip().lower()
            if axle not in DRIVE_CODES:
                raise UserError(f"parameter '{key}': unknown drive axle '{raw}' (expected "
                                f"one of {', '.join(DRIVE_CODES)})", where=where)
            values[spec.field] = axle
        else:
            values[spec.field] = _number(raw, key, where,
                                         allow_inf=spec.field == "max_regen_power_w")

    # mass: SUMO adds the param 'loading'
    if "mass_kg" in values and not values["mass_kg"] > 0:
        raise UserError(f"parameter '{given['mass_kg']}': the mass must be positive, got "
                        f"{values['mass_kg']:g} kg", where=where)
    loading = _number(params[_LOADING], _LOADING, where) if _LOADING in params else 0.0
    if loading < 0:
        raise UserError(f"parameter '{_LOADING}': must be >= 0, got {loading:g} kg",
                        where=where)

    # geometry: a1 + a2 = l and b1 + b2 = b
    a2 = _number(params[_CG_TO_REAR], _CG_TO_REAR, where) if _CG_TO_REAR in params else None
    b2 = _number(params[_CG_TO_RIGHT], _CG_TO_RIGHT, where) if _CG_TO_RIGHT in params else None
    _complete_pair(values, given, "wheelbase_m", "cg_to_front_m", a2, _CG_TO_REAR,
                   "a1 + a2 = wheelbase", where)
    _complete_pair(values, given, "track_m", "cg_to_left_m", b2, _CG_TO_RIGHT,
                   "b1 + b2 = track", where)

    # defaults, logged in one line per vType
    defaults = []
    drivetrain = _drivetrain_from_sumo(params, where, defaults) if mmpevem else None
    if drivetrain is not None:
        # the rotating parts as an equivalent mass at the wheels: Θ/r² (SUMO's mass
        # factor e_i = 1 + Θ/(m r²) in HelpersMMPEVEM.cpp)
        radius = values.get("wheel_radius_m", _BY_FIELD["wheel_radius_m"].default)
        values["rotating_mass_kg"] = drivetrain.moment_of_inertia_kgm2 / radius ** 2
    for spec in PARAMETERS:
        if spec.field in values:
            continue
        if mmpevem and spec.field in _MMPEVEM_ROAD_DEFAULTS:
            default, source = _MMPEVEM_ROAD_DEFAULTS[spec.field]
            values[spec.field] = default
            defaults.append((ParamSpec(spec.field, spec.key, spec.unit, default, source), default))
            continue
        if spec.field == "cg_to_front_m":
            default = values.get("wheelbase_m", _BY_FIELD["wheelbase_m"].default) / 2
        elif spec.field == "cg_to_left_m":
            default = values.get("track_m", _BY_FIELD["track_m"].default) / 2
        elif spec.field == "initial_charge_wh":
            default = DEFAULT_CHARGE_SHARE * values.get(
                "battery_capacity_wh", _BY_FIELD["battery_capacity_wh"].default)
        else:
            default = spec.default
        values[spec.field] = default
        defaults.append((spec, spec.default if isinstance(spec.default, str) else default))
    _log_defaults(vtype_id, defaults)
    values["mass_kg"] = float(values["mass_kg"]) + loading

    try:
        return VehicleParams(name=vtype_id, drivetrain=drivetrain, **values)
    except UserError as exc:
        message = str(exc)
        prefix = f"{exc.where}: " if exc.where else ""
        if prefix and message.startswith(prefix):
            message = message[len(prefix):]
        for spec in PARAMETERS:  # name the key the user wrote (an old SUMO name)
            used = given.get(spec.field)
            if used and used != spec.key and message.startswith(f"parameter '{spec.key}'"):
                message = message.replace(f"parameter '{spec.key}'", f"parameter '{used}'", 1)
        raise UserError(message, where=where) from None


def _complete_pair(values, given, total_f, part_f, other, other_key, rule, where):
    """Fill/check (l, a1) from a2, or (b, b1) from b2: part + other = total."""
    total_key = _BY_FIELD[total_f].key
    part_key = _BY_FIELD[part_f].key
    if other is None:
        if part_f in values:
            total = values.get(total_f, _BY_FIELD[total_f].default)
            if not 0 <= values[part_f] <= total:
                raise UserError(f"parameter '{part_key}': {values[part_f]:g} m must lie "
                                f"within [0, {total:g} m] ({rule}; {total_key} = "
                                f"{total:g} m)", where=where)
        return
    if other < 0:
        raise UserError(f"parameter '{other_key}': must be >= 0, got {other:g} m", where=where)
    if part_f in values:
        if total_f not in values:
            values[total_f] = values[part_f] + other
            given[total_f] = f"{part_key} + {other_key}"
        elif abs(values[part_f] + other - values[total_f]) > _GEOMETRY_TOL_M:
            raise UserError(f"parameter '{part_key}': {values[part_f]:g} m + {other_key} "
                            f"{other:g} m = {values[part_f] + other:g} m, but {total_key} "
                            f"is {values[total_f]:g} m ({rule})", where=where)
    else:
        total = values.get(total_f, _BY_FIELD[total_f].default)
        if other > total:
            raise UserError(f"parameter '{other_key}': {other:g} m exceeds {total_key} "
                            f"{total:g} m ({rule})", where=where)
        values[part_f] = total - other
        given[part_f] = f"{total_key} − {other_key}"


def given_fields(attrs: dict, params: dict) -> set[str]:
    """The :class:`VehicleParams` fields a vType sets itself (the rest are defaults)."""
    attrs, params = attrs or {}, params or {}
    out = set()
    for spec in PARAMETERS:
        source = attrs if spec.kind == "attr" else params
        if spec.key in source or any(k in params for k in spec.old_keys):
            out.add(spec.field)
    if _CG_TO_REAR in params:
        out.add("cg_to_front_m")
        if "cg_to_front_m" in out and _BY_FIELD["cg_to_front_m"].key in params:
            out.add("wheelbase_m")
    if _CG_TO_RIGHT in params:
        out.add("cg_to_left_m")
        if _BY_FIELD["cg_to_left_m"].key in params:
            out.add("track_m")
    return out


# --------------------------------------------------------------------------------------
# reading files

@dataclass(frozen=True)
class VTypeDef:
    """One ``<vType>`` as written in a file: raw attributes and params, and where."""

    id: str
    path: str
    line: int
    attrs: dict = field(default_factory=dict)
    params: dict = field(default_factory=dict)

    @property
    def where(self) -> str:
        return f"{self.path}:{self.line}: vType '{self.id}'"

    @property
    def electric(self) -> bool:
        """Whether SUMO treats this vType as an EV (:func:`is_electric`)."""
        return is_electric(self.attrs, self.params)

    def to_params(self) -> VehicleParams:
        return params_from_sumo(self.id, self.attrs, self.params, self.where)


def _open(path: Path):
    if path.suffix == ".gz":
        return gzip.open(path, "rb")
    return open(path, "rb")


def parse_xml_file(path, parser, what: str = "file") -> None:
    """Stream a SUMO XML file (``.xml`` or ``.xml.gz``) through an expat ``parser``;
    a malformed file or one that cannot be read is a :class:`UserError` with the place
    (line and column). ``what`` names the file in the message ("vehicle file", ...)."""
    path = Path(path)
    try:
        with _open(path) as fh:
            parser.ParseFile(fh)
    except xml.parsers.expat.ExpatError as exc:
        raise UserError(f"malformed XML: {xml.parsers.expat.ErrorString(exc.code)} "
                        f"(column {exc.offset + 1})", where=f"{path}:{exc.lineno}") from None
    except (OSError, EOFError) as exc:
        raise UserError(f"cannot read {what}: {exc}", where=str(path)) from None


def read_vtypes(path, *, require: bool = True) -> dict[str, VTypeDef]:
    """All ``<vType>`` elements of a SUMO XML file (routes or additional), in order.

    vTypes inside ``<vTypeDistribution>`` count. ``<param>`` children are collected;
    other children (e.g. car-following models) are ignored. The file is streamed
    (expat), so large route files are fine.

    Parameters
    ----------
    path : path-like
        ``.xml`` or ``.xml.gz``.
    require : bool
        A file without any vType is an error (True, for a vehicle file) or gives an
        empty dict (False, e.g. for the route files of a scenario).

    Raises
    ------
    UserError
        For a missing or malformed file (with the line), a ``<vType>`` without an id,
        a duplicate id, a ``<param>`` without a key, or (``require``) a file without any
        vType.
    """
    path = Path(path)
    if not path.is_file():
        raise UserError(f"vehicle file not found: {path}")
    found: dict[str, VTypeDef] = {}
    stack: list[str] = []
    current: list = []  # [VTypeDef] while inside a vType
    parser = xml.parsers.expat.ParserCreate()

    def start(tag, attrs):
        line = parser.CurrentLineNumber
        if tag == "vType":
            vid = attrs.get("id")
            if not vid:
                raise UserError("<vType> without an 'id'", where=f"{path}:{line}")
            if vid in found:
                raise UserError(f"vType '{vid}' is defined twice (first on line "
                                f"{found[vid].line})", where=f"{path}:{line}")
            vt = VTypeDef(vid, str(path), line, dict(attrs), {})
            found[vid] = vt
            current.append(vt)
        elif tag == "param" and stack and stack[-1] == "vType" and current:
            key = attrs.get("key")
            if not key:
                raise UserError("<param> without a 'key'",
                                where=f"{path}:{line}: vType '{current[-1].id}'")
            current[-1].params[key] = attrs.get("value", "")
        stack.append(tag)

    def end(tag):
        stack.pop()
        if tag == "vType":
            current.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    parse_xml_file(path, parser, "vehicle file")
    if not found and require:
        raise UserError("no <vType> in this file", where=str(path))
    return found


def load_vtypes(path, *, electric_only: bool = False) -> dict[str, VehicleParams]:
    """The vTypes of a SUMO XML file as :class:`VehicleParams`, by id.

    Parameters
    ----------
    path : path-like
        A SUMO routes or additional file (``.xml`` or ``.xml.gz``).
    electric_only : bool
        Only the vTypes SUMO treats as electric (:func:`is_electric`); the others are
        skipped without being checked. Use :func:`read_vtypes` to see every vType with
        its ``electric`` flag.
    """
    return {vid: vt.to_params() for vid, vt in read_vtypes(path).items()
            if vt.electric or not electric_only}


# --------------------------------------------------------------------------------------
# presets and specs

def list_presets() -> list[str]:
    """Names of the shipped presets (``plugin/presets/<name>.xml``), sorted."""
    return sorted(p.name[:-len(".xml")] for p in PRESET_DIR.glob("*.xml"))


def preset_path(name: str) -> Path:
    """The file of a preset; :class:`UserError` for an unknown name."""
    path = PRESET_DIR / f"{name}.xml"
    if name not in list_presets():
        raise UserError(f"unknown vehicle preset '{name}' (presets: "
                        f"{', '.join(list_presets())}; or give FILE.xml[:VTYPE])")
    return path


#: Prefix of the presets read from the MMPEVEM files that SUMO ships (``mmpevem:VW_ID3``).
MMPEVEM_PREFIX = "mmpevem:"

#: Geometry that the MMPEVEM files do not give, per vType id: the ``roadload.`` params
#: added when the file is loaded as a preset, and where each figure comes from. A value
#: the file itself sets wins. docs/vehicles.md prints this table.
MMPEVEM_GEOMETRY: dict[str, tuple[dict, str]] = {
    "VW_ID3": ({"roadload.wheelbase": 2.770, "roadload.track": 1.54, "roadload.cgHeight": 0.55,
                "roadload.driveAxle": "rear"},
               "Volkswagen: wheelbase 2,770 mm (2,765 mm in the 2019 pre-series data), motor "
               "on the rear axle (MEB); track 1,536/1,548 mm front/rear as recalled from VW "
               "data, mean 1.54 m"),
    "VW_ID4": ({"roadload.wheelbase": 2.765, "roadload.track": 1.58, "roadload.cgHeight": 0.60,
                "roadload.driveAxle": "rear"},
               "Volkswagen: wheelbase 2,765 mm, rear-wheel drive (single motor, MEB); track "
               "about 1.58 m as recalled from VW data"),
    "VW_eUp": ({"roadload.wheelbase": 2.420, "roadload.track": 1.43, "roadload.cgHeight": 0.55,
                "roadload.driveAxle": "front"},
               "Volkswagen: wheelbase 2,420 mm, front-wheel drive; track about 1.43 m as "
               "recalled from VW data"),
    "BMW_i3": ({"roadload.wheelbase": 2.570, "roadload.track": 1.57, "roadload.cgHeight": 0.55,
                "roadload.driveAxle": "rear"},
               "BMW: wheelbase 2,570 mm, rear motor and rear-wheel drive; track 1,571/1,576 mm "
               "as recalled from BMW data, mean 1.57 m"),
    "Hyundai_Ioniq_5": ({"roadload.wheelbase": 3.000, "roadload.track": 1.64,
                         "roadload.cgHeight": 0.60, "roadload.driveAxle": "rear"},
                        "Hyundai: wheelbase 3,000 mm; rear-wheel drive (the file's source is "
                        "the 125 kW RWD variant); track about 1.64 m as recalled from Hyundai data"),
    "Citroen_e-C4": ({"roadload.wheelbase": 2.670, "roadload.track": 1.55,
                      "roadload.cgHeight": 0.55, "roadload.driveAxle": "front"},
                     "Citroën: wheelbase 2,670 mm, front-wheel drive (e-CMP); track about "
                     "1.55 m as recalled from Citroën data"),
    "Peugeot_e-208": ({"roadload.wheelbase": 2.540, "roadload.track": 1.52,
                       "roadload.cgHeight": 0.55, "roadload.driveAxle": "front"},
                      "Peugeot: wheelbase 2,540 mm, front motor (Autocar, e-208 design "
                      "review: 12 mm wider rear axle than the 208); track about 1.52 m as "
                      "recalled from Peugeot data"),
    "Peugeot_e-2008": ({"roadload.wheelbase": 2.605, "roadload.track": 1.55,
                        "roadload.cgHeight": 0.60, "roadload.driveAxle": "front"},
                       "Peugeot: wheelbase 2,605 mm, front-wheel drive (e-CMP); track about "
                       "1.55 m as recalled from Peugeot data"),
    "Opel_Corsa_Electric": ({"roadload.wheelbase": 2.538, "roadload.track": 1.50,
                             "roadload.cgHeight": 0.55, "roadload.driveAxle": "front"},
                            "Opel: wheelbase 2,538 mm, front-wheel drive (e-CMP); track about "
                            "1.50 m as recalled from Opel data"),
    "Opel_Mokka-e": ({"roadload.wheelbase": 2.557, "roadload.track": 1.54,
                      "roadload.cgHeight": 0.60, "roadload.driveAxle": "front"},
                     "Opel: wheelbase 2,557 mm, front-wheel drive (e-CMP); track about 1.54 m "
                     "as recalled from Opel data"),
    "SUV": ({"roadload.wheelbase": 2.900, "roadload.track": 1.65, "roadload.cgHeight": 0.65,
             "roadload.driveAxle": "rear"},
            "no vehicle is named in the file (Koch et al.'s generic SUV): assumed mid-size "
            "electric SUV, wheelbase 2.9 m, track 1.65 m, one motor on the rear axle"),
}

def mmpevem_dir() -> Path:
    """The folder of SUMO's MMPEVEM vehicle files in the installed SUMO.

    ``data/emissions/MMPEVEM`` of :func:`roadload.io.sumo_tools.sumo_home` (the
    eclipse-sumo wheel, or a user's ``SUMO_HOME``), else the sumo-data package's copy.

    Raises
    ------
    UserError
        When neither exists.
    """
    import importlib.util

    from roadload.io.sumo_tools import sumo_home

    tail = Path("data") / "emissions" / "MMPEVEM"
    candidates = []
    try:
        candidates.append(sumo_home() / tail)
    except UserError:
        pass
    spec = importlib.util.find_spec("sumo_data")
    if spec is not None and spec.submodule_search_locations:
        candidates += [Path(loc) / tail for loc in spec.submodule_search_locations]
    for c in candidates:
        if c.is_dir():
            return c
    raise UserError("SUMO's MMPEVEM vehicle files were not found (install the eclipse-sumo "
                    "wheel; looked in: " + (", ".join(map(str, candidates)) or
                                           "no SUMO installation") + ")")


_mmpevem_files: dict[str, Path] = {}


def mmpevem_files() -> dict[str, Path]:
    """vType id -> file of each MMPEVEM vehicle SUMO ships, sorted by id."""
    if not _mmpevem_files:
        found = {}
        for path in sorted(mmpevem_dir().glob("*.xml")):
            for vid in read_vtypes(path, require=False):
                found[vid] = path
        _mmpevem_files.update(dict(sorted(found.items())))
    return dict(_mmpevem_files)


def list_mmpevem_presets() -> list[str]:
    """``mmpevem:<vType id>`` for each MMPEVEM vehicle file SUMO ships, sorted."""
    return [MMPEVEM_PREFIX + vid for vid in mmpevem_files()]


def mmpevem_vtype(name: str) -> VTypeDef:
    """The vType of ``mmpevem:<NAME>`` as read from SUMO's file, with the geometry of
    :data:`MMPEVEM_GEOMETRY` added as ``roadload.`` params where the file has none."""
    vid = name[len(MMPEVEM_PREFIX):] if name.startswith(MMPEVEM_PREFIX) else name
    files = mmpevem_files()
    if vid not in files:
        raise UserError(f"unknown MMPEVEM vehicle '{vid}' (SUMO ships: "
                        f"{', '.join(MMPEVEM_PREFIX + k for k in files)})")
    vt = read_vtypes(files[vid])[vid]
    extra = {k: str(v) for k, v in MMPEVEM_GEOMETRY.get(vid, ({}, ""))[0].items()
             if k not in vt.params}
    return VTypeDef(vt.id, vt.path, vt.line, dict(vt.attrs), {**vt.params, **extra})


def split_spec(spec: str):
    """FILE.xml[:VTYPE] -> (file, vtype or None); None if spec is not a file spec."""
    lowered = spec.lower()
    if lowered.endswith((".xml", ".xml.gz")):
        return spec, None
    head, sep, tail = spec.rpartition(":")
    if sep and head.lower().endswith((".xml", ".xml.gz")) and tail:
        return head, tail
    return None


def vtype_def(spec: str) -> VTypeDef:
    """The raw definition of a preset name, ``FILE.xml`` or ``FILE.xml:VTYPE``
    (as :func:`resolve_vehicle`, without mapping it)."""
    spec = (spec or "").strip()
    split = split_spec(spec)
    if split is None:
        path, vtype_id = preset_path(spec), spec
    else:
        path, vtype_id = Path(split[0]), split[1]
    vtypes = read_vtypes(path)
    if vtype_id is None:
        if len(vtypes) > 1:
            raise UserError(f"{len(vtypes)} vTypes in this file; name one as "
                            f"{path}:VTYPE ({', '.join(vtypes)})", where=str(path))
        vtype_id = next(iter(vtypes))
    if vtype_id not in vtypes:
        raise UserError(f"no vType '{vtype_id}' in this file (it has: "
                        f"{', '.join(vtypes)})", where=str(path))
    return vtypes[vtype_id]


def resolve_vehicle(spec: str) -> VehicleParams:
    """A vehicle from a preset name, ``mmpevem:NAME``, ``FILE.xml`` or ``FILE.xml:VTYPE``.

    A preset is loaded from its file in ``plugin/presets`` by the same reader as users'
    files; ``mmpevem:NAME`` from SUMO's own MMPEVEM file of that vType
    (:func:`mmpevem_vtype`, read at run time from the installed SUMO, not copied). ``FILE.xml`` must then hold exactly one vType; otherwise name it. A vType
    that SUMO would not treat as electric is still loaded (with a warning): its
    road-load parameters are whatever it defines plus the defaults.

    Raises
    ------
    UserError
        Unknown preset, missing or bad file, unknown vType (listing those in the file),
        several vTypes and none named (listing them), or a bad definition.
    """
    spec = (spec or "").strip()
    if not spec:
        raise UserError(f"no vehicle given (presets: {', '.join(list_presets())}; "
                        f"mmpevem:NAME, see 'roadload vehicles'; or FILE.xml[:VTYPE])")
    if spec.lower().startswith(MMPEVEM_PREFIX):
        return mmpevem_vtype(spec[len(MMPEVEM_PREFIX):]).to_params()
    vt = vtype_def(spec)
    if not vt.electric:
        logger.warning("%s is not an electric vType in SUMO's sense (emissionClass "
                       "'%s'); using its road-load parameters anyway", vt.where,
                       vt.attrs.get("emissionClass", ""))
    return vt.to_params()


# --------------------------------------------------------------------------------------
# changed copies of vType files (parameter studies)

#: The attributes of a SUMO 1.28 ``<vType>`` (sumo.dlr.de/docs/Definition_of_Vehicles,_Vehicle_Types,_and_Routes.html,
#: and the junction and lane-change model pages). Any other key is a ``<param>``.
SUMO_VTYPE_ATTRIBUTES = frozenset("""
    accel decel apparentDecel emergencyDecel sigma tau length minGap maxSpeed desiredMaxSpeed
    speedFactor speedDev color vClass emissionClass guiShape width height collisionMinGapFactor
    imgFile osgFile laneChangeModel carFollowModel personCapacity containerCapacity
    boardingDuration loadingDuration latAlignment minGapLat maxSpeedLat actionStepLength
    probability mass scale parkingBadges startupDelay carriageLength locomotiveLength
    carriageGap frontSeatPos seatingWidth boardingFactor maxAccelProfile desiredAccelProfile
    manoeuverAngleTimes impatience jmCrossingGap jmIgnoreKeepClearTime jmDriveAfterYellowTime
    jmDriveAfterRedTime jmDriveRedSpeed jmIgnoreFoeProb jmIgnoreFoeSpeed jmIgnoreJunctionFoeProb
    jmSigmaMinor jmStoplineGap jmStoplineGapMinor jmTimegapMinor jmAdvance jmExtraGap
    jmStopSignWait jmAllwayStopWait lcStrategic lcCooperative lcSpeedGain lcKeepRight
    lcOvertakeRight lcOpposite lcLookaheadLeft lcSpeedGainRight lcSpeedGainLookahead
    lcCooperativeRoundabout lcCooperativeSpeed lcSublane lcPushy lcPushyGap lcAssertive
    lcImpatience lcTimeToImpatience lcAccelLat lcMaxSpeedLatStanding lcMaxSpeedLatFactor
    lcTurnAlignmentDistance lcLaneDiscipline lcSigma lcKeepRightAcceptanceTime
    lcOvertakeDeltaSpeedFactor
""".split())

#: The other attributes of ``<vType>`` in SUMO 1.28's schema (the eclipse-sumo wheel's
#: data/xsd/types/route.xsd, ``vTypeBaseType``, with every car-following model's;
#: tests/test_vtypes.py holds the two sets to the installed schema).
SUMO_SCHEMA_VTYPE_ATTRIBUTES = frozenset("""
    Mbegin Mflatness adaptFactor adaptTime apProb applyDriverState c1 cc1 cc2 cc3 cc4 cc5
    cc6 cc7 cc8 cc9 ccAccel ccDecel ccoolness collisionAvoidanceGainGap
    collisionAvoidanceGainGapDot collisionAvoidanceGainSpace collisionAvoidanceGainSpeed
    collisionAvoidanceOverride constSpacing curveIntegration curveResistance delta
    desAccelProfile epsilonacc estimation flatbedD flatbedH flatbedKa flatbedKp flatbedKv
    gapClosingControlGainGap gapClosingControlGainGapDot gapClosingControlGainSpace
    gapClosingControlGainSpeed gapControlGainGap gapControlGainGapDot gapControlGainSpace
    gapControlGainSpeed hasDriverState jerkmax k kp lambda lanesCount lcContRight
    lcCooperativeHelpThreshold lcCooperativeHelpTime lcCooperativeMinSpeed
    lcMaxDistLatStanding lcSpeedGainRemainTime lcSpeedGainUrgency lcStrategicLookahead
    maneuverAngleTimes massFactor maxPower maxTraction maxvehpreview omegaN phi ploegH
    ploegKd ploegKp refId resCoef_constant resCoef_linear resCoef_quadratic resistanceTable
    roeckl_numerator roeckl_numerator_sharp roeckl_offset roeckl_offset_sharp
    roeckl_sharp_radius security sigmaStep sigmaerror sigmagap sigmaleader speedControlGain
    speedControlGainCACC speedControlMinGap speedFactorPremature speedTable stepping
    tPersDrive tPersEstimate taccmax tauCACCToACC tauEngine tauLast timeToTeleport
    timeToTeleportBidi tmp1 tmp2 tmp3 tmp4 tmp5 tpreview tractionTable trainType treaction
    vehdynamics xi
""".split())

#: ``<param>`` keys of SUMO's Energy and MMPEVEM models and its battery device
#: (Models/Electric, Models/MMPEVEM, SUMO 1.28) besides those of :data:`PARAMETERS`.
SUMO_ENERGY_PARAMS = frozenset("""
    loading radialDragCoefficient stoppingThreshold maximumPower maximumTorque
    maximumRecuperationTorque maximumRecuperationPower internalBatteryResistance
    nominalBatteryVoltage gearRatio gearEfficiency powerLossMap
""".split())

#: Prefixes of SUMO's device parameters (``device.battery.capacity``, ``has.battery.device``).
SUMO_PARAM_PREFIXES = ("device.", "has.")

# --------------------------------------------------------------------------------------
# the names SUMO knows: a misspelt one is refused (docs/vehicles.md, "Unknown names")

#: SUMO 1.28's ``--device.*`` options, without the ``device.`` (``sumo --help``;
#: tests/test_vtypes.py holds the list equal to the installed sumo's). Each is also a
#: vehicle and vType parameter of the same name: SUMO's devices read the parameter
#: ``device.<option>`` of the vehicle, then of its vType, before the option
#: (MSDevice::getStringParam, getFloatParam, getBoolParam).
SUMO_DEVICE_OPTIONS = frozenset("""
    battery.deterministic battery.explicit battery.probability battery.track-fuel
    bluelight.deterministic bluelight.explicit bluelight.mingapfactor bluelight.probability
    bluelight.reactiondist
    btreceiver.all-recognitions btreceiver.deterministic btreceiver.explicit
    btreceiver.offtime btreceiver.probability btreceiver.range
    btsender.deterministic btsender.explicit btsender.probability
    driverstate.deterministic driverstate.errorNoiseIntensityCoefficient
    driverstate.errorTimeScaleCoefficient driverstate.explicit
    driverstate.freeSpeedErrorCoefficient driverstate.headwayChangePerceptionThreshold
    driverstate.headwayErrorCoefficient driverstate.initialAwareness
    driverstate.maximalReactionTime driverstate.minAwareness driverstate.probability
    driverstate.speedDifferenceChangePerceptionThreshold
    driverstate.speedDifferenceErrorCoefficient
    elechybrid.deterministic elechybrid.explicit elechybrid.probability
    emissions.begin emissions.deterministic emissions.explicit emissions.period
    emissions.probability
    example.deterministic example.explicit example.parameter example.probability
    fcd-replay.consistency fcd-replay.deterministic fcd-replay.explicit fcd-replay.files
    fcd-replay.probability
    fcd.begin fcd.deterministic fcd.explicit fcd.period fcd.probability fcd.radius
    friction.deterministic friction.explicit friction.offset friction.probability
    friction.stdDev
    glosa.add-switchtime glosa.deterministic glosa.explicit glosa.ignore-cfmodel
    glosa.max-speedfactor glosa.min-speed glosa.override-safety glosa.probability
    glosa.range glosa.use-queue
    rerouting.adaptation-interval rerouting.adaptation-steps rerouting.adaptation-weight
    rerouting.bike-speeds rerouting.cch-ensemble rerouting.cch-update-threshold.constant
    rerouting.cch-update-threshold.factor rerouting.deterministic rerouting.explicit
    rerouting.init-with-loaded-weights rerouting.invalidation rerouting.mode
    rerouting.output rerouting.period rerouting.pre-period rerouting.probability
    rerouting.railsignal rerouting.synchronize rerouting.threads
    rerouting.threshold.constant rerouting.threshold.factor rerouting.with-taz
    ssm.deterministic ssm.exclude-conflict-types ssm.explicit ssm.extratime ssm.file
    ssm.filter-edges.input-file ssm.geo ssm.mdrac.prt ssm.measures ssm.probability
    ssm.range ssm.thresholds ssm.trajectories ssm.write-lane-positions ssm.write-na
    ssm.write-positions
    stationfinder.chargeType stationfinder.chargingStrategy
    stationfinder.checkEnergyForRoute stationfinder.deterministic
    stationfinder.emptyThreshold stationfinder.explicit
    stationfinder.maxDistanceToReplacedStop stationfinder.maxEuclideanDistance
    stationfinder.minOpportunityDuration stationfinder.needToChargeLevel
    stationfinder.opportunisticChargeLevel stationfinder.probability stationfinder.radius
    stationfinder.repeat stationfinder.replacePlannedStop stationfinder.rescueAction
    stationfinder.rescueTime stationfinder.reserveFactor stationfinder.saturatedChargeLevel
    stationfinder.waitForCharge
    taxi.deterministic taxi.dispatch-algorithm taxi.dispatch-algorithm.output
    taxi.dispatch-algorithm.params taxi.dispatch-keep-unreachable taxi.dispatch-period
    taxi.explicit taxi.idle-algorithm taxi.idle-algorithm.output taxi.probability
    taxi.vclasses
    toc.automatedType toc.deterministic toc.dynamicMRMProbability toc.dynamicToCThreshold
    toc.explicit toc.file toc.initialAwareness toc.lcAbstinence toc.manualType
    toc.maxPreparationAccel toc.mrmDecel toc.mrmKeepRight toc.mrmSafeSpot
    toc.mrmSafeSpotDuration toc.ogChangeRate toc.ogMaxDecel toc.ogNewSpaceHeadway
    toc.ogNewTimeHeadway toc.probability toc.recoveryRate toc.responseTime
    toc.useColorScheme
    tripinfo.deterministic tripinfo.explicit tripinfo.probability
    vehroute.deterministic vehroute.explicit vehroute.probability
""".split())

#: Device parameters of SUMO 1.28 that are not options, without the ``device.``: the
#: battery device's (MSDevice_Battery::buildVehicleDevices reads capacity, chargeLevel,
#: stoppingThreshold, maximumChargeRate, chargeLevelTable, chargeCurveTable,
#: maximumDischargeRate and minimumChargeLevel; SUMO's later stateOfHealth is not read
#: by 1.28: checked, a vType with 0.5 started with the full default charge), those that
#: the taxi, bluelight and station-finder devices read (the ``device.*`` strings of the
#: 1.28 sumo binary that are no options), and ``battery.maxPower``, which SUMO's own
#: MMPEVEM vType files (data/emissions/MMPEVEM) set.
SUMO_DEVICE_PARAMS = frozenset("""
    battery.capacity battery.chargeLevel battery.stoppingThreshold battery.maximumChargeRate
    battery.chargeLevelTable battery.chargeCurveTable battery.maximumDischargeRate
    battery.minimumChargeLevel battery.maxPower
    taxi.pickUpDuration taxi.dropOffDuration taxi.parking taxi.end taxi.stands-rerouter
    taxi.swapGroup
    bluelight.near-dist bluelight.reaction-prob-far bluelight.reaction-prob-near
    stationfinder.charging
""".split())

#: SUMO's devices (``has.<device>.device`` equips a vehicle with one).
SUMO_DEVICES = frozenset(k.split(".")[0] for k in SUMO_DEVICE_OPTIONS)

#: A key this close to a known one (difflib's ratio), or equal to it but for case, is a
#: typo of it (see :func:`check_param_key`).
TYPO_RATIO = 0.85


def _suggestion(key: str, known) -> str:
    import difflib

    close = difflib.get_close_matches(key, sorted(known), n=1, cutoff=0.6)
    return f" (did you mean '{close[0]}'?)" if close else ""


@functools.cache
def model_param_keys() -> frozenset:
    """The parameter keys SUMO's Energy and MMPEVEM models, its battery device (by their
    old names) and this package read (:data:`PARAMETERS`, :data:`SUMO_ENERGY_PARAMS`,
    :data:`MMPEVEM_PARAMETERS`): a key close to one of them is a typo."""
    return frozenset({p.key for p in PARAMETERS + MMPEVEM_PARAMETERS if p.kind == "param"}
                     | {k for p in PARAMETERS for k in p.old_keys}
                     | SUMO_ENERGY_PARAMS | {_LOADING})


def check_param_key(key: str) -> None:
    """Refuse a ``<param>`` key in a namespace that SUMO or this package interprets,
    unless it is known there; return quietly for any other key (SUMO lets a vType carry
    parameters of any name).

    * ``device.*``: a device parameter of SUMO 1.28 (:data:`SUMO_DEVICE_OPTIONS`,
      :data:`SUMO_DEVICE_PARAMS`); ``has.*``: ``has.<device>.device``;
    * ``roadload.*``: this package's (:data:`KNOWN_ROADLOAD_KEYS`);
    * any other key that equals a parameter of SUMO's Energy or MMPEVEM model but for
      case, or is as close to one as a typo (:data:`TYPO_RATIO`): ``airDragCoeficient``.

    Raises
    ------
    UserError
        One line naming the key, the namespace and the closest known key.
    """
    import difflib

    if key.startswith("device."):
        known = {f"device.{k}" for k in SUMO_DEVICE_OPTIONS | SUMO_DEVICE_PARAMS}
        if key not in known:
            raise UserError(f"'{key}' is not a parameter of SUMO 1.28's devices"
                            + _suggestion(key, known))
        return
    if key.startswith("has."):
        known = {f"has.{d}.device" for d in SUMO_DEVICES}
        if key not in known:
            raise UserError(f"'{key}' names no SUMO 1.28 device (has.<device>.device)"
                            + _suggestion(key, known))
        return
    if key.startswith(PREFIX):
        if key not in KNOWN_ROADLOAD_KEYS:
            raise UserError(f"'{key}' is not a roadload parameter"
                            + _suggestion(key, KNOWN_ROADLOAD_KEYS)
                            + f" (known: {', '.join(sorted(KNOWN_ROADLOAD_KEYS))})")
        return
    known = model_param_keys()
    if key in known:
        return
    ratio, best = max((1.0 if key.lower() == k.lower()
                       else difflib.SequenceMatcher(None, key, k).ratio(), k)
                      for k in sorted(known))
    if ratio >= TYPO_RATIO:
        raise UserError(f"'{key}' is not a parameter of SUMO's Energy or MMPEVEM model "
                        f"or of roadload (did you mean '{best}'?); SUMO would ignore it")


#: Every vType attribute of SUMO 1.28 (its own list and the schema's).
ALL_VTYPE_ATTRIBUTES = SUMO_VTYPE_ATTRIBUTES | SUMO_SCHEMA_VTYPE_ATTRIBUTES


def vtype_key_kind(key: str) -> str:
    """Where a vType key goes: ``"attr"``, ``"param"``; :class:`UserError` if unknown.

    Known are SUMO's vType attributes (:data:`SUMO_VTYPE_ATTRIBUTES`), the parameters of
    :data:`PARAMETERS` (and their old SUMO names), SUMO's Energy/MMPEVEM parameters
    (:data:`SUMO_ENERGY_PARAMS`), SUMO's device parameters (``device.*``, ``has.*``) and
    the ``roadload.`` keys.
    """
    if key in ALL_VTYPE_ATTRIBUTES:
        return "attr"
    if key.startswith((PREFIX, *SUMO_PARAM_PREFIXES)):
        check_param_key(key)
        return "param"
    if key in model_param_keys():
        return "param"
    raise UserError(f"'{key}' is not a SUMO vType attribute, a parameter of SUMO's Energy "
                    "or MMPEVEM model, a device.* parameter or a roadload. parameter"
                    + _suggestion(key, ALL_VTYPE_ATTRIBUTES | model_param_keys()))


def check_attribute_key(key: str) -> None:
    """Refuse a ``<vType>`` attribute that SUMO does not have (SUMO 1.28 ignores it
    without a word: checked with ``masss="1700"``); the known ones are
    :data:`SUMO_VTYPE_ATTRIBUTES` and :data:`SUMO_SCHEMA_VTYPE_ATTRIBUTES`."""
    if key != "id" and key not in ALL_VTYPE_ATTRIBUTES:
        raise UserError(f"'{key}' is not a vType attribute of SUMO 1.28"
                        + _suggestion(key, ALL_VTYPE_ATTRIBUTES))


def _energy_keys() -> frozenset:
    """The params that say what a vehicle is to the energy models (a preset replaces them)."""
    return frozenset({p.key for p in PARAMETERS if p.kind == "param"}
                     | {k for p in PARAMETERS for k in p.old_keys}
                     | SUMO_ENERGY_PARAMS | KNOWN_ROADLOAD_KEYS)


def xml_value(value) -> str:
    """A number, bool or string as SUMO reads it (``true``/``false``, ``repr`` of floats)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


def write_changed_vtypes(src, dst, ids, *, base: VTypeDef | None = None,
                         changes: dict | None = None) -> int:
    """Copy a SUMO XML file with the vTypes ``ids`` changed; return how many were changed.

    The changed copy is what SUMO loads *and* what the road-load model reads, so both
    see the same vehicle.

    Parameters
    ----------
    src, dst : path
        The file to copy (``.xml`` or ``.xml.gz``) and the copy (plain XML).
    ids : iterable of str
        vTypes to change; the others are copied as they are.
    base : VTypeDef, optional
        A vehicle (e.g. a preset) whose attributes and parameters replace the vType's
        energy-model parameters (:data:`PARAMETERS`, SUMO's Energy/MMPEVEM and device
        parameters, the ``roadload.`` keys) and attributes; the vType keeps its id and
        vClass, so the scenario's routes still fit it.
    changes : dict[str, object], optional
        Keys (attributes or parameters, :func:`vtype_key_kind`) and values set after
        ``base``. Setting a key removes the deprecated SUMO names of the same quantity,
        which SUMO would otherwise read instead (or as well).
    """
    import xml.etree.ElementTree as ET

    ids = set(ids)
    changes = dict(changes or {})
    src = Path(src)
    try:
        with _open(src) as fh:
            tree = ET.parse(fh)
    except ET.ParseError as exc:
        raise UserError(f"malformed XML: {exc}", where=str(src)) from None
    energy = _energy_keys()
    old_of = {p.key: p.old_keys for p in PARAMETERS}
    n = 0
    for el in tree.getroot().iter("vType"):
        if el.get("id") not in ids:
            continue
        n += 1
        if base is not None:
            for p in el.findall("param"):
                if p.get("key") in energy or str(p.get("key", "")).startswith(SUMO_PARAM_PREFIXES):
                    el.remove(p)
            for key, value in base.attrs.items():
                if key not in ("id", "vClass"):
                    el.set(key, value)
            for key, value in base.params.items():
                ET.SubElement(el, "param", {"key": key, "value": value})
        for key, value in changes.items():
            kind = vtype_key_kind(key)
            drop = set(old_of.get(key, ())) | ({key} if kind == "param" else set())
            for p in el.findall("param"):
                if p.get("key") in drop:
                    el.remove(p)
            if kind == "attr":
                el.set(key, xml_value(value))
            else:
                ET.SubElement(el, "param", {"key": key, "value": xml_value(value)})
    tree.write(dst, encoding="UTF-8", xml_declaration=True)
    return n


def speed_kwargs(attrs: dict, where: str = "vType") -> dict:
    """Cruising-speed inputs of a vType: ``maxSpeed`` and the mean of ``speedFactor``.

    SUMO writes ``speedFactor`` as a number or a distribution, ``norm(mean, dev)`` or
    ``normc(mean, dev, min, max)``; the mean is what a typical vehicle drives.
    """
    out = {}
    raw = None
    try:
        if "maxSpeed" in attrs:
            raw = attrs["maxSpeed"]
            out["max_speed_mps"] = float(raw)
        factor = str(attrs.get("speedFactor", "")).strip()
        if factor:
            raw = factor
            for prefix in ("normc(", "norm("):
                if factor.startswith(prefix):
                    factor = factor[len(prefix):].split(",")[0]
            out["speed_factor"] = float(factor)
    except ValueError:
        raise UserError(f"cannot read the speed '{raw}'", where=where) from None
    return out
