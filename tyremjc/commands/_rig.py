"""Arguments and outputs shared by the rolling-rig commands (roll, slip-curve, cleat, ...)."""

from __future__ import annotations

import argparse
import csv
import math
import pathlib
from collections.abc import Callable
from collections.abc import Mapping

import numpy as np

from tyremjc._atomic import atomic_path
from tyremjc.commands import _guard
from tyremjc.commands import add_belt_arguments
from tyremjc.commands import add_force_argument
from tyremjc.commands import add_params_argument
from tyremjc.commands import add_pretension_argument
from tyremjc.commands import config_pretension
from tyremjc.commands import params_from_args
from tyremjc.commands import pretension_from_args
from tyremjc.commands import sidewall_from_args
from tyremjc.commands import tyre_file_from_args
from tyremjc.model.config import TreadParams
from tyremjc.model.config import TyreModelConfig
from tyremjc.model.scene import Drum
from tyremjc.model.scene import Floor
from tyremjc.model.scene import Scene
from tyremjc.params import TyreParams
from tyremjc.sim import tyre_file
from tyremjc.sim.rolling import ROLL_TYRE
from tyremjc.sim.rolling import RollOptions
from tyremjc.sim.rolling import RollResult
from tyremjc.sim.rubber import LOSS_LAWS

__all__ = [
    "VIDEO_FPS",
    "add_loss_arguments",
    "add_rig_arguments",
    "add_tyre_arguments",
    "check_rig",
    "options_from_args",
    "params_from_rig_args",
    "tread_from_args",
    "tyre_from_args",
    "write_atomic",
    "write_columns",
    "write_roll_video",
    "add_video_arguments",
    "check_video_arguments",
]

#: Frame rate of the rolling videos [1/s].
VIDEO_FPS = 30.0


def add_rig_arguments(
    p: argparse.ArgumentParser, *, duration: float = 0.6, speed_kmh: float = 60.0
) -> None:
    """Speed, load, road, belt, formulation, timestep, duration and ``--force`` options."""
    p.add_argument(
        "--speed-kmh", type=float, default=speed_kmh, help=f"forward speed [km/h] ({speed_kmh:g})"
    )
    p.add_argument("--load-n", type=float, default=3000.0, help="vertical load [N] (3000)")
    p.add_argument(
        "--road",
        type=_guard.canonical(("flat", "drum")),
        default="flat",
        help="flat (a flat track) or drum (default flat)",
    )
    p.add_argument(
        "--drum-diameter", type=float, default=2.0, help="drum diameter [m] (default 2.0)"
    )
    add_tyre_arguments(p)
    p.add_argument(
        "--duration", type=float, default=duration, help=f"simulated time [s] ({duration:g})"
    )
    p.add_argument("--window", type=float, default=0.2, help="final averaging window [s] (0.2)")
    add_loss_arguments(p)
    add_pretension_argument(p)
    add_force_argument(p)


def add_loss_arguments(p: argparse.ArgumentParser) -> None:
    """``--loss`` and ``--loss-reference-kmh`` (read by :func:`options_from_args`)."""
    p.add_argument(
        "--loss",
        default="viscous",
        help="the dampers' law: viscous (default) or hysteretic (each damper keeps the loss "
        "factor it has at --loss-reference-kmh: coefficients scaled by V_ref / V, exact for "
        "steady rolling, not for transients; docs/rolling.md)",
    )
    p.add_argument(
        "--loss-reference-kmh",
        type=float,
        default=60.0,
        help="speed at which the hysteretic coefficients are the tyre's [km/h] (60)",
    )


def add_tyre_arguments(p: argparse.ArgumentParser) -> None:
    """The rig tyre's belt, -m, parameter file, formulation and timestep options."""
    add_belt_arguments(p, belt=ROLL_TYRE.belt.value, m=ROLL_TYRE.m)
    add_params_argument(p)
    p.add_argument(
        "--pressure-kpa",
        type=float,
        default=None,
        help="inflation pressure [kPa] (default: the parameter set's, 220); it sets the "
        "belt's pretension P R b; the sidewall's k_r follows it only with --pretension "
        "equilibrium",
    )
    p.add_argument(
        "--formulation",
        default=str(ROLL_TYRE.formulation),
        help=f"belt formulation (docs/performance.md; default {ROLL_TYRE.formulation}, or exact)",
    )
    p.add_argument("--timestep", type=float, default=None, help="timestep [s] (automatic)")
    p.add_argument(
        "--damping",
        type=float,
        default=None,
        help=f"stiffness-proportional damping beta [s] (default: a tyre file's [rubber] "
        f"belt_damping, else {ROLL_TYRE.damping:g})",
    )
    p.add_argument(
        "--sidewall-damping",
        type=float,
        default=None,
        help=f"sidewall damping [N s/m^2] (default: a tyre file's [rubber] sidewall_damping, "
        f"else {ROLL_TYRE.sidewall_damping:g}; 200 lets the loaded vertical mode ring, "
        "docs/rolling.md)",
    )


