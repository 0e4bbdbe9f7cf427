"""Locate SUMO's binaries and tools through the installed ``eclipse-sumo`` wheel.

No ``SUMO_HOME`` set-up by hand: the ``sumo`` package knows where it lives. A user's
own ``SUMO_HOME`` is honoured when it points at a real installation.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from roadload.errors import UserError


def sumo_home() -> Path:
    """The SUMO installation directory (the one holding ``bin/`` and ``tools/``)."""
    try:
        import sumo  # the eclipse-sumo wheel

        home = Path(sumo.SUMO_HOME)
        if (home / "bin").is_dir():
            return home
    except ImportError:  # pragma: no cover - the wheel is a hard dependency
        pass
    env = os.environ.get("SUMO_HOME")
    if env and (Path(env) / "bin").is_dir():
        return Path(env)
    raise UserError("SUMO is not installed: install the 'eclipse-sumo' package")


def binary(name: str) -> str:
    """Full path of a SUMO binary such as ``sumo``, ``netconvert`` or ``duarouter``."""
    candidate = sumo_home() / "bin" / name
    if candidate.exists():
        return str(candidate)
    found = shutil.which(name)
    if found:
        return found
    raise UserError(f"SUMO binary '{name}' not found in {sumo_home() / 'bin'}")


def tool(relpath: str) -> Path:
    """Path of a script under SUMO's ``tools/`` directory, e.g. ``randomTrips.py``."""
    path = sumo_home() / "tools" / relpath
    if not path.exists():
        raise UserError(f"SUMO tool '{relpath}' not found under {sumo_home() / 'tools'}")
    return path


def proj_data_env(env: dict | None = None) -> dict:
    """``env`` (default: this process's environment) with ``PROJ_LIB`` pointing at the
    wheel's PROJ data, unless it is set already.

    The eclipse-sumo wheel ships its own libproj with its database in
    ``<SUMO_HOME>/data/proj``; without ``PROJ_LIB`` every geo-referenced network makes
    it print "pj_obj_create: Cannot find proj.db". Modifies and returns ``env``.
    """
    env = os.environ if env is None else env
    proj = sumo_home() / "data" / "proj"
    if "PROJ_LIB" not in env and (proj / "proj.db").is_file():
        env["PROJ_LIB"] = str(proj)
    return env


def sumo_messages_in(text: str) -> tuple[list[str], list[str]]:
    """SUMO's error and warning messages in ``text`` (its log or its stderr), each on one
    line with its continuation lines (indented). ([errors], [warnings])"""
    errors, warnings = [], []
    last = None
    for line in text.splitlines():
        if line.startswith("Error:"):
            errors.append(line[len("Error:"):].strip())
            last = errors
        elif line.startswith("Warning:"):
            warnings.append(line[len("Warning:"):].strip())
            last = warnings
        elif last is not None and line.strip() and line[:1].isspace():
            last[-1] = f"{last[-1]} {line.strip()}"  # SUMO's continuation line
        else:
            last = None
    return errors, warnings


def _first_error(text: str) -> str:
    """SUMO's first error message of ``text`` (stderr) on one line, with its continuation
    lines; SUMO's closing "Could not parse ..." and "Quitting" lines left out."""
    errors, _ = sumo_messages_in(text)
    return errors[0] if errors else " ".join(text.split()) or "(no message)"


#: SUMO options that every command sets itself (see :func:`check_sumo_options`).
OWN_OPTIONS = {"log": "roadload keeps SUMO's messages itself (the report's sumo.log)",
               "save-configuration": "the options are for a simulation"}


def check_sumo_options(args, *, own: dict | None = None) -> dict:
    """Have SUMO check the options a user gave after ``--``; return them as SUMO read them.

    ``sumo ARGS --save-configuration FILE`` parses the options (their names, synonyms
    and abbreviations, numbers and switches) as SUMO's own command line does and writes
    the ones set, by their full names, without loading anything. Values SUMO reads only
    when it loads (times, file names) are checked when the simulation starts.

    Parameters
    ----------
    args : sequence of str
        The options, e.g. ``["--time-to-teleport", "100"]``.
    own : dict, optional
        SUMO option name (its full name, e.g. ``"seed"``) -> why the command sets it
        itself; such an option is refused.

    Returns
    -------
    dict
        Option name -> value, as SUMO saved them.

    Raises
    ------
    UserError
        SUMO's message on one line, or the reason an option is the command's own.
    """
    import subprocess
    import tempfile
    import xml.etree.ElementTree as ET

    args = [str(a) for a in args]
    if not args:
        return {}
    for a in args:
        if a in ("-c", "--configuration-file") or a.startswith("--configuration-file="):
            raise UserError(f"{a} after '--': the configuration is the command's own "
                            "argument (the scenario or .sumocfg)")
    own = {**OWN_OPTIONS, **(own or {})}
    with tempfile.TemporaryDirectory(prefix="roadload-options-") as tmp:
        saved = Path(tmp) / "options.sumocfg"
        p = subprocess.run([binary("sumo"), *args, "--save-configuration", str(saved)],
                           capture_output=True, text=True, stdin=subprocess.DEVNULL)
        if p.returncode != 0 or not saved.is_file():
            raise UserError(f"SUMO refuses the options after '--': "
                            f"{_first_error(p.stderr + p.stdout)}")
        values = {el.tag: el.get("value") for el in ET.parse(saved).getroot().iter()
                  if el.get("value") is not None}
    for name, why in own.items():
        if name in values:
            raise UserError(f"--{name} after '--': {why}")
    return values
