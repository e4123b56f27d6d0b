"""Where the shipped files are: the default SUMO checkpoint (and its card) and the bundled scenarios.

Two layouts, one answer:

- a source checkout (``pip install -e .`` or running from the repository): ``model/`` and
  ``sumo_scenarios/`` beside the ``sfem_sumo`` package;
- an installed wheel (``pip install .`` / ``pip install sfem-sumo-*.whl``): the build copies
  ``model/sfem_gcn_sumo.pt``, ``model/sfem_gcn_sumo.md`` and ``sumo_scenarios/`` into the
  package as ``sfem_sumo/_bundled/model/`` and ``sfem_sumo/_bundled/scenarios/`` (``setup.py``,
  ``build_py``), taking whatever files are there at build time.

The checkout wins when both exist, so a retrained ``model/sfem_gcn_sumo.pt`` is used at once.
``$SFEM_SUMO_CHECKPOINT`` overrides the default checkpoint.
"""

from __future__ import annotations

import os
from pathlib import Path

DEFAULT_CHECKPOINT_NAME = "sfem_gcn_sumo.pt"
BUNDLED = "_bundled"  # folder inside the installed package


def _package_dir() -> Path:
    return Path(__file__).resolve().parent


def _candidates(checkout: str, bundled: str) -> list[Path]:
    """The checkout's path first, then the installed package's."""
    pkg = _package_dir()
    return [pkg.parent / checkout, pkg / BUNDLED / bundled]


def _first(paths: list[Path]) -> Path:
    return next((p for p in paths if p.exists()), paths[0])


def default_checkpoint() -> Path:
    """``$SFEM_SUMO_CHECKPOINT`` when set, else the shipped SUMO checkpoint ``sfem_gcn_sumo.pt``.

    Returns the checkout's ``model/sfem_gcn_sumo.pt`` when neither it nor the installed copy
    exists (the caller reports the missing file).
    """
    env = os.environ.get("SFEM_SUMO_CHECKPOINT")
    if env:
        return Path(env)
    return _first(_candidates(f"model/{DEFAULT_CHECKPOINT_NAME}", f"model/{DEFAULT_CHECKPOINT_NAME}"))


def model_card() -> Path:
    """The default checkpoint's model card (``sfem_gcn_sumo.md``)."""
    return _first(_candidates("model/sfem_gcn_sumo.md", "model/sfem_gcn_sumo.md"))


def scenarios_dir() -> Path:
    """The folder of the bundled scenarios (one sub-folder per scenario)."""
    return _first(_candidates("sumo_scenarios", "scenarios"))


def bundled_scenarios() -> dict[str, Path]:
    """Name -> ``.sumocfg`` of every bundled scenario, sorted by name."""
    root = scenarios_dir()
    found = sorted(root.glob("*/*.sumocfg")) if root.is_dir() else []
    return {p.stem: p for p in found}
