"""The eye's teacher on DOOM: a Lesson from one ViZDoom state's labels and depth buffers.

Per working column (same nearest samples as the eye's shrink, doom-facts §1.1–1.3, §5):
- a sprite in the labels buffer (values 2…254) names the column: category Monster → enemy;
  Health, Ammo, Armor, Weapon, Key, Powerup → pickup; any other sprite (decorations, corpses,
  barrels, puffs) leaves the column unnamed, since the eye has no word for it;
- otherwise the wall (value 0) run nearest the horizon is the column's thing, and it is a door when
  the caller's `door_along(bearing_deg, distance)` says a door lies along the column's ray before
  the depth says the ray stopped; else a wall;
- the depth buffer gives the thing's perpendicular distance through a measured DepthScale;
- flats (value 1) teach the ceiling above the horizon and the floor below it. That is "the rows
  above and below the thing" for a wall, and also right for a pickup lying on the floor, where the
  floor shows above the pickup as well as below it (a flat is seen from above only below the eye).
Kept out of the teaching: the status bar (cropped), the pilot's own weapon (value 255, also
returned as the self mask), and every column where a wall reaches both the top and bottom rows.

Assumes pitch 0 (the horizon at mid-view), as the runtime never looks up or down on DOOM.
"""

from __future__ import annotations

from typing import Any, Callable, Iterable

import numpy as np

from vdsg.engines.base import Units
from vdsg.senses.classes import Seen
from vdsg.senses.doom_depth import SurfaceScales, scales_for
from vdsg.senses.labelling import NONE
from vdsg.senses.lesson import NOT_TAUGHT, Lesson
from vdsg.senses.quantiser import WORKING_COLUMNS, shrink
from vdsg.senses.ranging import RangeProfile, column_bearings_deg

WALL_VALUE = 0
FLAT_VALUE = 1
SELF_VALUE = 255
OTHER_SPRITE = -2  # a sprite the eye has no word for

CATEGORY_CLASS: dict[str, Seen] = {
    "Monster": Seen.ENEMY,
    "Health": Seen.PICKUP,
    "Ammo": Seen.PICKUP,
    "Armor": Seen.PICKUP,
    "Weapon": Seen.PICKUP,
    "Key": Seen.PICKUP,
    "Powerup": Seen.PICKUP,
}

DoorAlong = Callable[[float, float], bool]


def label_category(label: Any) -> str:
    """The object category of a ViZDoom Label (`object_category`) or of an adapter LabelInfo (`category`)."""
    return getattr(label, "object_category", None) or getattr(label, "category", "")


def value_classes(labels: Iterable[Any]) -> np.ndarray:
    """A 256-entry table: label value → class index, OTHER_SPRITE, or NONE for walls/flats/self."""
    table = np.full(256, OTHER_SPRITE, dtype=np.int16)
    table[[WALL_VALUE, FLAT_VALUE, SELF_VALUE]] = NONE
    for label in labels:
        cls = CATEGORY_CLASS.get(label_category(label))
        if cls is not None and 1 < int(label.value) < SELF_VALUE:
            table[int(label.value)] = int(cls)
    return table


def _nearest_run(rows: np.ndarray, horizon: int) -> tuple[int, int] | None:
    """[start, end) of the run of consecutive rows (sorted indices) nearest the horizon row."""
    if rows.size == 0:
        return None
    breaks = np.flatnonzero(np.diff(rows) > 1)
    starts = np.concatenate(([rows[0]], rows[breaks + 1]))
    ends = np.concatenate((rows[breaks], [rows[-1]])) + 1
    gap = np.maximum(starts - horizon, 0) + np.maximum(horizon - (ends - 1), 0)
    i = int(np.argmin(gap))
    return int(starts[i]), int(ends[i])


class DoomTeacher:
    """teach(depth, labels_buffer, labels, door_along) → Lesson at the eye's working resolution."""

    def __init__(self, units: Units, *, scales: SurfaceScales | None = None, status_bar_rows: int = 0) -> None:
        self.units = units
        self.scales = scales
        self.status_bar_rows = status_bar_rows
        self.bearings_deg = column_bearings_deg(WORKING_COLUMNS, units.fov_deg)
        self._cos = np.cos(np.radians(self.bearings_deg))

    def teach(
        self,
        depth: np.ndarray,
        labels_buffer: np.ndarray,
        labels: Iterable[Any],
        door_along: DoorAlong | None = None,
    ) -> Lesson:
        """The lesson of one state: its depth and labels buffers and its list of visible labels."""
        scales = self.scales or scales_for(depth.shape[0])
        lw = shrink(labels_buffer, self.status_bar_rows)
        dw = shrink(depth, self.status_bar_rows)
        lesson = _Builder(lw, scales.walls.perpendicular(dw), scales.sprites.perpendicular(dw), value_classes(labels))
        for c in range(WORKING_COLUMNS):
            lesson.column(c, self.bearings_deg[c], self._cos[c], door_along)
        return lesson.finish(self.bearings_deg, self._cos, scales.walls.max_distance)

    def teach_state(self, state: Any, door_along: DoorAlong | None = None) -> Lesson:
        """The lesson of a vizdoom.GameState (depth and labels buffers enabled)."""
        return self.teach(state.depth_buffer, state.labels_buffer, state.labels, door_along)


