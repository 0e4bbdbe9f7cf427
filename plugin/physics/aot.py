"""The compiled loops ahead of time: machine code built at installation, no numba at run time.

:mod:`roadload.physics.kernel` compiles the listener's per-step loops with numba on
their first call (from numba's cache after the first run). Even from the cache that costs
every process 0.6–0.9 s of CPU: numba's import (0.2–0.45 s) and the set-up of its code
generator on the first call (0.4 s), and LLVM adds about 165 MB to the process. So the
installation also compiles the same functions ahead of time, with ``numba.pycc``, into
the extension module ``roadload.physics._kernel_aot`` (``setup.py``'s ``build_ext``):
loading it, with the digest check below, takes about 0.03 s and needs neither numba nor
LLVM.

:func:`load` gives the loops to the listener and the book:

- the ahead-of-time module, when it is there and was built from the physics source that
  is installed now (:func:`source_digest` over every module of this package, which the
  module carries as a constant: an editable checkout whose physics changed after the
  build falls back, with an INFO log line, instead of running stale code;
  ``python -m roadload.physics.aot`` builds it again in place);
- else numba's just-in-time functions (:mod:`roadload.physics.kernel`);
- else ImportError (the listener then runs the NumPy step).

``ROADLOAD_KERNEL`` chooses: ``auto`` (default, the order above), ``aot`` (the
ahead-of-time module or ImportError), ``jit`` (numba's, even when the module is
there; the tests hold the two equal).

Both are compiled from the same Python functions (:mod:`roadload.physics.core` and the
loops of :mod:`roadload.physics.kernel`) by the same compiler, without fast-math (so no
reassociation and no fused multiply-add: the results are the same to the last bit,
which the recorded-run tests check). The ahead-of-time code is built for the generic
CPU of the platform (``x86-64``), so a wheel built on one machine runs on another.

Each exported function has one signature (:data:`SIGNATURES`): the one numba compiles
for the listener's calls (C-contiguous arrays of the dtypes it passes; the only one the
whole test suite produced). A call with other types raises TypeError instead of
compiling another version (:func:`_checked`: numba.pycc's own wrappers do not check).
"""

from __future__ import annotations

import functools
import hashlib
import logging
import os
import types
from pathlib import Path

log = logging.getLogger(__name__)

#: The extension module's name, in this package.
MODULE = "_kernel_aot"

# C-contiguous arrays, as the listener and the book pass them (and numba's own compilation
# of the same calls sees them)
_F1, _F2, _F3 = "float64[::1]", "float64[:, ::1]", "float64[:, :, ::1]"
_I1, _I2, _I8, _B1 = "int64[::1]", "int64[:, ::1]", "int8[::1]", "boolean[::1]"

#: name -> (result, argument types) of each exported loop; see the loops' docstrings in
#: :mod:`roadload.physics.kernel` for what the arguments are.
SIGNATURES = {
    "step_account": ("int64", [
        # dt, time_s, n_vehicles, speed, accel, last_speed, accel_from_speed, code, pos,
        # slots, vtype
        "float64", "float64", "int64", _F1, _F1, _F1, "boolean", _I1, _F1, _I1, _I1,
        # flat, exact_climb, grade_given, sin_in, cos_in, have_head, head, have_cross, cross
        "boolean", "boolean", "boolean", _F1, _F1, "boolean", _F1, "boolean", _F1,
        # g, half_rho, rolling_cos, rule_sumo, aux_before, have_roll_factor
        "float64", "float64", "boolean", "boolean", "boolean", "boolean",
        # tp, drive_code, map_n, map_n_len, map_m, map_m_len, map_loss
        _F2, _I8, _F2, _I1, _F2, _I1, _F3,
        # lanes, pieces, sf, si, depleted, ef, e_traversals, climb_out, hits
        _F2, _F2, _F2, _I2, _B1, _F2, _I1, _F1, _I1]),
    "advance_positions": ("UniTuple(int64, 3)", [
        # pos, speed, dt, code, lane_end, successor, lane_length, end_by_code
        _F1, _F1, "float64", _I1, _F1, _I1, _F1, _F1,
        # first_check, every, traced, have_traced, out, out_check
        "int64", "int64", _B1, "boolean", _I1, _I1]),
    "move_rows": ("void", [_I1, _I1, _I1, _I1, _F1, _B1, _I1, _F1, _F1, _I1]),
    "open_join": ("void", [
        # n_new, slots, tix, n0
        "int64", _I1, _I1, "int64",
        # sf, si, active, depleted, fresh_f, fresh_i, capacity_wh, initial_wh, slot_type
        _F2, _I2, _B1, _B1, _F1, _I1, _F1, _F1, _I1,
        # cs_slot, cs_vtype, cs_traced, cs_code, cs_pos, cs_end, end_by_code
        _I1, _I1, _B1, _I1, _F1, _F1, _F1,
        # seen, lanes, pieces
        "boolean", _F2, _F2]),
    "strays": ("int64", [_I1, _F1, _F1, "float64", _I1]),
    "check_rereads": ("boolean", [_I1, _I1, _F1, _F1, _I1, _F1, _I1, _F1, "float64",
                                  "float64"]),
    "elevations": ("void", [_I1, _F1, _F2, _F2, _F1]),
    "fcd_row_flags": ("void", [_I1, _F1, _F1, _F1, _F1, _F1, "boolean", "float64", "float64",
                               "int64", _B1, _B1]),
}


