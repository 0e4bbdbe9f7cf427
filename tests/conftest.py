"""Test-wide settings: the lane-index cache in a folder of the test session's own.

Runs cache lane indexes in ``$ROADLOAD_CACHE_DIR`` (default ``~/.cache/roadload``,
keeping the newest 8): the suite's many small networks would otherwise push a user's
own networks out of it. Set here, before any test runs, so that the commands the tests
start as subprocesses inherit it (removed at the end); tests of the cache itself set
their own folder."""

import atexit
import os
import shutil
import tempfile

_CACHE = tempfile.mkdtemp(prefix="roadload-test-cache-")
os.environ["ROADLOAD_CACHE_DIR"] = _CACHE
atexit.register(shutil.rmtree, _CACHE, True)
