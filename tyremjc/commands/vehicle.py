"""``tyremjc vehicle``: the passenger car in MuJoCo on point-contact or flexible 3-D tyres.

JSON keys (``--json``; SI units, named by their suffix): ``yaw_rate_rad_s``,
``lateral_acceleration_m_s2``, ``sideslip_deg`` (steady values: means over the last
0.5 s; sine steer: amplitudes over the last period), ``wheel_loads_n`` (``fl``, ``fr``,
``rl``, ``rr``), ``understeer_gradient_deg_per_g`` (circle; null otherwise),
``yaw_rate_gain`` (steady yaw rate per road-wheel steer angle [1/s]; the sine steer's
amplitude ratio; null without steer), ``deceleration_m_s2`` (brake), ``speed_mps``,
``real_time_factor`` (simulated / wall time), ``single_track`` (the linear single-track
model's ``yaw_rate_gain``, ``understeer_gradient_deg_per_g``, ``sideslip_gain`` with the
same axle cornering stiffnesses), ``vehicle`` (``mass_kg``, ``wheelbase_m``,
``cg_to_front_axle_m``, ``cg_height_m``, ``track_m``, ``speed_mps``, ``drive``,
``front_cornering_stiffness_n_per_rad``, ``rear_cornering_stiffness_n_per_rad``: two
tyres each; with ``--tyres flexible`` measured on the cornering rig at each axle's static
load), ``tyre`` ("point-brush" or "flexible-3d"), ``manoeuvre``; with ``--tyres flexible``
also ``point_tyre_comparison`` (the same manoeuvre's ``yaw_rate_rad_s``,
``lateral_acceleration_m_s2``, ``sideslip_deg``, ``wheel_loads_n``, ``yaw_rate_gain``,
``understeer_gradient_deg_per_g``, ``real_time_factor`` on point-contact brush tyres of the
measured stiffnesses); with ``--manoeuvre cleat`` (``--tyres flexible``: the in-plane
flexible tyres, ``tyre`` "flexible-2d", ``single_track`` and the cornering stiffnesses
null) also ``cleat`` (``height_m``, ``length_m``, ``shape``, ``x_m``,
``static_wheel_loads_n``, ``peak_wheel_loads_n``, ``lowest_wheel_loads_n``,
``peak_fx_n``, ``lowest_fx_n``: four each; ``peak_vertical_acceleration_m_s2``,
``pitch_range_deg``, ``front_arrival_s``, ``rear_arrival_s``); with ``--out`` also ``out`` (the
files written); with ``--video`` also ``video`` (its path: a chase camera, the tyre forces
drawn, :mod:`tyremjc.viz.vehicle_video`).
"""

from __future__ import annotations

import argparse
import math
import pathlib

import numpy as np

from tyremjc.commands import _guard
from tyremjc.commands import add_params_argument
from tyremjc.commands import check_output_dir
from tyremjc.commands import dumps_json
from tyremjc.commands import print_json
from tyremjc.commands._guard import VIDEO_SUFFIXES
from tyremjc.commands._guard import Output
from tyremjc.commands._rig import write_atomic
from tyremjc.commands._rig import write_columns

_MANOEUVRES = ("straight", "step-steer", "sine-steer", "circle", "brake", "cleat")
_STEERED = ("step-steer", "sine-steer", "circle")
_MAX_G = 0.7  # the steer manoeuvres' largest linear lateral acceleration [g]
_VIDEO_FPS = 30.0  # the video's frame rate [1/s]


