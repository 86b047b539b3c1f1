"""The Wolfenstein teacher on tiny maps rendered by the bundled engine: walls, doors, sprites, flats.

Each scene is a one-room map (tests/wolf/engine/helpers.box_map) with the eye placed exactly,
facing east, rendered by the engine's own renderer; the lesson is checked against the geometry
(distances from the map) and against the frame itself (which working pixels show what).
"""

from __future__ import annotations

import numpy as np
import pytest

from tests.wolf.engine.helpers import box_map
from vdsg.engines.base import Observation, Pose
from vdsg.wolf.engine.artwork import CLASS_COLOURS
from vdsg.wolf.engine.constants import FOCALLENGTH, GUARD, TILEGLOBAL
from vdsg.wolf.engine.detail import build_detail, build_grid
from vdsg.wolf.engine.engine import UNITS
from vdsg.wolf.engine.level import setup_level
from vdsg.wolf.engine.palette import DEFAULT_CEILING_COLOUR, FLOOR_COLOUR, vga_palette
from vdsg.wolf.engine.render import render
from vdsg.wolf.engine.textures import Textures
from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.labelling import NONE
from vdsg.senses.eye.lesson import NOT_TAUGHT
from vdsg.senses.eye.quantiser import WORKING_COLUMNS, WORKING_ROWS, FrameError, sample_indices, shrink
from vdsg.wolf.teacher import (
    WolfTeacher, half_heights_px, pack, predicted_k_rows, sprite_class, sprite_rows,
)

PALETTE = vga_palette()
CEILING, FLOOR = tuple(PALETTE[DEFAULT_CEILING_COLOUR]), tuple(PALETTE[FLOOR_COLOUR])
TEXTURES = Textures()
ATLAS = TEXTURES.atlas(CEILING, FLOOR)
ROW = 10  # the eye's map row
SAMPLE_ROWS, SAMPLE_COLS = sample_indices(200, 320)


def view(cells: dict, eye_x: float):
    """(detail, frame) of a room with the given cells, the eye at (eye_x, row 10.5) facing east."""
    world = setup_level(box_map(cells | {(2, 2): ">", (29, 29): "S"}), 2, 0)
    p = world.player
    p.x = int(round(eye_x * TILEGLOBAL)) + FOCALLENGTH  # the eye sits FOCALLENGTH behind the player
    p.y = (ROW << 16) + 0x8000
    p.tilex, p.tiley, p.angle = p.x >> 16, ROW, 0
    frame = render(world, TEXTURES, ATLAS)
    return build_detail(world, build_grid(world), frame.teacher, frame.drawn, 1, ()), frame.image


def wall_at(x: int) -> dict:
    return {(x, y): "#" for y in range(1, 31)}


