"""Atomic file output: a temporary file in the target's folder, renamed when complete.

Every file tyremjc writes (models, parameters, time series, summaries, plots, videos) goes
through :func:`atomic_path`: the content is written to a temporary name next to the target
(same folder, so that :func:`os.replace` is an atomic rename on the same file system, and
the same suffix, so that writers that pick a format by suffix, ffmpeg and NumPy's
``savez``, still do) and renamed over the target only once it is complete. A failure or an
interrupt (``KeyboardInterrupt``) while writing removes the temporary file: the target is
then either the complete new file or whatever was there before, never a truncated file.
"""

from __future__ import annotations

import contextlib
import os
import pathlib
import tempfile
from collections.abc import Iterator

__all__ = ["atomic_path", "write_bytes", "write_text"]


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[pathlib.Path]:
    """Yields a temporary path next to ``path``; renames it to ``path`` on success.

    The folder of ``path`` is created if needed. On any exception (an interrupt included)
    the temporary file is removed and the exception propagates.

    Args:
        path: The file to write.

    Yields:
        The temporary path to write to (same folder and suffix as ``path``).
    """
    target = pathlib.Path(path)
    folder = target.parent
    folder.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(
        prefix=f".{target.stem}.", suffix=f".part{target.suffix}", dir=folder
    )
    os.close(fd)
    tmp_path = pathlib.Path(tmp)
    try:
        yield tmp_path
        if not tmp_path.exists():
            raise OSError(f"nothing was written to {str(target)!r}.")
        # mkstemp creates the file with mode 0600; give it the usual mode (umask applied).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp_path, 0o666 & ~umask)
        os.replace(tmp_path, target)
    except BaseException:
        with contextlib.suppress(OSError):
            tmp_path.unlink()
        raise


def write_text(path: str | os.PathLike[str], text: str) -> pathlib.Path:
    """Writes ``text`` (UTF-8) to ``path`` atomically; returns the path."""
    with atomic_path(path) as tmp:
        tmp.write_text(text, encoding="utf-8")
    return pathlib.Path(path)


def write_bytes(path: str | os.PathLike[str], data: bytes) -> pathlib.Path:
    """Writes ``data`` to ``path`` atomically; returns the path."""
    with atomic_path(path) as tmp:
        tmp.write_bytes(data)
    return pathlib.Path(path)
