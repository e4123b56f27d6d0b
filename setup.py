"""Build hook: ship the default SUMO checkpoint, its card and the bundled scenarios in the wheel.

Everything else is in pyproject.toml. ``build_py`` copies, at build time, whatever files are in
``model/`` (``sfem_gcn_sumo.pt``, ``sfem_gcn_sumo.md``) and ``sumo_scenarios/`` into the built
package as ``sfem_sumo/_bundled/`` (see ``sfem_sumo/resources.py``). The repository keeps one copy
of each file; an editable install reads them from the checkout and copies nothing.
"""

from __future__ import annotations

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent
MODEL_FILES = ("sfem_gcn_sumo.pt", "sfem_gcn_sumo.md")
SCENARIO_SUFFIXES = (".sumocfg", ".xml")


def bundled_files() -> list[tuple[Path, str]]:
    """(source, destination relative to the package) of every shipped data file."""
    out = [(ROOT / "model" / name, f"_bundled/model/{name}") for name in MODEL_FILES]
    for path in sorted((ROOT / "sumo_scenarios").rglob("*")):
        if path.is_file() and path.suffix in SCENARIO_SUFFIXES:
            rel = path.relative_to(ROOT / "sumo_scenarios").as_posix()
            out.append((path, f"_bundled/scenarios/{rel}"))
    return out


class BuildWithData(build_py):
    """``build_py`` plus the shipped model and scenarios (not in editable mode)."""

    def run(self):
        super().run()
        if getattr(self, "editable_mode", False):
            return
        for src, rel in bundled_files():
            if not src.is_file():
                raise FileNotFoundError(f"{src}: shipped with the package but missing")
            dest = Path(self.build_lib) / "sfem_sumo" / rel
            dest.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src, dest)


setup(cmdclass={"build_py": BuildWithData})
