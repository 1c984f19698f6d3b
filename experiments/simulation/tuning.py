"""Process-level tuning for the array-heavy run loop.

Fleet-sized temporaries (80 kB for 10 000 aircraft) sit just under glibc's mmap threshold, and
glibc trims the freed top of the heap back to the OS after each operation, so every NumPy
temporary page-faults its memory in again: measured here, six chained array operations cost
180 us instead of 42 us. Raising the trim threshold and top pad keeps that memory in the process.
A no-op where the C library is not glibc.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import functools

_M_TRIM_THRESHOLD, _M_TOP_PAD = -1, -2


@functools.cache
def keep_heap_memory(trim_threshold: int = 256 << 20, top_pad: int = 16 << 20) -> bool:
    """Ask glibc to keep freed heap memory; True when it took effect."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
    except (OSError, AttributeError):
        return False
    return bool(mallopt(_M_TRIM_THRESHOLD, trim_threshold)) and bool(mallopt(_M_TOP_PAD, top_pad))
