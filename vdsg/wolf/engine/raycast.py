"""The column ray cast, vectorised: first wall, door or moving pushwall per column, and spotvis (WL_DR_A.ASM).

Every column's ray is intersected with all vertical and horizontal grid lines at once (numpy
arrays of crossings), the tile entered at each crossing is looked up, and the first blocking one
wins. A door is drawn in its tile's middle plane and only where its slab is (the along-door
fraction at or beyond its position), so it is recessed half a tile and opens by sliding. A moving
pushwall is a one-tile box offset by its progress. Every open tile a ray enters before its hit is
marked in spotvis (the camera's own tile is not, as in the original).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import DI_STEP, ELEVATORTILE, MAPSIZE
from .projection import PIXEL_FOCAL, VIEW_WIDTH, View
from .world import World

KIND_NONE, KIND_WALL, KIND_DOOR, KIND_ELEVATOR, KIND_PUSHWALL = 0, 1, 2, 3, 4
KIND_NAMES = ("none", "wall", "door", "elevator", "pushwall")

COLUMNS = np.arange(VIEW_WIDTH)
ANGLE_OFFSET = np.arctan((VIEW_WIDTH / 2 - 0.5 - COLUMNS) / PIXEL_FOCAL)  # positive = left of centre
COS_OFFSET = np.cos(ANGLE_OFFSET)
CROSSING_BATCHES = (8, 20, MAPSIZE)  # crossings per axis tried first, then the rest for unresolved rays


@dataclass
class Cast:
    """Per column: hit kind, Euclidean ray length and perpendicular distance (tiles), tile hit, the
    texture column 0..63, whether the face hit lies along y (an x-crossing, the "dark" side), the
    wall code or door number, and whether a wall shows the door-frame texture; plus spotvis."""

    kind: np.ndarray
    length: np.ndarray
    distance: np.ndarray
    tile: np.ndarray
    texture_column: np.ndarray
    x_face: np.ndarray
    code: np.ndarray
    door_frame: np.ndarray
    spotvis: np.ndarray  # (4096,) bool, index y*64 + x


def _codes_for_cast(world: World, tilemap: np.ndarray) -> tuple[np.ndarray, tuple[float, float, float, float] | None]:
    """The tile codes rays test, and the moving pushwall's box (x0, y0, x1, y1) if one moves."""
    codes = tilemap
    if not world.pwall_state:
        return codes, None
    codes = codes.copy()
    dx, dy = DI_STEP[world.pwall_dir]
    ax, ay = world.pwall_x, world.pwall_y
    codes[ay * MAPSIZE + ax] = 0
    codes[(ay + dy) * MAPSIZE + ax + dx] = 0
    shift = world.pwall_pos / 64
    x0, y0 = ax + dx * shift, ay + dy * shift
    return codes, (x0, y0, x0 + 1, y0 + 1)


def _box_hit(vx: float, vy: float, dx: np.ndarray, dy: np.ndarray, inv_dx: np.ndarray, inv_dy: np.ndarray,
             box: tuple[float, float, float, float] | None) -> tuple[np.ndarray, np.ndarray]:
    """Slab-method entry time into the pushwall box per column (inf when missed) and its face."""
    if box is None:
        return np.full(dx.shape, np.inf), np.zeros(dx.shape, bool)
    x0, y0, x1, y1 = box
    with np.errstate(invalid="ignore"):
        tx0, tx1 = (x0 - vx) * inv_dx, (x1 - vx) * inv_dx
        ty0, ty1 = (y0 - vy) * inv_dy, (y1 - vy) * inv_dy
    tx_near, tx_far = np.minimum(tx0, tx1), np.maximum(tx0, tx1)
    ty_near, ty_far = np.minimum(ty0, ty1), np.maximum(ty0, ty1)
    t_in = np.maximum(tx_near, ty_near)
    t_out = np.minimum(tx_far, ty_far)
    hit = (t_in <= t_out) & (t_in > 0)
    return np.where(hit, t_in, np.inf), tx_near >= ty_near


