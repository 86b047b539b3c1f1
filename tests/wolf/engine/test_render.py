"""The renderer against the Wolf3D projection law: wall heights, recessed and sliding doors, sprites."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vdsg.wolf.engine.actors import spawn_stand
from vdsg.wolf.engine.constants import DR_OPEN, FOCALLENGTH, GUARD, TILEGLOBAL
from vdsg.wolf.engine.level import setup_level
from vdsg.wolf.engine.palette import FLOOR_COLOUR, DEFAULT_CEILING_COLOUR, vga_palette
from vdsg.wolf.engine.projection import FOV_DEG, HEIGHTNUMERATOR, PIXEL_FOCAL, SCALE, VIEW_HEIGHT, VIEW_WIDTH
from vdsg.wolf.engine.render import render
from vdsg.wolf.engine.textures import Textures

from .helpers import box_map

PALETTE = vga_palette()
CEILING, FLOOR = tuple(PALETTE[DEFAULT_CEILING_COLOUR]), tuple(PALETTE[FLOOR_COLOUR])
TEXTURES = Textures()
ATLAS = TEXTURES.atlas(CEILING, FLOOR)


def scene(cells: dict, tile: tuple[int, int], angle: int, x_offset: int = 0):
    world = setup_level(box_map(cells | {(2, 2): ">", (29, 29): "S"}), 2, 0)
    p = world.player
    p.tilex, p.tiley = tile
    p.x, p.y = (tile[0] << 16) + 0x8000 + x_offset, (tile[1] << 16) + 0x8000
    p.angle = angle
    return world


def wall_pixels(frame: np.ndarray, column: int) -> int:
    col = frame[:, column]
    background = np.all(col == CEILING, axis=1) | np.all(col == FLOOR, axis=1)
    return int((~background).sum())


@pytest.mark.parametrize("distance", [0.75, 1.0, 1.5, 2.0, 3.5, 6.0, 11.0])
def test_wall_height_follows_the_projection_law(distance: float) -> None:
    # facing east at a flat wall: the eye is FOCALLENGTH behind the player's centre
    wall_x = 20
    eye_x = wall_x - distance
    player_x = int(round((eye_x * TILEGLOBAL) + FOCALLENGTH))
    world = scene({(wall_x, y): "#" for y in range(1, 31)}, (player_x >> 16, 10), 0, 0)
    world.player.x = player_x
    frame = render(world, TEXTURES, ATLAS)
    nx = int(round(distance * TILEGLOBAL))
    expected = 2 * ((HEIGHTNUMERATOR // (nx >> 8)) >> 3)  # 2 * (wallheight >> 3), WL_DRAW.C
    for column in (0, 80, 159, 160, 240, 319):
        assert abs(frame.teacher.hit_distance[column] - distance) < 2e-4
        assert frame.teacher.hit_kind[column] == "wall"
        assert wall_pixels(frame.image, column) == min(expected, VIEW_HEIGHT)
    if expected <= VIEW_HEIGHT:  # and that is the law h = scale / d, within the rounding to even pixels
        assert abs(expected - SCALE / distance) <= 2.5


def test_field_of_view_and_focal_length() -> None:
    assert FOV_DEG == pytest.approx(2 * math.degrees(math.atan(160 / 218.75)))
    assert FOV_DEG == pytest.approx(72.366, abs=1e-3)
    assert PIXEL_FOCAL == 218.75 and SCALE == 218


def test_a_pillar_appears_at_its_bearing() -> None:
    world = scene({(16, 7): "#"}, (10, 10), 0)  # pillar north-east of the eye
    frame = render(world, TEXTURES, ATLAS)
    eye_x = (world.player.x - FOCALLENGTH) / TILEGLOBAL
    eye_y = world.player.y / TILEGLOBAL
    bearing = math.atan2(eye_y - 7.5, 16.5 - eye_x)  # left of the view direction
    column = int(round(VIEW_WIDTH / 2 - 0.5 - PIXEL_FOCAL * math.tan(bearing)))
    assert frame.teacher.hit_kind[column] == "wall"
    assert (int(frame.teacher.hit_tile_x[column]), int(frame.teacher.hit_tile_y[column])) == (16, 7)


def door_scene(position: int):
    cells = {(14, y): "#" for y in range(1, 31)} | {(14, 10): "|"}
    world = scene(cells, (12, 10), 0)
    door = world.doors[0]
    door.position = position
    if position == 0xFFFF:
        door.action = DR_OPEN
        world.actorat[10 * 64 + 14] = 0
    return world, door


def test_a_shut_door_is_recessed_half_a_tile() -> None:
    world, _ = door_scene(0)
    frame = render(world, TEXTURES, ATLAS)
    eye_x = (world.player.x - FOCALLENGTH) / TILEGLOBAL
    assert frame.teacher.hit_kind[159] == "door"
    assert frame.teacher.hit_distance[159] == pytest.approx(14.5 - eye_x, abs=1e-4)
    assert frame.teacher.hit_kind[0] == "wall"
    assert frame.teacher.hit_distance[0] == pytest.approx(14 - eye_x, abs=1e-4)


def test_a_sliding_door_is_drawn_only_where_its_slab_is() -> None:
    world, _ = door_scene(0xC000)  # three quarters open: the slab covers y fractions 0.75..1
    frame = render(world, TEXTURES, ATLAS)
    eye_x = (world.player.x - FOCALLENGTH) / TILEGLOBAL
    eye_y = world.player.y / TILEGLOBAL
    plane = 14.5 - eye_x
    for column in range(VIEW_WIDTH):
        slope = (VIEW_WIDTH / 2 - 0.5 - column) / PIXEL_FOCAL  # tan of the ray's offset, left positive
        y_at_door = eye_y - plane * slope
        if not 10 <= y_at_door < 11 or abs(y_at_door - 10.75) < 0.01:
            continue
        door_here = frame.teacher.hit_kind[column] == "door"
        assert door_here == (y_at_door - 10 >= 0.75), column
        if not door_here:
            assert frame.teacher.hit_distance[column] > plane  # seen through the opening


def test_an_open_door_is_not_drawn() -> None:
    world, _ = door_scene(0xFFFF)
    frame = render(world, TEXTURES, ATLAS)
    assert "door" not in frame.teacher.hit_kind


def test_sprites_are_hidden_behind_nearer_walls() -> None:
    # a pillar two tiles ahead hides the middle of a guard six tiles ahead, offset to the right
    world = scene({(13, 10): "#"}, (10, 10), 0)
    guard = spawn_stand(world, GUARD, 16, 11, 4)
    frame = render(world, TEXTURES, ATLAS)
    t = frame.teacher
    covered = np.nonzero(t.sprite_id == guard.uid)[0]
    assert len(covered) > 0 and guard.uid in frame.drawn
    assert all(t.sprite_kind[c] == "guard" for c in covered)
    assert np.all(t.sprite_distance[covered] < t.hit_distance[covered])
    assert np.all(t.hit_tile_x[covered] != 13)  # never where the pillar is in front
    # columns of the guard's span that the pillar covers show the pillar
    span = range(guard.viewx - (guard.viewheight >> 3), guard.viewx + (guard.viewheight >> 3))
    hidden = [c for c in span if 0 <= c < VIEW_WIDTH and t.hit_tile_x[c] == 13]
    assert hidden and all(t.sprite_id[c] != guard.uid for c in hidden)


def test_frame_shape_and_type() -> None:
    world = scene({}, (10, 10), 30)
    frame = render(world, TEXTURES, ATLAS)
    assert frame.image.shape == (VIEW_HEIGHT, VIEW_WIDTH, 3) and frame.image.dtype == np.uint8
    assert np.all(frame.image[0, 0] == CEILING) and np.all(frame.image[-1, 0] == FLOOR)
