"""sfem_sumo.allocator: freed large blocks are reused without page faults."""

from __future__ import annotations

import subprocess
import sys

import pytest

PROBE = """
import resource, sys
import numpy as np
from sfem_sumo.allocator import retain_freed_memory
applied = retain_freed_memory()
a = np.ones(5_000_000, np.float32); del a  # 20 MB touched once, freed
before = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
b = np.ones(5_000_000, np.float32)  # the same size again
print(int(applied), resource.getrusage(resource.RUSAGE_SELF).ru_minflt - before)
"""


@pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt: Linux only")
def test_freed_blocks_are_reused_without_faults():
    out = subprocess.run([sys.executable, "-c", PROBE], capture_output=True, text=True, check=True).stdout.split()
    applied, faults = int(out[0]), int(out[1])
    if not applied:
        pytest.skip("the C library is not glibc")
    assert faults < 50  # 20 MB in 4 KiB pages would be ~4,900 faults