def _physics_files() -> list[Path]:
    here = Path(__file__).resolve().parent
    return sorted(p for p in here.glob("*.py"))


@functools.lru_cache(maxsize=None)
def source_digest() -> int:
    """A 63-bit digest of the source of every module of :mod:`roadload.physics` (what the
    loops are compiled from, their tables' columns included), by file name and content;
    read once a process (every book of a sweep worker's runs checks it)."""
    h = hashlib.blake2b(digest_size=8)
    for p in _physics_files():
        h.update(p.name.encode() + b"\0" + p.read_bytes() + b"\0")
    return int.from_bytes(h.digest(), "little") >> 1


_DTYPES = {"float64": "float64", "int64": "int64", "int8": "int8", "boolean": "bool"}


def _array_args(args) -> list[tuple[int, object, int]]:
    """(position, dtype, ndim) of each array argument of a signature's argument list."""
    import numpy as np

    out = []
    for i, a in enumerate(args):
        if "[" in a:
            base = a[:a.index("[")]
            out.append((i, np.dtype(_DTYPES[base]), a.count(",") + 1))
    return out


#: :func:`_checked` checks the first calls of a loop and then one call in this many.
CHECK_EVERY = 64


def _checked(fn, name: str, args):
    """``fn`` (an ahead-of-time loop) behind a check of its array arguments' dtype, number
    of dimensions and C order. numba.pycc's wrappers convert arrays without that check (an
    array of another dtype would be read as the signature's: wrong numbers, or a crash),
    where numba's dispatcher would compile another version.

    The check costs about 0.3 µs an array on this machine (4–11 µs a call of
    :func:`step_account`; 0.5 % of SUMO's step on the Berlin city for the listener's six
    loops a step), so it runs on the first :data:`CHECK_EVERY` calls of each loop and
    then on every :data:`CHECK_EVERY`-th: the package's callers build their arrays with
    fixed dtypes (the FCD's columns are made float64 on reading), so a wrong array is a
    bug of the caller's code path, which then fails with a TypeError within
    :data:`CHECK_EVERY` calls instead of running on with wrong numbers."""
    import numpy as np

    spec = _array_args(args)
    nd = np.ndarray
    calls = 0

    def call(*a):
        nonlocal calls
        calls += 1
        if calls <= CHECK_EVERY or calls % CHECK_EVERY == 0:
            for i, dtype, ndim in spec:
                x = a[i]
                if (x.__class__ is not nd or (x.dtype is not dtype and x.dtype != dtype)
                        or x.ndim != ndim or not x.flags.c_contiguous):
                    raise TypeError(f"roadload.physics.{MODULE}.{name}: argument {i} must be "
                                    f"a C-contiguous {ndim}-d {dtype} array, not "
                                    f"{getattr(x, 'dtype', type(x).__name__)!s} "
                                    f"{getattr(x, 'shape', '')}")
        return fn(*a)

    call.__name__ = call.__qualname__ = name
    call.__doc__ = fn.__doc__
    return call


