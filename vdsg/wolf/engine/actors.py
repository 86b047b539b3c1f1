"""Enemy behaviour on the tile grid: spawning, tile-to-tile walking, noticing and chasing (WL_ACT2.C, WL_STATE.C).

Actors walk from tile centre to tile centre (`distance` global units left, `tilex/tiley` the
destination), open doors in their way (ignoring locks) and wait for them, notice the player by
sight or noise after a reaction delay, then chase (dodging while they have a clear line) and
decide to shoot with a chance that falls with distance. Shooting itself is combat.py.
"""

from __future__ import annotations

from .actor_states import STATE_TABLES
from .constants import (
    AMBUSHTILE, AREATILE, CHASE_SPEED_FACTOR, DIR_STEP, DOG, DR_OPEN, FL_AMBUSH, FL_ATTACKMODE,
    FL_FIRSTATTACK, FL_SHOOTABLE, GUARD, HANS, GRETEL, ICONARROWS, MAPSIZE, MINACTORDIST, MUTANT, NODIR,
    NORTH, EAST, SOUTH, WEST, NORTHEAST, NORTHWEST, SOUTHEAST, SOUTHWEST, OFFICER, OPPOSITE, SPDDOG,
    SPDPATROL, SS, START_HITPOINTS, TILEGLOBAL,
)
from .doors import is_area_connected, open_door
from .sight import check_line, check_sight
from .world import WorldActor, World, tile_index

DIAGONAL = {(EAST, NORTH): NORTHEAST, (NORTH, EAST): NORTHEAST, (EAST, SOUTH): SOUTHEAST,
            (SOUTH, EAST): SOUTHEAST, (WEST, NORTH): NORTHWEST, (NORTH, WEST): NORTHWEST,
            (WEST, SOUTH): SOUTHWEST, (SOUTH, WEST): SOUTHWEST}
REACTION_DIVISOR = {GUARD: 4, SS: 6, MUTANT: 6, DOG: 8}  # temp2 = 1 + RndT()/n; officer 2, bosses 1


# --- spawning ------------------------------------------------------------------------------------


def new_state(ob: WorldActor, name: str) -> None:
    ob.state = ob.states[name]
    ob.ticcount = ob.state.tics


def spawn_new_obj(world: World, kind: str, tilex: int, tiley: int, state: str) -> WorldActor:
    """SpawnNewObj: a random phase into a timed first state (one RndT draw), marked on its tile."""
    ob = WorldActor(world.new_uid(), kind, tilex, tiley, STATE_TABLES[kind])
    ob.state = ob.states[state]
    ob.ticcount = world.rnd() % ob.state.tics if ob.state.tics else 0
    i = tile_index(tilex, tiley)
    world.actorat[i] = ob
    ob.areanumber = world.plane0[i] - AREATILE
    world.actors.append(ob)
    return ob


def _ambush_area(world: World, i: int) -> int:
    """The floor code an ambush tile takes: neighbours east, north, south, west, the last valid wins."""
    code = AMBUSHTILE
    for j in (i + 1, i - MAPSIZE, i + MAPSIZE, i - 1):
        if world.plane0[j] >= AREATILE:
            code = world.plane0[j]
    return code


def spawn_stand(world: World, kind: str, tilex: int, tiley: int, direction: int) -> WorldActor:
    ob = spawn_new_obj(world, kind, tilex, tiley, "stand")
    ob.speed = SPDDOG if kind == DOG else SPDPATROL
    world.game.killtotal += 1
    i = tile_index(tilex, tiley)
    if world.plane0[i] == AMBUSHTILE:
        world.tilemap[i] = 0
        world.plane0[i] = _ambush_area(world, i)
        ob.areanumber = world.plane0[i] - AREATILE
        ob.flags |= FL_AMBUSH
    ob.hitpoints = START_HITPOINTS[kind][world.game.difficulty]
    ob.dir = direction * 2
    ob.flags |= FL_SHOOTABLE
    return ob


def spawn_patrol(world: World, kind: str, tilex: int, tiley: int, direction: int) -> WorldActor:
    """SpawnPatrol: starts active, already walking toward the next tile in its direction."""
    ob = spawn_new_obj(world, kind, tilex, tiley, "path1")
    ob.speed = SPDDOG if kind == DOG else SPDPATROL
    world.game.killtotal += 1
    ob.dir = direction * 2
    ob.hitpoints = START_HITPOINTS[kind][world.game.difficulty]
    ob.distance = TILEGLOBAL
    ob.flags |= FL_SHOOTABLE
    ob.active = True
    world.actorat[tile_index(tilex, tiley)] = 0
    dx, dy = DIR_STEP[ob.dir]
    ob.tilex += dx
    ob.tiley += dy
    world.actorat[tile_index(ob.tilex, ob.tiley)] = ob
    return ob


def spawn_boss(world: World, kind: str, tilex: int, tiley: int, direction: int) -> WorldActor:
    ob = spawn_new_obj(world, kind, tilex, tiley, "stand")
    ob.speed = SPDPATROL
    ob.hitpoints = START_HITPOINTS[kind][world.game.difficulty]
    ob.dir = direction
    ob.flags |= FL_SHOOTABLE | FL_AMBUSH
    world.game.killtotal += 1
    return ob


