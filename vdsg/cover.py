"""Cover: the recent place from which the enemies shooting at the pilot now could not see it.

Every decision the memory notes the pilot's position and which enemies were hidden from it: in the
field of view, within reach, yet not on screen (the engine's own labels), so something stood
between. When enemies in view face the pilot, `cover_from` answers the most recent remembered
position from which every one of them was hidden: going back there breaks their line of sight.
Engine-neutral: it reads only Facts' enemies and what the engine declares (`Units`).
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field

from vdsg.engines.base import Pose, Units
from vdsg.facts import Enemy

REMEMBER_S = 4.0  # how far back positions are kept
HIDDEN_WITHIN_M = 30.0  # an enemy farther than this is not counted as hidden (it may be out of sight range)
FOV_MARGIN = 0.9  # the part of the field of view an enemy must be inside to count as hidden, not merely off-screen


@dataclass
class CoverMemory:
    units: Units
    _trail: deque = field(default_factory=deque)  # (tic, x, y, ids hidden from there)

    def reset(self) -> None:
        self._trail.clear()

    def observe(self, tic: int, pose: Pose, enemies: tuple[Enemy, ...] | list[Enemy]) -> None:
        """Note where the pilot is and which enemies are hidden from it."""
        half = FOV_MARGIN * self.units.fov_deg / 2
        reach = HIDDEN_WITHIN_M * self.units.units_per_metre
        hidden = frozenset(e.id for e in enemies if not e.in_view and abs(e.bearing_deg) < half and e.distance <= reach)
        self._trail.append((tic, pose.x, pose.y, hidden))
        horizon = tic - REMEMBER_S * self.units.tics_per_second
        while self._trail and self._trail[0][0] < horizon:
            self._trail.popleft()

    def cover_from(self, pose: Pose, shooters: list[Enemy]) -> tuple[float, float] | None:
        """The most recent position, at least a body's width away, from which every shooter was hidden."""
        if not shooters:
            return None
        ids = {e.id for e in shooters}
        apart = 2.0 * self.units.player_radius
        for _, x, y, hidden in reversed(self._trail):
            if ids <= hidden and math.hypot(x - pose.x, y - pose.y) >= apart:
                return (x, y)
        return None
