"""README images: a mosaic of the first modes of the beam+string tyre, as GIF and PNG.

Computes the modes of the MuJoCo tyre on a fixed rim (mjd_transitionFD) and renders
the --modes selected, tiled --columns wide, each tile labelled with its modal number n,
group and frequency. The motion is exaggerated (the largest belt displacement is
--amplitude times the radius R) and slowed (--period seconds of video per cycle), as the
caption strip says. Writes, under --out:

  modes_mosaic.gif   the animation (--duration s at --fps; GIF delays are centiseconds)
  modes_mosaic.png   the still at the largest displacement (a quarter period in)
  modes_mosaic.json  the rendered modes (index, n, group, frequency), settings, parameters

Usage:
  python scripts/render_modes.py [--params FILE] [--belt BELT] [-m M] [--modes SPEC]
      [--columns C] [--tile-width W] [--tile-height H] [--duration S] [--period S]
      [--fps F] [--amplitude A] [--out DIR]

Example:
  MUJOCO_GL=egl python scripts/render_modes.py --out renders/readme
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import pathlib
from collections.abc import Sequence

from tyremjc import render
from tyremjc.modal import modal_analysis
from tyremjc.model import TyreModelConfig
from tyremjc.model import build_model
from tyremjc.params import TyreParams
from tyremjc.params import load_params


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("--params", metavar="FILE", help="parameter file (.json/.toml, SI)")
    parser.add_argument("--belt", default="beamstring", choices=("truss", "beam", "beamstring"))
    parser.add_argument("-m", dest="m", type=int, default=64, help="belt elements (even)")
    parser.add_argument(
        "--modes",
        default="n0r,n1r,n2r,n3r,n4r,n5r,n0t,n1t",
        help="modes to show (render.parse_modes: '1-8', or n<N><group> items; default the "
        "lowest radial modes n = 0..5 and the first two tangential ones, one of each pair)",
    )
    parser.add_argument("--columns", type=int, default=4, help="tiles per row")
    parser.add_argument("--tile-width", type=int, default=200, help="tile width [px]")
    parser.add_argument("--tile-height", type=int, default=150, help="tile height [px]")
    parser.add_argument("--duration", type=float, default=2.0, help="GIF length [s]")
    parser.add_argument("--period", type=float, default=1.0, help="video seconds per cycle")
    parser.add_argument("--fps", type=float, default=20.0, help="frame rate [1/s]")
    parser.add_argument(
        "--amplitude", type=float, default=0.05, help="largest displacement / R [-]"
    )
    parser.add_argument("--out", default="renders/readme", help="output folder")
    parser.add_argument("--progress", action="store_true", help="show a progress bar")
    args = parser.parse_args(argv)

    params = load_params(args.params) if args.params else TyreParams()
    config = TyreModelConfig(belt=args.belt, m=args.m)
    model = build_model(params, config)
    result = modal_analysis(model, params, config)
    try:
        modes = render.parse_modes(args.modes, result.table)
    except ValueError as e:
        parser.error(str(e))
    animation = render.ModeAnimation(
        amplitude=args.amplitude, period=args.period, duration=args.duration, fps=args.fps
    )
    options = render.TILE_OPTIONS.replace(width=args.tile_width, height=args.tile_height)
    frames = render.mode_mosaic(
        model,
        result,
        modes,
        columns=args.columns,
        options=options,
        animation=animation,
        progress="mosaic" if args.progress else False,
    )

    out = pathlib.Path(args.out)
    gif = render.write_video(out / "modes_mosaic.gif", frames, animation.fps)
    still = int(round(animation.period * animation.fps / 4)) % len(frames)
    png = render.write_image(out / "modes_mosaic.png", frames[still])
    info = {
        "belt": config.belt.value,
        "m": config.m,
        "method": result.method,
        "frames": len(frames),
        "size": [int(frames.shape[2]), int(frames.shape[1])],
        "still_frame": still,
        "animation": dataclasses.asdict(animation),
        "amplitude_m": animation.amplitude * params.radius,
        "modes": [
            {
                "index": k + 1,
                "n": int(result.table.n[k]),
                "group": str(result.table.group[k]),
                "freq_hz": round(float(result.freq_hz[k]), 6),
            }
            for k in modes
        ],
        "params": params.to_dict(),
    }
    meta = out / "modes_mosaic.json"
    meta.write_text(json.dumps(info, indent=2) + "\n", encoding="utf-8")
    for path in (gif, png, meta):
        print(f"wrote {path} ({path.stat().st_size / 1024:.0f} KiB)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