def add_parser(sub: argparse._SubParsersAction) -> None:
    """Registers the subcommand."""
    p = sub.add_parser(
        "vehicle",
        help="a passenger car in MuJoCo on point-contact or flexible 3-D tyres: steer, "
        "circle, brake",
        description="Drive the mid-size car (1500 kg, wheelbase 2.70 m) of docs/vehicle.md "
        "on four point-contact brush tyres, or four flexible 3-D tyres (--tyres flexible: "
        "each its own MuJoCo model co-simulated with the car), at a held speed: straight "
        "running, a step steer, "
        "a sine steer (0.5 Hz), a steady circle or braking; report yaw rate, lateral "
        "acceleration, sideslip, wheel loads, the yaw-rate gain (and the understeer "
        "gradient on the circle) against the linear single-track model with the same axle "
        "cornering stiffnesses. JSON keys: see the module docstring of "
        "tyremjc.commands.vehicle.",
    )
    p.add_argument(
        "--manoeuvre",
        default="step-steer",
        help=f"one of {list(_MANOEUVRES)} (step-steer; cleat: with --tyres flexible, "
        "straight over a cleat across the road)",
    )
    p.add_argument("--cleat-height-mm", type=float, default=10.0,
                   help="cleat height [mm], (0, 50] (10; --manoeuvre cleat)")  # fmt: skip
    p.add_argument("--cleat-length-mm", type=float, default=20.0,
                   help="cleat length [mm], (0, 50] (20; --manoeuvre cleat)")  # fmt: skip
    p.add_argument("--speed-kmh", type=float, default=60.0, help="speed [km/h], [20, 160] (60)")
    p.add_argument(
        "--steer-deg",
        type=float,
        default=1.0,
        help="road-wheel steer angle [deg], [-6, 6], nonzero for steer manoeuvres (1)",
    )
    p.add_argument(
        "--tyres",
        default="point",
        help="point (point-contact brush tyres, fast) or flexible (four flexible 3-D "
        "tyres, beam+string m = 64, each its own MuJoCo model co-simulated with the car; "
        "their cornering stiffnesses measured on the cornering rig first) (point)",
    )
    add_params_argument(p)
    p.add_argument("--workers", type=int, default=1,
                   help="threads the flexible tyres run in, [1, 4] (1)")  # fmt: skip
    p.add_argument("--force", action="store_true", help="run past the work limit")
    p.add_argument("--front-cornering-stiffness", type=float, default=55e3,
                   help="one front tyre's cornering stiffness [N/rad] (55e3; with "
                   "--tyres flexible: measured)")  # fmt: skip
    p.add_argument("--rear-cornering-stiffness", type=float, default=60e3,
                   help="one rear tyre's cornering stiffness [N/rad] (60e3; with "
                   "--tyres flexible: measured)")  # fmt: skip
    p.add_argument(
        "--video",
        metavar="PATH",
        default=None,
        help="write a chase-camera video of the manoeuvre with the tyre forces drawn "
        "(.mp4/.gif; MUJOCO_GL=egl off-screen)",
    )
    p.add_argument("--out", metavar="DIR", default=None, help="write the series and summary")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    _guard.declare(
        p,
        Output("--out", "out", "dir"),
        Output("--video", "video", "file", VIDEO_SUFFIXES),
    )
    p.set_defaults(run=run, damping=None, sidewall_damping=None)


