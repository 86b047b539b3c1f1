"""Floors that hurt: DOOM's damaging sector specials, and the beat on which they hurt.

DOOM hurts a player standing on the floor of a damaging sector (nukage, slime, lava) once every
32 tics, on the tics that are a multiple of 32 (P_PlayerInSpecialSector: `leveltime & 31`), unless
a radiation suit is worn. The amounts are the sector types' own (id's released source; ZDoom keeps
them for DOOM-format maps): type 7 hurts 5, type 5 hurts 10, types 4, 11 and 16 hurt 20. Boom's
generalised sector types (32 and up) carry the amount in bits 5–6 (0: none, then 5, 10, 20).

The numbers are read as DOOM and Boom number them: the DOOM-format maps and the UDMF namespaces
that number specials as DOOM does. A map in ZDoom's Hexen numbering names its damaging floors with
other numbers, which this table does not read (such a floor is not known to hurt).
"""

from __future__ import annotations

from vdsg.doom.wad import DoomMap

FLOOR_DAMAGE_PERIOD_TICS = 32
# DOOM's sector types that hurt, and how much each beat.
DAMAGING_TYPES: dict[int, int] = {4: 20, 5: 10, 7: 5, 11: 20, 16: 20}
BOOM_GENERALISED = 32  # a sector special this large or larger is one of Boom's generalised types
BOOM_DAMAGE_SHIFT = 5
BOOM_DAMAGE_AMOUNTS = (0, 5, 10, 20)  # by the two damage bits


def floor_damage(special: int) -> int:
    """How much a floor of this sector special takes each beat (0: it does not hurt)."""
    if special >= BOOM_GENERALISED:
        return BOOM_DAMAGE_AMOUNTS[(special >> BOOM_DAMAGE_SHIFT) & 3]
    return DAMAGING_TYPES.get(special, 0)


def hurting_sectors(doom_map: DoomMap) -> frozenset[int]:
    """The sectors (WAD index) whose floor hurts a player standing on it."""
    return frozenset(s.index for s in doom_map.sectors if floor_damage(s.special) > 0)


def floor_beat_between(after_tic: int, upto_tic: int) -> bool:
    """Whether a damaging floor's beat (a tic that is a multiple of 32) falls in (after_tic, upto_tic]."""
    if upto_tic <= after_tic:
        return False
    return upto_tic // FLOOR_DAMAGE_PERIOD_TICS > after_tic // FLOOR_DAMAGE_PERIOD_TICS
