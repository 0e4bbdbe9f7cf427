"""The ``roadload`` command line: one entry point with sub-commands.

Each sub-command lives in its own module ``roadload.cli.<name>`` with two
functions, sumolib-style:

    add_arguments(parser)   # argparse.ArgumentParser of the sub-command
    main(options) -> int    # run it; returns the exit code

A :class:`roadload.errors.UserError` anywhere becomes one line on stderr and exit code 2;
Ctrl-C exits with 130. Other exceptions are bugs and keep their tracebacks.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib
import logging
import sys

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
    parser.add_argument("--version", action="version", version=f"sumo-roadload {__version__}")
    parser.add_argument("-v", "--verbose", action="store_true", help="log more detail")
    parser.add_argument("-q", "--quiet", action="store_true", help="only warnings and errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, (module_name, help_) in COMMANDS.items():
        p = sub.add_parser(name, help=help_, description=help_)
        if name == command:
            module = importlib.import_module(module_name)
            module.add_arguments(p)
            p.set_defaults(_module=module)
    return parser


def _command_of(args) -> str | None:
    """The sub-command named in ``args``: the first word that is not an option (the
    top-level options take no values)."""
    for a in args:
        if not a.startswith("-"):
            return a if a in COMMANDS else None
    return None


def get_options(args=None) -> argparse.Namespace:
    args = sys.argv[1:] if args is None else [str(a) for a in args]
    return get_parser(_command_of(args)).parse_args(args)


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


def main(args=None) -> int:
    options = get_options(args)
    with _logging_to_stderr(options):
        if not options.command:
            get_parser().print_help()
            return 2
        keep_freed_memory()
        try:
            return int(options._module.main(options) or 0)
        except UserError as exc:
            print(f"roadload: error: {exc}", file=sys.stderr)
            return 2
        except KeyboardInterrupt:
            print("roadload: interrupted", file=sys.stderr)
            return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
