"""The ``sfem-sumo`` command line: parse arguments, call library code, map errors to exit codes.

Each subcommand lives in its own module under ``sfem_sumo/commands/`` with a function
``add_parser(subparsers)`` that registers it and sets ``func`` (called with the parsed args,
returns an exit code). User mistakes raise :class:`~sfem_sumo.errors.UserError` and end as one
line on stderr with exit code 2; Ctrl-C ends with 130.
"""

from __future__ import annotations

import argparse
import importlib
import sys

from sfem_sumo import __version__
from sfem_sumo.errors import Terminated, UserError

#: Subcommand modules, in the order ``--help`` lists them.
COMMAND_MODULES = (
    "sfem_sumo.commands.run",
    "sfem_sumo.commands.generate",
    "sfem_sumo.commands.sweep",
    "sfem_sumo.commands.synth",
    "sfem_sumo.commands.train",
    "sfem_sumo.commands.evaluate",
    "sfem_sumo.commands.calibrate",
    "sfem_sumo.commands.sdd",
    "sfem_sumo.commands.report",
    "sfem_sumo.commands.tables",
    "sfem_sumo.commands.road_data",
    "sfem_sumo.commands.train_road",
)


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # one line, exit 2, as argparse does, but without usage spam
        self.exit(2, f"sfem-sumo: error: {message} (see '{self.prog} --help')\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="sfem-sumo", description=__doc__.splitlines()[0])
    parser.add_argument("--version", action="version", version=f"sfem-sumo {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for name in COMMAND_MODULES:
        try:
            module = importlib.import_module(name)
        except ModuleNotFoundError as exc:
            if exc.name == name:  # a command not built yet
                continue
            raise
        module.add_parser(sub)
    return parser


#: options whose value may start with "-" (a list of numbers such as ``--region -50,-50,50,50``)
_NUMBER_LIST_OPTIONS = ("--region", "--cv-noise")


def _join_number_lists(argv: list[str]) -> list[str]:
    """``["--region", "-50,-50,50,50"]`` -> ``["--region=-50,-50,50,50"]``: argparse would read a
    value starting with "-" as an option."""
    out: list[str] = []
    i = 0
    while i < len(argv):
        if argv[i] in _NUMBER_LIST_OPTIONS and i + 1 < len(argv) and argv[i + 1][:1] == "-" and "," in argv[i + 1]:
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


def _on_stop_signal(signum, frame):  # noqa: ARG001 - SIGTERM, SIGHUP, SIGQUIT: like Ctrl-C, exit 128+N
    from sfem_sumo.run_folder import stop_exception

    raise stop_exception(signum)


def main(argv: list[str] | None = None) -> int:
    import signal
    import threading

    from sfem_sumo.allocator import retain_freed_memory

    retain_freed_memory()  # large arrays reused instead of faulted in again every tick / batch
    from sfem_sumo.run_folder import STOP_SIGNALS

    main_thread = threading.current_thread() is threading.main_thread()
    others = [s for s in STOP_SIGNALS if s != signal.SIGINT] if main_thread else []
    previous = {s: signal.signal(s, _on_stop_signal) for s in others}
    try:
        return _main(argv)
    finally:
        for s, handler in previous.items():
            signal.signal(s, handler)


def _main(argv: list[str] | None) -> int:
    try:
        parser = build_parser()  # imports the commands: Ctrl-C may land here too
        args = parser.parse_args(_join_number_lists(list(sys.argv[1:] if argv is None else argv)))
        if not getattr(args, "func", None):
            parser.print_help()
            return 2
        code = int(args.func(args) or 0)
        sys.stdout.flush()  # a reader that went away fails here, inside the handlers below
        return code
    except UserError as exc:
        print(f"sfem-sumo: error: {exc}", file=sys.stderr)
        return 2
    except Terminated as exc:
        _say(f"sfem-sumo: terminated ({exc.signal_name})")
        return exc.exit_code
    except KeyboardInterrupt:
        _say("sfem-sumo: interrupted")
        return 130
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly, as Unix tools do
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # the interpreter's final flush must not fail again
        return 141


def _say(line: str) -> None:
    """A last line on stderr; after SIGHUP there may be no terminal to take it."""
    try:
        print(line, file=sys.stderr, flush=True)
    except OSError:
        pass


if __name__ == "__main__":
    sys.exit(main())