class _Rays:
    """Direction data of the 320 column rays from the eye at (vx, vy) (tiles, y south)."""

    def __init__(self, vx: float, vy: float, angle_rad: np.ndarray) -> None:
        self.vx, self.vy = vx, vy
        # no component exactly 0: a ray parallel to grid lines crosses them "at 1e9 tiles"
        self.dx = _nonzero(np.cos(angle_rad))
        self.dy = _nonzero(-np.sin(angle_rad))  # map y grows south
        self.inv_dx = 1.0 / self.dx
        self.inv_dy = 1.0 / self.dy

    def crossings(self, cols: np.ndarray, count: int) -> tuple[np.ndarray, np.ndarray]:
        """(t, tile index), shape (n, 2*count): the first `count` crossings of x = const lines, then
        of y = const lines, for the given columns.

        Crossing k of a ray is at t0 + k*|1/d|; the tile it enters is e0 + k*sign(d) on the crossed
        axis and floor(o0 + t*d') on the other. Both axes are computed at once (axis 0 of the
        stacked arrays). Indices are meaningful up to a ray's hit (beyond the solid map border
        they may be anything); lookups use `take(..., mode="clip")`.
        """
        k = np.arange(count, dtype=np.float64)
        d = np.stack((self.dx[cols], self.dy[cols]))  # crossing x lines uses dx, y lines dy
        inv = np.stack((self.inv_dx[cols], self.inv_dy[cols]))
        origin = np.array([[self.vx], [self.vy]])
        sign = np.where(d > 0, 1.0, -1.0)
        start = np.floor(origin)
        t0 = (start + (d > 0) - origin) * inv
        dt = np.abs(inv)
        t = t0[..., None] + k * dt[..., None]  # (2, n, count)
        entered = (start + sign)[..., None] + k * sign[..., None]
        other = np.floor((origin[::-1] + t0 * d[::-1])[..., None] + k * (dt * d[::-1])[..., None])
        np.clip(other, -1, MAPSIZE, out=other)
        index = np.concatenate((other[0] * MAPSIZE + entered[0], entered[1] * MAPSIZE + other[1]), axis=1)
        return np.concatenate((t[0], t[1]), axis=1), index.astype(np.int64)


def _nonzero(d: np.ndarray) -> np.ndarray:
    return np.where(np.abs(d) < 1e-9, np.where(d < 0, -1e-9, 1e-9), d)


