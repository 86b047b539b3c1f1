"""Enemies notice, chase, open doors and shoot by Wolf3D's hit-scan rule; the player's guns; pickups."""

from __future__ import annotations

import pytest

from vdsg.wolf.engine.actors import spawn_patrol, spawn_stand
from vdsg.wolf.engine.combat import damage_actor, gun_attack, t_bite, t_shoot
from vdsg.wolf.engine.constants import (
    DOG, DR_CLOSED, FL_ATTACKMODE, GUARD, SPDPATROL, SS, TILEGLOBAL, WP_MACHINEGUN,
)
from vdsg.wolf.engine.level import setup_level
from vdsg.wolf.engine.pickups import spawn_static
from vdsg.wolf.engine.rng import RNDTABLE, RndT
from vdsg.wolf.engine.statinfo import STATIC_TYPES
from vdsg.wolf.engine.tic import TicInput, run_tic
from vdsg.wolf.engine.visibility import update_visibility

from .helpers import box_map

IDLE = TicInput()


def arena(cells: dict | None = None, player: tuple[int, int] = (5, 10), angle: int = 0):
    world = setup_level(box_map((cells or {}) | {(2, 2): ">", (29, 29): "S"}), 2, 0)
    p = world.player
    p.tilex, p.tiley = player
    p.x, p.y = (player[0] << 16) + 0x8000, (player[1] << 16) + 0x8000
    p.angle = angle
    p.areanumber = world.plane0[player[1] * 64 + player[0]] - 107
    world.areabyplayer[p.areanumber] = True
    return world


def next_values(rnd: RndT, n: int) -> list[int]:
    return [RNDTABLE[(rnd.index + k + 1) & 255] for k in range(n)]


def test_rndt_sequence() -> None:
    rnd = RndT(0)
    assert [rnd() for _ in range(3)] == [8, 109, 220]  # index 0: the first value returned is 8


def test_a_guard_that_sees_the_player_reacts_after_its_delay() -> None:
    world = arena()
    guard = spawn_stand(world, GUARD, 12, 10, 2)  # facing west, toward the player
    delay = 1 + next_values(world.rnd, 1)[0] // 4  # face-animation draws come first each tic
    ticks = 0
    while not guard.flags & FL_ATTACKMODE:
        run_tic(world, IDLE)
        ticks += 1
        assert ticks < 200
    assert guard.state.phase == "chasing" and guard.speed == SPDPATROL * 3
    assert 1 <= ticks <= 66 and delay >= 1


def test_a_guard_facing_away_ignores_the_player_until_a_shot() -> None:
    world = arena(angle=180)  # back to back: the shot goes west, the guard looks east
    guard = spawn_stand(world, GUARD, 12, 10, 0)  # facing east, away from the player
    for _ in range(150):
        run_tic(world, IDLE)
    assert guard.state.phase == "standing"
    run_tic(world, TicInput(buttons=frozenset({"attack"})))  # the shot is heard
    for _ in range(100):
        run_tic(world, IDLE)
    assert guard.flags & FL_ATTACKMODE


def test_a_closed_door_keeps_a_guard_from_seeing_or_hearing() -> None:
    cells = {(10, y): "#" for y in range(1, 31)} | {(10, 10): "|"}
    world = arena(cells)
    guard = spawn_stand(world, GUARD, 14, 10, 2)
    for tic in range(150):
        run_tic(world, TicInput(buttons=frozenset({"attack"}) if tic % 30 == 0 else frozenset()))
    assert guard.state.phase == "standing"


def test_a_chasing_guard_opens_doors_even_locked_ones() -> None:
    cells = {(10, y): "#" for y in range(1, 31)} | {(10, 10): "["}
    world = arena(cells, player=(7, 10))
    guard = spawn_stand(world, GUARD, 13, 10, 2)
    guard.flags |= FL_ATTACKMODE
    guard.state = guard.states["chase1"]
    guard.ticcount = 10
    guard.speed = SPDPATROL * 3
    world.areabyplayer = [True] * len(world.areabyplayer)  # as if connected (it hunts the player)
    for _ in range(300):
        run_tic(world, IDLE)
        if world.doors[0].action != DR_CLOSED:
            break
    assert world.doors[0].action != DR_CLOSED  # opened without the gold key


def _shooter(kind: str, distance: int, visible: bool):
    world = arena(player=(5, 10), angle=0 if visible else 180)
    enemy = spawn_stand(world, kind, 5 + distance, 10, 2)
    update_visibility(world)
    return world, enemy


@pytest.mark.parametrize("kind, distance, visible", [
    (GUARD, 1, True), (GUARD, 3, True), (GUARD, 6, True), (GUARD, 6, False), (SS, 6, True), (GUARD, 12, False),
])
def test_enemy_hitscan_rule(kind: str, distance: int, visible: bool) -> None:
    for index in range(0, 256, 7):
        world, enemy = _shooter(kind, distance, visible)
        world.rnd.index = index
        roll, damage_roll = next_values(world.rnd, 2)
        dist = distance * 2 // 3 if kind == SS else distance
        hitchance = 256 - dist * (16 if visible else 8)
        if roll < hitchance:
            expected = damage_roll >> 2 if dist < 2 else damage_roll >> 3 if dist < 4 else damage_roll >> 4
        else:
            expected = 0
        t_shoot(world, enemy)
        assert 100 - world.game.health == expected


def test_running_players_are_harder_to_hit() -> None:
    world, enemy = _shooter(GUARD, 2, True)
    world.thrustspeed = 10500  # forward + strafe this tic
    world.rnd.index = 0
    roll = next_values(world.rnd, 1)[0]
    t_shoot(world, enemy)
    assert (world.game.health < 100) == (roll < 160 - 2 * 16)


