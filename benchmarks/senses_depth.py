"""Measure the scale of ViZDoom's depth buffer against the known positions of the sprites in view.

A scripted walk through E1M1 (tests/senses/doom_walk.py); at every decision, each visible sprite
gives one pair (perpendicular distance from its map position, median depth of its pixels) unless
the buffer saturated there. A robust line fit gives depth = slope·d⊥ + intercept per resolution.

Run from the checkout:  .venv/bin/python benchmarks/senses_depth.py [--decisions 1200] [--seeds 1 2 3]
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tests.senses.doom_walk import walk  # noqa: E402
from vdsg.senses.doom_depth import fit_depth, saturation, sprite_pairs  # noqa: E402


def machine() -> str:
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    return next((line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name")), "unknown")


def collect(seed: int, decisions: int, resolution: str) -> list[tuple[float, float]]:
    pairs: list[tuple[float, float]] = []

    def on_state(state, pose) -> None:
        sprites = [(l.value, l.object_position_x, l.object_position_y) for l in state.labels]
        pairs.extend(sprite_pairs(state.depth_buffer, state.labels_buffer, sprites, pose))

    walk(seed, decisions, resolution=resolution, on_state=on_state)
    return pairs


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decisions", type=int, default=1200)
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--resolutions", nargs="+", default=["320X240", "640X480"])
    args = parser.parse_args()
    print(f"machine: {machine()}")
    for resolution in args.resolutions:
        pairs = [p for seed in args.seeds for p in collect(seed, args.decisions, resolution)]
        d, v = zip(*pairs)
        fit = fit_depth(d, v)
        height = int(resolution.split("X")[1])
        print(f"{resolution} (saturates at {saturation(height)}): " + fit.describe("sprites")
              + f" [{len(pairs)} pairs before trimming]")
    return 0


if __name__ == "__main__":
    sys.exit(main())