class _Builder:
    """Fills a Lesson column by column."""

    def __init__(self, lw: np.ndarray, perp: np.ndarray, sprite_perp: np.ndarray, classes: np.ndarray) -> None:
        self.lw, self.perp, self.sprite_perp, self.classes = lw, perp, sprite_perp, classes
        rows, columns = lw.shape
        self.horizon = rows // 2
        self.pixel = np.full((rows, columns), NOT_TAUGHT, dtype=np.int8)
        self.label = np.full(columns, NONE, dtype=np.int64)
        self.top = np.zeros(columns, dtype=np.int64)
        self.bottom = np.zeros(columns, dtype=np.int64)
        self.dist = np.full(columns, np.nan)
        self.sprite_value = np.full(columns, -1, dtype=np.int64)  # the sprite naming each column

    def column(self, c: int, bearing: float, cos: float, door_along: DoorAlong | None) -> None:
        col, perp = self.lw[:, c], self.perp[:, c]
        walls = np.flatnonzero(col == WALL_VALUE)
        run = _nearest_run(walls, self.horizon)
        structure, run_distance = Seen.WALL, np.nan
        if run is not None:
            run_distance = perp[min(max(self.horizon, run[0]), run[1] - 1)]
            if door_along is not None and np.isfinite(run_distance) and door_along(float(bearing), float(run_distance / cos)):
                structure = Seen.DOOR
        sprite = self._sprite(col)
        if sprite is not None:
            where = np.flatnonzero(col == sprite)
            if self.classes[sprite] >= 0:
                self.sprite_value[c] = sprite
                seen = self.sprite_perp[where, c]
                known = seen[np.isfinite(seen)]
                self._name(c, Seen(int(self.classes[sprite])), where[0], where[-1] + 1,
                           float(np.median(known)) if known.size else np.nan)
        elif run is not None:
            self._name(c, structure, run[0], run[1], run_distance)
        if walls.size and walls[0] == 0 and walls[-1] == col.size - 1:
            return  # a wall reaching the top and bottom rows: kept out of the teaching
        self._teach_pixels(c, col, run, structure)

    def _sprite(self, col: np.ndarray) -> int | None:
        """The sprite value naming this column: of the eye's classes, the one with most rows."""
        values = col[self.classes[col] != NONE]
        if values.size == 0:
            return None
        counts = np.bincount(values, minlength=256)
        named = counts * (self.classes >= 0)
        return int(np.argmax(named)) if named.any() else int(np.argmax(counts))

    def _name(self, c: int, cls: Seen, top: int, bottom: int, distance: float) -> None:
        self.label[c], self.top[c], self.bottom[c], self.dist[c] = int(cls), top, bottom, distance

    def _teach_pixels(self, c: int, col: np.ndarray, run: tuple[int, int] | None, structure: Seen) -> None:
        rows = np.arange(col.size)
        taught = self.pixel[:, c]  # a view: writing it writes the lesson
        taught[col == WALL_VALUE] = Seen.WALL
        if run is not None:
            taught[run[0]:run[1]] = structure
        flats = col == FLAT_VALUE
        taught[flats & (rows < self.horizon)] = Seen.CEILING
        taught[flats & (rows >= self.horizon)] = Seen.FLOOR
        sprite = self.classes[col]
        taught[sprite >= 0] = sprite[sprite >= 0]

    def finish(self, bearings: np.ndarray, cos: np.ndarray, max_distance: float) -> Lesson:
        rows = self.lw.shape[0]
        whole = (self.top > 0) & (self.bottom < rows)
        extent = self.bottom - self.top
        for value in np.unique(self.sprite_value[self.sprite_value >= 0]):
            cols = self.sprite_value == value  # one sprite: one height, one distance, seen whole or not
            extent[cols] = extent[cols].max()
            whole[cols] = whole[cols].all()
            self.dist[cols] = np.nanmedian(self.dist[cols]) if np.isfinite(self.dist[cols]).any() else np.nan
        rangeable = (self.label != NONE) & whole & np.isfinite(self.dist)
        # The profile reads the two rows around the horizon; saturated depth is "at least this far".
        horizon = self.perp[self.horizon - 1:self.horizon + 1]
        ahead = np.where(np.isnan(horizon), max_distance, horizon).min(axis=0)
        profile = RangeProfile(bearings, ahead / cos)
        return Lesson(self.label, self.pixel, self.top, self.bottom, extent, self.dist, rangeable,
                      self.lw == SELF_VALUE, profile)