def test_dog_bite_reach_and_roll() -> None:
    world = arena()
    dog = spawn_patrol(world, DOG, 6, 10, 0)
    dog.x = world.player.x + TILEGLOBAL
    world.rnd.index = 40
    roll, damage = next_values(world.rnd, 2)
    t_bite(world, dog)
    assert 100 - world.game.health == (damage >> 4 if roll < 180 else 0)
    dog.x = world.player.x + 3 * TILEGLOBAL  # out of reach: no roll at all
    draws = world.rnd.draws
    t_bite(world, dog)
    assert world.rnd.draws == draws


@pytest.mark.parametrize("distance", [1, 3, 5])
def test_player_gun_damage_rule(distance: int) -> None:
    world = arena(player=(5, 10), angle=0)
    guard = spawn_stand(world, GUARD, 5 + distance, 10, 0)  # facing away: not in attack mode
    guard.hitpoints = 1000
    update_visibility(world)
    world.rnd.index = 17
    values = next_values(world.rnd, 2)
    if distance < 2:
        expected = values[0] // 4
    elif distance < 4:
        expected = values[0] // 6
    else:
        expected = 0 if values[0] // 12 < distance else values[1] // 6
    gun_attack(world)
    assert 1000 - guard.hitpoints == 2 * expected  # doubled: it had not noticed the player
    assert world.madenoise


def test_killing_a_guard() -> None:
    world = arena()
    guard = spawn_stand(world, GUARD, 9, 10, 0)
    damage_actor(world, guard, 13)  # doubled to 26 >= 25 hit points
    assert guard.state.phase == "dying" and not guard.flags & 1
    assert world.game.killcount == 1 and world.game.score == 100
    drops = [s for s in world.statics if s.item == "small_ammo"]
    assert [(s.tilex, s.tiley) for s in drops] == [(9, 10)]
    for _ in range(60):
        run_tic(world, IDLE)
    assert guard.state.phase == "dead"


def test_ss_drops_a_machine_gun_until_the_player_has_one() -> None:
    world = arena()
    damage_actor(world, spawn_stand(world, SS, 9, 10, 0), 200)
    world.game.bestweapon = WP_MACHINEGUN
    damage_actor(world, spawn_stand(world, SS, 9, 12, 0), 200)
    assert [s.item for s in world.statics[-2:]] == ["machine_gun", "small_ammo"]


# --- pickups -----------------------------------------------------------------------------------------


def _type(item: str) -> int:
    return next(i for i, t in enumerate(STATIC_TYPES) if t.item == item)


@pytest.mark.parametrize("item, health, ammo, taken, after", [
    ("food", 100, 8, False, (100, 8)), ("food", 50, 8, True, (60, 8)), ("first_aid", 90, 8, True, (100, 8)),
    ("dog_food", 70, 8, True, (74, 8)), ("ammo", 100, 99, False, (100, 99)), ("ammo", 100, 95, True, (100, 99)),
    ("small_ammo", 100, 8, True, (100, 12)), ("gibs", 50, 8, False, (50, 8)), ("gibs", 10, 8, True, (11, 8)),
    ("one_up", 30, 8, True, (100, 33)),
])
def test_pickups(item: str, health: int, ammo: int, taken: bool, after: tuple[int, int]) -> None:
    world = arena(player=(5, 10), angle=0)
    world.game.health, world.game.ammo = health, ammo
    static = spawn_static(world, 6, 10, _type(item))
    for _ in range(12):
        run_tic(world, TicInput(controly=-35))
    assert static.taken == taken
    assert (world.game.health, world.game.ammo) == after


def test_keys_weapons_and_treasure() -> None:
    world = arena(player=(5, 10), angle=0)
    for x, item in zip(range(6, 11), ("gold_key", "machine_gun", "crown", "silver_key", "chaingun")):
        spawn_static(world, x, 10, _type(item))
    for _ in range(80):
        run_tic(world, TicInput(controly=-35))
    g = world.game
    assert g.keys == 3 and g.bestweapon == 3 and g.weapon == 3 and g.ammo == 8 + 12
    assert g.score == 5000 and g.treasurecount == 1


def test_walking_backwards_onto_an_item_does_not_take_it() -> None:
    world = arena(player=(8, 10), angle=180)  # facing west, item to the east
    static = spawn_static(world, 6 + 4, 10, _type("first_aid"))
    world.game.health = 50
    for _ in range(40):
        run_tic(world, TicInput(controly=35))  # backing east over it
    assert not static.taken


@pytest.mark.parametrize("kind", ["guard", "officer", "ss", "mutant", "dog", "hans", "gretel"])
def test_every_enemy_kind_wakes_attacks_and_dies(kind: str) -> None:
    from vdsg.wolf.engine.actors import spawn_boss

    world = arena(player=(5, 10), angle=0)
    if kind in ("hans", "gretel"):
        enemy = spawn_boss(world, kind, 11, 10, 4)
    elif kind == "dog":
        enemy = spawn_patrol(world, kind, 11, 10, 2)
    else:
        enemy = spawn_stand(world, kind, 11, 10, 2)
    for _ in range(400):
        run_tic(world, IDLE)
        if world.game.health < 100:
            break
    assert enemy.flags & FL_ATTACKMODE and world.game.health < 100  # it noticed and hurt the player
    damage_actor(world, enemy, 5000)
    for _ in range(80):
        run_tic(world, IDLE)
    assert enemy.state.phase == "dead" and world.game.killcount == 1
    if kind in ("hans", "gretel"):
        assert any(s.item == "gold_key" for s in world.statics)