def tread_from_args(args: argparse.Namespace, base: TreadParams) -> TreadParams:
    """``base`` with a ``--params`` tyre file's ``[tread]`` (or a flat file's tread table)."""
    if getattr(args, "params", None):
        return tyre_file.load_tread(args.params, base=base)
    return base


def tyre_from_args(args: argparse.Namespace, **changes: object) -> TyreModelConfig:
    """:data:`~tyremjc.sim.rolling.ROLL_TYRE` with the options of :func:`add_tyre_arguments`."""
    tread = tread_from_args(args, ROLL_TYRE.tread)
    damping, sidewall_damping = carcass_damping_from_args(args)
    return ROLL_TYRE.replace(
        tread=tread,
        pretension=config_pretension(args),
        sidewall=sidewall_from_args(args),
        belt=args.belt,
        m=args.m,
        formulation=args.formulation,
        timestep=args.timestep,
        damping=damping,
        sidewall_damping=sidewall_damping,
        **changes,
    )


def carcass_damping_from_args(args: argparse.Namespace) -> tuple[float, float]:
    """(beta [s], sidewall damping [N s/m^2]): the flags, else a tyre file's, else the rig's.

    A tyre file (``--params``) holds them in ``[rubber]`` (``belt_damping``,
    ``sidewall_damping``: what ``calibrate --rig`` fits to the rolling resistance); a flag
    given overrides the file.
    """
    tyre = tyre_file_from_args(args)
    rubber = tyre.rubber if tyre is not None else None
    damping = args.damping
    if damping is None:
        damping = rubber.belt_damping if rubber is not None else ROLL_TYRE.damping
    sidewall = args.sidewall_damping
    if sidewall is None:
        sidewall = rubber.sidewall_damping if rubber is not None else ROLL_TYRE.sidewall_damping
    for flag, value in (("--damping", damping), ("--sidewall-damping", sidewall)):
        if not (math.isfinite(value) and value >= 0):
            raise ValueError(f"{flag} must be in [0, inf), got {value!r}.")
    return float(damping), float(sidewall)


def options_from_args(args: argparse.Namespace, **fields: object) -> RollOptions:
    """The :class:`~tyremjc.sim.rolling.RollOptions` of the command line."""
    for flag, value in (("--speed-kmh", args.speed_kmh), ("--load-n", args.load_n)):
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{flag} must be in (0, inf), got {value!r}.")
    if args.road not in ("flat", "drum"):
        raise ValueError(f"--road must be one of ['flat', 'drum'], got {args.road!r}.")
    if args.road == "drum" and not (math.isfinite(args.drum_diameter) and args.drum_diameter > 0):
        raise ValueError(f"--drum-diameter must be in (0, inf), got {args.drum_diameter!r}.")
    if args.loss not in LOSS_LAWS:
        raise ValueError(f"--loss must be one of {list(LOSS_LAWS)}, got {args.loss!r}.")
    ref = args.loss_reference_kmh
    if not (math.isfinite(ref) and ref > 0):
        raise ValueError(f"--loss-reference-kmh must be in (0, inf), got {ref!r}.")
    ground = (Floor(),) if args.road == "flat" else (Drum(diameter=args.drum_diameter),)
    tyre = tyre_from_args(args, scene=Scene(ground=ground))
    return RollOptions(
        tyre=tyre,
        speed=args.speed_kmh / 3.6,
        load=args.load_n,
        duration=args.duration,
        window=args.window,
        loss=args.loss,
        loss_reference_speed=ref / 3.6,
        **fields,
    )


