"""The compiled loops built ahead of time at installation (roadload.physics._kernel_aot,
setup.py, roadload.physics.aot): there, current, used by a run without numba, and the
same to the last bit as numba's compilation of the same functions at run time."""

from __future__ import annotations

import json
import logging
import subprocess
import sys

import numpy as np
import pytest

from roadload.errors import UserError
from roadload.physics import aot
from sumo_builders import assert_same_books, windy_hilltown_books


def test_the_installation_built_the_loops_from_this_source():
    """`pip install` (setup.py's build_ext) compiled the module, from the physics source
    installed now (an editable install rebuilds it with `pip install -e .`)."""
    ns = aot.load_aot()
    assert ns.source == "aot"
    assert set(aot.SIGNATURES) <= set(vars(ns))
    import importlib

    mod = importlib.import_module(f"roadload.physics.{aot.MODULE}")
    assert mod.source_digest() == aot.source_digest()


def test_a_stale_module_is_not_used(monkeypatch, caplog):
    """Physics source changed after the build: numba compiles the loops instead (an INFO
    line says why); ROADLOAD_KERNEL=aot refuses; an unknown value is a user error."""
    real = aot.source_digest()
    monkeypatch.setattr(aot, "source_digest", lambda: real ^ 1)
    with caplog.at_level(logging.INFO, logger="roadload.physics.aot"):
        assert aot.load().source == "jit"
    assert "built from other physics source" in caplog.text
    monkeypatch.setenv("ROADLOAD_KERNEL", "aot")
    with pytest.raises(ImportError, match="reinstall"):
        aot.load()
    monkeypatch.setenv("ROADLOAD_KERNEL", "fast")
    with pytest.raises(UserError, match="ROADLOAD_KERNEL='fast'"):
        aot.load()


def test_the_digest_covers_every_physics_module():
    names = {p.name for p in aot._physics_files()}
    assert {"core.py", "drivetrain.py", "kernel.py", "tables.py", "accounting.py"} <= names


def test_a_call_of_another_type_is_refused_not_recompiled():
    """Another dtype, a strided view, another number of dimensions, a list: TypeError (the
    first calls of a loop are all checked)."""
    ns = aot.load_aot()
    out = np.empty(2, dtype=np.int64)
    idx = np.array([0, 1], dtype=np.int64)
    at, pos = np.array([0.0, 1.0]), np.array([0.0, 2.0])
    assert ns.strays(idx, at, pos, 1e-6, out) == 1
    with pytest.raises(TypeError, match="argument 0 must be a C-contiguous 1-d int64"):
        ns.strays(idx.astype(np.int32), at, pos, 1e-6, out)
    with pytest.raises(TypeError, match="argument 1"):
        ns.strays(idx, np.array([0.0, 9.0, 1.0, 9.0])[::2], pos, 1e-6, out)
    with pytest.raises(TypeError, match="argument 2"):
        ns.strays(idx, at, pos.reshape(1, 2), 1e-6, out)
    with pytest.raises(TypeError, match="argument 4"):
        ns.strays(idx, at, pos, 1e-6, [0, 0])
    assert ns.strays(idx, at, pos, 1e-6, out) == 1


def test_a_wrong_array_after_many_calls_fails_within_check_every_calls():
    """After its first CHECK_EVERY calls a loop checks one call in CHECK_EVERY: a caller
    that starts passing a wrong array (here int64 where float64 belongs: the same size, so
    the unchecked calls read wrong numbers, no crash) gets a TypeError within
    CHECK_EVERY calls."""
    ns = aot.load_aot()
    out = np.empty(2, dtype=np.int64)
    idx = np.array([0, 1], dtype=np.int64)
    at, pos = np.array([0.0, 1.0]), np.array([0.0, 2.0])
    for _ in range(3 * aot.CHECK_EVERY + 5):
        assert ns.strays(idx, at, pos, 1e-6, out) == 1
    wrong = np.array([0, 1], dtype=np.int64)
    with pytest.raises(TypeError, match="argument 1"):
        for _ in range(aot.CHECK_EVERY):
            ns.strays(idx, wrong, pos, 1e-6, out)


@pytest.mark.sumo
def test_a_run_imports_no_numba(tmp_path):
    """The whole `roadload run` of the Tezpur scenario in a fresh process, as a user
    starts it: the compiled step runs and numba is never imported."""
    code = (
        "import sys\n"
        "from roadload.cli.main import main\n"
        f"rc = main(['-q', 'run', '--out', {str(tmp_path / 'out')!r}, '--no-figures'])\n"
        "print('numba' in sys.modules, 'llvmlite' in sys.modules, rc)\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       cwd=tmp_path, timeout=300)
    assert p.returncode == 0, p.stderr
    assert p.stdout.split()[-3:] == ["False", "False", "0"], p.stdout + p.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["vehicles"] > 0


@pytest.mark.sumo
def test_ahead_of_time_and_numba_runs_give_the_same_bits(monkeypatch):
    """hilltown's test demand with wind (head- and cross-wind terms): every total of every
    vehicle and edge equal to the last bit."""
    books = {}
    for kind in ("aot", "jit"):
        monkeypatch.setenv("ROADLOAD_KERNEL", kind)
        books[kind] = windy_hilltown_books()
        listener = books[kind][0].listener
        assert listener.fused and listener._kernels.source == kind
    assert_same_books(books["aot"], books["jit"])
