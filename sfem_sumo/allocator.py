"""Keep freed memory in the process, so large arrays do not pay page faults every tick.

The live loop allocates a few arrays of megabytes every tick (a 5,000-agent tick draws 20 × 5,000 ×
12 × 2 float32 samples, 9.6 MB) and frees those of twelve ticks before. glibc's ``malloc``
serves such blocks with fresh ``mmap`` pages and returns them to the system on ``free``, so
every tick faults its arrays in again, page by page. On the development machine a fault costs
about 4 µs: 2,300 faults (9.6 MB) took the sampling of a 5,000-agent tick from 12 ms to 20 ms
(``resource.getrusage`` minor faults counted around the call). With :func:`retain_freed_memory`
large blocks come from the heap and freed ones are reused, with no faults once the loop's working
set has been touched.

The price: the process keeps the memory of its largest working set (its resident size does not
shrink after a peak). It is a process-wide setting, so only the command line applies it
(:func:`sfem_sumo.cli.main`); programs embedding the plugin may call it themselves.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import sys

#: ``mallopt`` parameters (glibc's ``malloc.h``)
_M_TRIM_THRESHOLD = -1
_M_MMAP_THRESHOLD = -3
#: blocks up to this size come from the heap instead of fresh ``mmap`` pages
HEAP_BLOCKS_UP_TO = 1 << 30  # 1 GiB
#: free memory at the top of the heap kept instead of returned to the system
KEEP_FREE_UP_TO = 1 << 30


def retain_freed_memory() -> bool:
    """Tell glibc's allocator to serve large blocks from the heap and keep freed memory.

    Returns True when applied; False where the C library is not glibc (macOS, Windows, musl):
    nothing is changed there."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    ok = mallopt(_M_MMAP_THRESHOLD, HEAP_BLOCKS_UP_TO) == 1
    return mallopt(_M_TRIM_THRESHOLD, KEEP_FREE_UP_TO) == 1 and ok
