"""Keep numba's on-disk cache of the kernels consistent with every source they are built from.

numba stamps a cached function with its own source file only: a kernel that calls into another
file (``bdf.advance`` runs ``dynamics.rhs``, which runs ``kinematics`` and the laws) would keep
its stale machine code when only the callee's file changes. :class:`KernelCacheLocator` keys
every kernel of a kernel folder by one digest of all the sources that folder's kernels read
(``KERNEL_FOLDERS``): the cache lives in a subfolder named by the digest (and carries it as its
stamp), so a change to any of those sources makes numba compile afresh into a new subfolder.
Nothing is deleted, and an entry of other sources is never even opened (its index may name
types of modules that no longer exist).

:func:`install` registers the locator with numba, before any kernel module is imported (this
package's ``__init__`` does it). With ``NUMBA_CACHE_DIR`` set, the cache lives there, under the
same stamps.
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Iterator
from contextlib import contextmanager
from functools import cache
from pathlib import Path

from numba.core import caching, config

ROOT = Path(__file__).resolve().parents[2]  # the repository (the packages' parent folder)
# Each kernel folder and the folders whose sources its kernels read (constants, callees).
KERNEL_FOLDERS: dict[str, tuple[str, ...]] = {
    "custom_model/compiled": ("custom_model/compiled", "custom_model/water"),
    "softsnake_mj/law": ("softsnake_mj/law", "custom_model/compiled", "custom_model/water"),
}

_IN_TREE = getattr(caching, "InTreeCacheLocator", None) or caching._InTreeCacheLocator
_IMPL = getattr(caching, "CacheImpl", None) or caching._CacheImpl


@cache
def sources_digest(folders: tuple[str, ...]) -> str:
    """SHA-256 over the names and bytes of the .py files of ``folders`` (relative to the
    repository), in sorted order; computed once per process (sources do not change under it)."""
    h = hashlib.sha256()
    for folder in folders:
        for path in sorted((ROOT / folder).glob("*.py")):
            h.update(f"{folder}/{path.name}".encode())
            h.update(path.read_bytes())
    return h.hexdigest()


def user_cache() -> Path:
    """$XDG_CACHE_HOME/softsnake/numba, else ~/.cache/softsnake/numba: where the kernels are
    cached when the installation's own folders are read-only."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "softsnake" / "numba"


def kernel_folder(py_file: str | os.PathLike) -> str | None:
    """The key of ``KERNEL_FOLDERS`` that holds ``py_file``, or None (not a kernel source)."""
    try:
        rel = Path(py_file).resolve().parent.relative_to(ROOT).as_posix()
    except ValueError:
        return None
    return rel if rel in KERNEL_FOLDERS else None


def cache_folders(folder: str) -> tuple[str, str]:
    """Where the kernels of kernel folder ``folder`` are cached: the first writable of
    ``NUMBA_CACHE_DIR/<folder>`` (or ``<folder>/__pycache__`` in the tree) and the user's
    cache, each in the subfolder of the sources' digest."""
    sub = "kernels-" + sources_digest(KERNEL_FOLDERS[folder])[:16]
    tree = (
        os.path.join(config.CACHE_DIR, folder)
        if config.CACHE_DIR
        else str(ROOT / folder / "__pycache__")
    )
    return os.path.join(tree, sub), str(user_cache() / folder / sub)


@contextmanager
def compile_lock(name: str, folder: str = "custom_model/compiled") -> Iterator[None]:
    """Hold an exclusive inter-process lock (``fcntl.flock`` on ``name.lock`` in the kernel
    cache) while compiling: numba has no lock of its own and writes its cache only when a
    compilation ends, so processes starting together (test workers, a sweep's pool) would
    each compile the same kernels; under the lock the later ones wait and load the cache.
    Without ``fcntl`` or a writable cache folder, no lock."""
    try:
        import fcntl
    except ImportError:  # not on a POSIX system
        yield
        return
    for path in cache_folders(folder):
        try:
            os.makedirs(path, exist_ok=True)
            handle = open(os.path.join(path, f"{name}.lock"), "a")  # noqa: SIM115
        except OSError:
            continue
        with handle:
            fcntl.flock(handle, fcntl.LOCK_EX)
            try:
                yield
            finally:
                fcntl.flock(handle, fcntl.LOCK_UN)
        return
    yield


class KernelCacheLocator(_IN_TREE):
    """numba's in-tree locator (``__pycache__`` beside the source, or ``NUMBA_CACHE_DIR``)
    with the digest of the folder's sources as the stamp instead of the file's own."""

    def __init__(self, py_func, py_file) -> None:  # noqa: ANN001 (numba's signature)
        super().__init__(py_func, py_file)
        self._folder = kernel_folder(py_file)
        self._folders = KERNEL_FOLDERS[self._folder]
        self._cache_path = cache_folders(self._folder)[0]

    def subfolder(self) -> str:
        """The digest's first 16 hex digits: one cache folder per version of the sources."""
        return os.path.basename(cache_folders(self._folder)[0])

    def get_source_stamp(self) -> str:
        return sources_digest(self._folders)

    @classmethod
    def from_function(cls, py_func, py_file):  # noqa: ANN001, ANN206 (numba's signature)
        if kernel_folder(py_file) is None:
            return None
        self = cls(py_func, py_file)
        try:
            self.ensure_cache_path()
        except OSError:  # a read-only installation: the user's cache folder instead
            self._cache_path = cache_folders(self._folder)[1]
            try:
                self.ensure_cache_path()
            except OSError:
                return None  # nowhere to write: compiled in memory, cached nowhere
        return self


def install() -> None:
    """Put :class:`KernelCacheLocator` first among numba's locators (idempotent)."""
    classes = _IMPL._locator_classes
    if KernelCacheLocator not in classes:
        classes.insert(0, KernelCacheLocator)