def _check(args: argparse.Namespace) -> None:
    """Every argument, before any work."""
    args.manoeuvre = str(args.manoeuvre).lower()  # choices are case-insensitive (as --belt)
    if args.manoeuvre not in _MANOEUVRES:
        raise ValueError(f"--manoeuvre must be one of {list(_MANOEUVRES)}, got {args.manoeuvre!r}.")
    args.tyres = str(args.tyres).lower()
    if args.tyres not in ("point", "flexible"):
        raise ValueError(f"--tyres must be one of ['point', 'flexible'], got {args.tyres!r}.")
    if args.manoeuvre == "cleat" and args.tyres != "flexible":
        raise ValueError(
            "--manoeuvre cleat needs --tyres flexible: the point-contact tyre cannot envelop "
            "a cleat."
        )
    for flag, value in (("--cleat-height-mm", args.cleat_height_mm),
                        ("--cleat-length-mm", args.cleat_length_mm)):  # fmt: skip
        if not (math.isfinite(value) and 0.0 < value <= 50.0):
            raise ValueError(f"{flag} must be in (0, 50] mm, got {value!r}.")
    if isinstance(args.workers, bool) or not 1 <= args.workers <= 4:
        raise ValueError(f"--workers must be in [1, 4], got {args.workers!r}.")
    if args.params:
        from tyremjc.commands import params_from_args

        params_from_args(args)  # the file checked whole, before any work
        if args.tyres != "flexible":
            raise ValueError("--params sets the flexible tyres' parameters: add --tyres flexible.")
    if not (math.isfinite(args.speed_kmh) and 20.0 <= args.speed_kmh <= 160.0):
        raise ValueError(f"--speed-kmh must be in [20, 160], got {args.speed_kmh!r}.")
    if not (math.isfinite(args.steer_deg) and abs(args.steer_deg) <= 6.0):
        raise ValueError(f"--steer-deg must be in [-6, 6], got {args.steer_deg!r}.")
    if args.manoeuvre in _STEERED and args.steer_deg == 0.0:
        raise ValueError(f"--steer-deg must be nonzero for --manoeuvre {args.manoeuvre}.")
    for flag in ("front_cornering_stiffness", "rear_cornering_stiffness"):
        value = getattr(args, flag)
        if not (math.isfinite(value) and 1e3 <= value <= 5e5):
            name = "--" + flag.replace("_", "-")
            raise ValueError(f"{name} must be in [1e3, 5e5] N/rad, got {value!r}.")
    if args.manoeuvre in _STEERED:
        from tyremjc.theory.single_track import SingleTrack
        from tyremjc.theory.vehicle_params import VehicleParams

        car = VehicleParams()
        speed = args.speed_kmh / 3.6
        gain = SingleTrack.from_vehicle(
            car, args.front_cornering_stiffness, args.rear_cornering_stiffness
        ).yaw_rate_gain(speed)
        a_y = speed * float(gain) * math.radians(abs(args.steer_deg)) / car.gravity
        if not a_y <= _MAX_G:
            raise ValueError(
                f"--steer-deg {args.steer_deg:g} at {args.speed_kmh:g} km/h asks for about "
                f"{a_y:.2f} g (the linear single-track model), past {_MAX_G} g of the tyres' "
                f"grip (mu = 1): use a smaller --steer-deg."
            )
    if args.out is not None:
        check_output_dir(args.out, "--out")


