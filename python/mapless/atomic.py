"""Atomic output files: every file mapless writes (reports, CSV and Parquet exports, plots, run
and scene files) goes to a temporary file in the same folder, then is renamed over the target.
A process killed at any moment leaves the old file or none, never a partial one (``os.replace``
is atomic on POSIX within one file system; the temporary file is in the target's folder so the
rename never crosses file systems).

``with atomic_write(path) as f: f.write(...)`` for text or bytes written through a file object;
``with atomic_path(path) as tmp: lib.save(tmp)`` for a library that writes by path (pyarrow,
matplotlib). A leftover ``.NAME.*.tmp`` after a kill -9 is harmless and never read.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from typing import IO, Any, Iterator

__all__ = ["atomic_write", "atomic_path", "atomic_savefig"]


def _temp_beside(path: str) -> str:
    d = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=d, prefix="." + os.path.basename(path) + ".", suffix=".tmp")
    os.close(fd)
    return tmp


def _commit(tmp: str, path: str) -> None:
    # Keep the permissions an ordinary open() would have given (mkstemp makes 0600).
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
    os.replace(tmp, path)


@contextlib.contextmanager
def atomic_path(path: str) -> Iterator[str]:
    """A temporary path beside ``path``; renamed onto ``path`` if the block succeeds."""
    path = os.fspath(path)
    tmp = _temp_beside(path)
    try:
        yield tmp
        _commit(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise


@contextlib.contextmanager
def atomic_write(path: str, mode: str = "w", **kwargs: Any) -> Iterator[IO[Any]]:
    """``open(path, mode)`` that appears at ``path`` only complete (flushed and fsynced)."""
    if "b" not in mode and "encoding" not in kwargs:
        kwargs["encoding"] = "utf-8"
    with atomic_path(path) as tmp:
        with open(tmp, mode, **kwargs) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())


def atomic_savefig(fig: Any, path: str, **kwargs: Any) -> None:
    """``fig.savefig(path, **kwargs)`` through :func:`atomic_path`; the format comes from ``path``'s
    suffix (the temporary file's own suffix is ``.tmp``)."""
    path = os.fspath(path)
    kwargs.setdefault("format", os.path.splitext(path)[1].lstrip(".").lower() or None)
    with atomic_path(path) as tmp:
        fig.savefig(tmp, **kwargs)
