"""Weapons by name, and the selection slot each one answers to (docs/design.md §1; Proposition 1).

One enumeration serves both engines: DOOM's and Wolfenstein 3D's numbering of selection slots agree
(1 melee, 2 pistol, 3 shotgun or machine gun, 4 chaingun, ...), so a weapon's slot is a contract
fact, not an engine constant. An engine adapter maps its own weapon identities onto these names.
"""

from __future__ import annotations

from enum import IntEnum


class Weapon(IntEnum):
    FIST = 0
    CHAINSAW = 1
    PISTOL = 2
    SHOTGUN = 3
    SUPER_SHOTGUN = 4
    CHAINGUN = 5
    ROCKET_LAUNCHER = 6
    PLASMA_RIFLE = 7
    BFG = 8
    KNIFE = 9
    MACHINE_GUN = 10


WEAPONS: tuple[Weapon, ...] = tuple(Weapon)
NO_WEAPON = -1

SLOT_OF: dict[Weapon, int] = {
    Weapon.FIST: 1,
    Weapon.CHAINSAW: 1,
    Weapon.KNIFE: 1,
    Weapon.PISTOL: 2,
    Weapon.SHOTGUN: 3,
    Weapon.SUPER_SHOTGUN: 3,
    Weapon.MACHINE_GUN: 3,
    Weapon.CHAINGUN: 4,
    Weapon.ROCKET_LAUNCHER: 5,
    Weapon.PLASMA_RIFLE: 6,
    Weapon.BFG: 7,
}
SLOTS: tuple[int, ...] = tuple(range(1, 8))


def weapon_name(weapon: int) -> str:
    """`rocket launcher`, or `none` for NO_WEAPON."""
    return "none" if weapon == NO_WEAPON else Weapon(weapon).name.lower().replace("_", " ")


def weapons_in_slot(slot: int) -> tuple[Weapon, ...]:
    return tuple(w for w in WEAPONS if SLOT_OF[w] == slot)
