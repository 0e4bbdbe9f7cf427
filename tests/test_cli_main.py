"""The ``roadload`` entry point imports only the sub-command that runs (issue 14).

Building every sub-command's parser imported the modules of all of them (about 1.5 s
on a real city run). The help texts stay in ``COMMANDS``; these tests check, in fresh
processes, that ``roadload --help`` imports no sub-command and no NumPy, that a
sub-command imports only its own module, and that the help of each still works.
"""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from roadload.cli.main import COMMANDS

PROBE = """
import contextlib, io, json, sys
from roadload.cli import main
out = io.StringIO()
with contextlib.redirect_stdout(out):
    try:
        main.main(sys.argv[1:])
    except SystemExit as exc:
        code = exc.code
print(json.dumps({"code": code, "help": out.getvalue(),
                  "modules": sorted(m for m in sys.modules
                                    if m.startswith("roadload.cli.") or m in ("numpy", "pandas"))}))
"""


#: Sub-commands that reuse another's options.
SHARED = {"fcd": {"roadload.cli.run"}, "range": {"roadload.cli.cycle"}}


def _probe(*args):
    r = subprocess.run([sys.executable, "-c", PROBE, *args], capture_output=True, text=True,
                       timeout=120)
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout.strip().splitlines()[-1])


def test_top_level_help_imports_no_sub_command():
    got = _probe("--help")
    assert got["code"] == 0
    assert got["modules"] == ["roadload.cli.main"]
    for name, (_, help_) in COMMANDS.items():
        assert name in got["help"] and help_ in got["help"]


@pytest.mark.parametrize("name", sorted(COMMANDS))
def test_a_sub_command_imports_only_itself(name):
    got = _probe("-q", name, "--help")
    assert got["code"] == 0
    assert f"usage: roadload {name}" in got["help"]
    own = COMMANDS[name][0]
    others = {m for m, _ in COMMANDS.values()} - {own}
    others -= SHARED.get(name, set())
    assert own in got["modules"]
    assert not others & set(got["modules"])


def test_main_in_a_process_leaves_the_logging_as_it_found_it(capsys):
    """`main()` called within a process (a test, a notebook) sets up its stderr messages
    for the command only: the root logger's handlers and level afterwards are the ones
    before, so no handler is left bound to a stream that is gone (it printed "Logging
    error" tracebacks into later tests' output)."""
    import logging

    from roadload.cli.main import main

    root = logging.getLogger()
    before = root.handlers[:], root.level
    assert main(["vehicles"]) == 0
    assert "roadload: INFO: vType" in capsys.readouterr().err  # the command's own messages
    assert (root.handlers, root.level) == before
    assert main(["-q", "run", "--end", "-1"]) == 2  # a user's mistake: the same
    assert (root.handlers, root.level) == before
