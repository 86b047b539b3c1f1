"""`vdsg calibrate depth`: measure the scale of ViZDoom's depth buffer against the map and the sprites.

A short scripted walk on the map collects walls seen along clean rays (the nearest line is one-sided)
and visible sprites at their known positions (vdsg.doom.calibration); each set is fitted as
depth = slope·d⊥ + intercept (vdsg.doom.depth.fit_depth). Prints both fits beside the
paper's figures and writes a PNG scatter with the fitted lines.
"""

from __future__ import annotations

import argparse
import struct
import zlib
from pathlib import Path

import numpy as np

from vdsg.doom.depth import DepthFit, fit_depth, saturation

NAME = "calibrate"
HELP = "measure a sensor's scale on a real engine: `depth` fits ViZDoom's depth buffer to map distances"

# The paper's figures at 640×480 (issue 5), printed beside ours.
PAPER = {
    "walls": "depth = 0.1309·d⊥ − 1.04, 7.64 map units per step, 1336 samples",
    "sprites": "depth = 0.1360·d⊥ − 0.82, 7.35 map units per step, 367 samples",
}
COLUMN_STEP = {240: 4, 480: 8}  # sample one screen column in this many: 80 rays a frame
# Clean rays to walls are mostly short ones (farther, something two-sided is usually in between),
# and within a few metres the buffer reads about two steps under the far-range line; the walls
# beyond this distance are fitted again on their own so the two regimes can be told apart.
FAR_WALL_M = 4.0
MIN_PAIRS = 10


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("sensor", choices=["depth"], help="what to calibrate")
    parser.add_argument("--map", default="E1M1", help="the map to walk (default E1M1)")
    parser.add_argument("--resolution", default="640x480", help="320x240 or 640x480 (default)")
    parser.add_argument("--iwad", metavar="PATH", help="your own IWAD (default: Freedoom's freedoom1.wad)")
    parser.add_argument("--skill", type=int, default=3)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--decisions", type=int, default=1200, help="length of the walk (default 1200)")
    parser.add_argument("--png", metavar="PATH", help="where to write the scatter (default depth-<map>-<resolution>.png)")


def run(args: argparse.Namespace) -> int:
    from vdsg.doom.adapter import VizDoomEngine
    from vdsg.doom.wad import load_map
    from vdsg.doom.calibration import CalibrationError, RayCaster

    if args.decisions <= 0:
        raise CalibrationError(f"`{args.decisions}` decisions is no walk: give a positive number")
    with VizDoomEngine(iwad=args.iwad, map_name=args.map, skill=args.skill, resolution=args.resolution) as engine:
        caster = RayCaster(load_map(str(engine.iwad), engine.map_name))
        samples = collect(engine, caster, args.decisions, args.seed)
    height = int(args.resolution.lower().split("x")[1])
    fits = {}
    for name, pairs in (("walls", samples.walls), ("sprites", samples.sprites)):
        if len(pairs) < MIN_PAIRS:
            raise CalibrationError(f"the walk saw {len(pairs)} {name} to fit: walk longer (`--decisions`)")
        fits[name] = fit_depth(*zip(*pairs))
    far = [p for p in samples.walls if p[0] >= FAR_WALL_M * engine.units.units_per_metre]
    far_name = f"walls beyond {FAR_WALL_M:.0f} m"
    print(f"depth buffer at {args.resolution} on {engine.map_name} (saturates at {saturation(height)}), "
          f"{args.decisions} decisions, seed {args.seed}")
    for name, fit in fits.items():
        print(f"  {fit.describe(name)}")
        if name in PAPER:
            print(f"  {'':{len(name)}}  paper at 640x480: {PAPER[name]}")
    if len(far) >= MIN_PAIRS:
        print(f"  {fit_depth(*zip(*far)).describe(far_name)}")
    else:
        print(f"  {far_name}: {len(far)} samples, too few to fit")
    png = Path(args.png or f"depth-{engine.map_name}-{args.resolution}.png")
    png.write_bytes(scatter_png(samples.walls, samples.sprites, fits, saturation(height)))
    print(f"  scatter with the fits: {png}")
    return 0


def collect(engine, caster, decisions: int, seed: int):
    """Walk the map and gather wall and sprite pairs (a new episode after each death or exit)."""
    from vdsg.doom.calibration import CalibrationWalk, Samples, detail_sprite_pairs, wall_pairs
    from vdsg.spec import BUTTONS, Button, ButtonVector, concrete_atoms, mask_command

    samples = Samples()
    walker = CalibrationWalk(engine.units, caster, np.random.default_rng(seed))
    obs = engine.reset(seed)
    step = COLUMN_STEP.get(engine_height(engine), 8)
    for n in range(decisions):
        if obs.terminal:
            obs = engine.reset(seed + n)
            walker = CalibrationWalk(engine.units, caster, np.random.default_rng(seed + n))
        detail = obs.detail
        if walker.moved(obs.pose):  # standing still would only repeat the last samples
            samples.walls += wall_pairs(detail.depth, detail.labels_buffer, obs.pose, caster, engine.units.fov_deg, step)
            samples.sprites += detail_sprite_pairs(detail, obs.pose)
        run_ahead, turn, use = walker.act(obs.pose)
        pressed = [False] * len(BUTTONS)
        pressed[Button.FORWARD] = pressed[Button.SPEED] = run_ahead
        pressed[Button.USE] = use
        if turn:
            pressed[Button.TURN_LEFT if turn > 0 else Button.TURN_RIGHT] = True
        # No orders stand during a calibration: the mask passes the walker's buttons unchanged.
        command = mask_command(ButtonVector(tuple(pressed), turn or None), concrete_atoms(), ())
        obs = engine.step(command, engine.units.tics_per_decision)
    return samples


def engine_height(engine) -> int:
    return int(engine.resolution.lower().split("x")[1])


# --- the scatter -------------------------------------------------------------------------------


def scatter_png(walls, sprites, fits: dict[str, DepthFit], top: int, size: tuple[int, int] = (640, 400)) -> bytes:
    """A PNG: walls in blue, sprites in red, each fit as a darker line; axes d⊥ (x) and depth (y)."""
    width, height = size
    canvas = np.full((height, width, 3), 255, dtype=np.uint8)
    every = [d for d, _ in walls + sprites]
    x_max = max(every) * 1.05 if every else 1.0
    margin = 20

    def px(d, v):
        x = margin + (np.asarray(d, float) / x_max) * (width - 2 * margin)
        y = height - margin - (np.asarray(v, float) / top) * (height - 2 * margin)
        return np.clip(x.astype(int), 0, width - 1), np.clip(y.astype(int), 0, height - 1)

    canvas[height - margin, margin:width - margin] = 0  # the axes
    canvas[margin:height - margin, margin] = 0
    for pairs, colour in ((walls, (60, 90, 220)), (sprites, (220, 50, 50))):
        if pairs:
            x, y = px(*zip(*pairs))
            canvas[y, x] = colour
    for name, colour in (("walls", (0, 0, 120)), ("sprites", (120, 0, 0))):
        if name in fits:
            d = np.linspace(0, x_max, 2000)
            x, y = px(d, fits[name].slope * d + fits[name].intercept)
            inside = (y > margin) & (y < height - margin)
            canvas[y[inside], x[inside]] = colour
    return _png(canvas)


def _png(rgb: np.ndarray) -> bytes:
    """Encode an (H, W, 3) uint8 image as PNG (no filter, zlib)."""
    height, width, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[r].tobytes() for r in range(height))

    def chunk(kind: bytes, data: bytes) -> bytes:
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 6)) + chunk(b"IEND", b"")
