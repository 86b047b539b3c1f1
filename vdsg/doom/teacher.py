"""The eye's teacher on DOOM: a Lesson from one ViZDoom state's labels and depth buffers.

Per working column (same nearest samples as the eye's shrink, docs/doom.md §1.1–1.3, §5):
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

from vdsg.engines.base import Observation, Pose, Units
from vdsg.senses.eye.classes import Seen
from vdsg.doom.depth import SurfaceScales, scales_for
from vdsg.senses.eye.labelling import NONE
from vdsg.senses.eye.lesson import NOT_TAUGHT, Lesson
from vdsg.senses.eye.quantiser import WORKING_COLUMNS, shrink
from vdsg.senses.eye.ranging import RangeProfile, column_bearings_deg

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


def door_tolerance(units: Units) -> float:
    """How near the distance the depth says a ray stopped at a door face must lie for the column to
    be a door: a player radius plus about one step of the depth buffer (7.1 map units, doom_depth.py),
    rounded up to 8. The lane's and the walks' door queries (navigator/door_rays.py) are built with it."""
    return units.player_radius + 8.0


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


def doors_along(door_along: DoorAlong, bearings_deg: np.ndarray, distances: np.ndarray) -> np.ndarray:
    """`door_along` for several rays at once: its `many(bearings_deg, distances)` when it has one
    (a vectorised query, one call a frame), else one call per ray."""
    many = getattr(door_along, "many", None)
    if many is not None:
        return np.asarray(many(bearings_deg, distances), dtype=bool).reshape(bearings_deg.shape)
    return np.array([bool(door_along(b, d)) for b, d in zip(bearings_deg.tolist(), distances.tolist())], dtype=bool)


def nearest_runs(mask: np.ndarray, horizon: int) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per column of a (R, C) mask: whether it has a run of set rows, and [start, end) of the run
    nearest the horizon row (the upper one of two equally near).

    The nearest run is the one holding the set row nearest the horizon, so that row is found first
    (argmin takes the upper one on a tie) and its run is grown from it.
    """
    rows = mask.shape[0]
    r = np.arange(rows)[:, None]
    has = mask.any(axis=0)
    nearest = np.argmin(np.where(mask, np.abs(r - horizon), 2 * rows), axis=0)
    above = np.vstack((np.zeros((1, mask.shape[1]), bool), mask[:-1]))
    below = np.vstack((mask[1:], np.zeros((1, mask.shape[1]), bool)))
    run_start = np.maximum.accumulate(np.where(mask & ~above, r, -1), axis=0)  # valid on set rows
    run_last = np.minimum.accumulate(np.where(mask & ~below, r, rows)[::-1], axis=0)[::-1]
    cols = np.arange(mask.shape[1])
    start = np.where(has, run_start[nearest, cols], 0)
    end = np.where(has, run_last[nearest, cols] + 1, 0)
    return has, start, end


