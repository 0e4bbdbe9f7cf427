"""The compiled loops built ahead of time at installation (roadload.sim._kernel_aot,
setup.py, roadload._build.aot; loaded by roadload.sim.loops.load): there, current, used
by a run without numba, and the same to the last bit as numba's compilation of the same
functions at run time; its digest covers the code, not the docstrings.

The tests of the built module skip, saying why, on an installation without it, unless
ROADLOAD_REQUIRE_BUILT=1 (CI) asks for it (tests/built.py)."""

from __future__ import annotations

import json
import logging
import subprocess
import sys

import numpy as np
import pytest

import built
from roadload._build import aot
from roadload.errors import UserError
from roadload.sim import loops
from sumo_builders import assert_same_books, windy_hilltown_books


@pytest.fixture
def aot_loops():
    return built.aot_loops()


def test_the_installation_built_the_loops_from_this_source(aot_loops):
    """`pip install` (setup.py's build_ext) compiled the module, from the code installed
    now (an editable install rebuilds it with `pip install -e .` or
    `python -m roadload._build.aot`)."""
    assert aot_loops.source == "aot"
    assert set(aot.SIGNATURES) == set(loops.FUNCTIONS) | set(loops.KERNEL_FUNCTIONS)
    assert set(aot.SIGNATURES) <= set(vars(aot_loops))
    import importlib

    mod = importlib.import_module(f"roadload.sim.{loops.MODULE}")
    assert mod.code_digest() == loops.code_digest_now()


def test_a_stale_module_is_not_used(aot_loops, monkeypatch, caplog):
    """Code changed after the build: numba compiles the loops instead (an INFO line says
    why); ROADLOAD_KERNEL=aot refuses; an unknown value is a user error. Files that
    differ in their docstrings and comments only keep the module."""
    files, code = loops.file_digest(), loops.code_digest_now()
    monkeypatch.setattr(loops, "file_digest", lambda: files ^ 1)  # other bytes, same code
    assert loops.load().source == "aot"
    monkeypatch.setattr(loops, "code_digest_now", lambda: code ^ 1)  # other code
    with caplog.at_level(logging.INFO, logger="roadload.sim.loops"):
        assert loops.load().source == "jit"
    assert "built from other code" in caplog.text
    monkeypatch.setenv("ROADLOAD_KERNEL", "aot")
    with pytest.raises(ImportError, match="reinstall"):
        loops.load()
    monkeypatch.setenv("ROADLOAD_KERNEL", "fast")
    with pytest.raises(UserError, match="ROADLOAD_KERNEL='fast'"):
        loops.load()


def test_the_digest_covers_the_compiled_modules():
    names = {p.name for p in loops.compiled_sources()}
    assert {"core.py", "drivetrain.py", "kernel.py", "tables.py", "accounting.py",
            "loops.py"} <= names


def test_the_code_digest_ignores_docstrings_and_comments_not_code():
    """Of the real sources: a docstring reworded, a comment, blank lines, a lone string
    added keep the digest; a constant, an operator, a name changed do not."""
    sources = [(p.name, p.read_text()) for p in loops.compiled_sources()]
    kernel = dict(sources)["kernel.py"]
    ref = loops.code_digest(sources)

    def with_kernel(text):
        return loops.code_digest([(n, text if n == "kernel.py" else t) for n, t in sources])

    docstring = '"""Ask for every cache line of ``arr[row]``: :func:`_prefetch_lines` of the row."""'
    assert docstring in kernel and "PREFETCH_AHEAD = 2\n" in kernel
    same = [
        kernel.replace(docstring, '"""Reworded: every cache line of the row."""'),
        kernel.replace("PREFETCH_AHEAD = 2\n", "PREFETCH_AHEAD = 2  # a comment\n\n\n"),
        kernel.replace('    """One listener step for all vehicles', '    """One step'),
        kernel.replace("PREFETCH_AHEAD = 2\n", 'PREFETCH_AHEAD = 2\n"""a lone string"""\n'),
    ]
    for text in same:
        assert text != kernel and with_kernel(text) == ref
    other = [
        kernel.replace("PREFETCH_AHEAD = 2\n", "PREFETCH_AHEAD = 3\n"),
        kernel.replace("a_in = (v_end - last_speed[i]) / dt", "a_in = (v_end + last_speed[i]) / dt"),
        kernel.replace("climb_out[i] = climb", "climb_out[i] = -climb"),
    ]
    for text in other:
        assert text != kernel and with_kernel(text) != ref
    # and a file of the set renamed or left out
    assert loops.code_digest(sources[1:]) != ref


def test_a_call_of_another_type_is_refused_not_recompiled(aot_loops):
    """Another dtype, a strided view, another number of dimensions, a list: TypeError (the
    first calls of a loop are all checked)."""
    ns = aot_loops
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


def test_a_wrong_array_after_many_calls_fails_within_check_every_calls(aot_loops):
    """After its first CHECK_EVERY calls a loop checks one call in CHECK_EVERY: a caller
    that starts passing a wrong array (here int64 where float64 belongs: the same size, so
    the unchecked calls read wrong numbers, no crash) gets a TypeError within
    CHECK_EVERY calls."""
    ns = aot_loops
    out = np.empty(2, dtype=np.int64)
    idx = np.array([0, 1], dtype=np.int64)
    at, pos = np.array([0.0, 1.0]), np.array([0.0, 2.0])
    for _ in range(3 * loops.CHECK_EVERY + 5):
        assert ns.strays(idx, at, pos, 1e-6, out) == 1
    wrong = np.array([0, 1], dtype=np.int64)
    with pytest.raises(TypeError, match="argument 1"):
        for _ in range(loops.CHECK_EVERY):
            ns.strays(idx, wrong, pos, 1e-6, out)


def test_the_build_tooling_imports_no_numba():
    """roadload._build.aot (what the loader reads its signatures from) imports numba only
    when it builds."""
    code = ("import sys, roadload._build.aot, roadload.sim.loops\n"
            "print('numba' in sys.modules)\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                       timeout=120)
    assert p.stdout.split() == ["False"], p.stderr


@pytest.mark.sumo
def test_a_run_imports_no_numba(aot_loops, tmp_path):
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
def test_ahead_of_time_and_numba_runs_give_the_same_bits(aot_loops, monkeypatch):
    """hilltown's test demand with wind (head- and cross-wind terms): every total of every
    vehicle and edge equal to the last bit."""
    books = {}
    for kind in ("aot", "jit"):
        monkeypatch.setenv("ROADLOAD_KERNEL", kind)
        books[kind] = windy_hilltown_books()
        listener = books[kind][0].listener
        assert listener.fused and listener._kernels.source == kind
    assert_same_books(books["aot"], books["jit"])
