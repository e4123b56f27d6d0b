"""Where SUMO lives: binaries and version, found from the ``sumo`` pip package.

The user's ``SUMO_HOME`` environment variable is not needed: the ``eclipse-sumo`` package knows
its own installation. When that package is missing, ``SUMO_HOME`` is used as a fallback.
"""

from __future__ import annotations

import os
import shutil
from pathlib import Path

from sfem_sumo.errors import UserError


def sumo_home() -> Path:
    """The SUMO installation directory (holds ``bin/`` and ``tools/``)."""
    try:
        import sumo  # the eclipse-sumo pip package; no simulator is started by importing it
    except ImportError:
        home = os.environ.get("SUMO_HOME")
        if not home:
            raise UserError(
                "SUMO not found: install the 'eclipse-sumo' package or set SUMO_HOME"
            ) from None
        return Path(home)
    return Path(sumo.SUMO_HOME)


def sumo_binary(name: str = "sumo") -> str:
    """Absolute path of a SUMO executable (``sumo``, ``sumo-gui``, ``netconvert``, ...)."""
    candidate = sumo_home() / "bin" / name
    if candidate.is_file():
        return str(candidate)
    found = shutil.which(name)
    if found:
        return found
    raise UserError(f"SUMO executable '{name}' not found in {sumo_home() / 'bin'} or on PATH")


def sumo_tools_dir() -> Path:
    """The ``tools/`` folder of the SUMO installation (``randomTrips.py`` etc.)."""
    return sumo_home() / "tools"


def sumo_version() -> str:
    """Version of the installed SUMO (the ``eclipse-sumo`` package), e.g. ``'1.28.0'``."""
    from importlib import metadata

    for dist in ("eclipse-sumo", "libsumo", "sumolib"):
        try:
            return metadata.version(dist)
        except metadata.PackageNotFoundError:
            continue
    return "unknown"