def flat_rows(frame: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Working pixels showing the ceiling colour, and the floor colour."""
    small = pack(shrink(frame))
    return small == pack(np.array(CEILING, np.uint8)), small == pack(np.array(FLOOR, np.uint8))


@pytest.mark.parametrize("distance", [1.5, 3.0, 6.0, 12.0])
def test_a_wall_at_a_known_distance(distance: float) -> None:
    detail, frame = view(wall_at(20), 20 - distance)
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    assert np.all(lesson.column_label == Seen.WALL)
    assert np.allclose(lesson.distance_perp, distance, atol=1e-4), "facing a flat wall, d⊥ is the same everywhere"
    ceiling, floor = flat_rows(frame)
    for c in range(WORKING_COLUMNS):  # the rows the law gives are the rows the frame shows
        wall = np.flatnonzero(~ceiling[:, c] & ~floor[:, c])
        assert (lesson.top[c], lesson.bottom[c]) == (wall[0], wall[-1] + 1)
        px = lesson.pixel_class[:, c]
        assert np.all(px[:wall[0]] == Seen.CEILING) and np.all(px[wall[0]:wall[-1] + 1] == Seen.WALL)
        assert np.all(px[wall[-1] + 1:] == Seen.FLOOR)
    column = frame[:, SAMPLE_COLS[5]]
    wall_px = int((~np.all(column == CEILING, axis=1) & ~np.all(column == FLOOR, axis=1)).sum())
    assert lesson.extent[5] * 200 / WORKING_ROWS == pytest.approx(wall_px), "the true extent, in working rows"
    assert lesson.rangeable.all()
    along = lesson.profile.distances * np.cos(np.radians(lesson.profile.bearings_deg))
    assert np.allclose(along, distance, atol=1e-4), "the profile is euclidean along each column's ray"


def test_the_height_law_predicts_k() -> None:
    assert predicted_k_rows(218, 200) == pytest.approx(43.6)
    d = np.array([1.0, 2.0, 4.0, 8.0])
    assert np.all(np.abs(2 * half_heights_px(d, 218) - 218 / d) <= 2.0), "≈ scale_px / d pixels tall"


def test_a_wall_filling_the_view_is_named_but_not_taught_nor_ranged() -> None:
    detail, frame = view(wall_at(20), 19.5)
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    assert np.all(lesson.column_label == Seen.WALL) and not lesson.rangeable.any()
    assert np.all(lesson.pixel_class == NOT_TAUGHT)


def test_columns_map_onto_the_render_by_the_eyes_nearest_sample() -> None:
    detail, frame = view(wall_at(20) | {(16, 8): "#", (15, 12): "#"}, 10.0)  # two pillars, off-centre
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    t = detail.teacher
    assert np.allclose(lesson.distance_perp, t.hit_distance[SAMPLE_COLS])
    pillar = np.flatnonzero(lesson.distance_perp < 9)
    assert pillar.size and np.all(np.isin(t.hit_tile_x[SAMPLE_COLS[pillar]], (15, 16)))


def test_a_door_tile_is_labelled_door() -> None:
    detail, frame = view(wall_at(14) | {(14, ROW): "|"}, 12.0)
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    centre = slice(28, 36)
    assert np.all(lesson.column_label[centre] == Seen.DOOR)
    assert np.allclose(lesson.distance_perp[centre], 2.5, atol=1e-4), "the slab stands in the tile's middle"
    assert np.all(lesson.column_label[:4] == Seen.WALL) and np.allclose(lesson.distance_perp[:4], 2.0, atol=1e-4)
    c = 32
    assert np.all(lesson.pixel_class[lesson.top[c]:lesson.bottom[c], c] == Seen.DOOR)


def test_an_enemy_nearer_than_the_wall_overwrites_its_columns() -> None:
    detail, frame = view(wall_at(20) | {(13, ROW): "3"}, 10.0)  # a standing guard 3.5 tiles ahead
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    guard = next(a for a in detail.actors if a.kind == GUARD)
    covered = detail.teacher.sprite_id[SAMPLE_COLS] == guard.id
    enemy = lesson.column_label == Seen.ENEMY
    assert enemy.sum() >= 4 and np.all(covered[enemy])
    assert np.all(lesson.column_label[~covered] == Seen.WALL), "the wall keeps every column the guard leaves"
    assert np.allclose(lesson.distance_perp[enemy], guard.x - 10.0 - 0.25, atol=1e-3), "its drawn plane"
    ceiling, floor = flat_rows(frame)
    assert not np.any((lesson.pixel_class == Seen.ENEMY) & (ceiling | floor)), "no flat pixel taught as enemy"
    body = pack(shrink(frame)) == pack(np.array(CLASS_COLOURS[GUARD], np.uint8))
    rows = np.arange(WORKING_ROWS)[:, None]
    band = (rows >= 18) & (rows < 22)  # the wall's rows at ten tiles: frame rows 90..109
    assert (lesson.top[0], lesson.bottom[0]) == (18, 22)
    assert body.any() and np.all(lesson.pixel_class[body & ~band] == Seen.ENEMY)
    assert np.all(np.isin(lesson.pixel_class[body & band], (Seen.ENEMY, NOT_TAUGHT))), "never taught as wall"
    assert len(set(lesson.extent[enemy])) == 1, "one sprite, one height"
    assert lesson.rangeable[enemy].all(), "its tallest column is taller than any it is unsure of could be"


def test_an_enemy_hidden_in_the_walls_rows_is_named_but_not_ranged() -> None:
    detail, frame = view(wall_at(20) | {(16, ROW): "3"}, 10.0)  # six tiles ahead: head and feet only clear
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    enemy = lesson.column_label == Seen.ENEMY
    assert enemy.any() and not lesson.rangeable[enemy].any()


def test_a_pickup_on_the_floor_shows_floor_above_it() -> None:
    detail, frame = view(wall_at(20) | {(12, ROW): "h"}, 10.0)  # first aid 2.5 tiles ahead, wall at ten
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    pickup = np.flatnonzero(lesson.column_label == Seen.PICKUP)
    assert pickup.size >= 3
    assert np.allclose(lesson.distance_perp[pickup], 12.5 - 10.0 - 0.125, atol=1e-3)
    c = int(pickup[pickup.size // 2])
    px = lesson.pixel_class[:, c]
    top, bottom = lesson.top[c], lesson.bottom[c]
    assert np.all(px[top:bottom] == Seen.PICKUP)
    wall = np.flatnonzero(px == Seen.WALL)
    assert wall.size and np.all(px[wall[-1] + 1:top] == Seen.FLOOR), "the wall is taught behind it, floor between"
    assert lesson.rangeable[c], "the floor between says where it starts"


def test_sprites_the_eye_has_no_word_for_leave_their_columns_unnamed() -> None:
    detail, frame = view(wall_at(20) | {(14, ROW): "b"}, 10.0)  # a barrel
    lesson = WolfTeacher(UNITS).teach(detail, frame)
    barrel = next(s for s in detail.statics if s.kind == "obstacle")
    covered = detail.teacher.sprite_id[SAMPLE_COLS] == barrel.id
    assert covered.any() and np.all(lesson.column_label[covered] == NONE)
    assert np.all(lesson.column_label[~covered] == Seen.WALL)
    assert not np.any(np.isin(lesson.pixel_class[:, covered], (Seen.ENEMY, Seen.PICKUP)))
    assert sprite_class("corpse") is None and sprite_class("decoration") is None
    assert sprite_class("dog") == Seen.ENEMY and sprite_class("treasure") == Seen.PICKUP


def test_the_flat_colours_are_read_from_the_frame_and_the_self_mask_is_empty() -> None:
    detail, frame = view(wall_at(20), 14.0)
    teacher = WolfTeacher(UNITS)
    lesson = teacher.teach(detail, frame)
    assert teacher.ceiling_colour == pack(np.array(CEILING, np.uint8))
    assert teacher.floor_colour == pack(np.array(FLOOR, np.uint8))
    assert not lesson.self_mask.any() and lesson.self_mask.shape == (WORKING_ROWS, WORKING_COLUMNS)


def column_of(*segments: tuple[int, int, int]) -> np.ndarray:
    """A working column of packed colours: 1 ceiling above row 20, 2 floor below, then segments."""
    col = np.where(np.arange(WORKING_ROWS) < 20, 1, 2)
    for colour, a, b in segments:
        col[a:b] = colour
    return col


ABOVE = np.arange(WORKING_ROWS) < 20
BAND, BOX = (16, 24), (10, 30)  # the wall's rows and the sprite's drawn box


def test_sprite_rows_fill_the_wall_band_between_pixels_above_and_below() -> None:
    found = sprite_rows(column_of((7, 16, 24), (5, 12, 28)), ABOVE, BAND, BOX, 1, 2)
    assert found.band == "sprite" and found.certain
    assert np.array_equal(np.flatnonzero(found.rows), np.arange(12, 28))


def test_sprite_rows_below_the_band_with_floor_between_leave_the_band_to_the_wall() -> None:
    found = sprite_rows(column_of((7, 16, 24), (5, 26, 30)), ABOVE, BAND, BOX, 1, 2)
    assert found.band == "structure" and found.certain
    assert np.array_equal(np.flatnonzero(found.rows), np.arange(26, 30))


def test_sprite_rows_touching_the_band_from_below_are_uncertain() -> None:
    found = sprite_rows(column_of((7, 16, 24), (5, 24, 30)), ABOVE, BAND, BOX, 1, 2)
    assert found.band == "unknown" and not found.certain
    empty = sprite_rows(column_of((7, 16, 24)), ABOVE, BAND, BOX, 1, 2)
    assert not empty.rows.any(), "nothing outside the band: nothing the teacher can place"


def test_lesson_of_an_observation() -> None:
    detail, frame = view(wall_at(20), 14.0)
    teacher = WolfTeacher(UNITS)
    obs = Observation(tic=0, pose=Pose(0.0, 0.0, 0.0), health=100.0, armour=None, frame=frame, detail=detail)
    assert teacher.lesson(obs) is not None
    assert teacher.lesson(Observation(0, Pose(0.0, 0.0, 0.0), 100.0, None, None, detail=detail)) is None
    assert teacher.lesson(Observation(0, Pose(0.0, 0.0, 0.0), 100.0, None, frame, detail=None)) is None
    with pytest.raises(FrameError, match="does not match"):
        teacher.teach(detail, frame[:, :160])
