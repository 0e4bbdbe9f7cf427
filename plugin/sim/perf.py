"""Process-level performance settings for long simulation runs.

Each simulation step allocates a few dozen arrays of one float per vehicle and frees them
again. With glibc's default malloc, freed blocks at the top of the heap are handed back to
the kernel (``M_TRIM_THRESHOLD``) and blocks above 128 KiB are ``mmap``-ed; the next step
then page-faults the same memory in again, which at 10⁵ vehicles more than doubles the
cost of a step. :func:`keep_freed_memory` raises both thresholds so that the memory is
reused. It is called by the command line and by the runner, not on import: a library
should not change the process's allocator behind its caller's back.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import logging
import sys

log = logging.getLogger(__name__)

_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
_done = False


def keep_freed_memory(trim_threshold_bytes: int = 512 << 20,
                      mmap_threshold_bytes: int = 32 << 20) -> bool:
    """Tell glibc's malloc to keep freed memory for reuse. Returns True when applied.

    Parameters
    ----------
    trim_threshold_bytes : int
        Free memory at the top of the heap kept before it is returned to the kernel. [B]
    mmap_threshold_bytes : int
        Allocations at least this large use ``mmap`` (glibc caps it at 32 MiB). [B]
    """
    global _done
    if _done:
        return True
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):  # not glibc (musl, ...): nothing to tune
        return False
    ok = bool(mallopt(_M_TRIM_THRESHOLD, int(trim_threshold_bytes))) and \
        bool(mallopt(_M_MMAP_THRESHOLD, int(mmap_threshold_bytes)))
    _done = ok
    log.debug("malloc thresholds %s", "raised" if ok else "unchanged")
    return ok


#: The switch interval while :func:`import_in_background` imports: the main thread waits
#: at most this long for the interpreter after each SUMO step. [s]
BACKGROUND_SWITCH_INTERVAL_S = 0.0005


def import_in_background(*modules: str):
    """Import ``modules`` in a daemon thread, while the simulation runs. Returns the
    thread.

    With libsumo's step run without the GIL (:meth:`roadload.sim.adapter.Connection.step`)
    the imports proceed on the other core while SUMO computes, so that the modules the
    end of a run needs (pandas, for the reports: 0.3 s) are there when it comes. A later
    ``import`` of the same module in the main thread waits for this one (Python's import
    lock) and gets the same module. Errors are not raised here: the main thread's own
    import raises them where they matter. Meanwhile the interpreter's switch interval is
    :data:`BACKGROUND_SWITCH_INTERVAL_S`, so the main thread, back from a step, waits
    for the interpreter at most that long (the default 5 ms would cost it up to 5 ms a
    step); the interval is put back when the imports end.
    """
    import importlib
    import threading

    interval = sys.getswitchinterval()

    def work():
        try:
            for name in modules:
                try:
                    importlib.import_module(name)
                except Exception as exc:  # raised again by the main thread's import
                    log.debug("background import of %s: %s", name, exc)
        finally:
            sys.setswitchinterval(interval)

    sys.setswitchinterval(min(interval, BACKGROUND_SWITCH_INTERVAL_S))
    thread = threading.Thread(target=work, name="roadload-imports", daemon=True)
    thread.start()
    return thread