def spawn_dead_guard(world: World, tilex: int, tiley: int) -> WorldActor:
    return spawn_new_obj(world, "dead guard", tilex, tiley, "stand")


# --- walking -------------------------------------------------------------------------------------


def _free_for(world: World, x: int, y: int, door_ok: bool) -> tuple[bool, int]:
    """(walkable, door number or -1): CHECKSIDE when door_ok, else CHECKDIAG."""
    if not (0 <= x < MAPSIZE and 0 <= y < MAPSIZE):
        return False, -1
    check = world.actorat[y * MAPSIZE + x]
    if isinstance(check, WorldActor):
        return not check.flags & FL_SHOOTABLE, -1
    if not check:
        return True, -1
    if door_ok and 128 <= check < 256:
        return True, check & 63
    return False, -1


def try_walk(world: World, ob: WorldActor) -> bool:
    """TryWalk: step the destination one tile in ob.dir if free (a door: open it and wait)."""
    if ob.dir == NODIR:
        return False
    dx, dy = DIR_STEP[ob.dir]
    tx, ty = ob.tilex + dx, ob.tiley + dy
    door = -1
    if dx and dy:
        for cx, cy in ((tx, ty), (tx, ob.tiley), (ob.tilex, ty)):
            if not _free_for(world, cx, cy, False)[0]:
                return False
    else:
        ok, door = _free_for(world, tx, ty, ob.kind != DOG)
        if not ok:
            return False
    ob.tilex, ob.tiley = tx, ty
    if door != -1:
        open_door(world, world.doors[door])
        ob.distance = -door - 1
        return True
    ob.areanumber = world.plane0[tile_index(tx, ty)] - AREATILE
    ob.distance = TILEGLOBAL
    return True


def _try_dirs(world: World, ob: WorldActor, dirs: list[int], turnaround: int) -> bool:
    for d in dirs:
        if d == NODIR or d == turnaround:
            continue
        ob.dir = d
        if try_walk(world, ob):
            return True
    return False


def select_dodge_dir(world: World, ob: WorldActor) -> None:
    """SelectDodgeDir: toward the player but sideways first, chosen with one RndT draw."""
    if ob.flags & FL_FIRSTATTACK:
        turnaround = NODIR  # turning around is only allowed right after noticing the player
        ob.flags &= ~FL_FIRSTATTACK
    else:
        turnaround = OPPOSITE[ob.dir]
    p = world.player
    deltax, deltay = p.tilex - ob.tilex, p.tiley - ob.tiley
    d1, d3 = (EAST, WEST) if deltax > 0 else (WEST, EAST)
    d2, d4 = (SOUTH, NORTH) if deltay > 0 else (NORTH, SOUTH)
    if abs(deltax) > abs(deltay):
        d1, d2, d3, d4 = d2, d1, d4, d3
    if world.rnd() < 128:
        d1, d2, d3, d4 = d2, d1, d4, d3
    tries = [DIAGONAL.get((d1, d2), NODIR), d1, d2, d3, d4]
    if _try_dirs(world, ob, tries, turnaround):
        return
    if turnaround != NODIR:
        ob.dir = turnaround
        if try_walk(world, ob):
            return
    ob.dir = NODIR


def select_chase_dir(world: World, ob: WorldActor) -> None:
    """SelectChaseDir: the axis directions toward the player, the old one, a sweep, then reverse."""
    olddir = ob.dir
    turnaround = OPPOSITE[olddir]
    p = world.player
    deltax, deltay = p.tilex - ob.tilex, p.tiley - ob.tiley
    d1 = EAST if deltax > 0 else WEST if deltax < 0 else NODIR
    d2 = SOUTH if deltay > 0 else NORTH if deltay < 0 else NODIR
    if abs(deltay) > abs(deltax):
        d1, d2 = d2, d1
    if _try_dirs(world, ob, [d1, d2], turnaround):
        return
    if olddir != NODIR:
        ob.dir = olddir
        if try_walk(world, ob):
            return
    # the original sweeps enum values north..west only (an older N,E,S,W enum): south/east never
    sweep = [NORTH, NORTHWEST, WEST] if world.rnd() > 128 else [WEST, NORTHWEST, NORTH]
    if _try_dirs(world, ob, sweep, turnaround):
        return
    if turnaround != NODIR:
        ob.dir = turnaround
        if try_walk(world, ob):
            return
    ob.dir = NODIR


def move_obj(world: World, ob: WorldActor, move: int) -> None:
    """MoveObj: advance `move` units in ob.dir, undone if it would come within MINACTORDIST of the player."""
    dx, dy = DIR_STEP[ob.dir]
    if not (dx or dy):
        return
    ob.x += dx * move
    ob.y += dy * move
    if is_area_connected(world, ob.areanumber):
        p = world.player
        if -MINACTORDIST <= ob.x - p.x <= MINACTORDIST and -MINACTORDIST <= ob.y - p.y <= MINACTORDIST:
            ob.x -= dx * move
            ob.y -= dy * move
            return
    ob.distance -= move


