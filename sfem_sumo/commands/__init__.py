"""Subcommands of the ``sfem-sumo`` CLI, one module each, and what their parsers share.

Each module's ``add_parser(subparsers)`` registers its command with :func:`add_command` (the
parser and the function it runs) and adds its options; an option that several commands take
with the same meaning is added by one function here, so that it reads and parses the same in
each of them.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable

#: how ``--seeds`` is written (parsed by :func:`sfem_sumo.generate.parse_seeds`)
SEEDS_HELP = "A:B for seeds A..B-1, or a list 1,5,7"

#: the ``--address`` of a command that runs on a Ray cluster
RAY_ADDRESS_HELP = "Ray cluster address (auto, HOST:6379, ray://HOST:10001); default: a Ray instance started here"


def add_command(subparsers, name: str, run: Callable[[argparse.Namespace], int], help: str,
                description: str | None = None) -> argparse.ArgumentParser:
    """Register the subcommand ``name``: its parser, whose ``func`` is ``run`` (the parsed
    arguments in, the exit code out). Returns the parser, for the command's options."""
    p = subparsers.add_parser(name, help=help, description=description)
    p.set_defaults(func=run)
    return p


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
