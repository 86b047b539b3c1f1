"""The eye's teacher on Wolfenstein 3D: a Lesson from the renderer's own ray per column.

The bundled engine reports, per render column (WolfDetail.teacher, vdsg/wolf/engine/render.py),
what the column's ray hit first — a wall (the elevator switch and a pushwall are walls), or a door
slab where the door still stands in the ray — its perpendicular distance from the eye, and the
nearest sprite drawn in front of it. Per working column (the render column under the eye's
nearest sample, quantiser.sample_indices):
- the structure is the hit: a door where the ray stopped on a door slab, else a wall. Its rows
  follow Wolf3D's height law exactly: half-height (heightnumerator // (d⊥·256)) >> 3 pixels about
  the horizon, heightnumerator = scale_px · 1024, so a wall is ~scale_px / d⊥ pixels tall; the rows
  are those of the frame's sample rows that fall inside. Its distance is the ray's d⊥;
- a sprite the renderer drew in that column (always nearer than the wall: it is hidden otherwise)
  overwrites it: an enemy kind → enemy; a pickup class → pickup; a corpse, a decoration or an
  obstacle leaves the column unnamed, since the eye has no word for it. Its distance is the plane
  Wolf3D draws it at (TransformActor: the centre less a fudge of 0.25 tile for actors, 0.125 for
  statics), the distance its apparent height obeys;
- ceiling and floor are taught from the rows above and below the structure or sprite.
Which working pixels a sprite covers: the engine reports sprites per column, not per pixel, so the
teacher reads that column of the frame where it is certain what lies behind the sprite. Outside
the structure's rows only the flat ceiling (above) or flat floor (below) can be behind it, so a
pixel of another colour inside the sprite's drawn box is the sprite's. The flat colours are read
from the same frame where geometry alone says a pixel is ceiling or floor (a column no sprite
covers), and remembered for frames that show none. Inside the structure's rows the sprite fills
the rows between its pixels above and below; when it shows only below them, the rows are the
structure's if a floor pixel separates the two, else unknown (not taught; the sprite's height is
then known only if its tallest column is still the tallest were it to span those rows too). A sprite with no pixel the teacher can place in the working
image leaves the column unnamed: the eye is never asked to see what the teacher cannot place.
The pairs for k̂: a structure's extent is its true apparent height by that law, 2·half · R / H in
working rows (fractions of a row kept: the true extent, not a count of sample rows, which would
add the sampling's own bias); a sprite's is the span of its placed working rows, its tallest
column for all its columns (the engine does not say which of its box's pixels are opaque).
So the projection law predicts k = scale_px · R / H rows·tiles for walls and doors (`predicted_k_rows`:
218 · 40 / 200 = 43.6), less the height law's two integer truncations (≈ 1 px of the wall's height).
Kept out of the teaching, as on DOOM: columns where the structure fills every row (still named,
never ranged). There is no status bar and no weapon sprite, so the self mask is empty.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdsg.engines.base import Observation, Units
from vdsg.wolf.engine.constants import (
    ACTORSIZE, DOG, GRETEL, GUARD, HANS, MINDIST, MUTANT, OFFICER, SS, STATICSIZE, TILEGLOBAL,
)
from vdsg.wolf.engine.detail import WolfDetail
from vdsg.wolf.engine.statinfo import PICKUP_CLASS
from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.labelling import NONE
from vdsg.senses.eye.lesson import NOT_TAUGHT, Lesson
from vdsg.senses.eye.quantiser import WORKING_COLUMNS, WORKING_ROWS, FrameError, sample_indices
from vdsg.senses.eye.ranging import RangeProfile, column_bearings_deg

ENEMY_KINDS = frozenset({GUARD, OFFICER, SS, DOG, MUTANT, HANS, GRETEL})
PICKUP_KINDS = frozenset(PICKUP_CLASS.values())
BLOCKING_KINDS = ENEMY_KINDS | {"obstacle"}  # sprites that stop the pilot (the range profile's obstacles)
DOOR_KIND = "door"
NO_HIT = "none"  # a ray that left the map (never, on an enclosed map)


def sprite_class(kind: str | None) -> Seen | None:
    """The eye's word for a sprite kind the renderer reports, None for one it has no word for."""
    if kind in ENEMY_KINDS:
        return Seen.ENEMY
    if kind in PICKUP_KINDS:
        return Seen.PICKUP
    return None


