"""The one build step that pyproject.toml cannot say: the compiled loops ahead of time.

Everything else about the package is in pyproject.toml. This adds the extension module
``roadload.physics._kernel_aot``: the listener's per-step loops
(plugin/physics/kernel.py) compiled by numba.pycc at installation, so that a run does
not import numba (plugin/physics/aot.py says why and how). numba and NumPy come from
``[build-system] requires``; a C compiler and the Python headers are needed. Where the
compilation fails the installation goes on without the module (a warning says why), and
the package compiles the loops with numba at run time as before.
"""

import importlib.util
import sys
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).resolve().parent
AOT = "roadload.physics._kernel_aot"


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
    import roadload.physics.aot as aot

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


setup(ext_modules=[Extension(AOT, sources=[])], cmdclass={"build_ext": BuildKernel})
