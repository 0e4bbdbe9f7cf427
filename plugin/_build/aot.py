"""The compiled loops ahead of time: machine code built at installation, no numba at run time.

:mod:`roadload.physics.kernel` and :mod:`roadload.sim.loops` are compiled with numba on
their first call (from numba's cache after the first run). Even from the cache that costs
every process 0.6–0.9 s of CPU: numba's import (0.2–0.45 s) and the set-up of its code
generator on the first call (0.4 s), and LLVM adds about 165 MB to the process. So the
installation also compiles the same functions ahead of time, with ``numba.pycc``, into
the extension module ``roadload.sim._kernel_aot`` (``setup.py``'s ``build_ext`` calls
:func:`build`): loading it, with the digest check, takes about 0.03 s and needs neither
numba nor LLVM. :func:`roadload.sim.loops.load` loads it (or numba's functions).

Both are compiled from the same Python functions by the same compiler, without fast-math
(so no reassociation and no fused multiply-add: the results are the same to the last
bit, which the recorded-run tests check). The ahead-of-time code is built for the generic
CPU of the platform (``x86-64``), so a wheel built on one machine runs on another.

Each exported function has one signature (:data:`SIGNATURES`): the one numba compiles
for the listener's calls (C-contiguous arrays of the dtypes it passes; the only one the
whole test suite produced). A call with other types raises TypeError instead of
compiling another version (:func:`roadload.sim.loops.load_aot` checks the arrays, as
numba.pycc's own wrappers do not). The module carries two digests of the sources it was
built from (:func:`roadload.sim.loops.file_digest`, :func:`~roadload.sim.loops.code_digest`),
so a run falls back to numba where the code changed since, but not for a docstring or a
comment.

numba marks ``numba.pycc`` as pending deprecation (its deprecation notice: "Deprecation
of the numba.pycc module", with a replacement to come); numba's policy asks projects that
silence its deprecation warnings to bound its version, so ``pyproject.toml`` requires
``numba>=0.60,<0.69`` (0.68 the newest tested) for the build and the run.

This module imports numba only in :func:`build`. :data:`SIGNATURES` (name -> result and
argument types of each exported loop) is :mod:`roadload.sim.loops`'s: the run-time
loader checks every call's arrays against it, and the tooling only reads it.
"""

from __future__ import annotations

from pathlib import Path

# The loops' signatures and the module's name are the run-time loader's too (it checks
# every call's arrays against them): they live in roadload.sim.loops, which this imports.
from roadload.sim.loops import MODULE, SIGNATURES


def build(path) -> Path:
    """Compile the loops of :mod:`roadload.physics.kernel` and :mod:`roadload.sim.loops`
    ahead of time into the extension module file ``path``
    (``.../roadload/sim/_kernel_aot<EXT_SUFFIX>``), with ``numba.pycc``; a C compiler and
    the Python headers are needed. Returns ``path``."""
    import warnings

    from numba.core.errors import NumbaPendingDeprecationWarning

    with warnings.catch_warnings():
        # numba.pycc is marked for replacement; it is what numba offers for this today
        # (numba's version is bounded for it: the module notes)
        warnings.simplefilter("ignore", NumbaPendingDeprecationWarning)
        warnings.simplefilter("ignore", DeprecationWarning)
        from numba.pycc import CC

    from roadload.sim import loops

    compiled = loops.load_jit()
    path = Path(path).resolve()
    name = path.name.split(".")[0]
    cc = CC(name, source_module="roadload.sim.loops")
    cc.output_dir = str(path.parent)
    cc.output_file = path.name
    cc.target_cpu = "generic"
    cc.verbose = False
    for fn_name, (result, args) in SIGNATURES.items():
        cc.export(fn_name, f"{result}({', '.join(args)})")(getattr(compiled, fn_name).py_func)
    files, code = loops.file_digest(), loops.code_digest_now()

    def file_digest():
        return files

    def code_digest():
        return code

    cc.export("file_digest", "int64()")(file_digest)
    cc.export("code_digest", "int64()")(code_digest)
    path.parent.mkdir(parents=True, exist_ok=True)
    cc.compile()
    return path


def _main(argv=None) -> int:
    """``python -m roadload._build.aot [PATH]``: build the module again (by default in
    place, in the package's sim/ folder: what an editable checkout needs after a change
    of the compiled code, instead of a whole ``pip install -e .``)."""
    import argparse
    import sysconfig

    ap = argparse.ArgumentParser(prog="python -m roadload._build.aot",
                                 description=_main.__doc__.split("\n\n")[0])
    ap.add_argument("path", nargs="?", help="the module file to write (default: in place)")
    args = ap.parse_args(argv)
    path = args.path or (Path(__file__).resolve().parent.parent / "sim" /
                         (MODULE + sysconfig.get_config_var("EXT_SUFFIX")))
    print(build(path))
    return 0


if __name__ == "__main__":
    raise SystemExit(_main())
