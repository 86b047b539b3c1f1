"""Statics, bonus items and what they give (WL_ACT1.C SpawnStatic/PlaceItemType, WL_AGENT.C GetBonus).

A bonus is taken when the renderer's view transform puts its tile centre 0x5800..0x10000 ahead of
the eye and within half a tile sideways, and a ray crossed its tile this tic (TransformTile and
DrawScaleds). Items that would not help (health at 100, ammo at 99) stay where they are.
"""

from __future__ import annotations

from .constants import (
    EXTRAPOINTS, MAX_AMMO, MAX_HEALTH, MAX_LIVES, MINDIST, STATICSIZE, TILEGLOBAL, WP_CHAINGUN, WP_MACHINEGUN,
)
from .fixed import fixed_by_frac
from .statinfo import STATIC_TYPES, TREASURE_ITEMS
from .world import Static, World, tile_index

MAXSTATS = 400
TREASURE_POINTS = {"cross": 100, "chalice": 500, "chest": 1000, "crown": 5000}


def spawn_static(world: World, tilex: int, tiley: int, type_index: int) -> Static:
    """SpawnStatic: an obstacle makes its tile solid (actorat 1); treasures add to the total."""
    kind = STATIC_TYPES[type_index]
    static = Static(world.new_uid(), tilex, tiley, type_index, kind.item)
    if kind.blocking:
        world.actorat[tile_index(tilex, tiley)] = 1
    if kind.item in TREASURE_ITEMS:
        world.game.treasuretotal += 1
    world.statics.append(static)
    world.all_statics.append(static)
    return static


def place_item_type(world: World, type_index: int, tilex: int, tiley: int) -> None:
    """PlaceItemType: a dropped bonus takes the first free static slot (none left: nothing)."""
    static = Static(world.new_uid(), tilex, tiley, type_index, STATIC_TYPES[type_index].item)
    for slot, old in enumerate(world.statics):
        if old.taken:
            world.statics[slot] = static
            break
    else:
        if len(world.statics) >= MAXSTATS:
            return
        world.statics.append(static)
    world.all_statics.append(static)


# --- giving --------------------------------------------------------------------------------------


def give_points(world: World, points: int) -> None:
    g = world.game
    g.score += points
    while g.score >= g.nextextra:
        g.nextextra += EXTRAPOINTS
        g.lives = min(g.lives + 1, MAX_LIVES)


def heal_self(world: World, points: int) -> None:
    world.game.health = min(world.game.health + points, MAX_HEALTH)


def give_ammo(world: World, ammo: int) -> None:
    g = world.game
    if not g.ammo and not g.attackframe:
        g.weapon = g.chosenweapon  # the knife was out only for lack of ammo
    g.ammo = min(g.ammo + ammo, MAX_AMMO)


def give_weapon(world: World, weapon: int) -> None:
    give_ammo(world, 6)
    g = world.game
    if g.bestweapon < weapon:
        g.bestweapon = g.weapon = g.chosenweapon = weapon


def get_bonus(world: World, static: Static) -> bool:
    """GetBonus: apply the item; False (and the item stays) when it would not help."""
    g = world.game
    item = static.item
    if item in ("first_aid", "food", "dog_food") and g.health == MAX_HEALTH:
        return False
    if item in ("ammo", "small_ammo") and g.ammo == MAX_AMMO:
        return False
    if item == "gibs" and g.health > 10:
        return False
    if item in ("gold_key", "silver_key"):
        g.keys |= 1 << (0 if item == "gold_key" else 1)
    elif item in TREASURE_POINTS:
        give_points(world, TREASURE_POINTS[item])
        g.treasurecount += 1
    elif item in ("ammo", "small_ammo"):
        give_ammo(world, 8 if item == "ammo" else 4)
    elif item in ("machine_gun", "chaingun"):
        give_weapon(world, WP_MACHINEGUN if item == "machine_gun" else WP_CHAINGUN)
    elif item == "one_up":
        heal_self(world, 99)
        give_ammo(world, 25)
        g.lives = min(g.lives + 1, MAX_LIVES)
        g.treasurecount += 1
    else:
        heal_self(world, {"first_aid": 25, "food": 10, "dog_food": 4, "gibs": 1}[item])
    static.taken = True
    return True


# --- the renderer's grab test --------------------------------------------------------------------


def grab_reach(world: World, view: tuple[int, int, tuple[int, bool], tuple[int, bool]], static: Static) -> bool:
    """TransformTile's test: is the tile centre within grabbing reach in front of the eye?"""
    viewx, viewy, vcos, vsin = view
    gx = (static.tilex << 16) + 0x8000 - viewx
    gy = (static.tiley << 16) + 0x8000 - viewy
    nx = fixed_by_frac(gx, vcos) - fixed_by_frac(gy, vsin) - STATICSIZE
    ny = fixed_by_frac(gy, vcos) + fixed_by_frac(gx, vsin)
    return MINDIST <= nx < TILEGLOBAL and -TILEGLOBAL // 2 < ny < TILEGLOBAL // 2


def bonus_candidates(world: World) -> list[Static]:
    """Untaken bonus statics within two tiles of the player (the only ones grab_reach can accept)."""
    p = world.player
    return [s for s in world.statics
            if s.bonus and not s.taken and abs(s.tilex - p.tilex) <= 2 and abs(s.tiley - p.tiley) <= 2]
