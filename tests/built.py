"""The compiled modules that the installation builds where it can (setup.py): the loops
ahead of time (roadload.sim._kernel_aot) and libsumo's public C++ functions
(roadload.sim._sumo_direct).

An installation without a compiler runs without them (numba at run time, SWIG's
getters: the same results), so a test of a built module skips there, saying why,
unless ``ROADLOAD_REQUIRE_BUILT=1`` (CI's ``.ci/run`` sets it) asks for the modules: then
a missing or stale module fails the test."""

from __future__ import annotations

import importlib
import os

import pytest

#: The environment variable that makes a module that was not built a failure.
REQUIRE = "ROADLOAD_REQUIRE_BUILT"


def required() -> bool:
    return os.environ.get(REQUIRE, "").strip() == "1"


def missing(what: str, exc: BaseException):
    """Fail (``ROADLOAD_REQUIRE_BUILT=1``) or skip: ``what`` is not available."""
    if required():
        pytest.fail(f"{what} is not available ({exc}), and {REQUIRE}=1 asks for it")
    pytest.skip(f"{what} is not available ({exc}): an installation without the compiled "
                f"modules; {REQUIRE}=1 makes this a failure")


def module(name: str):
    """The extension module ``name``, or :func:`missing`."""
    try:
        return importlib.import_module(name)
    except ImportError as exc:
        missing(name, exc)


def aot_loops():
    """The ahead-of-time loops (:func:`roadload.sim.loops.load_aot`: built, and from the
    code installed now), or :func:`missing`."""
    from roadload.sim import loops

    try:
        return loops.load_aot()
    except ImportError as exc:
        missing(f"roadload.sim.{loops.MODULE}", exc)
