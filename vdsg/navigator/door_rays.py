"""Where a view ray crosses a door: the eye's teacher asks it before trusting the depth buffer.

A door is a sector (navigator/doors.py); its faces are the two-sided lines between it and its
neighbours. A column's ray "stopped at a door" when it crosses a door face within `tolerance` of
the distance the depth buffer reports for that column.
"""

from __future__ import annotations

import math
from typing import Callable, Iterable

import numpy as np

from vdsg.engines.base import Pose
from vdsg.navigator.wad import DoomMap


class DoorRays:
    """The door faces of one map, and a ray query against them (vectorised over the faces)."""

    def __init__(self, doom_map: DoomMap, door_sectors: Iterable[int], tolerance: float) -> None:
        doors = set(door_sectors)
        faces = [(*ln.v1, *ln.v2) for ln in doom_map.linedefs
                 if ln.two_sided and (ln.front in doors or ln.back in doors)]
        self.faces = np.array(faces, dtype=float).reshape(-1, 4)
        self.tolerance = tolerance

    def crossings(self, x: float, y: float, heading_deg: float) -> np.ndarray:
        """Distances along the ray at which it crosses a door face (inf where it does not)."""
        a = math.radians(heading_deg)
        dx, dy = math.cos(a), math.sin(a)
        x1, y1, x2, y2 = self.faces.T
        ex, ey = x2 - x1, y2 - y1
        denom = dx * ey - dy * ex
        with np.errstate(divide="ignore", invalid="ignore"):
            t = ((x1 - x) * ey - (y1 - y) * ex) / denom
            u = ((x1 - x) * dy - (y1 - y) * dx) / denom
        hit = (np.abs(denom) > 1e-9) & (t > 0) & (u >= 0) & (u <= 1)
        return np.where(hit, t, np.inf)

    def along(self, pose: Pose) -> Callable[[float, float], bool]:
        """door_along(bearing_deg, distance) for this pose: bearing left positive, distance along the ray."""

        def door_along(bearing_deg: float, distance: float) -> bool:
            if not self.faces.size:
                return False
            t = self.crossings(pose.x, pose.y, pose.angle_deg + bearing_deg)
            return bool(np.any(np.abs(t - distance) <= self.tolerance))

        return door_along
