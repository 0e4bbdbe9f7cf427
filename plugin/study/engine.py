"""The engine that runs many simulations: Dask distributed, one simulation per process.

Every command that starts several simulations (``roadload compare``, ``roadload sweep``)
hands them to an :class:`Engine`::

    with Engine(jobs=4) as engine:
        outcomes = engine.run(simulate, tasks, on_result=store)

Where the simulations run
    By default on a local Dask cluster of ``jobs`` worker processes, each with one
    thread: libsumo holds one simulation per process, so a process never runs two. With
    ``scheduler="tcp://host:8786"`` (or the environment variable
    ``DASK_SCHEDULER_ADDRESS``) they run on an existing Dask cluster (``dask
    scheduler`` / ``dask worker`` on a few workstations, or dask-jobqueue on Slurm or
    PBS; docs/sweep.md). There a lock in each worker process still lets only one
    simulation run at a time; start the workers with ``--nthreads 1`` so that no thread
    waits for it. The workers need roadload installed and the scenario files at the
    same paths (a shared file system).
What a task may do
    ``fn(task)`` runs in a worker process and returns a picklable value. An exception
    does not stop the other runs: it becomes the run's error message
    (:attr:`Outcome.error`; a :class:`roadload.errors.UserError` as its one line, any
    other exception as its type and message, the traceback logged at DEBUG). A worker
    process that dies while running a task (a crash inside SUMO, the memory exhausted)
    fails that task at once (``distributed.scheduler.allowed-failures`` is 0 on the
    local cluster; set it on yours) instead of retrying it on the next worker. No more
    tasks are handed to Dask than the cluster has worker threads, so that no task
    waits in a worker's queue and dies with a task it did not run (a cluster that
    scales itself to the queue, dask-jobqueue's ``adapt``, sees only those: give it a
    fixed size with ``scale``).
    The messages the task logs at WARNING and above under ``roadload`` are sent back with
    its result and logged here, prefixed with the run's label.
Ctrl-C
    Cancels the runs that have not finished, keeps the ones that have (they were
    handed to ``on_result`` as they finished) and sets :attr:`Engine.interrupted`. The
    local workers ignore SIGINT (a terminal sends it to every process of the group), so
    that only this process handles it; the signal is noted besides its KeyboardInterrupt,
    which Python swallows where it arrives in a garbage-collection callback.
Progress
    One bar of finished runs on a terminal (:mod:`roadload.io.progress`).
Noise
    The local cluster's dashboard (if bokeh is installed) is on a free port, not on
    8787 where another cluster may be; distributed's own logging is cut to errors in
    this process, and silenced in the workers (their heartbeat to a scheduler that a
    Ctrl-C is closing logs a traceback at error level; a run's own errors come back
    with its result, and a dead worker is reported as such).
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import threading
import time
import traceback
from dataclasses import dataclass, field

from roadload.errors import UserError
from roadload.io.progress import bar

log = logging.getLogger(__name__)

#: distributed's loggers are cut to this level (its INFO and WARNING lines are about
#: the cluster, not about the runs).
DASK_LOG_LEVEL = "critical"

#: The message of a run whose worker process died.
WORKER_DIED = ("the worker process died while running it (a crash inside SUMO, or the "
               "memory exhausted)")


@dataclass
class Outcome:
    """What became of one task."""

    index: int                       # position in the list given to Engine.run
    ok: bool
    value: object = None             # fn's return value when ok
    error: str = ""                  # one line when not ok
    wall_s: float = 0.0              # time in fn (in the worker) [s]
    messages: list = field(default_factory=list)   # (levelno, text) logged by the task


# ------------------------------------------------------------------ in the worker
#: One simulation per process at a time (libsumo), whatever the worker's thread count.
_ONE_SIMULATION = threading.Lock()


class _Collect(logging.Handler):
    def __init__(self):
        super().__init__(logging.WARNING)
        self.records = []

    def emit(self, record):
        with contextlib.suppress(Exception):
            self.records.append((record.levelno, record.getMessage()))


def _call(fn, index: int, task) -> Outcome:
    """Run ``fn(task)`` in a worker: one at a time, errors and warnings caught."""
    with _ONE_SIMULATION:
        logger = logging.getLogger("roadload")
        collect = _Collect()
        propagate = logger.propagate
        logger.addHandler(collect)
        logger.propagate = False      # the worker's stderr stays quiet; sent back instead
        t0 = time.perf_counter()
        try:
            value = fn(task)
            return Outcome(index, True, value, wall_s=time.perf_counter() - t0,
                           messages=collect.records)
        except UserError as exc:
            return Outcome(index, False, error=str(exc), wall_s=time.perf_counter() - t0,
                           messages=collect.records)
        except Exception as exc:  # noqa: BLE001 - a bug or a SUMO error ends this run only
            text = " ".join(str(exc).split()) or "(no message)"
            return Outcome(index, False, error=f"{type(exc).__name__}: {text}",
                           wall_s=time.perf_counter() - t0,
                           messages=collect.records + [(logging.DEBUG, traceback.format_exc())])
        finally:
            logger.removeHandler(collect)
            logger.propagate = propagate


# ------------------------------------------------------------------ in the caller
def add_engine_arguments(parser) -> None:
    """``--jobs`` and ``--scheduler``, the same for every command that runs several
    simulations."""
    g = parser.add_argument_group("engine (Dask distributed)")
    g.add_argument("--jobs", type=int, default=1, metavar="N",
                   help="simulations at a time: worker processes of the local Dask "
                        "cluster (default: 1)")
    g.add_argument("--scheduler", default=None, metavar="ADDRESS",
                   help="run on an existing Dask cluster, e.g. tcp://head:8786 (default: "
                        "$DASK_SCHEDULER_ADDRESS, else a local cluster of --jobs workers)")


def scheduler_address(scheduler: str | None) -> str | None:
    """The scheduler given, else ``DASK_SCHEDULER_ADDRESS`` (dask's config), else None."""
    if scheduler:
        return scheduler
    import dask

    return dask.config.get("scheduler-address", None) or None


def _quiet_dask() -> dict:
    """Dask settings of the local cluster: no retries of a dead worker's task, quiet logs."""
    for name in ("distributed", "distributed.worker", "distributed.scheduler",
                 "distributed.nanny", "distributed.core", "distributed.comm",
                 "distributed.http.proxy", "tornado", "bokeh"):
        logging.getLogger(name).setLevel(logging.ERROR)
    return {
        "distributed.scheduler.allowed-failures": 0,
        # the worker processes read their logging config at import, from the environment
        "distributed.nanny.pre-spawn-environ.DASK_LOGGING__DISTRIBUTED": DASK_LOG_LEVEL,
        # a simulation that holds its worker for minutes is normal, not a hung task
        "distributed.admin.tick.limit": "1h",
        "distributed.worker.memory.target": False,
        "distributed.worker.memory.spill": False,
        "distributed.worker.memory.pause": False,
        # a worker's own threads and event loop take the GIL from the simulation
        # (libsumo's step holds it): the statistical profiler samples every 10 ms, the
        # GIL monitor every 1 ms, the tick every 20 ms, the memory monitor every 100 ms
        # and the system monitor every 500 ms; none of them is needed for a study
        # (bench/bench_engine.py: +20 % a simulation with them, +2-6 % without)
        "distributed.worker.profile.enabled": False,
        "distributed.admin.system-monitor.gil.enabled": False,
        "distributed.admin.tick.interval": "1s",
        "distributed.worker.memory.monitor-interval": "5s",
        "distributed.admin.system-monitor.interval": "5s",
    }


@contextlib.contextmanager
def _sigint_handled_by(handler):
    """SIGINT handled by ``handler`` while in it, in the main thread (elsewhere, where
    Python sets no signal handlers, nothing changes); the previous handler after."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGINT, handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


class _Noted(list):
    """The SIGINTs noted; while :attr:`held` they only are noted, and the code that held
    them raises KeyboardInterrupt after its critical part (a finished run's outcome and
    its storing happen together or not at all)."""

    held = False


@contextlib.contextmanager
def _sigint_noted():
    """While in it, a SIGINT raises KeyboardInterrupt as Python's own handler does, and
    is also noted in the list it yields: Python ignores an exception raised inside a
    garbage-collection callback (distributed has one), so a Ctrl-C that arrives there
    would otherwise be lost and the runs go on (seen once in CI). Outside the main
    thread the list stays empty."""
    noted = _Noted()

    def on_sigint(signum, frame):
        noted.append(signum)
        if not noted.held:
            raise KeyboardInterrupt

    with _sigint_handled_by(on_sigint):
        yield noted


@contextlib.contextmanager
def _sigint_ignored_by_children():
    """Start the worker processes with SIGINT ignored (inherited through exec).

    A Ctrl-C on a terminal goes to the whole process group: the workers would each
    print a KeyboardInterrupt traceback, and a simulation would stop half-way. This
    process alone handles it (cancelling the runs); the workers are closed with the
    cluster. Ctrl-C is ignored during the few seconds the workers take to start.
    """
    with _sigint_handled_by(signal.SIG_IGN):
        yield


class Engine:
    """Run tasks on Dask: a local cluster of ``jobs`` processes, or ``scheduler``.

    Parameters
    ----------
    jobs : int
        Worker processes of the local cluster (ignored with a scheduler).
    scheduler : str, optional
        Address of an existing Dask scheduler (default: ``DASK_SCHEDULER_ADDRESS``).
    progress : bool or None
        The bar of finished runs: shown, never, or only on a terminal (None).
    """

    def __init__(self, jobs: int = 1, scheduler: str | None = None,
                 progress: bool | None = None):
        if not isinstance(jobs, int) or jobs < 1:
            raise UserError(f"--jobs must be at least 1, got {jobs}")
        self.jobs = jobs
        self.address = scheduler_address(scheduler)
        self.progress = progress
        self.interrupted = False
        self._cluster = None
        self._client = None
        self._config = None

    # -- life cycle
    def __enter__(self) -> "Engine":
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _start(self, n_tasks: int):
        if self._client is not None:
            return self._client
        import dask
        from distributed import Client, LocalCluster

        self._config = dask.config.set(_quiet_dask())
        self._config.__enter__()
        if self.address:
            try:
                self._client = Client(self.address)
            except (OSError, TimeoutError) as exc:
                raise UserError(f"cannot reach the Dask scheduler at {self.address}: {exc}") from None
            log.info("running on the Dask cluster at %s", self.address)
        else:
            n = max(1, min(self.jobs, n_tasks))
            with _sigint_ignored_by_children():
                self._cluster = LocalCluster(n_workers=n, threads_per_worker=1, processes=True,
                                             dashboard_address=":0", memory_limit=0,
                                             scheduler_port=0, silence_logs=logging.ERROR)
            self._client = Client(self._cluster)
            log.debug("local Dask cluster of %d worker processes", n)
        return self._client

    def close(self) -> None:
        with contextlib.suppress(Exception):
            if self._client is not None:
                self._client.close()
        with contextlib.suppress(Exception):
            if self._cluster is not None:
                self._cluster.close()
        self._client = self._cluster = None
        if self._config is not None:
            self._config.__exit__(None, None, None)
            self._config = None

    # -- running
    def run(self, fn, tasks, *, labels=None, on_result=None, done: int = 0) -> list[Outcome]:
        """Run ``fn(task)`` for every task; return the outcomes in the tasks' order.

        Parameters
        ----------
        fn : callable
            A module-level function (the workers import it by name).
        tasks : sequence
            Picklable arguments, one simulation each.
        labels : sequence of str, optional
            A name per task for the log (default: its index).
        on_result : callable, optional
            ``on_result(outcome)`` in this process as each task finishes, in the order
            they finish (e.g. to store the result at once).
        done : int
            Runs finished before (a resumed study), for the bar.

        Returns
        -------
        list of Outcome
            Only the tasks that finished (all of them unless :attr:`interrupted`).
        """
        tasks = list(tasks)
        labels = list(labels) if labels is not None else [str(i) for i in range(len(tasks))]
        self.interrupted = False
        outcomes: dict[int, Outcome] = {}
        progress = bar(len(tasks) + done, unit="run", progress=self.progress, initial=done,
                       desc="runs")
        in_flight: set = set()
        logs_above_bar = contextlib.nullcontext()
        stack = contextlib.ExitStack()
        if not progress.disable:  # log lines go above the bar instead of through it
            from tqdm.contrib.logging import logging_redirect_tqdm
            from tqdm.std import tqdm

            logs_above_bar = logging_redirect_tqdm(tqdm_class=tqdm)
        try:
            logs_above_bar.__enter__()
            if not tasks:
                return []
            from distributed import as_completed

            client = self._start(len(tasks))
            waiting = iter(enumerate(tasks))
            finished = as_completed()

            def submit_more():
                # no more tasks out than worker threads: a task waits here, not queued in
                # a worker, so that a worker's death fails only the task it was running
                capacity = max(1, sum(client.nthreads().values()))
                while len(in_flight) < capacity:
                    item = next(waiting, None)
                    if item is None:
                        return
                    i, t = item
                    f = client.submit(_call, fn, i, t, pure=False,
                                      key=f"roadload-run-{i}-{os.urandom(4).hex()}")
                    in_flight.add(f)
                    finished.add(f)

            submit_more()
            failed = 0
            sigint = stack.enter_context(_sigint_noted())
            for future in finished:
                in_flight.discard(future)
                outcome = self._outcome(future)
                sigint.held = True  # a Ctrl-C now: after the outcome is kept and handed on
                try:
                    if on_result is not None:
                        on_result(outcome)
                    outcomes[outcome.index] = outcome
                finally:
                    sigint.held = False
                for level, text in outcome.messages:
                    log.log(level, "run %s: %s", labels[outcome.index], text)
                if not outcome.ok:
                    failed += 1
                    log.debug("run %s failed: %s", labels[outcome.index], outcome.error)
                progress.update(1)
                if failed:
                    progress.set_postfix_str(f"{failed} failed", refresh=False)
                if sigint:  # a Ctrl-C whose KeyboardInterrupt was swallowed (_sigint_noted)
                    raise KeyboardInterrupt
                submit_more()
            if sigint:
                raise KeyboardInterrupt
        except KeyboardInterrupt:
            self.interrupted = True
            # closing the cluster now breaks its connections: nothing of that is news
            for name in ("distributed", "tornado"):
                logging.getLogger(name).setLevel(logging.CRITICAL)
            with contextlib.suppress(Exception):
                if in_flight:
                    self._client.cancel(list(in_flight))
            log.warning("interrupted: %d of %d runs finished, %d cancelled", len(outcomes),
                        len(tasks), len(tasks) - len(outcomes))
        finally:
            stack.close()
            progress.close()
            logs_above_bar.__exit__(None, None, None)
        return [outcomes[i] for i in sorted(outcomes)]

    @staticmethod
    def _outcome(future) -> Outcome:
        from distributed.scheduler import KilledWorker

        index = int(future.key.split("-")[2])
        try:
            return future.result()
        except KilledWorker:
            return Outcome(index, False, error=WORKER_DIED)
        except Exception as exc:  # noqa: BLE001 - e.g. the task could not be unpickled
            return Outcome(index, False, error=f"{type(exc).__name__}: {exc}")
