"""The build steps that pyproject.toml cannot say: two optional extension modules.

Everything else about the package is in pyproject.toml. This adds

- ``roadload.sim._kernel_aot``: the listener's per-step loops
  (plugin/physics/kernel.py, plugin/sim/loops.py) compiled by numba.pycc at
  installation, so that a run does not import numba (plugin/_build/aot.py says why and
  how). numba and NumPy come from
  ``[build-system] requires``; a C compiler and the Python headers are needed.
- ``roadload.sim._sumo_direct`` (Linux): the adapter's bulk reads of vehicle state
  through libsumo's public C++ API (plugin/sim/_sumo_direct.cpp; roadload.sim.adapter
  says why); a C++ compiler and the Python headers are needed, SUMO's are not.

Where a compilation fails the installation goes on without that module (a warning says
why): the package then compiles the loops with numba at run time, and reads through
libsumo's Python getters, with the same results.
"""

import importlib.util
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
AOT = "roadload.sim._kernel_aot"
READS = "roadload.sim._sumo_direct"


def _source_package():
    """``roadload`` from this checkout (plugin/ is the package, pyproject.toml's
    package-dir), importable by the build."""
    if "roadload" not in sys.modules:
        spec = importlib.util.spec_from_file_location(
            "roadload", HERE / "plugin" / "__init__.py",
            submodule_search_locations=[str(HERE / "plugin")])
        mod = importlib.util.module_from_spec(spec)
        sys.modules["roadload"] = mod
        spec.loader.exec_module(mod)
    import roadload._build.aot as aot

    return aot


class BuildKernel(build_ext):
    """``build_ext`` that compiles :data:`AOT` with numba.pycc (optional)."""

    def build_extension(self, ext):
        if ext.name != AOT:
            return super().build_extension(ext)
        target = Path(self.get_ext_fullpath(ext.name))
        try:
            _source_package().build(target)
        except Exception as exc:  # no compiler, no numba.pycc: numba at run time instead
            self.warn(f"{AOT} not built ({type(exc).__name__}: {exc}); the compiled "
                      "loops will be compiled by numba at run time")
            return
        print(f"built {AOT} -> {target}")


EXTENSIONS = [Extension(AOT, sources=[])]
if sys.platform.startswith("linux"):  # libsumo's C++ names as g++/libstdc++ spell them
    EXTENSIONS.append(Extension(READS, sources=["plugin/sim/_sumo_direct.cpp"], language="c++",
                                extra_compile_args=["-std=c++17", "-O2"],
                                libraries=["dl"],
                                optional=True))

setup(ext_modules=EXTENSIONS, cmdclass={"build_ext": BuildKernel})
