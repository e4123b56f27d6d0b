"""The command line's parsers: each command's ``--help`` description is its module's docstring."""

from __future__ import annotations

import importlib

from sfem_sumo.cli import COMMAND_MODULES, build_parser
from sfem_sumo.commands import description_of


def _commands():
    parser = build_parser()
    return next(a for a in parser._actions if a.dest == "command").choices


def test_description_of_drops_the_summary_line_and_folds_white_space():
    doc = "``sfem-sumo x A``: the summary.\n\nThe  first line\nand the second.\n"
    assert description_of(doc) == "The first line and the second."
    assert description_of("``sfem-sumo x``: only a summary.") is None
    assert description_of("No summary line.\n\nSecond  paragraph.") == "No summary line. Second paragraph."
    assert description_of(None) is None  # python -OO


def test_each_command_describes_itself_with_its_module_docstring():
    commands = _commands()
    for name in COMMAND_MODULES:
        module = importlib.import_module(name)
        parser = commands[name.rsplit(".", 1)[1].replace("_", "-")]
        if name.endswith((".sdd", ".tables")):  # their subcommands carry the descriptions
            continue
        assert parser.description == description_of(module.__doc__), name


def test_report_names_the_status_it_writes():
    from sfem_sumo.run_folder import STATUS_RECOVERED

    assert f"status '{STATUS_RECOVERED}'" in _commands()["report"].description
