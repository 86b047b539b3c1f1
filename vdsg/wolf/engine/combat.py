"""Damage both ways: the player's weapons and the enemies' hit-scan shots and bites (WL_AGENT.C, WL_ACT2.C, WL_STATE.C).

Player: every weapon runs four 6-tic frames; the gun frames pick the nearest visible shootable
actor whose sprite centre is within shootdelta columns of the middle, and the hit needs a clear
CheckLine and a distance roll. Enemies: T_Shoot hits with chance 256 (160 when the player runs)
minus 16 (8 when the enemy is off screen) per tile of distance, damage shrinking with distance.
Damage to an actor not yet in attack mode is doubled; it wakes up and flinches.
"""

from __future__ import annotations

from .actors import first_sighting, new_state
from .constants import (
    DOG, FL_ATTACKMODE, FL_NONMARK, FL_SHOOTABLE, FL_VISABLE, GUARD, HANS, GRETEL, KILL_POINTS, KNIFE_REACH,
    MINACTORDIST, MUTANT, OFFICER, RUNSPEED, SS, TILEGLOBAL, WP_KNIFE, WP_MACHINEGUN, ATTACK_FRAME_TICS,
)
from .doors import is_area_connected
from .pickups import give_points, place_item_type
from .projection import CENTERX, SHOOTDELTA
from .sight import check_line
from .statinfo import GOLD_KEY_TYPE, MACHINE_GUN_TYPE, SMALL_CLIP_TYPE
from .visibility import update_visibility
from .world import WorldActor, World, tile_index

# attackinfo: per weapon, per frame, the frame's attack (0 none, 1 gun, 2 knife, 3 MG loop, 4 chain
# loop+shot, -1 end)
ATTACKS = ((0, 2, 0, -1), (0, 1, 0, -1), (0, 1, 3, -1), (0, 1, 4, -1))


# --- the player takes damage ----------------------------------------------------------------------


def take_damage(world: World, points: int) -> None:
    """TakeDamage: a quarter on baby; at 0 health the player is dead."""
    g = world.game
    if g.playstate == "victorious":
        return
    if g.difficulty == 0:
        points >>= 2
    world.counters.damage_taken += min(points, g.health)
    g.health -= points
    if g.health <= 0:
        g.health = 0
        g.playstate = "died"


# --- actors take damage ---------------------------------------------------------------------------


def death_scream(world: World, ob: WorldActor) -> None:
    """A_DeathScream draws the RNG (sound choice) and the draws keep the stream exact."""
    if world.map_slot % 10 == 9 and ob.kind in (GUARD, OFFICER, SS, DOG, MUTANT) and not world.rnd():
        return
    if ob.kind == GUARD:
        world.rnd()


def kill_actor(world: World, ob: WorldActor) -> None:
    """KillActor: points, death sequence, drop, and the body stops blocking the player."""
    ob.tilex, ob.tiley = ob.x >> 16, ob.y >> 16
    give_points(world, KILL_POINTS[ob.kind])
    new_state(ob, "die1")
    if ob.kind in (GUARD, OFFICER, MUTANT):
        place_item_type(world, SMALL_CLIP_TYPE, ob.tilex, ob.tiley)
    elif ob.kind == SS:
        drop = MACHINE_GUN_TYPE if world.game.bestweapon < WP_MACHINEGUN else SMALL_CLIP_TYPE
        place_item_type(world, drop, ob.tilex, ob.tiley)
    elif ob.kind in (HANS, GRETEL):
        place_item_type(world, GOLD_KEY_TYPE, ob.tilex, ob.tiley)
    world.game.killcount += 1
    ob.flags &= ~FL_SHOOTABLE
    world.actorat[tile_index(ob.tilex, ob.tiley)] = 0
    ob.flags |= FL_NONMARK


def damage_actor(world: World, ob: WorldActor, damage: int) -> None:
    """DamageActor: noise; double damage before attack mode; kill, or wake and enter pain."""
    world.madenoise = True
    if not ob.flags & FL_ATTACKMODE:
        damage <<= 1
    world.counters.damage_dealt += min(damage, max(ob.hitpoints, 0))
    ob.hitpoints -= damage
    if ob.hitpoints <= 0:
        kill_actor(world, ob)
        return
    if not ob.flags & FL_ATTACKMODE:
        first_sighting(world, ob)
    if ob.kind in (GUARD, OFFICER, MUTANT, SS):
        new_state(ob, "pain" if ob.hitpoints & 1 else "pain1")


# --- enemies attack -------------------------------------------------------------------------------


