"""`vdsg calibrate depth`: clean-ray wall samples on a synthetic map, the PNG, bad input, a real run."""

import io
import math

import numpy as np
import pytest

from vdsg.cli import main
from vdsg.commands.calibrate import scatter_png
from vdsg.engines.base import Pose
from vdsg.doom.wad import DoomMap, Linedef
from vdsg.doom.calibration import RayCaster, wall_pairs
from vdsg.doom.depth import fit_depth


def box_with_a_step() -> DoomMap:
    """A 512×512 room of one-sided walls; a two-sided line (a step) crosses it at x = 256, y ≥ 256."""
    corners = [(0.0, 0.0), (512.0, 0.0), (512.0, 512.0), (0.0, 512.0)]
    lines = [Linedef(i, corners[i], corners[(i + 1) % 4], 1, 0, 0, 0, None) for i in range(4)]
    lines.append(Linedef(4, (256.0, 256.0), (256.0, 512.0), 4, 0, 0, 0, 1))
    return DoomMap("TEST", "synthetic", tuple(corners), tuple(lines), (), ())


def test_a_ray_is_clean_only_when_the_nearest_line_is_one_sided():
    caster = RayCaster(box_with_a_step())
    assert caster.clean_wall(100.0, 100.0, 0.0) == pytest.approx(412.0)  # east wall, nothing between
    assert caster.clean_wall(100.0, 400.0, 0.0) is None  # the step is nearer
    assert caster.clearance(100.0, 400.0, 0.0) == pytest.approx(412.0), "a step does not block the walk"


def test_wall_pairs_use_the_perpendicular_distance_at_the_horizon_row():
    caster = RayCaster(box_with_a_step())
    depth = np.full((240, 320), 50, np.uint8)
    labels = np.zeros((240, 320), np.uint8)
    labels[120, :40] = 1  # a flat at the horizon there: no wall sample
    pose = Pose(312.0, 256.0, 0.0)  # facing the east wall, 200 away; the step behind
    pairs = wall_pairs(depth, labels, pose, caster, 90.0, column_step=8)
    assert len(pairs) == 40 - 5
    assert all(d == pytest.approx(200.0) for d, _ in pairs), "a fronto-parallel wall: one d⊥ for every column"
    assert all(v == 50.0 for _, v in pairs)


def test_the_scatter_is_a_png_with_points_fits_and_the_papers_lines():
    from PIL import Image

    walls = [(d, 0.14 * d - 2) for d in np.linspace(50, 900, 50)]
    sprites = [(d, 0.136 * d - 0.8) for d in np.linspace(50, 900, 50)]
    fits = {"walls": fit_depth(*zip(*walls)), "sprites": fit_depth(*zip(*sprites))}
    data = scatter_png(walls, sprites, fits, 127)
    image = Image.open(io.BytesIO(data))
    assert image.format == "PNG" and image.size == (1000, 625)
    pixels = np.asarray(image.convert("RGB"))
    assert (pixels.min(axis=2) < 250).mean() > 0.02  # something is drawn, not a blank page


def test_no_walk_is_refused_in_one_line(capsys):
    assert main(["calibrate", "depth", "--decisions", "0"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("vdsg: `0` decisions is no walk") and err.count("\n") == 1


@pytest.mark.engine
def test_calibrate_depth_on_e1m1(tmp_path, capsys):
    png = tmp_path / "depth.png"
    assert main(["calibrate", "depth", "--resolution", "320x240", "--decisions", "450", "--png", str(png)]) == 0
    out = capsys.readouterr().out
    assert "walls: depth = 0.1" in out and "sprites: depth = 0.13" in out and "map units per step" in out
    assert png.read_bytes()[:4] == b"\x89PNG"
    slope = float(out.split("sprites: depth = ")[1].split("·")[0])
    assert math.isclose(1 / slope, 7.35, rel_tol=0.03), "about 7.3 map units per step (docs/doom.md §5)"