def _door_hits(rays: _Rays, cols: np.ndarray, t: np.ndarray, index: np.ndarray, code: np.ndarray,
               doors: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Per row: earliest door-plane hit time, its tile, door number and texture column (inf/-1 if none)."""
    n = len(cols)
    best_t = np.full(n, np.inf)
    best_tile = np.full(n, -1, np.int64)
    best_door = np.full(n, -1, np.int64)
    best_u = np.zeros(n, np.int64)
    rows, ks = np.nonzero((code & 0xC0) == 0x80)
    if len(rows) == 0:
        return best_t, best_tile, best_door, best_u
    tiles = index[rows, ks]
    number = code[rows, ks] & 0x3F
    vertical, position = doors[0][number], doors[1][number]
    c = cols[rows]
    ty, tx = tiles // MAPSIZE, tiles % MAPSIZE
    inv = np.where(vertical, rays.inv_dx[c], rays.inv_dy[c])
    plane_t = np.where(vertical, tx + 0.5 - rays.vx, ty + 0.5 - rays.vy) * inv
    along = np.where(vertical, rays.vy + plane_t * rays.dy[c], rays.vx + plane_t * rays.dx[c])
    cell = np.floor(along)
    frac = along - cell
    hit = (cell == np.where(vertical, ty, tx)) & (plane_t >= t[rows, ks]) & (frac * 65536 >= position)
    hr, ht = rows[hit], plane_t[hit]
    if len(hr) == 0:
        return best_t, best_tile, best_door, best_u
    order = np.lexsort((ht, hr))  # by row, then time: the first of each row is its nearest door
    first = np.ones(len(order), bool)
    first[1:] = hr[order][1:] != hr[order][:-1]
    pick = order[first]
    best_t[hr[pick]] = ht[pick]
    best_tile[hr[pick]] = tiles[hit][pick]
    best_door[hr[pick]] = number[hit][pick]
    best_u[hr[pick]] = ((frac[hit][pick] * 65536 - position[hit][pick]).astype(np.int64) >> 10) & 63
    return best_t, best_tile, best_door, best_u


def cast_view(world: World, view: View) -> Cast:
    tilemap = np.frombuffer(bytes(world.tilemap), dtype=np.uint8)
    codes, box = _codes_for_cast(world, tilemap)
    doors = (np.array([d.vertical for d in world.doors] + [False], bool),
             np.array([d.position for d in world.doors] + [0], np.int64))
    rays = _Rays(view.x / 65536, view.y / 65536, np.radians(view.angle) + ANGLE_OFFSET)
    box_t, box_xface = _box_hit(rays.vx, rays.vy, rays.dx, rays.dy, rays.inv_dx, rays.inv_dy, box)
    out = _empty_cast()
    pending = COLUMNS
    for count in CROSSING_BATCHES:
        if len(pending) == 0:
            break
        t, index = rays.crossings(pending, count)
        code = codes.take(index, mode="clip")
        wall_t = np.where((code != 0) & (code < 0x80), t, np.inf)
        first = np.argmin(wall_t, axis=1)
        rows = np.arange(len(pending))
        wall_t = wall_t[rows, first]
        door_t, door_tile, door_num, door_u = _door_hits(rays, pending, t, index, code, doors)
        candidates = np.stack([wall_t, door_t, box_t[pending]])
        choice = np.argmin(candidates, axis=0)
        t_hit = candidates[choice, rows]
        horizon = np.minimum(t[:, count - 1], t[:, -1])
        done = (t_hit <= horizon) | (count >= MAPSIZE)
        sel = np.nonzero(done)[0]
        hit_door = np.where(choice == 1, door_tile, -1)[sel]
        seen = (t[sel] < t_hit[sel, None]) & (index[sel] != hit_door[:, None])
        out.spotvis[index[sel][seen]] = True
        _record(out, rays, tilemap, pending[sel], choice[sel], t_hit[sel], index[sel, first[sel]],
                first[sel] < count, door_tile[sel], door_num[sel], door_u[sel], box_xface[pending[sel]], box,
                world.pwall_y * MAPSIZE + world.pwall_x)
        pending = pending[~done]
    return out


def _empty_cast() -> Cast:
    n = VIEW_WIDTH
    return Cast(np.zeros(n, np.int8), np.full(n, np.inf), np.full(n, np.inf), np.full(n, -1, np.int64),
                np.zeros(n, np.int64), np.zeros(n, bool), np.zeros(n, np.int64), np.zeros(n, bool),
                np.zeros(MAPSIZE * MAPSIZE, bool))


def _record(out: Cast, rays: _Rays, tilemap: np.ndarray, cols: np.ndarray, choice: np.ndarray, t: np.ndarray,
            wall_tile: np.ndarray, wall_xface: np.ndarray, door_tile: np.ndarray, door_num: np.ndarray,
            door_u: np.ndarray, box_xface: np.ndarray, box: tuple[float, float, float, float] | None,
            pwall_tile: int) -> None:
    """Fill the per-column hit description (choice 0 wall, 1 door, 2 pushwall) for resolved columns."""
    dx, dy = rays.dx[cols], rays.dy[cols]
    x_face = np.where(choice == 0, wall_xface, np.where(choice == 2, box_xface, False))
    along = np.where(x_face, rays.vy + t * dy, rays.vx + t * dx)
    if box is not None:  # texture the pushwall relative to its box, not the grid
        along = np.where(choice == 2, along - np.where(x_face, box[1], box[0]), along)
    column = (np.floor((along - np.floor(along)) * 64).astype(np.int64)) & 63
    column = np.where(np.where(x_face, dx < 0, dy > 0), 63 - column, column)
    tile = np.where(choice == 0, wall_tile, np.where(choice == 1, door_tile, pwall_tile))
    code = tilemap[np.maximum(tile, 0)].astype(np.int64)
    wall_code = code & 0x3F
    elevator = (wall_code == ELEVATORTILE) | (wall_code == ELEVATORTILE + 1)
    kind = np.where(choice == 1, KIND_DOOR, np.where(choice == 2, KIND_PUSHWALL,
                                                      np.where(elevator, KIND_ELEVATOR, KIND_WALL)))
    # a wall flagged 0x40 seen from a door tile shows the door frame
    step_back = np.where(x_face, np.where(dx > 0, -1, 1), np.where(dy > 0, -MAPSIZE, MAPSIZE))
    previous = np.clip(tile + step_back, 0, MAPSIZE * MAPSIZE - 1)
    frame = (choice == 0) & ((code & 0x40) != 0) & ((tilemap[previous] & 0x80) != 0)
    out.kind[cols] = np.where(np.isfinite(t), kind, KIND_NONE)
    out.length[cols] = t
    out.distance[cols] = t * COS_OFFSET[cols]
    out.tile[cols] = tile
    out.texture_column[cols] = np.where(choice == 1, door_u, column)
    out.x_face[cols] = x_face
    out.code[cols] = np.where(choice == 1, door_num, wall_code)
    out.door_frame[cols] = frame