def run(args: argparse.Namespace) -> int:
    """Runs the subcommand."""
    _check(args)
    from tyremjc.sim.point_tyre import PointTyreParams
    from tyremjc.sim.vehicle import CarOptions
    from tyremjc.sim.vehicle import run_manoeuvre

    options = CarOptions(
        front_tyre=PointTyreParams(cornering_stiffness=args.front_cornering_stiffness),
        rear_tyre=PointTyreParams(cornering_stiffness=args.rear_cornering_stiffness),
    )
    if args.tyres == "flexible":
        options = _flexible_options(args, options)
    steer = math.radians(args.steer_deg) if args.manoeuvre in _STEERED else 0.0
    every = 0
    if args.video is not None:  # about one recorded state per video frame
        every = max(1, round(1.0 / (_VIDEO_FPS * _car_timestep(options))))
    cleat = None
    if args.manoeuvre == "cleat":
        from tyremjc.model.scene import Cleat
        from tyremjc.sim.vehicle_cleat import CleatPass

        size = {"height": args.cleat_height_mm * 1e-3, "length": args.cleat_length_mm * 1e-3}
        cleat = CleatPass(cleat=Cleat(**size))
    result = run_manoeuvre(
        args.manoeuvre, speed=args.speed_kmh / 3.6, steer=steer, options=options,
        record_every=every, cleat_pass=cleat,
    )  # fmt: skip
    series = result.pop("series")
    frames = result.pop("frames", None)
    if args.tyres == "flexible" and args.manoeuvre != "cleat":
        result["point_tyre_comparison"] = _point_comparison(args, options, steer)
    if args.video is not None:
        result["video"] = _write_video(args, frames, options)
    if args.out is not None:
        result["out"] = _write(pathlib.Path(args.out), result, series, args)
    if args.json:
        print_json(result)
        return 0
    print(f"vehicle, {args.manoeuvre}, {args.speed_kmh:g} km/h, tyre {result['tyre']}")
    loads = " ".join(f"{c} {f:.0f}" for c, f in result["wheel_loads_n"].items())
    rows = [
        ("yaw rate", f"{result['yaw_rate_rad_s']:.4f} rad/s"),
        ("lateral acceleration", f"{result['lateral_acceleration_m_s2']:.3f} m/s^2"),
        ("sideslip", f"{result['sideslip_deg']:.3f} deg"),
        ("wheel loads", f"{loads} N"),
        ("real-time factor", f"{result['real_time_factor']:.2f}"),
    ]
    if result["yaw_rate_gain"] is not None:
        ref = result["single_track"]["yaw_rate_gain"]
        rows.append(
            ("yaw-rate gain", f"{result['yaw_rate_gain']:.3f} 1/s (single track {ref:.3f})")
        )
    if result["understeer_gradient_deg_per_g"] is not None:
        ref = result["single_track"]["understeer_gradient_deg_per_g"]
        value = result["understeer_gradient_deg_per_g"]
        rows.append(("understeer gradient", f"{value:.3f} deg/g (single track {ref:.3f})"))
    if "cleat" in result:
        c = result["cleat"]
        peaks = " ".join(f"{k} {v:.0f}" for k, v in c["peak_wheel_loads_n"].items())
        rows.append(("cleat peak loads", f"{peaks} N"))
        rows.append(("peak vertical accel.", f"{c['peak_vertical_acceleration_m_s2']:.2f} m/s^2"))
    if "deceleration_m_s2" in result:
        rows.append(("deceleration", f"{result['deceleration_m_s2']:.3f} m/s^2"))
    if "point_tyre_comparison" in result:
        point = result["point_tyre_comparison"]
        rows.append(("point tyres", f"yaw rate {point['yaw_rate_rad_s']:.4f} rad/s, gain "
                     f"{point['yaw_rate_gain'] or 0.0:.3f} 1/s (same stiffnesses)"))  # fmt: skip
    if "video" in result:
        rows.append(("video", result["video"]))
    for name, value in rows:
        print(f"  {name:<22}{value}")
    return 0


def _flexible_options(args: argparse.Namespace, options):
    """The car on flexible tyres: the work checked, then their cornering stiffnesses measured.

    Each axle's tyre is run on the cornering rig at its static load and the speed
    (:func:`tyremjc.sim.vehicle_tyres.cornering_stiffness`, 0.25 deg): the stiffnesses
    the single-track reference and the point-tyre comparison use.
    """
    import dataclasses

    from tyremjc.commands import params_from_args
    from tyremjc.commands._rig import carcass_damping_from_args
    from tyremjc.commands._rig import tread_from_args
    from tyremjc.sim.flex_tyre import default_tyre
    from tyremjc.sim.point_tyre import PointTyreParams
    from tyremjc.sim.rolling import RollOptions
    from tyremjc.sim.vehicle import manoeuvre_duration
    from tyremjc.sim.vehicle_tyres import cornering_stiffness

    params = params_from_args(args)
    tyre = default_tyre()
    if args.params:
        damping, sidewall = carcass_damping_from_args(args)
        tread = tread_from_args(args, tyre.tread)
        tyre = tyre.replace(tread=tread, damping=damping, sidewall_damping=sidewall)
    if args.manoeuvre == "cleat":  # its length from the cleat's place and the speed
        from tyremjc.model.vehicle import corner_geometry
        from tyremjc.sim import vehicle_cleat

        geometry = corner_geometry(options.vehicle, options.model)
        run = vehicle_cleat.CleatPass()
        duration = vehicle_cleat.duration(geometry, run, args.speed_kmh / 3.6)[1]
    else:
        duration = manoeuvre_duration(args.manoeuvre)
    duration += 0.3  # and each tyre's settle
    # The estimate's step cost is the in-plane tyre's; the 3-D tyre's step costs about 2.7
    # of it (BENCHMARKS.md: 0.37 of the 2-D model's speed), the rig's two C runs included.
    runs = 4.0 if args.manoeuvre == "cleat" else (4.0 + 1.0 / duration) / 0.37
    _guard.check_rig_work(
        params, RollOptions(tyre=tyre, duration=duration), args,
        what="the car on four flexible tyres", advice="--tyres point", runs=runs,
    )  # fmt: skip
    speed = args.speed_kmh / 3.6
    front, rear = options.vehicle.static_wheel_loads
    if args.manoeuvre == "cleat":  # the in-plane tyre: nothing to corner with
        c_front, c_rear = (
            options.front_tyre.cornering_stiffness,
            options.rear_tyre.cornering_stiffness,
        )
    else:
        c_front = cornering_stiffness(params, tyre, front, speed)
        c_rear = cornering_stiffness(params, tyre, rear, speed)
    return dataclasses.replace(
        options, tyres="flexible", tyre_params=params, tyre_model=tyre, workers=args.workers,
        front_tyre=PointTyreParams(cornering_stiffness=c_front),
        rear_tyre=PointTyreParams(cornering_stiffness=c_rear),
    )  # fmt: skip


