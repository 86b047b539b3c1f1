"""The player's motion: turning, Thrust, and ClipMove's axis-by-axis sliding (WL_AGENT.C).

Per tic: turn by controlx/20 whole degrees (the remainder carried in anglefrac), then the strafe
Thrust at angle -+ 90, then the forward (controly*150) or backward (controly*100) Thrust. Each
Thrust is capped at 0xAFFF, split by the sine table, and clipped against the player's square box
(half-width 0x5800) with axis sliding; thrustspeed sums the requested speeds (enemy aim reads it).
"""

from __future__ import annotations

from .constants import (
    ANGLES, ANGLESCALE, AREATILE, BACKMOVESCALE, EXITTILE, MAPSIZE, MINACTORDIST, MOVESCALE, PLAYERSIZE,
    THRUST_CAP, TILESHIFT, FL_SHOOTABLE,
)
from .fixed import c_div, cos_frac, fixed_by_frac, sin_frac, wrap_angle
from .world import WorldActor, World, tile_index


def try_move(world: World, x: int, y: int) -> bool:
    """TryMove: the box at (x, y) touches no solid tile and no shootable actor within MINACTORDIST."""
    xl, xh = (x - PLAYERSIZE) >> TILESHIFT, (x + PLAYERSIZE) >> TILESHIFT
    yl, yh = (y - PLAYERSIZE) >> TILESHIFT, (y + PLAYERSIZE) >> TILESHIFT
    actorat = world.actorat
    for ty in range(yl, yh + 1):
        base = ty * MAPSIZE
        for tx in range(xl, xh + 1):
            check = actorat[base + tx]
            if check and not isinstance(check, WorldActor):
                return False
    for ty in range(max(yl - 1, 0), min(yh + 1, MAPSIZE - 1) + 1):
        base = ty * MAPSIZE
        for tx in range(max(xl - 1, 0), min(xh + 1, MAPSIZE - 1) + 1):
            check = actorat[base + tx]
            if (isinstance(check, WorldActor) and check.flags & FL_SHOOTABLE
                    and -MINACTORDIST <= x - check.x <= MINACTORDIST
                    and -MINACTORDIST <= y - check.y <= MINACTORDIST):
                return False
    return True


def clip_move(world: World, xmove: int, ymove: int) -> None:
    """ClipMove: the whole move, else only x, else only y, else stay."""
    p = world.player
    basex, basey = p.x, p.y
    for nx, ny in ((basex + xmove, basey + ymove), (basex + xmove, basey), (basex, basey + ymove)):
        if try_move(world, nx, ny):
            p.x, p.y = nx, ny
            return


def thrust(world: World, angle: int, speed: int) -> None:
    """Thrust: add to thrustspeed, cap, move, then update tile, area and the exit-tile test."""
    world.thrustspeed += speed
    if speed >= THRUST_CAP + 1:
        speed = THRUST_CAP
    xmove = fixed_by_frac(speed, cos_frac(angle))
    ymove = -fixed_by_frac(speed, sin_frac(angle))
    clip_move(world, xmove, ymove)
    p = world.player
    p.tilex, p.tiley = p.x >> TILESHIFT, p.y >> TILESHIFT
    i = tile_index(p.tilex, p.tiley)
    p.areanumber = world.plane0[i] - AREATILE
    if world.plane1[i] == EXITTILE:
        world.game.playstate = "victorious"


def turn(world: World, controlx: int) -> None:
    """The not-strafing branch: right (controlx > 0) decreases the angle."""
    p = world.player
    p.anglefrac += controlx
    units = c_div(p.anglefrac, ANGLESCALE)
    p.anglefrac -= units * ANGLESCALE
    p.angle = wrap_angle(p.angle - units)


def control_movement(world: World) -> None:
    """ControlMovement for one tic from world.controls.

    # SPEC: Wolf3D strafes only while a strafe button turns controlx into sideways motion, and then
    # cannot turn. The adapter's STRAFE_LEFT/RIGHT are separate buttons (as in Wolf4SDL and ECWolf),
    # so here the turn and a strafe Thrust of the walk/run speed may happen in the same tic. An
    # exact turn (the adapter's turn_deg, in whole degrees) replaces the controlx turn.
    """
    c = world.controls
    world.thrustspeed = 0
    if c.turn_exact is not None:
        world.player.angle = (world.player.angle + c.turn_exact) % ANGLES
    elif c.controlx:
        turn(world, c.controlx)
    p = world.player
    if c.strafe:
        speed = (70 if c.run else 35) * MOVESCALE
        side = p.angle - ANGLES // 4 if c.strafe > 0 else p.angle + ANGLES // 4
        thrust(world, wrap_angle(side), speed)
    if c.controly < 0:
        thrust(world, p.angle, -c.controly * MOVESCALE)
    elif c.controly > 0:
        thrust(world, wrap_angle(p.angle + ANGLES // 2), c.controly * BACKMOVESCALE)