def params_from_rig_args(args: argparse.Namespace) -> TyreParams:
    """``--params``, ``--pressure-kpa`` and ``--pretension`` applied, in that order."""
    params = params_from_args(args)
    pressure = getattr(args, "pressure_kpa", None)
    if pressure is not None:
        if not (math.isfinite(pressure) and 0 <= pressure <= 1e4):
            raise ValueError(f"--pressure-kpa must be in [0, 10000] kPa, got {pressure!r}.")
        params = params.replace(pressure=pressure * 1e3)
    _, params = pretension_from_args(args, params)
    return params


def check_rig(
    params: TyreParams,
    options: RollOptions,
    args: argparse.Namespace,
    *,
    what: str,
    advice: str,
    runs: float = 1.0,
) -> None:
    """The rig's inputs (belt outside the rim, drum larger than the tyre) and its work."""
    drum = options.tyre.scene.drum if options.tyre.scene is not None else None
    _guard.check_rig_inputs(
        params, options.tyre, drum_diameter=None if drum is None else 2 * drum.radius
    )
    _guard.check_rig_work(params, options, args, what=what, advice=advice, runs=runs)


def add_video_arguments(p: argparse.ArgumentParser, *, speed: float) -> None:
    """``--video``, ``--video-speed`` and ``--magnify`` of the rolling videos."""
    p.add_argument("--video", metavar="PATH", default=None, help="render the run (MP4, GIF)")
    p.add_argument("--video-speed", type=float, default=speed, help=f"playback speed ({speed:g})")
    p.add_argument(
        "--magnify",
        type=float,
        default=1.0,
        help="video: factor on the belt's deformation relative to the rim, written on the "
        "frames (default 1: true scale)",
    )


def check_video_arguments(args: argparse.Namespace) -> None:
    """``--video-speed`` and ``--magnify`` in (0, inf), before any work (with ``--video``)."""
    if args.video is None:
        return
    for flag, value in (("--video-speed", args.video_speed), ("--magnify", args.magnify)):
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{flag} must be in (0, inf), got {value!r}.")


def write_roll_video(
    result: RollResult,
    path: str,
    speed: float,
    caption: str,
    *,
    margin: float = 1.6,
    magnify: float = 1.0,
) -> None:
    """Renders a roll's qpos frames with a camera that follows the axle along the road.

    The road's Fz and Fx against time are drawn beside the view (a cursor at each frame's
    time), as in the cleat video; ``magnify`` scales the belt's deformation relative to the
    rim (written on the frames). ``margin``: the view's half-height in outer tyre radii
    (taller for a quarter car's body).
    """
    from tyremjc.viz import render  # the OpenGL stack loads only for a video
    from tyremjc.viz.cleat_video import ForceTraces
    from tyremjc.viz.cleat_video import magnified_belt

    tyre = result.options.tyre
    shown = magnified_belt(result.model, result.qpos, tyre, magnify)
    scale = "true scale" if magnify == 1 else f"belt deformation x{magnify:g}"
    frames = render.render_trajectory(
        result.model,
        shown,
        result.qpos_time,
        VIDEO_FPS,
        speed,
        options=render.RenderOptions(track="rim_x", margin=margin),
        caption=f"{caption}; {scale}",
    )
    height, width = frames.shape[1:3]
    if width >= 320 and len(result.time) >= 2:
        strip = ForceTraces(
            result.time,
            {"road Fz": result.fz, "road Fx": result.fx},
            width // 4 * 2,
            height,
            title=f"{tyre.belt.value} m = {tyre.m}",
        )
        times, _ = render.trajectory_frame_times(result.qpos_time, VIDEO_FPS, speed)
        frames = np.stack(
            [
                np.concatenate([f, strip.frame(t)], axis=1)
                for f, t in zip(frames, times, strict=True)
            ]
        )
    render.write_video(path, frames, VIDEO_FPS)


def write_atomic(path: pathlib.Path, write: Callable[[str], None]) -> str:
    """Writes a file through ``write(temporary path)``, moved into place when complete.

    Returns:
        The path written, as a string (for the command's list of outputs).
    """
    with atomic_path(path) as tmp:
        write(str(tmp))
    return str(path)


def write_columns(path: str, columns: Mapping[str, np.ndarray]) -> None:
    """A CSV table: the column names (with units), then one row per sample, full precision."""
    with open(path, "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        w.writerow(columns)
        for row in zip(*columns.values(), strict=True):
            w.writerow([repr(float(v)) for v in row])