def sprite_fudge(kind: str | None) -> float:
    """How far in front of its centre Wolf3D draws a sprite of this kind, in tiles."""
    return (ACTORSIZE if kind in ENEMY_KINDS or kind == "corpse" else STATICSIZE) / TILEGLOBAL


def half_heights_px(distance_perp: np.ndarray, scale_px: int) -> np.ndarray:
    """Wolf3D's half-height in pixels of a one-tile-high surface drawn at d⊥ tiles (WL_DRAW.C)."""
    numerator = (TILEGLOBAL * int(scale_px)) >> 6  # heightnumerator
    d = np.where(np.isfinite(distance_perp), distance_perp, 1e6)
    nx = np.maximum((np.minimum(d, 1e6) * TILEGLOBAL).astype(np.int64), MINDIST)
    return (numerator // (nx >> 8)) >> 3


def predicted_k_rows(scale_px: int, frame_rows: int, working_rows: int = WORKING_ROWS) -> float:
    """The projection law's k = f·H_w for walls: h·d⊥ in working rows·tiles (43.6 for 218, 200, 40)."""
    return scale_px * working_rows / frame_rows


def working_span(half_px: np.ndarray, sample_rows: np.ndarray, horizon: int) -> tuple[np.ndarray, np.ndarray]:
    """Working rows [top, bottom) whose sample rows fall in frame rows [horizon − h, horizon + h)."""
    return (np.searchsorted(sample_rows, horizon - half_px, side="left"),
            np.searchsorted(sample_rows, horizon + half_px, side="left"))


def pack(rgb: np.ndarray) -> np.ndarray:
    """(..., 3) uint8 → one int per colour, for exact colour comparisons."""
    rgb = rgb.astype(np.int64)
    return (rgb[..., 0] << 16) | (rgb[..., 1] << 8) | rgb[..., 2]


@dataclass(frozen=True)
class SpriteRows:
    """What the teacher can place of one column's sprite in the working image."""

    rows: np.ndarray  # (R,) bool: working pixels that are the sprite's
    band: str  # the structure's rows: "sprite" (filled), "structure" (certainly behind), "unknown"
    certain: bool  # the sprite's top and bottom rows in this column are known


def sprite_rows(colours: np.ndarray, above_horizon: np.ndarray, band: tuple[int, int], box: tuple[int, int],
                ceiling: int, floor: int) -> SpriteRows:
    """Place one column's sprite in the working image: the rows of its drawn box [box) that show
    neither the flat ceiling (above the horizon) nor the flat floor (below it), outside the
    structure's rows [band); and what the structure's rows are (see the module docstring)."""
    r = np.arange(colours.size)
    expected = np.where(above_horizon, ceiling, floor)
    outside = (r < band[0]) | (r >= band[1])
    rows = (r >= box[0]) & (r < box[1]) & outside & (colours != expected)
    above, below = rows[:band[0]].any(), rows[band[1]:].any()
    if above and below:
        rows[band[0]:band[1]] = True
        return SpriteRows(rows, "sprite", True)
    if band[0] == band[1]:
        return SpriteRows(rows, "structure", True)  # the structure shows no row to be unsure of
    if below and not above and rows[band[1]:].argmax() > 0:  # a floor pixel between structure and sprite
        return SpriteRows(rows, "structure", True)
    return SpriteRows(rows, "unknown", False)


@dataclass(frozen=True, eq=False)  # holds numpy arrays
class _Rays:
    """The renderer's ray per working column: the structure hit and the sprite drawn in front of it."""

    structure: np.ndarray  # (C,) Seen.WALL or Seen.DOOR, NONE where the ray hit nothing
    distance: np.ndarray  # (C,) the structure's d⊥, tiles
    half_px: np.ndarray  # (C,) its half-height in frame pixels
    sprite: np.ndarray  # (C,) bool: a sprite is drawn in front of the structure
    sprite_uid: np.ndarray  # (C,) its uid
    kinds: tuple[str | None, ...]  # (C,) its kind
    plane: np.ndarray  # (C,) the plane it is drawn at, tiles (NaN where none)

    @classmethod
    def under(cls, detail: WolfDetail, columns: np.ndarray) -> "_Rays":
        """The render columns `columns` (one per working column) of the detail's ColumnTeacher."""
        t = detail.teacher
        distance = np.asarray(t.hit_distance, float)[columns]
        hit = [t.hit_kind[c] for c in columns.tolist()]
        structure = np.array([NONE if k == NO_HIT else int(Seen.DOOR if k == DOOR_KIND else Seen.WALL) for k in hit])
        distance = np.where(structure == NONE, np.inf, distance)
        kinds = tuple(t.sprite_kind[c] for c in columns.tolist())
        plane = np.asarray(t.sprite_distance, float)[columns] - np.array([sprite_fudge(k) for k in kinds])
        uid = np.asarray(t.sprite_id)[columns]
        sprite = (uid >= 0) & np.isfinite(plane) & (plane < distance)
        return cls(structure, distance, half_heights_px(distance, detail.scale_px), sprite, uid, kinds, plane)


class WolfTeacher:
    """teach(detail, frame) → Lesson at the eye's working resolution; lesson(obs) for the runtime.

    Keeps one thing between frames: the flat ceiling and floor colours last read (see above).
    """

    def __init__(self, units: Units) -> None:
        self.units = units
        self.bearings_deg = column_bearings_deg(WORKING_COLUMNS, units.fov_deg)
        self._cos = np.cos(np.radians(self.bearings_deg))
        self.ceiling_colour: int | None = None  # packed RGB (see `pack`), read from the frames
        self.floor_colour: int | None = None

    def lesson(self, obs: Observation) -> Lesson | None:
        """The lesson of one observation, None when it carries no frame or no WolfDetail."""
        if obs.frame is None or not isinstance(obs.detail, WolfDetail):
            return None
        return self.teach(obs.detail, obs.frame)

    def teach(self, detail: WolfDetail, frame: np.ndarray) -> Lesson:
        """The lesson of one frame (H, W, 3) and the detail observed with it."""
        if frame.ndim != 3 or frame.shape[2] != 3 or len(detail.teacher.hit_kind) != frame.shape[1]:
            raise FrameError(f"a frame of shape {tuple(frame.shape)} does not match a teacher of "
                             f"{len(detail.teacher.hit_kind)} columns")
        height, width = frame.shape[:2]
        sample_rows, sample_cols = sample_indices(height, width)
        horizon = height // 2
        rays = _Rays.under(detail, sample_cols)
        top, bottom = working_span(rays.half_px, sample_rows, horizon)
        build = _Builder(pack(frame[sample_rows[:, None], sample_cols[None, :]]), sample_rows < horizon)
        build.structures(rays.structure, top, bottom, rays.distance, ~rays.sprite,
                         2.0 * rays.half_px * WORKING_ROWS / height)
        self._remember_flats(build, ~rays.sprite, top, bottom)
        box_top, box_bottom = working_span(half_heights_px(rays.plane, detail.scale_px), sample_rows, horizon)
        for c in np.flatnonzero(rays.sprite).tolist():
            build.sprite(c, sprite_class(rays.kinds[c]), int(rays.sprite_uid[c]), (int(top[c]), int(bottom[c])),
                         (int(box_top[c]), int(box_bottom[c])), float(rays.plane[c]), int(rays.structure[c]),
                         self.ceiling_colour, self.floor_colour)
        blocking = rays.sprite & np.array([k in BLOCKING_KINDS for k in rays.kinds])
        ahead = np.where(blocking, np.minimum(rays.plane, rays.distance), rays.distance)
        return build.finish(RangeProfile(self.bearings_deg, ahead / self._cos))

    def _remember_flats(self, build: "_Builder", clear: np.ndarray, top: np.ndarray, bottom: np.ndarray) -> None:
        """Read the flat colours where geometry alone says ceiling or floor (no sprite in the column)."""
        rows = np.arange(build.colours.shape[0])[:, None]
        ceiling = build.colours[(rows < top[None, :]) & clear[None, :]]
        floor = build.colours[(rows >= bottom[None, :]) & clear[None, :]]
        if ceiling.size:
            self.ceiling_colour = _mode(ceiling)
        if floor.size:
            self.floor_colour = _mode(floor)


def _mode(values: np.ndarray) -> int:
    found, counts = np.unique(values, return_counts=True)
    return int(found[np.argmax(counts)])


class _Builder:
    """Fills a Lesson column by column: structures for every column, then sprites over theirs."""

    def __init__(self, colours: np.ndarray, above_horizon: np.ndarray) -> None:
        self.colours = colours  # (R, C) packed RGB of the working image
        self.above_horizon = above_horizon  # (R,) the sample row lies above the horizon
        rows, columns = colours.shape
        self.pixel = np.full((rows, columns), NOT_TAUGHT, dtype=np.int8)
        self.label = np.full(columns, NONE, dtype=np.int64)
        self.top = np.zeros(columns, dtype=np.int64)
        self.bottom = np.zeros(columns, dtype=np.int64)
        self.dist = np.full(columns, np.nan)
        self.bound = np.zeros(columns)  # the most rows the column's thing could span (its extent, when known)
        self.sprite_id = np.full(columns, -1, dtype=np.int64)  # the sprite naming each column
        self.extent = np.zeros(columns)

    def structures(self, cls: np.ndarray, top: np.ndarray, bottom: np.ndarray, distance: np.ndarray,
                   teach: np.ndarray, extent: np.ndarray) -> None:
        """Every column names its structure; columns without a sprite teach ceiling | structure | floor."""
        rows = self.pixel.shape[0]
        hit = cls != NONE
        self.label[:] = cls
        self.top[:], self.bottom[:] = np.where(hit, top, 0), np.where(hit, bottom, 0)
        self.dist[:], self.extent[:] = np.where(hit, distance, np.nan), np.where(hit, extent, 0)
        self.bound[:] = self.extent
        r = np.arange(rows)[:, None]
        full = (top == 0) & (bottom == rows)  # kept out of the teaching, as on DOOM
        taught = teach & ~full
        layers = np.where(r < top, int(Seen.CEILING), np.where(r < bottom, cls[None, :], int(Seen.FLOOR)))
        self.pixel[:, taught] = layers[:, taught]

    def sprite(self, c: int, cls: Seen | None, uid: int, band: tuple[int, int], box: tuple[int, int],
               distance: float, structure: int, ceiling: int | None, floor: int | None) -> None:
        """Overwrite column c with the sprite drawn in it (or leave it unnamed: no word, or not placed)."""
        self.label[c], self.top[c], self.bottom[c], self.dist[c], self.extent[c] = NONE, 0, 0, np.nan, 0
        self.bound[c] = 0
        if ceiling is None or floor is None:
            return  # no flat colour known yet: nothing in a sprite column can be placed
        found = sprite_rows(self.colours[:, c], self.above_horizon, band, box, ceiling, floor)
        col = self.pixel[:, c]  # a view: writing it writes the lesson
        outside = np.ones(col.size, bool)
        outside[band[0]:band[1]] = False
        flat = outside & ~found.rows & (self.colours[:, c] == np.where(self.above_horizon, ceiling, floor))
        col[flat] = np.where(self.above_horizon, Seen.CEILING, Seen.FLOOR)[flat]
        if found.band == "structure":
            col[band[0]:band[1]] = structure
        if cls is None or not found.rows.any():
            return
        col[found.rows] = cls
        where = np.flatnonzero(found.rows)
        self.label[c], self.top[c], self.bottom[c], self.dist[c] = int(cls), where[0], where[-1] + 1, distance
        self.extent[c] = where[-1] + 1 - where[0]
        # unsure where it ends inside the structure's rows: it may span them all, no more
        self.bound[c] = self.extent[c] if found.certain else max(where[-1] + 1, band[1]) - min(where[0], band[0])
        self.sprite_id[c] = uid

    def finish(self, profile: RangeProfile) -> Lesson:
        rows = self.pixel.shape[0]
        whole = (self.bound <= self.extent) & (self.top > 0) & (self.bottom < rows)
        extent = self.extent
        for uid in np.unique(self.sprite_id[self.sprite_id >= 0]):
            cols = self.sprite_id == uid  # one sprite: one height, one distance, seen whole or not
            extent[cols] = extent[cols].max()
            # its height is known when no column it is unsure of could be taller than its tallest
            whole[cols] = (self.bound[cols] <= extent[cols]).all() and (self.top[cols] > 0).all() \
                and (self.bottom[cols] < rows).all()
        rangeable = (self.label != NONE) & whole & np.isfinite(self.dist)
        return Lesson(self.label, self.pixel, self.top, self.bottom, extent, self.dist, rangeable,
                      np.zeros(self.pixel.shape, dtype=bool), profile)
