"""Samples for measuring DOOM's depth scale: walls along clean rays, and sprites at known positions.

Walls: for sampled screen columns, the column's ray is cast on the map's own linedefs from the
pilot's position; it is a sample only if the nearest line of any kind along it is one-sided (so
nothing two-sided — a step, a window, a door — stands in between) and the labels buffer shows a
wall at the horizon row. The pair is (perpendicular distance to that wall, depth at the horizon
row). Sprites: each visible sprite's map position (joined through its object id) against the median
depth of its pixels (doom_depth.sprite_pairs). A short scripted walk collects both.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any, Sequence

import numpy as np

from vdsg.engines.base import Pose, Units
from vdsg.errors import VdsgError
from vdsg.doom.wad import DoomMap
from vdsg.doom.depth import saturation, sprite_pairs
from vdsg.senses.odometer import Odometer
from vdsg.senses.eye.ranging import RangeProfile
from vdsg.stuck import StuckGuard

WALL_LABEL = 0


class CalibrationError(VdsgError):
    """A calibration run was asked for something it cannot do (no decisions, no samples)."""


class RayCaster:
    """Nearest linedef along a ray on a DOOM map."""

    def __init__(self, doom_map: DoomMap) -> None:
        self.segments = doom_map.segments()
        self.one_sided = np.array([ln.back is None or ln.front is None for ln in doom_map.linedefs])
        self.blocking = self.one_sided | np.array([ln.impassable for ln in doom_map.linedefs])

    def hits(self, x: float, y: float, heading_deg: float) -> np.ndarray:
        """Distance along the ray to every linedef (inf where the ray misses it)."""
        return self.hits_many(x, y, [heading_deg])[0]

    def hits_many(self, x: float, y: float, headings_deg: Sequence[float]) -> np.ndarray:
        """`hits` for several rays from one point at once: one row per heading, one column per linedef."""
        a = [math.radians(h) for h in headings_deg]
        dx = np.array([math.cos(r) for r in a])[:, None]
        dy = np.array([math.sin(r) for r in a])[:, None]
        x1, y1, x2, y2 = self.segments.T
        ex, ey = x2 - x1, y2 - y1
        denom = dx * ey - dy * ex
        with np.errstate(divide="ignore", invalid="ignore"):
            t = ((x1 - x) * ey - (y1 - y) * ex) / denom
            u = ((x1 - x) * dy - (y1 - y) * dx) / denom
        hit = (np.abs(denom) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
        return np.where(hit, t, np.inf)

    def clean_wall(self, x: float, y: float, heading_deg: float) -> float | None:
        """Distance to the nearest line if it is one-sided, else None."""
        return self.clean_walls(x, y, [heading_deg])[0]

    def clean_walls(self, x: float, y: float, headings_deg: Sequence[float]) -> list[float | None]:
        """`clean_wall` along each heading."""
        if not headings_deg:
            return []
        t = self.hits_many(x, y, headings_deg)
        nearest = np.argmin(t, axis=1)
        return [float(row[i]) if np.isfinite(row[i]) and self.one_sided[i] else None for row, i in zip(t, nearest)]

    def clearance(self, x: float, y: float, heading_deg: float) -> float:
        """Distance to the nearest blocking line straight ahead."""
        return float(self.clearances(x, y, [heading_deg])[0])

    def clearances(self, x: float, y: float, headings_deg: Sequence[float]) -> np.ndarray:
        """`clearance` along each heading."""
        t = self.hits_many(x, y, headings_deg)
        return np.min(np.where(self.blocking, t, np.inf), axis=1)


def wall_pairs(depth: np.ndarray, labels_buffer: np.ndarray, pose: Pose, caster: RayCaster,
               fov_deg: float, column_step: int) -> list[tuple[float, float]]:
    """(d⊥, depth at the horizon row) for every `column_step`-th column whose ray meets a clean wall."""
    height, width = depth.shape
    row = height // 2
    top = saturation(height)
    half = math.tan(math.radians(fov_deg) / 2.0)
    columns, bearings = [], []
    for x in range(column_step // 2, width, column_step):
        if labels_buffer[row, x] != WALL_LABEL or depth[row, x] >= top:
            continue
        columns.append(x)
        bearings.append(-math.degrees(math.atan(((x + 0.5) / width * 2.0 - 1.0) * half)))
    walls = caster.clean_walls(pose.x, pose.y, [pose.angle_deg + b for b in bearings])
    return [(t * math.cos(math.radians(bearing)), float(depth[row, x]))
            for x, bearing, t in zip(columns, bearings, walls) if t is not None]


def detail_sprite_pairs(detail: Any, pose: Pose) -> list[tuple[float, float]]:
    """Sprite pairs from the ViZDoom adapter's DoomDetail (labels joined to objects by id)."""
    where = {o.id: (o.x, o.y) for o in detail.objects}
    sprites = [(l.value, *where[l.object_id]) for l in detail.labels if l.object_id in where]
    return sprite_pairs(detail.depth, detail.labels_buffer, sprites, pose)


