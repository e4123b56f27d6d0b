"""Import a module of this repository as it was at a git revision (for benchmarks that compare
the current code with an earlier one in one process)."""

from __future__ import annotations

import importlib.util
import os
import subprocess
import sys
import tempfile
from pathlib import Path
from types import ModuleType

REPO = Path(__file__).resolve().parents[2]


def module_at(rev: str, path: str) -> ModuleType:
    """The file ``path`` (relative to the repository root) at git revision ``rev``, imported
    under its own module name (``<stem>_<rev>``); its imports resolve against the current tree."""
    source = subprocess.run(["git", "-C", str(REPO), "show", f"{rev}:{path}"],
                            check=True, capture_output=True, text=True).stdout
    with tempfile.NamedTemporaryFile("w", suffix=".py", delete=False) as fh:
        fh.write(source)
    try:
        spec = importlib.util.spec_from_file_location(f"{Path(path).stem}_{rev}", fh.name)
        module = importlib.util.module_from_spec(spec)
        sys.modules[spec.name] = module  # dataclasses look their module up
        spec.loader.exec_module(module)
    finally:
        os.unlink(fh.name)
    return module
