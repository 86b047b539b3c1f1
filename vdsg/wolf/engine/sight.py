"""Line of sight between an actor and the player: CheckLine and CheckSight (WL_STATE.C).

CheckLine works in 1/256-tile units from the actor's centre to the player's position: it visits
every vertical grid crossing, then every horizontal one, and looks at the tile entered. Walls
block; a door blocks when the crossing's absolute coordinate along it (tile*256 + fraction, taken
at the tile middle) exceeds the door's position 0..0xFFFF, so shut doors block, open doors never
do, and half-open doors compare as the original does.
"""

from __future__ import annotations

from .constants import EAST, MAPSIZE, MINSIGHT, NORTH, SOUTH, UNSIGNEDSHIFT, WEST
from .doors import is_area_connected
from .fixed import c_div
from .world import WorldActor, World


def _blocked(world: World, x: int, y: int, intercept: int) -> bool:
    if not (0 <= x < MAPSIZE and 0 <= y < MAPSIZE):
        return True
    value = world.tilemap[y * MAPSIZE + x]
    if not value:
        return False
    if value < 128 or value >= 0xC0:  # wall, or a moving pushwall (the original reads past its table)
        return True
    return intercept < 0 or intercept > world.doors[value & 0x3F].position


def _clamp_step(delta: int, deltafrac: int) -> int:
    step = c_div(delta << 8, deltafrac)
    return max(-0x7FFF, min(0x7FFF, step))


def check_line(world: World, ob: WorldActor) -> bool:
    """True when the straight line from `ob` to the player is unobstructed."""
    p = world.player
    x1, y1 = ob.x >> UNSIGNEDSHIFT, ob.y >> UNSIGNEDSHIFT
    xt1, yt1 = x1 >> 8, y1 >> 8
    x2, y2 = p.x >> UNSIGNEDSHIFT, p.y >> UNSIGNEDSHIFT
    xt2, yt2 = p.tilex, p.tiley

    if xt2 != xt1:
        xstep = 1 if xt2 > xt1 else -1
        partial = 256 - (x1 & 0xFF) if xstep > 0 else x1 & 0xFF
        ystep = _clamp_step(y2 - y1, abs(x2 - x1)) if x2 != x1 else 0x7FFF
        yfrac = y1 + ((ystep * partial) >> 8)
        x, end = xt1 + xstep, xt2 + xstep
        while x != end:
            y = yfrac >> 8
            yfrac += ystep
            if _blocked(world, x, y, yfrac - c_div(ystep, 2)):
                return False
            x += xstep

    if yt2 != yt1:
        ystep = 1 if yt2 > yt1 else -1
        partial = 256 - (y1 & 0xFF) if ystep > 0 else y1 & 0xFF
        xstep = _clamp_step(x2 - x1, abs(y2 - y1)) if y2 != y1 else 0x7FFF
        xfrac = x1 + ((xstep * partial) >> 8)
        y, end = yt1 + ystep, yt2 + ystep
        while y != end:
            x = xfrac >> 8
            xfrac += xstep
            if _blocked(world, x, y, xfrac - c_div(xstep, 2)):
                return False
            y += ystep
    return True


def check_sight(world: World, ob: WorldActor) -> bool:
    """CheckSight: connected area; automatic within MINSIGHT; cardinal facing test; then CheckLine."""
    if not is_area_connected(world, ob.areanumber):
        return False
    p = world.player
    dx, dy = p.x - ob.x, p.y - ob.y
    if -MINSIGHT < dx < MINSIGHT and -MINSIGHT < dy < MINSIGHT:
        return True
    if (ob.dir == NORTH and dy > 0) or (ob.dir == EAST and dx < 0) \
            or (ob.dir == SOUTH and dy < 0) or (ob.dir == WEST and dx > 0):
        return False
    return check_line(world, ob)
