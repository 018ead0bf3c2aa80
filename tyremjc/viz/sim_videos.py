"""Videos of simulations: the dynamic inflation and the drop test.

Thin compositions of :mod:`tyremjc.sim.inflation`, :mod:`tyremjc.sim.drop` and
:func:`tyremjc.viz.render.render_trajectory`. The inflation deflects the belt by a fraction of a
millimetre in a few milliseconds, so its video magnifies the belt displacements (a stated
factor, written on the frames) and slows time down; the drop is shown in slow motion with
the camera following the rim.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from tyremjc.build.tyre import belt_qpos_indices
from tyremjc.params import TyreParams
from tyremjc.sim import inflation
from tyremjc.sim.rig import build_contact_model
from tyremjc.viz import render

__all__ = ["VideoSettings", "drop_frames", "inflation_frames"]


@dataclasses.dataclass(frozen=True, kw_only=True)
class VideoSettings:
    """Frame size, rate and duration of a simulation video.

    Attributes:
        width: Frame width [px], even.
        height: Frame height [px], even.
        fps: Frames per second of the video [1/s].
        video_seconds: Length of the video [s]; the simulated span is stretched to it.
    """

    width: int = 480
    height: int = 360
    fps: float = 25.0
    video_seconds: float = 3.0

    def __post_init__(self) -> None:
        """Validates the settings."""
        for name in ("width", "height"):
            value = getattr(self, name)
            if not isinstance(value, int) or value < 16 or value % 2:
                raise ValueError(f"{name} must be an even integer >= 16, got {value!r}.")
        for name in ("fps", "video_seconds"):
            value = getattr(self, name)
            if not (isinstance(value, int | float) and np.isfinite(value) and value > 0):
                raise ValueError(f"{name} must be in (0, inf), got {value!r}.")


def inflation_frames(
    params: TyreParams,
    pressure: float,
    options: inflation.InflationOptions | None = None,
    *,
    settings: VideoSettings | None = None,
    magnify: float = 100.0,
    progress: bool = False,
) -> tuple[np.ndarray, inflation.InflationResult, float]:
    """Frames of the dynamic inflation, belt displacements magnified.

    Args:
        params: Tyre parameters (radius = rim radius + L0 of the geometry).
        pressure: Inflation pressure [Pa].
        options: Inflation settings.
        settings: Video settings.
        magnify: Factor on the belt joint displacements in the frames [-], >= 1.
        progress: Show progress bars.

    Returns:
        (frames (n, h, w, 3) uint8, the inflation result, the playback speed [-]).
    """
    if not (np.isfinite(magnify) and magnify >= 1):
        raise ValueError(f"magnify must be >= 1, got {magnify!r}.")
    settings = settings or VideoSettings()
    options = options or inflation.InflationOptions()
    result, model, times, qpos = inflation.inflate_trajectory(
        params, pressure, options, qpos_every=2, progress=progress
    )
    belt = belt_qpos_indices(model, options.m, options.belt.dofs_per_node)
    shown = qpos.copy()
    shown[:, belt] = model.qpos0[belt] + magnify * (qpos[:, belt] - model.qpos0[belt])
    span = float(times[-1] - times[0])
    speed = span / settings.video_seconds
    frames = render.render_trajectory(
        model,
        shown,
        times,
        fps=settings.fps,
        speed=speed,
        options=render.RenderOptions(
            width=settings.width, height=settings.height, floor=False, track="fixed", margin=1.7
        ),
        caption=f"{pressure / 1e3:g} kPa step; belt displacements x{magnify:g}",
        progress="render inflation" if progress else False,
    )
    return frames, result, speed


def drop_frames(
    result: object,
    *,
    settings: VideoSettings | None = None,
    progress: bool = False,
) -> tuple[np.ndarray, float]:
    """Frames of a drop test recorded with ``DropOptions.qpos_interval``.

    Args:
        result: A :class:`tyremjc.sim.drop.DropResult` with qpos frames.
        settings: Video settings.
        progress: Show a progress bar.

    Returns:
        (frames (n, h, w, 3) uint8, the playback speed [-]).
    """
    settings = settings or VideoSettings()
    if len(result.qpos) < 2:
        raise ValueError(
            "the drop result has no qpos frames: run it with DropOptions(qpos_interval=...)."
        )
    model = result.model
    if model is None:
        model = build_contact_model(result.params, result.options.model_config(result.params))
    span = float(result.qpos_time[-1] - result.qpos_time[0])
    speed = span / settings.video_seconds
    frames = render.render_trajectory(
        model,
        result.qpos,
        result.qpos_time,
        fps=settings.fps,
        speed=speed,
        options=render.RenderOptions(width=settings.width, height=settings.height, margin=1.6),
        caption=(
            f"{result.options.height * 1e3:g} mm drop, +{result.options.axle_load:g} N; "
            f"peak {result.peak_force / 1e3:.1f} kN"
        ),
        progress="render drop" if progress else False,
    )
    return frames, speed
