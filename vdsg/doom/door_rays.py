"""Where a view ray crosses a door: the eye's teacher asks it before trusting the depth buffer.

A door is a sector (vdsg/doom/doors.py); its faces are the two-sided lines between it and its
neighbours. A column's ray "stopped at a door" when it crosses a door face within `tolerance` of
the distance the depth buffer reports for that column.
"""

from __future__ import annotations

from typing import Iterable

import numpy as np

from vdsg.engines.base import Pose
from vdsg.doom.wad import DoomMap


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
        return self._crossings(x, y, np.array([heading_deg], dtype=float))[0]

    def _crossings(self, x: float, y: float, headings_deg: np.ndarray) -> np.ndarray:
        """(rays, faces): distance along each ray to each door face it crosses, inf elsewhere."""
        a = np.radians(headings_deg)[:, None]
        dx, dy = np.cos(a), np.sin(a)
        x1, y1, x2, y2 = self.faces.T
        ex, ey = x2 - x1, y2 - y1
        denom = dx * ey - dy * ex
        with np.errstate(divide="ignore", invalid="ignore"):
            t = ((x1 - x) * ey - (y1 - y) * ex) / denom
            u = ((x1 - x) * dy - (y1 - y) * dx) / denom
        hit = (np.abs(denom) > 1e-9) & (t > 0) & (u >= 0) & (u <= 1)
        return np.where(hit, t, np.inf)

    def along(self, pose: Pose) -> "DoorsAlong":
        """door_along(bearing_deg, distance) for this pose: bearing left positive, distance along the ray."""
        return DoorsAlong(self, pose)


class DoorsAlong:
    """For one pose: does a door face lie where a ray stopped? One ray (call) or many at once (`many`,
    one numpy pass over rays × faces, as the eye's teacher asks a frame's columns)."""

    def __init__(self, rays: DoorRays, pose: Pose) -> None:
        self.rays, self.pose = rays, pose

    def __call__(self, bearing_deg: float, distance: float) -> bool:
        return bool(self.many(np.array([bearing_deg]), np.array([distance]))[0])

    def many(self, bearings_deg: np.ndarray, distances: np.ndarray) -> np.ndarray:
        bearings = np.asarray(bearings_deg, dtype=float).reshape(-1)
        if not self.rays.faces.size:
            return np.zeros(bearings.size, dtype=bool)
        t = self.rays._crossings(self.pose.x, self.pose.y, self.pose.angle_deg + bearings)
        near = np.abs(t - np.asarray(distances, dtype=float).reshape(-1, 1)) <= self.rays.tolerance
        return near.any(axis=1)