def _car_timestep(options) -> float:
    """The car's step: the model's, or with flexible tyres a whole number of theirs."""
    if options.tyres != "flexible":
        return options.model.timestep
    from tyremjc.model.tyre import timestep as tyre_timestep
    from tyremjc.params import TyreParams
    from tyremjc.sim.flex_tyre import default_tyre
    from tyremjc.sim.vehicle import car_timestep

    tyre = options.tyre_model or default_tyre()
    dt = tyre.timestep or tyre_timestep(options.tyre_params or TyreParams(), tyre.replace(dims=3))
    return car_timestep(options.model.timestep, dt)


def _point_comparison(args: argparse.Namespace, options, steer: float) -> dict:
    """The same manoeuvre on point-contact brush tyres of the measured stiffnesses."""
    import dataclasses

    from tyremjc.sim.vehicle import run_manoeuvre

    point = dataclasses.replace(options, tyres="point")
    result = run_manoeuvre(args.manoeuvre, speed=args.speed_kmh / 3.6, steer=steer, options=point)
    keys = ("yaw_rate_rad_s", "lateral_acceleration_m_s2", "sideslip_deg", "wheel_loads_n",
            "yaw_rate_gain", "understeer_gradient_deg_per_g", "real_time_factor")  # fmt: skip
    return {k: result[k] for k in keys}


def _write_video(args: argparse.Namespace, frames, options) -> str:
    """Renders the recorded manoeuvre (:mod:`tyremjc.viz.vehicle_video`); returns the path."""
    from tyremjc.viz.vehicle_video import VehicleVideoSettings
    from tyremjc.viz.vehicle_video import vehicle_frames
    from tyremjc.viz.video import write_video

    settings = VehicleVideoSettings(fps=_VIDEO_FPS)
    kind = "flexible 3-D" if args.tyres == "flexible" else "point-brush"
    caption = f"{args.manoeuvre}, {args.speed_kmh:g} km/h, {kind} tyres"
    if args.manoeuvre in _STEERED:
        caption += f", steer {args.steer_deg:g} deg"
    images = vehicle_frames(frames, options, settings, caption=caption)
    return str(write_video(args.video, images, settings.fps))


def _write(out: pathlib.Path, result: dict, series: dict, args) -> list[str]:
    """The time series (CSV) and the summary (JSON)."""
    out.mkdir(parents=True, exist_ok=True)
    stem = f"vehicle_{args.manoeuvre}_{args.speed_kmh:g}kmh"
    columns = {
        "t_s": np.asarray(series["t"]),
        "steer_rad": np.asarray(series["steer"]),
        "speed_mps": np.asarray(series["speed"]),
        "yaw_rate_rad_s": np.asarray(series["yaw_rate"]),
        "lateral_acceleration_m_s2": np.asarray(series["lateral_acceleration"]),
        "sideslip_rad": np.asarray(series["sideslip"]),
    }
    written = [write_atomic(out / f"{stem}.csv", lambda p: write_columns(p, columns))]
    text = dumps_json(result)
    written.append(write_atomic(out / f"{stem}.json", lambda p: pathlib.Path(p).write_text(text)))
    return written
