"""Subcommands of the ``sfem-sumo`` CLI, one module each, and what their parsers share.

Each module's ``add_parser(subparsers)`` registers its command with :func:`add_command` (the
parser and the function it runs) and adds its options; an option that several commands take
with the same meaning is added by one function here, so that it reads and parses the same in
each of them.
"""

from __future__ import annotations

import argparse
import re
from collections.abc import Callable

#: how ``--seeds`` is written (parsed by :func:`sfem_sumo.generate.parse_seeds`)
SEEDS_HELP = "A:B for seeds A..B-1, or a list 1,5,7"

#: the ``--address`` of a command that runs on a Ray cluster
RAY_ADDRESS_HELP = "Ray cluster address (auto, HOST:6379, ray://HOST:10001); default: a Ray instance started here"


def add_command(subparsers, name: str, run: Callable[[argparse.Namespace], int], help: str,
                doc: str | None = None) -> argparse.ArgumentParser:
    """Register the subcommand ``name``: its parser, whose ``func`` is ``run`` (the parsed
    arguments in, the exit code out). Returns the parser, for the command's options.

    ``doc`` is the command module's docstring (``doc=__doc__``): its text after the summary line
    is the command's ``--help`` description (see :func:`description_of`), so that the prose is
    written once, where a reader of the module finds it."""
    p = subparsers.add_parser(name, help=help, description=description_of(doc))
    p.set_defaults(func=run)
    return p


def description_of(doc: str | None) -> str | None:
    """A command module's docstring as its ``--help`` description: without its first paragraph
    where that is the summary line (it starts with the command, ``sfem-sumo NAME``), white space
    folded (argparse rewraps it anyway); ``None`` where nothing is left (or ``python -OO`` dropped
    the docstring)."""
    if not doc:
        return None
    first, *rest = re.split(r"\n[ \t]*\n", doc.strip(), maxsplit=1)
    text = " ".join((" ".join(rest) if first.startswith("``sfem-sumo") else doc).split())
    return text or None


def add_seeds(p: argparse.ArgumentParser, note: str = "", **kwargs) -> None:
    """``--seeds A:B`` or ``--seeds 1,5,7``; ``note`` ends the help (e.g. the default)."""
    p.add_argument("--seeds", help=SEEDS_HELP + note, **kwargs)


def add_duration(p: argparse.ArgumentParser, help: str) -> None:
    """``--duration SECONDS``: simulated seconds, positive; default ``None`` (the config's)."""
    from sfem_sumo.commands import validate

    p.add_argument("--duration", type=validate.positive, default=None, metavar="SECONDS", help=help)


def add_ray(p: argparse.ArgumentParser, engine_help: str) -> None:
    """``--engine local|ray`` and the Ray cluster's ``--address``."""
    p.add_argument("--engine", choices=("local", "ray"), default="local", help=engine_help)
    p.add_argument("--address", default=None, metavar="ADDR", help=RAY_ADDRESS_HELP)


def add_no_progress(p: argparse.ArgumentParser) -> None:
    """``--no-progress``: no progress bar."""
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
