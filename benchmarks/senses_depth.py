"""Measure the scale of ViZDoom's depth buffer, walls and sprites apart, at 320×240 and 640×480.

The walk and the samples are those of `vdsg calibrate depth` (vdsg.doom.calibration): walls
seen along clean rays (the nearest line is one-sided) against their perpendicular distance, and
sprites against their known map positions. Several seeds are pooled per resolution; the figures
printed here are the ones vdsg.doom.depth.MEASURED holds.

Run from the checkout:  .venv/bin/python benchmarks/senses_depth.py [--decisions 1200] [--seeds 1 2 3]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vdsg.commands.calibrate import collect  # noqa: E402
from vdsg.doom.adapter import VizDoomEngine  # noqa: E402
from vdsg.doom.wad import load_map  # noqa: E402
from vdsg.doom.calibration import RayCaster  # noqa: E402
from vdsg.doom.depth import fit_depth, saturation  # noqa: E402


def machine() -> str:
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    return next((line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name")), "unknown")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decisions", type=int, default=1200)
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--resolutions", nargs="+", default=["320x240", "640x480"])
    args = parser.parse_args()
    print(f"machine: {machine()}; E1M1 skill 3, {args.decisions} decisions per seed, seeds {args.seeds}")
    for resolution in args.resolutions:
        walls, sprites = [], []
        with VizDoomEngine(resolution=resolution) as engine:
            caster = RayCaster(load_map(str(engine.iwad), engine.map_name))
            for seed in args.seeds:
                samples = collect(engine, caster, args.decisions, seed)
                walls += samples.walls
                sprites += samples.sprites
        height = int(resolution.split("x")[1])
        print(f"{resolution} (saturates at {saturation(height)}):")
        print("  " + fit_depth(*zip(*walls)).describe("walls"))
        print("  " + fit_depth(*zip(*sprites)).describe("sprites"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
