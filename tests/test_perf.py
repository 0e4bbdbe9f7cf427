"""Process-level helpers of roadload.sim.perf: the background import of the report
modules (and its switch interval), and malloc's thresholds."""

from __future__ import annotations

import subprocess
import sys

from roadload.sim import perf


def test_background_import_imports_and_puts_the_switch_interval_back(tmp_path):
    """In a fresh process: the modules are imported by the thread (one that takes 2 s),
    an unknown module is not an error there (the main thread's own import raises it),
    and the interpreter's switch interval is short only while the imports run."""
    (tmp_path / "slow_module_xyz.py").write_text("import time\ntime.sleep(2.0)\n")
    code = (
        "import sys\n"
        f"sys.path.insert(0, {str(tmp_path)!r})\n"
        "from roadload.sim import perf\n"
        "before = sys.getswitchinterval()\n"
        "t = perf.import_in_background('no_such_module_xyz', 'slow_module_xyz', 'colorsys')\n"
        "during = sys.getswitchinterval()\n"
        "t.join(60)\n"
        "print(before, during, sys.getswitchinterval(), 'colorsys' in sys.modules and "
        "'slow_module_xyz' in sys.modules, t.is_alive())\n")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert p.returncode == 0, p.stderr
    before, during, after, imported, alive = p.stdout.split()
    assert float(during) <= perf.BACKGROUND_SWITCH_INTERVAL_S < float(before)
    assert float(after) == float(before)
    assert imported == "True" and alive == "False"
    assert "Traceback" not in p.stderr


def test_keep_freed_memory_is_applied_once():
    ok = perf.keep_freed_memory()
    assert perf.keep_freed_memory() == ok
    if sys.platform.startswith("linux"):
        assert ok