def _snap(ob: WorldActor) -> None:
    ob.x = (ob.tilex << 16) + 0x8000
    ob.y = (ob.tiley << 16) + 0x8000


def _wait_for_door(world: World, ob: WorldActor) -> bool:
    """True while the door ob walks into is not yet fully open (it keeps asking it to open)."""
    door = world.doors[-ob.distance - 1]
    open_door(world, door)
    if door.action != DR_OPEN:
        return True
    ob.distance = TILEGLOBAL
    return False


# --- noticing ------------------------------------------------------------------------------------


def first_sighting(world: World, ob: WorldActor) -> None:
    """FirstSighting: attack mode, chase state, chase speed."""
    new_state(ob, "chase1")
    if ob.kind == HANS:
        ob.speed = SPDPATROL * 3
    else:
        ob.speed *= CHASE_SPEED_FACTOR[ob.kind]
    if ob.distance < 0:
        ob.distance = 0  # ignore the door-opening command (original quirk: snaps next step)
    ob.flags |= FL_ATTACKMODE | FL_FIRSTATTACK


def sight_player(world: World, ob: WorldActor) -> bool:
    """SightPlayer: sight or noise starts a reaction countdown; when it runs out, FirstSighting."""
    if ob.temp2:
        ob.temp2 -= 1
        if ob.temp2 > 0:
            return False
        ob.temp2 = 0
    else:
        if not is_area_connected(world, ob.areanumber):
            return False
        if ob.flags & FL_AMBUSH:
            if not check_sight(world, ob):
                return False
            ob.flags &= ~FL_AMBUSH
        elif not world.madenoise and not check_sight(world, ob):
            return False
        if ob.kind in REACTION_DIVISOR:
            ob.temp2 = 1 + world.rnd() // REACTION_DIVISOR[ob.kind]
        else:
            ob.temp2 = 2 if ob.kind == OFFICER else 1
        return False
    first_sighting(world, ob)
    return True


# --- thinks --------------------------------------------------------------------------------------


def t_stand(world: World, ob: WorldActor) -> None:
    sight_player(world, ob)


def _select_path_dir(world: World, ob: WorldActor) -> None:
    spot = world.plane1[tile_index(ob.tilex, ob.tiley)] - ICONARROWS
    if 0 <= spot < 8:
        ob.dir = spot
    ob.distance = TILEGLOBAL
    if not try_walk(world, ob):
        ob.dir = NODIR


def t_path(world: World, ob: WorldActor) -> None:
    if sight_player(world, ob):
        return
    if ob.dir == NODIR:
        _select_path_dir(world, ob)
        if ob.dir == NODIR:
            return
    move = ob.speed
    while move:
        if ob.distance < 0 and _wait_for_door(world, ob):
            return
        if move < ob.distance:
            move_obj(world, ob, move)
            break
        _snap(ob)
        move -= ob.distance
        _select_path_dir(world, ob)
        if ob.dir == NODIR:
            return


SHOOT_STATE = {GUARD: "shoot1", OFFICER: "shoot1", SS: "shoot1", MUTANT: "shoot1", HANS: "shoot1",
               GRETEL: "shoot1"}


def t_chase(world: World, ob: WorldActor) -> None:
    """T_Chase: with a clear line, maybe start shooting (chance 16/dist per tic), else dodge."""
    if world.game.playstate == "victorious":
        return
    dodge = False
    if check_line(world, ob):
        p = world.player
        dist = max(abs(ob.tilex - p.tilex), abs(ob.tiley - p.tiley))
        chance = 300 if not dist or (dist == 1 and ob.distance < 0x4000) else 16 // dist
        if world.rnd() < chance:
            new_state(ob, SHOOT_STATE[ob.kind])
            return
        dodge = True
    select = select_dodge_dir if dodge else select_chase_dir
    if ob.dir == NODIR:
        select(world, ob)
        if ob.dir == NODIR:
            return
    move = ob.speed
    while move:
        if ob.distance < 0 and _wait_for_door(world, ob):
            return
        if move < ob.distance:
            move_obj(world, ob, move)
            break
        _snap(ob)
        move -= ob.distance
        select(world, ob)
        if ob.dir == NODIR:
            return


def t_dog_chase(world: World, ob: WorldActor) -> None:
    """T_DogChase: always dodging; jumps when the player is within reach on both axes."""
    if ob.dir == NODIR:
        select_dodge_dir(world, ob)
        if ob.dir == NODIR:
            return
    move = ob.speed
    p = world.player
    while move:
        if abs(p.x - ob.x) - move <= MINACTORDIST and abs(p.y - ob.y) - move <= MINACTORDIST:
            new_state(ob, "jump1")
            return
        if move < ob.distance:
            move_obj(world, ob, move)
            break
        _snap(ob)
        move -= ob.distance
        select_dodge_dir(world, ob)
        if ob.dir == NODIR:
            return


THINKS = {"T_Stand": t_stand, "T_Path": t_path, "T_Chase": t_chase, "T_DogChase": t_dog_chase}