def t_shoot(world: World, ob: WorldActor) -> None:
    """T_Shoot: the hit-scan rule (two RndT draws on a hit, one on a miss)."""
    if not is_area_connected(world, ob.areanumber) or not check_line(world, ob):
        return
    p = world.player
    dist = max(abs(ob.tilex - p.tilex), abs(ob.tiley - p.tiley))
    if ob.kind in (SS, HANS):
        dist = dist * 2 // 3  # better shots
    base = 160 if world.thrustspeed >= RUNSPEED else 256
    visible = _visible(world, ob)
    hitchance = base - dist * (16 if visible else 8)
    if world.rnd() < hitchance:
        roll = world.rnd()
        take_damage(world, roll >> 2 if dist < 2 else roll >> 3 if dist < 4 else roll >> 4)


def t_bite(world: World, ob: WorldActor) -> None:
    """T_Bite: within a tile (plus MINDIST) on both axes, 180/256 to bite for RndT()>>4."""
    p = world.player
    if abs(p.x - ob.x) - TILEGLOBAL <= MINACTORDIST and abs(p.y - ob.y) - TILEGLOBAL <= MINACTORDIST:
        if world.rnd() < 180:
            take_damage(world, world.rnd() >> 4)


def _visible(world: World, ob: WorldActor) -> bool:
    update_visibility(world)
    return bool(ob.flags & FL_VISABLE)


# --- the player attacks ---------------------------------------------------------------------------


def cmd_fire(world: World) -> None:
    """Cmd_Fire: start the weapon's four-frame attack sequence."""
    world.controls.held["attack"] = True
    g = world.game
    world.player.attacking = True
    g.attackframe = 0
    g.attackcount = ATTACK_FRAME_TICS
    g.weaponframe = 1


def _targets(world: World) -> list[WorldActor]:
    """Shootable actors on screen near the middle column, nearest (by transx) first."""
    update_visibility(world)
    found = [a for a in world.actors
             if a.flags & FL_SHOOTABLE and a.flags & FL_VISABLE and abs(a.viewx - CENTERX) < SHOOTDELTA]
    found.sort(key=lambda a: a.transx)  # stable: ties keep list order as the original's strict <
    return found


def knife_attack(world: World) -> None:
    world.counters.shots_fired += 1
    targets = _targets(world)
    if not targets or targets[0].transx > KNIFE_REACH:
        return
    world.counters.shots_hit += 1
    damage_actor(world, targets[0], world.rnd() >> 4)


def gun_attack(world: World) -> None:
    """GunAttack: noise; the nearest candidate, if the line to it is clear, then the distance roll."""
    world.madenoise = True
    world.counters.shots_fired += 1
    targets = _targets(world)
    if not targets or not check_line(world, targets[0]):
        return  # the nearest candidate is behind something: the shot misses (no farther target)
    target = targets[0]
    p = world.player
    dist = max(abs(target.tilex - p.tilex), abs(target.tiley - p.tiley))
    if dist < 2:
        damage = world.rnd() // 4
    elif dist < 4:
        damage = world.rnd() // 6
    else:
        if world.rnd() // 12 < dist:
            return  # missed
        damage = world.rnd() // 6
    world.counters.shots_hit += 1
    damage_actor(world, target, damage)


def t_attack_frames(world: World) -> None:
    """T_Attack's frame loop, run after this tic's movement."""
    g = world.game
    fire_held = world.controls.pressed("attack")
    g.attackcount -= 1
    while g.attackcount <= 0:
        attack = ATTACKS[g.weapon][g.attackframe]
        if attack == -1:
            world.player.attacking = False
            if not g.ammo:
                g.weapon = WP_KNIFE
            elif g.weapon != g.chosenweapon:
                g.weapon = g.chosenweapon
            g.attackframe = g.weaponframe = 0
            return
        if attack == 4:
            if g.ammo:
                if fire_held:
                    g.attackframe -= 2
                _fire_gun(world)
        elif attack == 1:
            _fire_gun(world)
        elif attack == 2:
            knife_attack(world)
        elif attack == 3:
            if g.ammo and fire_held:
                g.attackframe -= 2
        g.attackcount += ATTACK_FRAME_TICS
        g.attackframe += 1
        g.weaponframe = g.attackframe + 1 if g.attackframe <= 3 else 0


def _fire_gun(world: World) -> None:
    g = world.game
    if not g.ammo:  # can only happen with the chain gun
        g.attackframe += 1
        return
    gun_attack(world)
    g.ammo -= 1
