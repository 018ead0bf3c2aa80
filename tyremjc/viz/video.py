"""Video files and deterministic output names for tyremjc renders.

Videos are written with :mod:`mediapy` through the ``ffmpeg`` binary of
:mod:`imageio_ffmpeg` (pip brings it; the machines have no system ffmpeg): MP4 as H.264,
yuv420p, even sizes; GIF with one global palette and frame delays in whole centiseconds.
They are read back with ``imageio_ffmpeg.read_frames``: ``mediapy.read_video`` passes
``-vsync``, which that ffmpeg no longer accepts. mediapy and imageio-ffmpeg are imported
inside the functions that need them.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import os
import pathlib
from collections.abc import Sequence
from typing import TYPE_CHECKING

import numpy as np
import numpy.typing as npt

from tyremjc._atomic import atomic_path
from tyremjc.params import TyreParams

if TYPE_CHECKING:
    from tyremjc.theory.elements import Belt
    from tyremjc.theory.modeid import ModeTable

__all__ = [
    "ffmpeg_path",
    "mode_name",
    "parse_modes",
    "read_video",
    "write_image",
    "write_video",
]

VIDEO_SUFFIXES = (".mp4", ".gif")

# --------------------------------------------------------------------------- mode specs, names


def parse_modes(spec: str, table: ModeTable) -> list[int]:
    """Parses a mode selection into 0-based indices in frequency order.

    Items, separated by commas: ``k`` (1-based index in frequency order), ``a-b`` (an
    inclusive range of them), ``d<k>`` or ``d<a>-<b>`` (the same among the distinct modes,
    each repeated pair once: :meth:`~tyremjc.theory.modeid.ModeTable.distinct`), or
    ``n<N><g>`` for the first (lowest) mode of modal number N and group g: ``r`` radial,
    ``t`` tangential, ``rot`` rotation (or the full group name), e.g. ``"1-6"``,
    ``"d1-6"``, ``"2,3,7"``, ``"n2r,n3r,n0t"``. Duplicates are dropped.

    Args:
        spec: The selection.
        table: The :class:`tyremjc.theory.modeid.ModeTable` of the modes.

    Returns:
        Indices, in the order given.

    Raises:
        ValueError: For a malformed item, an index out of range or an absent (n, group).
    """
    groups = {"r": "radial", "t": "tangential", "rot": "rotation"}
    n_modes = len(table.freq_hz)
    out: list[int] = []
    items = [s.strip().lower() for s in str(spec).split(",")]
    if not any(items):
        raise ValueError(f"the mode selection is empty: {spec!r}.")
    for item in items:
        if item.startswith("n"):
            digits = "".join(ch for ch in item[1:] if ch.isdigit())
            rest = item[1 + len(digits) :]
            group = groups.get(rest, rest)
            if not digits or group not in groups.values():
                raise ValueError(
                    f"mode item {item!r}: expected n<N><group>, group r, t or rot (e.g. 'n2r')."
                )
            hits = np.flatnonzero(
                (np.asarray(table.n) == int(digits)) & (np.asarray(table.group) == group)
            )
            if hits.size == 0:
                raise ValueError(
                    f"no mode with n={digits} in group {group!r} among the {n_modes} modes."
                )
            picked = [int(hits[0])]
        else:
            distinct = item.startswith("d")
            pool = table.distinct() if distinct else np.arange(n_modes)
            lo, sep, hi = item[1:].partition("-") if distinct else item.partition("-")
            try:
                a, b = int(lo), int(hi if sep else lo)
            except ValueError:
                raise ValueError(
                    f"mode item {item!r}: expected k, a-b (1-based, by frequency), d<k>, "
                    "d<a>-<b> (among the distinct modes) or n<N><group>."
                ) from None
            if not 1 <= a <= b <= len(pool):
                what = "distinct modes, " if distinct else ""
                raise ValueError(
                    f"mode item {item!r}: indices must satisfy 1 <= a <= b <= {len(pool)} "
                    f"({what}by frequency)."
                )
            picked = [int(k) for k in pool[a - 1 : b]]
        out.extend(k for k in picked if k not in out)
    return out


def _spec_tag(modes_spec: str | Sequence[int]) -> str:
    if isinstance(modes_spec, str):
        items = [s.strip().lower() for s in modes_spec.split(",") if s.strip()]
    else:  # 1-based indices: runs as a-b
        ks = [int(k) for k in modes_spec]
        items, i = [], 0
        while i < len(ks):
            j = i
            while j + 1 < len(ks) and ks[j + 1] == ks[j] + 1:
                j += 1
            items.append(f"{ks[i]}-{ks[j]}" if j > i else f"{ks[i]}")
            i = j + 1
    tag = "_".join(items)
    if not tag or any(not (ch.isalnum() or ch in "-_") for ch in tag):
        raise ValueError(f"mode selection {modes_spec!r} cannot be used in a file name.")
    return tag


def mode_name(
    belt: Belt | str,
    m: int,
    modes_spec: str | Sequence[int],
    width: int,
    height: int,
    ext: str = "mp4",
    *,
    method: str = "transition",
    params: TyreParams | None = None,
) -> str:
    """Deterministic file name of a mode render, e.g. ``beamstring_m64_modes1-6_640x480.mp4``.

    Args:
        belt: Belt (:class:`tyremjc.theory.elements.Belt` or its name).
        m: Number of belt elements [-].
        modes_spec: The selection as typed (``"1-6"``, ``"n2r,n3r"``) or 1-based indices.
        width: Frame (tile) width [px].
        height: Frame (tile) height [px].
        ext: Suffix, with or without the dot.
        method: Modal method; anything but ``transition`` is appended.
        params: Tyre parameters; when they differ from Table 1 a short hash of them is
            appended (``_p1a2b3c4d``).

    Returns:
        The file name.
    """
    belt_name = getattr(belt, "value", str(belt)).lower()
    name = f"{belt_name}_m{int(m)}_modes{_spec_tag(modes_spec)}_{int(width)}x{int(height)}"
    if method != "transition":
        name += f"_{method}"
    if params is not None:
        if params != TyreParams():
            blob = json.dumps(dataclasses.asdict(params), sort_keys=True).encode()
            name += f"_p{hashlib.sha1(blob).hexdigest()[:8]}"
    return f"{name}.{ext.lstrip('.')}"


# --------------------------------------------------------------------------- video files


def ffmpeg_path() -> str:
    """Path of the ffmpeg binary bundled with imageio-ffmpeg.

    Raises:
        RuntimeError: If imageio-ffmpeg is missing or has no binary for this platform.
    """
    try:
        import imageio_ffmpeg
    except ImportError as e:
        raise RuntimeError("writing videos needs imageio-ffmpeg: pip install imageio-ffmpeg") from e
    try:
        return imageio_ffmpeg.get_ffmpeg_exe()
    except RuntimeError as e:
        raise RuntimeError(
            f"imageio-ffmpeg has no ffmpeg binary here ({e}); set IMAGEIO_FFMPEG_EXE to an ffmpeg."
        ) from e


def _mediapy():
    import mediapy

    mediapy.set_ffmpeg(ffmpeg_path())
    return mediapy


def _check_frames(frames: npt.ArrayLike) -> np.ndarray:
    arr = np.asarray(frames)
    if arr.ndim != 4 or arr.shape[-1] != 3 or arr.shape[0] < 1:
        raise ValueError(f"frames must have shape (n >= 1, height, width, 3), got {arr.shape}.")
    if arr.dtype != np.uint8:
        raise ValueError(f"frames must be uint8, got {arr.dtype}.")
    return arr


def write_video(path: str | os.PathLike, frames: npt.ArrayLike, fps: float) -> pathlib.Path:
    """Writes frames as .mp4 (H.264, yuv420p) or .gif, chosen by the suffix.

    GIF frame delays are whole centiseconds, so a GIF plays at 100 / round(100 / fps) fps.

    Args:
        path: Output file; its folder is created. Written atomically (a temporary file in
            the same folder, renamed when complete).
        frames: Frames, shape (n, height, width, 3), uint8 RGB; MP4 needs even sizes.
        fps: Frame rate [1/s].

    Returns:
        The path written.

    Raises:
        ValueError: For another suffix, odd MP4 sizes or malformed frames.
    """
    path = pathlib.Path(path)
    arr = _check_frames(frames)
    suffix = path.suffix.lower()
    if suffix not in VIDEO_SUFFIXES:
        raise ValueError(
            f"video file must end in {' or '.join(VIDEO_SUFFIXES)}, got {str(path)!r}."
        )
    if not (math.isfinite(fps) and fps > 0):
        raise ValueError(f"fps must be in (0, inf), got {fps!r}.")
    h, w = arr.shape[1:3]
    if suffix == ".mp4" and (w % 2 or h % 2):
        raise ValueError(
            f"MP4 (H.264, yuv420p) needs an even width and height, got {w}x{h}; use .gif."
        )
    media = _mediapy()
    # Written under a temporary name and renamed when ffmpeg has finished: an interrupted
    # or failed write (Ctrl-C, a full disk) leaves no truncated video that looks complete.
    with atomic_path(path) as tmp:
        try:
            if suffix == ".gif":
                media.write_video(tmp, arr, fps=fps, codec="gif")
            else:
                media.write_video(tmp, arr, fps=fps, codec="h264", encoded_format="yuv420p")
        except (RuntimeError, BrokenPipeError) as e:
            # Ctrl-C reaches ffmpeg too (same process group): mediapy then reports the
            # dead encoder as a RuntimeError or a broken pipe; it is the interrupt.
            if isinstance(e.__context__, KeyboardInterrupt):
                raise KeyboardInterrupt from None
            raise OSError(f"ffmpeg could not write {str(path)!r}: {e}") from None
    return path


def write_image(path: str | os.PathLike, image: npt.ArrayLike) -> pathlib.Path:
    """Writes one frame (shape (height, width, 3), uint8) as PNG; returns the path."""
    path = pathlib.Path(path)
    arr = _check_frames(np.asarray(image)[None])[0]
    media = _mediapy()
    with atomic_path(path) as tmp:
        media.write_image(tmp, arr, fmt=path.suffix.lstrip(".") or "png")
    return path


def read_video(
    path: str | os.PathLike,
    *,
    n_frames: int | None = None,
    size: tuple[int, int] | None = None,
) -> np.ndarray:
    """Decodes a video file with ``imageio_ffmpeg.read_frames``.

    Args:
        path: An .mp4 or .gif file.
        n_frames: Expected number of frames, or None.
        size: Expected (width, height) [px], or None.

    Returns:
        Frames, shape (n, height, width, 3), uint8 RGB.

    Raises:
        FileNotFoundError: If the file does not exist.
        ValueError: If a frame is truncated or the count or size differ from the expected.
    """
    import imageio_ffmpeg

    path = pathlib.Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no video file {str(path)!r}.")
    reader = imageio_ffmpeg.read_frames(str(path), pix_fmt="rgb24")
    meta = next(reader)
    w, h = meta["size"]
    frames = []
    for i, raw in enumerate(reader):
        if len(raw) != w * h * 3:
            raise ValueError(f"{path}: frame {i} has {len(raw)} bytes, expected {w * h * 3}.")
        frames.append(np.frombuffer(raw, np.uint8).reshape(h, w, 3))
    if size is not None and tuple(size) != (w, h):
        raise ValueError(f"{path}: size {w}x{h}, expected {size[0]}x{size[1]}.")
    if n_frames is not None and len(frames) != n_frames:
        raise ValueError(f"{path}: {len(frames)} frames, expected {n_frames}.")
    if not frames:
        raise ValueError(f"{path}: no frames decoded.")
    return np.stack(frames)
