"""``tyremjc render {inflate,drop}``: videos of the dynamic inflation and of a drop."""

from __future__ import annotations

import argparse
import os

from tyremjc.build.config import RimParams
from tyremjc.commands import add_belt_arguments
from tyremjc.commands import add_params_argument
from tyremjc.commands import params_from_args


def _add_video_arguments(p: argparse.ArgumentParser) -> None:
    p.add_argument("--width", type=int, default=480, help="frame width [px], even (default 480)")
    p.add_argument("--height-px", type=int, default=360, help="frame height [px] (default 360)")
    p.add_argument("--fps", type=float, default=25.0, help="frames per second (default 25)")
    p.add_argument("--seconds", type=float, default=3.0, help="video length [s] (default 3)")
    p.add_argument(
        "-o",
        "--output",
        default=None,
        metavar="PATH",
        help="output .mp4 or .gif (default renders/videos/<name>.mp4)",
    )


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Registers the subcommand."""
    p = sub.add_parser(
        "render",
        help="videos of simulations: inflate, drop",
        description="Render a simulation to MP4 or GIF (off-screen, MUJOCO_GL=egl).",
    )
    kinds = p.add_subparsers(dest="what", metavar="{inflate,drop}", required=True)
    q = kinds.add_parser("inflate", help="the dynamic inflation (displacements magnified)")
    q.add_argument("--pressure-kpa", type=float, default=220.0, help="pressure [kPa]")
    q.add_argument(
        "--magnify",
        type=float,
        default=100.0,
        help="factor on the belt displacements in the frames (default 100)",
    )
    add_belt_arguments(q)
    add_params_argument(q)
    _add_video_arguments(q)
    q.set_defaults(run=run)
    q = kinds.add_parser("drop", help="a drop onto the ground (slow motion)")
    q.add_argument(
        "--height",
        type=float,
        default=0.02,
        help="tread clearance above the ground at release [m] (default 0.02)",
    )
    q.add_argument("--rim-mass", type=float, default=10.0, help="rim mass [kg] (default 10)")
    q.add_argument(
        "--load-n", type=float, default=2000.0, help="extra axle load [N] (default 2000)"
    )
    q.add_argument("--duration", type=float, default=0.4, help="simulated time [s]")
    add_belt_arguments(q)
    add_params_argument(q)
    _add_video_arguments(q)
    q.set_defaults(run=run)


def _output(args: argparse.Namespace, stem: str) -> str:
    path = args.output or os.path.join(
        "renders", "videos", f"{stem}_{args.width}x{args.height_px}.mp4"
    )
    if not path.endswith((".mp4", ".gif")):
        raise ValueError(f"-o must end in .mp4 or .gif, got {path!r}.")
    return path


def run(args: argparse.Namespace) -> int:
    """Runs the subcommand."""
    from tyremjc.viz import render
    from tyremjc.viz import sim_videos
    from tyremjc.viz import video

    settings = sim_videos.VideoSettings(
        width=args.width, height=args.height_px, fps=args.fps, video_seconds=args.seconds
    )
    try:
        render.check_gl()
    except render.GLUnavailableError as e:
        print(f"tyremjc render: {e}")
        return 4
    params = params_from_args(args)
    if args.what == "inflate":
        from tyremjc.sim import inflation

        if not args.pressure_kpa > 0:
            raise ValueError(f"--pressure-kpa must be > 0, got {args.pressure_kpa!r}.")
        options = inflation.InflationOptions(belt=args.belt, m=args.m)
        if args.params is None:
            params = params.replace(radius=options.geometry.belt_radius)
        frames, result, speed = sim_videos.inflation_frames(
            params,
            args.pressure_kpa * 1e3,
            options,
            settings=settings,
            magnify=args.magnify,
            progress=True,
        )
        stem = f"inflate_{args.belt}_m{args.m}_{args.pressure_kpa:g}kPa_x{args.magnify:g}"
        note = (
            f"equilibrium deflection {result.radial_deflection_m * 1e3:.4f} mm after "
            f"{result.settle_time_s * 1e3:.2f} ms"
        )
    else:
        from tyremjc.sim import drop

        tyre = drop.DROP_TYRE.replace(
            belt=args.belt,
            m=args.m,
            rim_params=RimParams(mass=args.rim_mass),
        )
        options = drop.DropOptions(
            tyre=tyre,
            height=args.height,
            axle_load=args.load_n,
            duration=args.duration,
            qpos_interval=args.duration / (args.fps * args.seconds),
        )
        result = drop.drop_test(params, options, progress="drop")
        frames, speed = sim_videos.drop_frames(result, settings=settings, progress=True)
        stem = f"drop_{args.belt}_m{args.m}_h{args.height * 1e3:g}mm_load{args.load_n:g}N"
        note = (
            f"peak force {result.peak_force:.0f} N, max deflection "
            f"{result.max_deflection * 1e3:.2f} mm"
        )
    path = _output(args, stem)
    os.makedirs(os.path.dirname(path) or ".", exist_ok=True)
    video.write_video(path, frames, args.fps)
    print(f"wrote {path} ({len(frames)} frames, {speed:.3g}x speed; {note})")
    return 0
