"""The ``roadload`` command line: one entry point with sub-commands.

Each sub-command lives in its own module ``roadload.cli.<name>`` with two
functions, sumolib-style:

    add_arguments(parser)   # argparse.ArgumentParser of the sub-command
    main(options) -> int    # run it; returns the exit code

A :class:`roadload.errors.UserError` anywhere becomes one line on stderr and exit code 2;
Ctrl-C exits with 130. Other exceptions are bugs and keep their tracebacks.

The global flags (``--version``, ``-v``, ``-q``) go before or after the sub-command.
Everything after the first ``--`` is SUMO's (``roadload run CFG -- --time-to-teleport
100``): it is handed to the sub-command as ``options.sumo_args``, for those whose module
sets ``SUMO_OPTIONS = True`` (the commands that start SUMO); the others refuse it. SIGINT
stops every command, also one started with SIGINT ignored (:func:`_sigint_stops_the_command`).
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import logging
import signal
import sys
import threading

from roadload import __version__
from roadload.errors import UserError
from roadload.sim.perf import keep_freed_memory

#: name -> (module, one-line help).
COMMANDS = {
    "run": ("roadload.cli.run", "run a SUMO scenario with the road-load model in the loop"),
    "fcd": ("roadload.cli.fcd", "compute energy reports from a SUMO FCD output file"),
    "cycle": ("roadload.cli.cycle", "run the road-load model over drive cycles"),
    "range": ("roadload.cli.range_", "driving range against grade or per cycle"),
    "profile": ("roadload.cli.profile", "estimate the road surface from an elevation profile"),
    "build": ("roadload.cli.build", "build a SUMO network with elevation on its lanes"),
    "compare": ("roadload.cli.compare", "eco-routes against shortest routes in traffic"),
    "sweep": ("roadload.cli.sweep", "a parameter study over vTypes, settings, demand, seeds"),
    "vehicles": ("roadload.cli.vehicles", "list and check vehicle presets and vType files"),
}


def get_parser(command: str | None = None) -> argparse.ArgumentParser:
    """The parser of the ``roadload`` command.

    Every sub-command is listed (with its help text from :data:`COMMANDS`), but only
    ``command``'s module is imported and given its arguments: a sub-command's module
    imports what it runs, and ``roadload run`` should not pay for the modules of all
    the others. ``command=None`` (``roadload --help``) imports none.
    """
    parser = argparse.ArgumentParser(
        prog="roadload",
        description="Road-load energy model for electric vehicles in SUMO traffic simulations.")
    _global_flags(parser, None)
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module_name, help_) in COMMANDS.items():
        p = sub.add_parser(name, help=help_, description=help_)
        if name == command:
            _global_flags(p, argparse.SUPPRESS)
            module = importlib.import_module(module_name)
            module.add_arguments(p)
            p.set_defaults(_module=module)
            if getattr(module, "SUMO_OPTIONS", False):
                p.epilog = " ".join(filter(None, (p.epilog, SUMO_OPTIONS_HELP, SIGINT_HELP)))
    return parser


def _global_flags(parser, default) -> None:
    """``--version``, ``-v`` and ``-q`` on the top-level parser and again on the
    sub-command's, so that they work after it too (the sub-command's default is
    SUPPRESS: it leaves a flag given before the sub-command as it is)."""
    kw = {} if default is None else {"default": default}
    parser.add_argument("--version", action="version", version=f"sumo-roadload {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log more detail", **kw)
    parser.add_argument("-q", "--quiet", action="store_true", help="only warnings and errors",
                        **kw)


#: What a command's --help says about the options after ``--``.
SUMO_OPTIONS_HELP = ("Options after -- are SUMO's, as on sumo's command line (e.g. -- "
                     "--time-to-teleport 100 --step-length 0.5); SUMO checks them, before "
                     "any simulation runs.")


#: What a command's --help says about SIGINT (README, "A tour").
SIGINT_HELP = ("Ctrl-C (SIGINT) stops it cleanly and keeps what is done, also when it was "
               "started with SIGINT ignored (a background job of a script): kill -INT PID "
               "stops a background run as Ctrl-C does.")


@contextlib.contextmanager
def _sigint_stops_the_command():
    """SIGINT raises KeyboardInterrupt while the command runs, also in a process that
    was started with SIGINT ignored (a background job of a non-interactive shell
    inherits SIG_IGN, and Python then installs no handler): every command stops on it
    as on a Ctrl-C, keeping what is done (``run``'s partial report, ``compare``'s and
    ``sweep``'s finished runs). Outside the main thread nothing changes."""
    if (threading.current_thread() is not threading.main_thread()
            or signal.getsignal(signal.SIGINT) is not signal.SIG_IGN):
        yield
        return
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        yield
    finally:
        signal.signal(signal.SIGINT, previous)


def split_sumo_args(args: list[str]) -> tuple[list[str], list[str]]:
    """``roadload``'s arguments and SUMO's: those after the first ``--``."""
    if "--" in args:
        i = args.index("--")
        return args[:i], args[i + 1:]
    return args, []


def _command_of(args) -> str | None:
    """The sub-command named in ``args``: the first word that is not an option (the
    top-level options take no values)."""
    for a in args:
        if not a.startswith("-"):
            return a if a in COMMANDS else None
    return None


def get_options(args=None) -> argparse.Namespace:
    args = sys.argv[1:] if args is None else [str(a) for a in args]
    args, sumo_args = split_sumo_args(args)
    options = get_parser(_command_of(args)).parse_args(args)
    options.sumo_args = tuple(sumo_args)
    return options


@contextlib.contextmanager
def _logging_to_stderr(options):
    """The command's messages on stderr as ``roadload: LEVEL: message`` (INFO; DEBUG with
    ``-v``, WARNING with ``-q``), for as long as the command runs: the root logger's
    handlers and level are put back afterwards, so that ``main()`` called within a
    process (the tests, a notebook) leaves no handler bound to a stream that is gone."""
    level = logging.INFO
    if getattr(options, "verbose", False):
        level = logging.DEBUG
    elif getattr(options, "quiet", False):
        level = logging.WARNING
    root = logging.getLogger()
    saved = root.handlers[:], root.level
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("roadload: %(levelname)s: %(message)s"))
    root.handlers[:] = [handler]
    root.setLevel(level)
    try:
        yield
    finally:
        root.handlers[:] = saved[0]
        root.setLevel(saved[1])


def _run_command(options) -> int:
    if options.sumo_args and not getattr(options._module, "SUMO_OPTIONS", False):
        raise UserError(f"roadload {options.command} starts no SUMO: it takes no SUMO "
                        f"options after '--' (got {' '.join(options.sumo_args)})")
    return int(options._module.main(options) or 0)


def main(args=None) -> int:
    options = get_options(args)
    with _logging_to_stderr(options):
        if not options.command:
            get_parser().print_help()
            return 2
        keep_freed_memory()
        try:
            with _sigint_stops_the_command():
                return _run_command(options)
        except UserError as exc:
            print(f"roadload: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print("roadload: interrupted", file=sys.stderr)
            return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