def _namespace(mod, source: str):
    if source == "aot":
        fns = {name: _checked(getattr(mod, name), name, args)
               for name, (_, args) in SIGNATURES.items()}
    else:
        fns = {name: getattr(mod, name) for name in SIGNATURES}
    ns = types.SimpleNamespace(**fns)
    ns.source = source
    return ns


def load_aot():
    """The ahead-of-time loops, or ImportError (missing, or built from other source)."""
    import importlib

    mod = importlib.import_module(f"roadload.physics.{MODULE}")
    built, now = mod.source_digest(), source_digest()
    if built != now:
        raise ImportError(f"roadload.physics.{MODULE} was built from other physics source "
                          f"(digest {built:x}, now {now:x}): reinstall, or python -m "
                          "roadload.physics.aot, to rebuild it")
    return _namespace(mod, "aot")


def load_jit():
    """numba's just-in-time loops (:mod:`roadload.physics.kernel`), or ImportError."""
    from roadload.physics import kernel

    return _namespace(kernel, "jit")


def load():
    """The compiled loops: ahead of time, else numba's (``ROADLOAD_KERNEL``, module notes).
    Raises ImportError when neither is available, :class:`roadload.errors.UserError` for
    an unknown ``ROADLOAD_KERNEL``."""
    choice = os.environ.get("ROADLOAD_KERNEL", "auto").strip().lower() or "auto"
    if choice not in ("auto", "aot", "jit"):
        from roadload.errors import UserError

        raise UserError(f"environment variable ROADLOAD_KERNEL={choice!r}: expected auto, "
                        "aot or jit")
    if choice == "jit":
        return load_jit()
    try:
        return load_aot()
    except ImportError as exc:
        if choice == "aot":
            raise
        log.info("compiled loops: numba at run time (%s)", exc)
    return load_jit()


def build(path) -> Path:
    """Compile the loops of :mod:`roadload.physics.kernel` ahead of time into the extension
    module file ``path`` (``.../roadload/physics/_kernel_aot<EXT_SUFFIX>``), with
    ``numba.pycc``; a C compiler and the Python headers are needed. Returns ``path``."""
    import warnings

    from numba.core.errors import NumbaPendingDeprecationWarning

    with warnings.catch_warnings():
        # numba.pycc is marked for replacement; it is what numba offers for this today
        warnings.simplefilter("ignore", NumbaPendingDeprecationWarning)
        warnings.simplefilter("ignore", DeprecationWarning)
        from numba.pycc import CC

    from roadload.physics import kernel

    path = Path(path).resolve()
    name = path.name.split(".")[0]
    cc = CC(name, source_module="roadload.physics.kernel")
    cc.output_dir = str(path.parent)
    cc.output_file = path.name
    cc.target_cpu = "generic"
    cc.verbose = False
    for fn_name, (result, args) in SIGNATURES.items():
        cc.export(fn_name, f"{result}({', '.join(args)})")(getattr(kernel, fn_name).py_func)
    digest = source_digest()

    def source_digest_():
        return digest

    cc.export("source_digest", "int64()")(source_digest_)
    path.parent.mkdir(parents=True, exist_ok=True)
    cc.compile()
    return path


def _main(argv=None) -> int:
    """``python -m roadload.physics.aot [PATH]``: build the module again (by default in
    place, beside this file: what an editable checkout needs after a change of its
    physics, instead of a whole ``pip install -e .``)."""
    import argparse
    import sysconfig

    ap = argparse.ArgumentParser(prog="python -m roadload.physics.aot",
                                 description=_main.__doc__.split("\n\n")[0])
    ap.add_argument("path", nargs="?", help="the module file to write (default: in place)")
    args = ap.parse_args(argv)
    path = args.path or Path(__file__).with_name(MODULE + sysconfig.get_config_var("EXT_SUFFIX"))
    print(build(path))
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
