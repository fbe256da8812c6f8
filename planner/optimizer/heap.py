"""Keep freed memory in the process heap while whole sequences are solved.

A whole-sequence confirmation (a KKT system of thousands of rows) allocates and frees its
factorisation's workspace, megabytes, at every Ipopt iteration. glibc serves blocks of that size
with ``mmap`` and returns them with ``munmap`` on free, so every iteration touches fresh pages
and page faults take a share of the solve (benchmarks/confirmation.py's ``plain_malloc``).
Raising glibc's mmap and trim thresholds keeps those blocks in the heap, so the second iteration
reuses the first one's pages. Arithmetic is untouched: the solves return the same iterates bit
for bit.

Transitions (a few hundred rows) allocate below glibc's thresholds already, so data generation
gains nothing and never calls this. ``DYNCONTACT_KEEP_MALLOC=1`` leaves the allocator as it is.
"""

from __future__ import annotations

import ctypes
import os

#: glibc's mallopt parameters (malloc.h)
M_TRIM_THRESHOLD, M_MMAP_THRESHOLD = -1, -3
#: blocks below this size [bytes] come from the heap, not from mmap (glibc: 128 KiB, rising to at
#: most 32 MiB as blocks are freed)
MMAP_THRESHOLD = 64 << 20
#: free memory [bytes] at the heap's top that is kept rather than returned to the system
TRIM_THRESHOLD = 128 << 20

_done: bool | None = None


def keep_freed_memory() -> bool:
    """Raise glibc's mmap and trim thresholds once per process (later calls do nothing).

    Returns:
        True where the thresholds are set (glibc), False where the allocator was left as it is
        (another C library, or ``DYNCONTACT_KEEP_MALLOC=1``).
    """
    global _done
    if _done is None:
        _done = False
        if os.environ.get("DYNCONTACT_KEEP_MALLOC", "") not in ("", "0"):
            return False
        try:  # the process's own symbols: glibc's where it is the C library (no ldconfig call)
            mallopt = getattr(ctypes.CDLL(None), "mallopt", None)
        except (OSError, TypeError):
            mallopt = None
        if mallopt is not None:
            ok_mmap = mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD) == 1
            ok_trim = mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD) == 1
            _done = ok_mmap and ok_trim
    return _done
