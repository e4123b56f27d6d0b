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


def _on_sigterm(signum, frame):  # noqa: ARG001 - SIGTERM is handled like Ctrl-C (exit 143)
    raise Terminated()


def main(argv: list[str] | None = None) -> int:
    import signal
    import threading

    from sfem_sumo.allocator import retain_freed_memory

    retain_freed_memory()  # large arrays reused instead of faulted in again every tick / batch
    main_thread = threading.current_thread() is threading.main_thread()
    previous = signal.signal(signal.SIGTERM, _on_sigterm) if main_thread else None
    try:
        return _main(argv)
    finally:
        if main_thread:
            signal.signal(signal.SIGTERM, previous)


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
    except Terminated:
        print("sfem-sumo: terminated (SIGTERM)", file=sys.stderr)
        return Terminated.exit_code
    except KeyboardInterrupt:
        print("sfem-sumo: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # output piped into `head` and the like: stop quietly, as Unix tools do
        import os

        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # the interpreter's final flush must not fail again
        return 141


if __name__ == "__main__":
    sys.exit(main())
