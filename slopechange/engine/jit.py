"""Numba set-up shared by every engine module: where compiled kernels are cached, the
decorators, and the lock around parallel kernels. Every kernel is decorated with this
module's ``jit`` or ``parallel_jit``, so the cache folder is set before any kernel compiles."""

from __future__ import annotations

import hashlib
import os
import threading


def _user_cache_dir() -> str:
    base = os.environ.get("XDG_CACHE_HOME") or os.path.join(os.path.expanduser("~"), ".cache")
    return os.path.join(base, "slope_change", "numba")


def _engine_fingerprint() -> str:
    """Digest of the engine's sources. Numba checks only the timestamp of a kernel's own file,
    not of the kernels it calls from other files (nor a plugin update that keeps timestamps),
    so each version of the engine gets a cache folder of its own."""
    digest = hashlib.sha1()
    folder = os.path.dirname(os.path.abspath(__file__))
    for name in sorted(os.listdir(folder)):
        if name.endswith(".py"):
            with open(os.path.join(folder, name), "rb") as source:
                digest.update(source.read())
    return digest.hexdigest()[:16]


# The plugin folder may be read-only: numba caches its compiled kernels in the user cache
# (or where NUMBA_CACHE_DIR says), in a sub-folder per engine version.
os.environ.setdefault("NUMBA_CACHE_DIR", _user_cache_dir())

import numba  # noqa: E402

numba.config.CACHE_DIR = os.path.join(os.environ["NUMBA_CACHE_DIR"], _engine_fingerprint())

#: Numba's default (workqueue) threading layer is not safe for concurrent callers, and QGIS
#: may run two algorithms in two threads: every parallel kernel call holds this lock.
KERNEL_LOCK = threading.Lock()

jit = numba.njit(cache=True, fastmath=False, nogil=True)
parallel_jit = numba.njit(parallel=True, cache=True, fastmath=False, nogil=True)
#: small helpers of the kernels, inlined into them (no call, no reference counting)
inline_jit = numba.njit(cache=True, fastmath=False, nogil=True, inline="always")


def first_compile_notice() -> str | None:
    """The line for the log when no kernel of this engine version is compiled on this
    computer yet (the first run compiles each kernel as a step first needs it, 20–60 s on
    a small machine, and caches it); None when some are (later runs load them in ~0.5 s)."""
    for _folder, _subfolders, names in os.walk(numba.config.CACHE_DIR):
        if any(name.endswith(".nbi") for name in names):
            return None
    from ..i18n import tr

    return tr(
        "First run of this version of Slope Change on this computer: its computation kernels "
        "are compiled for this machine as each step first needs them (20 s to a minute, "
        "once); later runs start at once."
    )