@dataclass
class Samples:
    walls: list[tuple[float, float]] = field(default_factory=list)
    sprites: list[tuple[float, float]] = field(default_factory=list)


class CalibrationWalk:
    """Run ahead; turn away (45–135°) from a wall closer than two metres; press USE now and then.

    The runtime's own stuck rule watches it: when it fires, the escape (sized on a fan of rays cast
    on the map, all round) takes the wheel. `moved(pose)` says whether the pose changed since the
    last sampled decision, so a pilot pressed against a wall does not repeat one sample a hundred
    times.
    """

    def __init__(self, units: Units, caster: RayCaster, rng: np.random.Generator) -> None:
        self.units, self.caster, self.rng = units, caster, rng
        self.turn_rate = 180.0 * units.seconds_per_decision
        self.odometer = Odometer(units)
        self.guard = StuckGuard(units, self.odometer)
        self._turn_left = 0.0
        self._last: Pose | None = None
        self._sampled: Pose | None = None
        self._asked = (0.0, 0.0)
        self.t = 0

    def fan(self, pose: Pose) -> RangeProfile:
        """Distance to the nearest blocking line every 10°, all round, relative bearings."""
        bearings = np.arange(-180.0, 180.0, 10.0)
        return RangeProfile(bearings, self.caster.clearances(pose.x, pose.y, [pose.angle_deg + b for b in bearings]))

    def moved(self, pose: Pose) -> bool:
        same = self._sampled is not None and (pose.x, pose.y, pose.angle_deg) == (self._sampled.x, self._sampled.y, self._sampled.angle_deg)
        self._sampled = pose
        return not same

    def act(self, pose: Pose) -> tuple[bool, float, bool]:
        """(run forward?, turn this decision in degrees left-positive, use?) after observing `pose`."""
        self.t += 1
        if self._last is not None:
            forward, turn = self._asked
            self.odometer.observe(forward, 0.0, turn, self._last, pose)
            self.guard.observe(forward, 0.0, self._last, pose, self.fan(self._last))
        self._last = pose
        escape = self.guard.command()
        if escape is not None:
            self._asked = (escape.forward, escape.turn_deg)
            return escape.forward > 0, escape.turn_deg, False
        if self._turn_left == 0.0 and self.caster.clearance(pose.x, pose.y, pose.angle_deg) < 2 * self.units.units_per_metre:
            self._turn_left = float(self.rng.choice([-1.0, 1.0]) * self.rng.uniform(45.0, 135.0))
        turn = float(np.clip(self._turn_left, -self.turn_rate, self.turn_rate))
        self._turn_left -= turn
        if abs(self._turn_left) < 1e-6:
            self._turn_left = 0.0
        self._asked = (1.0 if turn == 0.0 else 0.0, turn)
        return turn == 0.0, turn, self.t % 5 == 0
