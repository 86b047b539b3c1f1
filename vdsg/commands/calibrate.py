"""`vdsg calibrate depth`: measure the scale of ViZDoom's depth buffer against the map and the sprites.

A short scripted walk on the map collects walls seen along clean rays (the nearest line is one-sided)
and visible sprites at their known positions (vdsg.doom.calibration); each set is fitted as
depth = slope·d⊥ + intercept (vdsg.doom.depth.fit_depth). Prints both fits beside the
paper's figures and draws the scatter with both fits and the paper's lines (matplotlib, Agg).
"""

from __future__ import annotations

import argparse
import io
from pathlib import Path

import numpy as np

from vdsg.doom.depth import DepthFit, fit_depth, saturation

NAME = "calibrate"
HELP = "measure a sensor's scale on a real engine: `depth` fits ViZDoom's depth buffer to map distances"

# The paper's fits at 640×480 (docs/measurements.md), printed beside ours and drawn on the scatter:
# (slope, intercept, samples).
PAPER_FITS = {"walls": (0.1309, -1.04, 1336), "sprites": (0.1360, -0.82, 367)}
PAPER = {name: f"depth = {a:.4f}·d⊥ − {abs(b):.2f}, {1 / a:.2f} map units per step, {n} samples"
         for name, (a, b, n) in PAPER_FITS.items()}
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
    parser.add_argument("--quiet", action="store_true", help="no progress bar on the terminal")


def run(args: argparse.Namespace) -> int:
    from vdsg.doom.adapter import VizDoomEngine
    from vdsg.doom.wad import load_map
    from vdsg.doom.calibration import CalibrationError, RayCaster

    if args.decisions <= 0:
        raise CalibrationError(f"`{args.decisions}` decisions is no walk: give a positive number")
    with VizDoomEngine(iwad=args.iwad, map_name=args.map, skill=args.skill, resolution=args.resolution) as engine:
        caster = RayCaster(load_map(str(engine.iwad), engine.map_name))
        samples = collect(engine, caster, args.decisions, args.seed, quiet=args.quiet)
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
    try:
        png.write_bytes(scatter_png(samples.walls, samples.sprites, fits, saturation(height),
                                    title=f"ViZDoom depth buffer at {args.resolution} on {engine.map_name}, "
                                          f"{args.decisions} decisions, seed {args.seed}"))
    except OSError as exc:
        raise CalibrationError(f"cannot write `{png}`: {exc.strerror or exc}") from None
    print(f"  scatter with the fits: {png}")
    return 0


def collect(engine, caster, decisions: int, seed: int, *, quiet: bool = False):
    """Walk the map and gather wall and sprite pairs (a new episode after each death or exit)."""
    from vdsg.doom.calibration import CalibrationWalk, Samples, detail_sprite_pairs, wall_pairs
    from vdsg.progress import tracked
    from vdsg.spec import BUTTONS, Button, ButtonVector, concrete_atoms, mask_command

    samples = Samples()
    walker = CalibrationWalk(engine.units, caster, np.random.default_rng(seed))
    obs = engine.reset(seed)
    step = COLUMN_STEP.get(engine_height(engine), 8)
    for n in tracked(range(decisions), decisions, "calibrating: walking", quiet=quiet, unit="decision"):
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


def scatter_png(walls, sprites, fits: dict[str, DepthFit], top: int, *, title: str = "ViZDoom depth buffer") -> bytes:
    """The scatter as PNG bytes: wall and sprite samples, both fits, the paper's two lines, a legend;
    x in map units (d⊥), y in depth steps up to the buffer's saturation `top`."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    every = [d for d, _ in walls + sprites]
    x_max = max(every) * 1.05 if every else 1.0
    fig, ax = plt.subplots(figsize=(10, 6.25), layout="constrained")
    try:
        for pairs, name, colour in ((walls, "walls", "#1f77b4"), (sprites, "sprites", "#d62728")):
            if pairs:
                d, v = zip(*pairs)
                ax.scatter(d, v, s=6, alpha=0.35, color=colour, linewidths=0, label=f"{name}: {len(pairs)} samples")
        d = np.linspace(0.0, x_max, 200)
        for name, colour in (("walls", "#0b3d91"), ("sprites", "#8b0000")):
            if name in fits:
                fit = fits[name]
                ax.plot(d, fit.slope * d + fit.intercept, color=colour, linewidth=2,
                        label=f"{name}, this fit: {fit.slope:.4f}·d⊥ {'+' if fit.intercept >= 0 else '−'} {abs(fit.intercept):.2f}")
            slope, intercept, _ = PAPER_FITS[name]
            ax.plot(d, slope * d + intercept, color=colour, linewidth=1.5, linestyle="--",
                    label=f"{name}, the paper at 640×480: {slope:.4f}·d⊥ − {abs(intercept):.2f}")
        ax.axhline(top, color="#555555", linewidth=1, linestyle=":", label=f"the buffer saturates at {top}")
        ax.set_xlim(0, x_max)
        ax.set_ylim(0, top * 1.05)
        ax.set_xlabel("perpendicular distance d⊥ (map units)")
        ax.set_ylabel("depth buffer value (depth steps)")
        ax.set_title(title)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper left", fontsize=9, markerscale=3)
        out = io.BytesIO()
        fig.savefig(out, format="png", dpi=100)
    finally:
        plt.close(fig)
    return out.getvalue()
