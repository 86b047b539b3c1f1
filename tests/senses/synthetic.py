"""Synthetic scenes with known answers: columns of flat-coloured segments and their exact lessons.

A scene is one list of segments per working column, (class, first row, end row) in working rows,
from which `render` paints a 240×320 frame (each working pixel a 6×5 block, so the eye's nearest
sample sees exactly the segment colours) and `lesson` writes what a perfect teacher would say.
"""

from __future__ import annotations

import numpy as np

from vdsg.senses.eye.classes import SPRITES, Seen
from vdsg.senses.eye.labelling import NONE
from vdsg.senses.eye.lesson import NOT_TAUGHT, Lesson
from vdsg.senses.eye.quantiser import WORKING_COLUMNS, WORKING_ROWS
from vdsg.senses.eye.ranging import RangeProfile, column_bearings_deg

COLOURS = {
    Seen.CEILING: [(40, 40, 160), (30, 30, 120)],
    Seen.FLOOR: [(120, 70, 20), (90, 50, 10)],
    Seen.WALL: [(128, 128, 128), (100, 100, 100)],
    Seen.DOOR: [(30, 160, 30), (20, 120, 20)],
    Seen.ENEMY: [(210, 20, 20), (160, 10, 10)],
    Seen.PICKUP: [(230, 230, 40), (250, 250, 90)],
}
FRAME = (240, 320)

Segment = tuple[Seen, int, int]


def column(thing: Seen, top: int, bottom: int, behind: tuple[int, int] | None = None) -> list[Segment]:
    """Ceiling above, floor below, the thing in [top, bottom); optionally a wall behind a sprite."""
    horizon = WORKING_ROWS // 2
    segs: list[Segment] = []
    if behind is not None:
        segs += [(Seen.CEILING, 0, behind[0]), (Seen.WALL, behind[0], behind[1])]
        segs += [(Seen.FLOOR, behind[1], top)] if behind[1] < top else []
    else:
        segs += [(Seen.CEILING, 0, min(top, horizon))]
        segs += [(Seen.FLOOR, horizon, top)] if top > horizon else []
    segs += [(thing, top, bottom), (Seen.FLOOR, bottom, WORKING_ROWS)]
    return [s for s in segs if s[2] > s[1]]


def working_classes(scene: list[list[Segment]]) -> np.ndarray:
    out = np.full((WORKING_ROWS, WORKING_COLUMNS), NOT_TAUGHT, dtype=np.int8)
    for c, segs in enumerate(scene):
        for cls, a, b in segs:
            out[a:b, c] = int(cls)
    return out


def render(scene: list[list[Segment]], rng: np.random.Generator | None = None) -> np.ndarray:
    """A 240×320 RGB frame; each pixel takes one of its class's colours (at random with rng)."""
    classes = working_classes(scene)
    small = np.zeros((WORKING_ROWS, WORKING_COLUMNS, 3), dtype=np.uint8)
    for cls, colours in COLOURS.items():
        where = classes == cls
        pick = rng.integers(0, len(colours), where.sum()) if rng is not None else np.zeros(where.sum(), int)
        small[where] = np.array(colours, dtype=np.uint8)[pick]
    return np.repeat(np.repeat(small, FRAME[0] // WORKING_ROWS, 0), FRAME[1] // WORKING_COLUMNS, 1)


def lesson(scene: list[list[Segment]], distances: np.ndarray, fov_deg: float = 90.0) -> Lesson:
    """A perfect teacher's lesson: the thing in each column is its non-ceiling, non-floor segment."""
    columns = len(scene)
    label = np.full(columns, NONE)
    top = np.zeros(columns, int)
    bottom = np.zeros(columns, int)
    for c, segs in enumerate(scene):
        things = [s for s in segs if s[0] not in (Seen.CEILING, Seen.FLOOR)]
        if things:
            thing = next((s for s in things if s[0] in SPRITES), things[-1])
            label[c], top[c], bottom[c] = int(thing[0]), thing[1], thing[2]
    distances = np.asarray(distances, float)
    rangeable = (label != NONE) & (top > 0) & (bottom < WORKING_ROWS) & np.isfinite(distances)
    bearings = column_bearings_deg(columns, fov_deg)
    return Lesson(label, working_classes(scene), top, bottom, bottom - top, distances, rangeable,
                  np.zeros((WORKING_ROWS, columns), bool), RangeProfile(bearings, distances / np.cos(np.radians(bearings))))


def wall_scene(height_rows: int, thing: Seen = Seen.WALL) -> list[list[Segment]]:
    """A flat wall of the given apparent height, centred on the horizon, across the whole view."""
    top = WORKING_ROWS // 2 - height_rows // 2
    return [column(thing, top, top + height_rows) for _ in range(WORKING_COLUMNS)]