def median_of_finite(values: np.ndarray, axis: int = 0) -> np.ndarray:
    """Median of the finite values along `axis`, NaN where there are none.

    The two middle values of the sorted finite ones, halved after summing — what np.median and
    np.nanmedian compute, so the results are the same to the bit.
    """
    finite = np.isfinite(values)
    ordered = np.sort(np.where(finite, values, np.inf), axis=axis)
    n = finite.sum(axis=axis, keepdims=True)
    low = np.take_along_axis(ordered, np.maximum(n - 1, 0) // 2, axis=axis)
    high = np.take_along_axis(ordered, n // 2, axis=axis)
    return np.squeeze(np.where(n > 0, (low + high) / 2.0, np.nan), axis=axis)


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
        build = _Builder(lw, scales.walls.perpendicular(dw), scales.sprites.perpendicular(dw), value_classes(labels))
        door = build.doors(self.bearings_deg, self._cos, door_along)
        return build.finish(door, self.bearings_deg, self._cos, scales.walls.max_distance)

    def teach_state(self, state: Any, door_along: DoorAlong | None = None) -> Lesson:
        """The lesson of a vizdoom.GameState (depth and labels buffers enabled)."""
        return self.teach(state.depth_buffer, state.labels_buffer, state.labels, door_along)


class _Builder:
    """Fills a Lesson for all columns at once (numpy over the (R, C) working image)."""

    def __init__(self, lw: np.ndarray, perp: np.ndarray, sprite_perp: np.ndarray, classes: np.ndarray) -> None:
        self.lw, self.perp, self.sprite_perp, self.classes = lw, perp, sprite_perp, classes
        rows, columns = lw.shape
        self.horizon = rows // 2
        self.cols = np.arange(columns)
        self.walls = lw == WALL_VALUE
        self.has_run, self.run_start, self.run_end = nearest_runs(self.walls, self.horizon)
        # The depth at the run's row nearest the horizon: the distance the ray stopped at.
        at = np.clip(self.horizon, self.run_start, np.maximum(self.run_end - 1, self.run_start))
        self.run_distance = np.where(self.has_run, perp[at, self.cols], np.nan)
        self.pixel_sprite = classes[lw]  # class per pixel; OTHER_SPRITE, or NONE for walls/flats/self
        self.has_sprite = (self.pixel_sprite != NONE).any(axis=0)
        self.sprite_value = self._sprites()
        # A wall reaching the top and bottom rows: the column is kept out of the teaching.
        self.skipped = self.walls[0] & self.walls[-1]

    def _sprites(self) -> np.ndarray:
        """The sprite value naming each column: of the eye's classes, the one with most rows
        (the lowest value of a tie); -1 where no sprite of the eye's classes shows."""
        rows, columns = self.lw.shape
        named = self.pixel_sprite >= 0
        if not named.any():
            return np.full(columns, -1, dtype=np.int64)
        keys = (self.cols[None, :] * 256 + self.lw)[named]
        counts = np.bincount(keys, minlength=columns * 256).reshape(columns, 256)
        return np.where(counts.any(axis=1), counts.argmax(axis=1), -1).astype(np.int64)

    def doors(self, bearings: np.ndarray, cos: np.ndarray, door_along: DoorAlong | None) -> np.ndarray:
        """Whether each column's structure is a door. Asked only where the answer is used: to name
        a column no sprite covers, or to teach the pixels of a column that is taught."""
        door = np.zeros(self.cols.size, dtype=bool)
        ask = self.has_run & np.isfinite(self.run_distance) & (~self.has_sprite | ~self.skipped)
        if door_along is not None and ask.any():
            which = np.flatnonzero(ask)
            door[which] = doors_along(door_along, bearings[which], self.run_distance[which] / cos[which])
        return door

    def finish(self, door: np.ndarray, bearings: np.ndarray, cos: np.ndarray, max_distance: float) -> Lesson:
        rows, columns = self.lw.shape
        label = np.full(columns, NONE, dtype=np.int64)
        top = np.zeros(columns, dtype=np.int64)
        bottom = np.zeros(columns, dtype=np.int64)
        dist = np.full(columns, np.nan)
        by_structure = self.has_run & ~self.has_sprite  # any sprite pixel leaves structure unnamed
        label[by_structure] = np.where(door, int(Seen.DOOR), int(Seen.WALL))[by_structure]
        top[by_structure] = self.run_start[by_structure]
        bottom[by_structure] = self.run_end[by_structure]
        dist[by_structure] = self.run_distance[by_structure]
        by_sprite = self.sprite_value >= 0
        if by_sprite.any():
            mine = (self.lw == self.sprite_value[None, :]) & by_sprite[None, :]
            label[by_sprite] = self.classes[self.sprite_value[by_sprite]]
            top[by_sprite] = np.argmax(mine, axis=0)[by_sprite]
            bottom[by_sprite] = rows - np.argmax(mine[::-1], axis=0)[by_sprite]
            dist[by_sprite] = median_of_finite(np.where(mine, self.sprite_perp, np.nan)[:, by_sprite])
        whole = (top > 0) & (bottom < rows)
        extent = bottom - top
        for value in np.unique(self.sprite_value[by_sprite]):
            cols = self.sprite_value == value  # one sprite: one height, one distance, seen whole or not
            extent[cols] = extent[cols].max()
            whole[cols] = whole[cols].all()
            dist[cols] = median_of_finite(dist[cols])
        rangeable = (label != NONE) & whole & np.isfinite(dist)
        # The profile reads the two rows around the horizon; saturated depth is "at least this far".
        horizon = self.perp[self.horizon - 1:self.horizon + 1]
        ahead = np.where(np.isnan(horizon), max_distance, horizon).min(axis=0)
        profile = RangeProfile(bearings, ahead / cos)
        return Lesson(label, self._pixels(door), top, bottom, extent, dist, rangeable, self.lw == SELF_VALUE, profile)

    def _pixels(self, door: np.ndarray) -> np.ndarray:
        """What each pixel teaches: walls (the nearest run as its structure), ceiling above the
        horizon and floor below it on flats, and the eye's sprites; NOT_TAUGHT elsewhere."""
        rows = np.arange(self.lw.shape[0])[:, None]
        taught = np.full(self.lw.shape, NOT_TAUGHT, dtype=np.int8)
        taught[self.walls] = Seen.WALL
        in_run = (rows >= self.run_start[None, :]) & (rows < self.run_end[None, :])
        taught[in_run & door[None, :]] = Seen.DOOR
        flats = self.lw == FLAT_VALUE
        taught[flats & (rows < self.horizon)] = Seen.CEILING
        taught[flats & (rows >= self.horizon)] = Seen.FLOOR
        sprite = self.pixel_sprite >= 0
        taught[sprite] = self.pixel_sprite[sprite]
        taught[:, self.skipped] = NOT_TAUGHT
        return taught


class DoomTeacherAdapter:
    """DOOM's teacher: the labels and depth buffers, with doors from the navigator's map."""

    def __init__(self, units: Units, door_rays: Callable[[Pose], Callable[[float, float], bool]] | None) -> None:
        self.teacher = DoomTeacher(units)
        self.door_rays = door_rays

    def lesson(self, obs: Observation) -> Lesson | None:
        d = obs.detail
        if d is None:
            return None
        along = self.door_rays(obs.pose) if self.door_rays is not None else None
        return self.teacher.teach(d.depth, d.labels_buffer, d.labels, along)
