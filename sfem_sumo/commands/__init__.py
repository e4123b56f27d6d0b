"""Subcommands of the ``sfem-sumo`` CLI, one module each."""
