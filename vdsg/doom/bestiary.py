"""DOOM's monsters and projectiles as the footwork needs them: size, pace, reach and kind of attack.

From the engine's own actor definitions (ZDoom's DECORATE for the DOOM classes, which keep id's
info.c values): a monster walks `speed` map units per step of its walk animation, one step each
`step_tics` tics (half as many for the kinds marked fast when the skill has fast monsters, as
ZDoom's `Fast` state flag does: Nightmare, skill 5). A melee attack lands when the target's centre
is within 44 units plus the target's radius (P_CheckMeleeRange with the default melee range, 64 − 20).
"""

from __future__ import annotations

from dataclasses import dataclass

MELEE_RANGE = 44.0  # the default melee range, before the target's radius is added


@dataclass(frozen=True)
class MonsterKind:
    radius: float
    speed: float  # map units per walk step
    step_tics: int  # tics per walk step
    attack: str  # "hitscan", "projectile", "melee" (melee only), "charge" (a lost soul's flight)
    melee: bool = False  # it also bites or claws at arm's length
    fast_steps: bool = False  # its walk steps halve with fast monsters

    def pace(self, tics_per_second: float, fast: bool) -> float:
        """How fast it walks, map units per second."""
        tics = self.step_tics / 2 if fast and self.fast_steps else self.step_tics
        return self.speed * tics_per_second / tics


MONSTERS: dict[str, MonsterKind] = {
    "Zombieman": MonsterKind(20, 8, 4, "hitscan"),
    "ShotgunGuy": MonsterKind(20, 8, 3, "hitscan"),
    "ChaingunGuy": MonsterKind(20, 8, 3, "hitscan"),
    "WolfensteinSS": MonsterKind(20, 8, 3, "hitscan"),
    "SpiderMastermind": MonsterKind(128, 12, 3, "hitscan"),
    "DoomImp": MonsterKind(20, 8, 3, "projectile", melee=True),
    "Demon": MonsterKind(30, 10, 2, "melee", melee=True, fast_steps=True),
    "Spectre": MonsterKind(30, 10, 2, "melee", melee=True, fast_steps=True),
    "LostSoul": MonsterKind(16, 8, 6, "charge"),
    "Cacodemon": MonsterKind(31, 8, 3, "projectile", melee=True),
    "PainElemental": MonsterKind(31, 8, 3, "projectile"),
    "BaronOfHell": MonsterKind(24, 8, 3, "projectile", melee=True),
    "HellKnight": MonsterKind(24, 8, 3, "projectile", melee=True),
    "Revenant": MonsterKind(20, 10, 2, "projectile", melee=True),
    "Fatso": MonsterKind(48, 8, 4, "projectile"),
    "Arachnotron": MonsterKind(64, 12, 3, "projectile"),
    "Archvile": MonsterKind(20, 15, 2, "projectile"),
    "Cyberdemon": MonsterKind(40, 16, 3, "projectile"),
    "CommanderKeen": MonsterKind(16, 0, 1, "none"),
}
UNKNOWN_MONSTER = MonsterKind(20, 8, 3, "projectile")  # a PWAD's own class: an imp's size and pace

# Projectiles' radii (their actor definitions); one not listed is taken at PROJECTILE_RADIUS.
PROJECTILE_RADII: dict[str, float] = {
    "DoomImpBall": 6, "CacodemonBall": 6, "BaronBall": 6, "FatShot": 6, "ArachnotronPlasma": 13,
    "PlasmaBall": 13, "Rocket": 11, "RevenantTracer": 11, "BFGBall": 13,
}
PROJECTILE_RADIUS = 8.0


NIGHTMARE = 5  # the skill whose monsters are fast


def fast_monsters(skill: int) -> bool:
    return skill >= NIGHTMARE


def monster(name: str) -> MonsterKind:
    return MONSTERS.get(name, UNKNOWN_MONSTER)
