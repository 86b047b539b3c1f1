"""Plane geometry on arrays of segments: point-to-segment distance, which side, ray hits, scanlines.

Engine-neutral and vectorised with numpy; segments are (N, 4) arrays x1, y1, x2, y2. Nothing here
knows what a wall or a sector is.
"""

from __future__ import annotations

import math

import numpy as np

COMPASS = ("east", "north-east", "north", "north-west", "west", "south-west", "south", "south-east")


def point_segment_distance(px: np.ndarray, py: np.ndarray, seg: np.ndarray) -> np.ndarray:
    """Exact Euclidean distance from each point to one segment (x1, y1, x2, y2)."""
    x1, y1, x2, y2 = (float(v) for v in seg)
    dx, dy = x2 - x1, y2 - y1
    length2 = dx * dx + dy * dy
    if length2 == 0.0:
        return np.hypot(px - x1, py - y1)
    t = np.clip(((px - x1) * dx + (py - y1) * dy) / length2, 0.0, 1.0)
    return np.hypot(px - (x1 + t * dx), py - (y1 + t * dy))


def points_near_segments(xs: np.ndarray, ys: np.ndarray, origin: tuple[float, float], cell: float,
                         segments: np.ndarray, radius: float, inclusive: bool = False):
    """For every segment, the grid points (xs[i], ys[j]) strictly closer than `radius` to it
    (`inclusive`: at most `radius` from it).

    `xs`/`ys` are the regularly spaced centre coordinates of a grid (spacing `cell`, first centre
    at origin + cell/2). Yields (segment index, row indices, column indices). Each segment only
    looks at the window of its bounding box grown by `radius`, so the cost is linear in the
    total length of the segments, not in the number of cells times the number of segments.
    """
    ox, oy = origin
    nx, ny = len(xs), len(ys)
    for index, seg in enumerate(segments):
        x_lo, x_hi = min(seg[0], seg[2]) - radius, max(seg[0], seg[2]) + radius
        y_lo, y_hi = min(seg[1], seg[3]) - radius, max(seg[1], seg[3]) + radius
        i0 = max(int(math.floor((x_lo - ox) / cell)), 0)
        i1 = min(int(math.ceil((x_hi - ox) / cell)), nx)
        j0 = max(int(math.floor((y_lo - oy) / cell)), 0)
        j1 = min(int(math.ceil((y_hi - oy) / cell)), ny)
        if i0 >= i1 or j0 >= j1:
            continue
        gx, gy = np.meshgrid(xs[i0:i1], ys[j0:j1])
        distance = point_segment_distance(gx, gy, seg)
        near = distance <= radius if inclusive else distance < radius
        rows, cols = np.nonzero(near)
        if rows.size:
            yield index, rows + j0, cols + i0


def side_of(px: float, py: float, seg) -> float:
    """> 0 on the right-hand (front) side walking x1,y1 → x2,y2; < 0 on the left; 0 on the line."""
    x1, y1, x2, y2 = seg
    return (y2 - y1) * (px - x1) - (x2 - x1) * (py - y1)


def ray_hits(ox: float, oy: float, angle_deg: float, length: float, segments: np.ndarray):
    """Where a ray from (ox, oy) along `angle_deg` meets each segment within `length`.

    Returns (distance along the ray for each segment, inf where it misses, and a boolean array that
    is True where the ray arrives from the segment's front side).
    """
    if len(segments) == 0:
        return np.zeros(0), np.zeros(0, dtype=bool)
    rad = math.radians(angle_deg)
    rx, ry = math.cos(rad), math.sin(rad)
    x1, y1, x2, y2 = segments[:, 0], segments[:, 1], segments[:, 2], segments[:, 3]
    sx, sy = x2 - x1, y2 - y1
    denom = rx * sy - ry * sx
    with np.errstate(divide="ignore", invalid="ignore"):
        t = ((x1 - ox) * sy - (y1 - oy) * sx) / denom  # distance along the ray
        u = ((x1 - ox) * ry - (y1 - oy) * rx) / denom  # fraction along the segment
    hit = (denom != 0) & (t >= 0) & (t <= length) & (u >= 0) & (u <= 1)
    distance = np.where(hit, t, np.inf)
    # The front side is on the right of x1→x2: its outward normal is (sy, -sx). Coming from the
    # front means travelling against that normal.
    from_front = (rx * sy - ry * sx) < 0
    return distance, from_front


def scanline_crossings(segments: np.ndarray, y: float):
    """Segments crossed by the horizontal line at `y` (half-open in y, so a vertex counts once).

    Returns (indices, x of the crossing, True where the segment runs upwards).
    """
    y1, y2 = segments[:, 1], segments[:, 3]
    crosses = ((y1 <= y) & (y < y2)) | ((y2 <= y) & (y < y1))
    idx = np.flatnonzero(crosses)
    s = segments[idx]
    t = (y - s[:, 1]) / (s[:, 3] - s[:, 1])
    x = s[:, 0] + t * (s[:, 2] - s[:, 0])
    return idx, x, s[:, 3] > s[:, 1]


def compass(dx: float, dy: float) -> str:
    """The nearest of eight compass words for a direction (x east, y north)."""
    angle = math.degrees(math.atan2(dy, dx)) % 360.0
    return COMPASS[int(((angle + 22.5) % 360.0) // 45.0)]


def angle_difference_deg(target_deg: float, current_deg: float) -> float:
    """Signed smallest rotation from current to target, in (-180, 180]; positive = counter-clockwise."""
    diff = (target_deg - current_deg + 180.0) % 360.0 - 180.0
    return 180.0 if diff == -180.0 else diff
