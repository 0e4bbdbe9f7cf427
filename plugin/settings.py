"""The model settings of a run, from its options: ``roadload run``/``fcd`` and sweep specs.

Below the command line and the study layer, so that both build settings the same way
(docs/DEVELOPING.md, "Layers"): :func:`settings_from_options` takes any object with the
attributes of ``roadload run``'s model options (an ``argparse.Namespace``, or the
``SimpleNamespace`` that :func:`roadload.study.spec.run_settings` makes of a spec's
``[settings]``) and returns a :class:`roadload.physics.constants.ModelSettings`.
"""

from __future__ import annotations

import math

from roadload.errors import UserError
from roadload.physics.constants import DEFAULT_SETTINGS, SUMO_COMPAT


def settings_from_options(options):
    """ModelSettings from the options (``sumo_compat``, ``rule``, ``pressure_pa``,
    ``temperature_c``, ``air_density_kgpm3``, ``altitude_m``, ``wind_speed_mps``,
    ``wind_from_deg``).

    Raises
    ------
    UserError
        Pressure without temperature, an altitude outside the ISA troposphere, wind or
        an air density with ``--sumo-compat``, a negative wind speed, a wind direction
        that is not a number. The message names the command-line options.
    """
    from roadload.physics.forces import air_density, air_density_from_altitude

    base = SUMO_COMPAT if options.sumo_compat else DEFAULT_SETTINGS
    changes = {}
    if options.rule:
        changes["rule"] = options.rule
    if options.pressure_pa is not None and options.temperature_c is None:
        raise UserError("--pressure-pa needs --temperature-c")
    if options.air_density_kgpm3 is not None:
        changes["air_density_kgpm3"] = options.air_density_kgpm3
    elif options.temperature_c is not None:
        p = options.pressure_pa if options.pressure_pa is not None else 101325.0
        changes["air_density_kgpm3"] = float(air_density(options.temperature_c + 273.15, p))
    elif options.altitude_m is not None:
        if not -500 <= options.altitude_m <= 11000:
            raise UserError(f"--altitude-m {options.altitude_m} is outside the ISA "
                            "troposphere (-500 to 11000 m)")
        changes["air_density_kgpm3"] = float(air_density_from_altitude(options.altitude_m))
    if options.sumo_compat and (options.wind_speed_mps or changes.get("air_density_kgpm3")):
        raise UserError("--sumo-compat mirrors SUMO's Energy model: it has no wind and "
                        "a fixed air density")
    if not options.wind_speed_mps >= 0:
        raise UserError(f"--wind-speed-mps must be >= 0, got {options.wind_speed_mps}")
    if not math.isfinite(options.wind_from_deg):
        raise UserError("--wind-from-deg must be a number of degrees")
    return base.with_(**changes) if changes else base
