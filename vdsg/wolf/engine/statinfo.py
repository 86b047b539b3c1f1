"""The static-object table: what each plane-1 code 23..71 spawns (WL_ACT1.C `statinfo`, WL6 build).

A static is decoration (walk through), an obstacle (solid in the tile map) or a bonus the player
picks up. Bonus items carry a pickup class, the unit a situation report reasons in.
"""

from __future__ import annotations

from dataclasses import dataclass

from .constants import FIRST_STATIC_CODE


@dataclass(frozen=True)
class StaticType:
    name: str
    category: str  # "decoration" | "obstacle" | "bonus"
    item: str | None = None  # bonus item (GetBonus case) when category == "bonus"

    @property
    def blocking(self) -> bool:
        return self.category == "obstacle"


def _d(name: str) -> StaticType:
    return StaticType(name, "decoration")


def _o(name: str) -> StaticType:
    return StaticType(name, "obstacle")


def _b(name: str, item: str) -> StaticType:
    return StaticType(name, "bonus", item)


# index = plane-1 code - 23 (= sprite index - 2)
STATIC_TYPES: tuple[StaticType, ...] = (
    _d("puddle"), _o("green barrel"), _o("table and chairs"), _o("floor lamp"),
    _d("chandelier"), _o("hanged man"), _b("dog food", "dog_food"), _o("red pillar"),
    _o("tree"), _d("skeleton"), _o("sink"), _o("potted plant"),
    _o("urn"), _o("bare table"), _d("ceiling light"), _d("kitchen stuff"),
    _o("suit of armour"), _o("hanging cage"), _o("skeleton in cage"), _d("bones"),
    _b("gold key", "gold_key"), _b("silver key", "silver_key"), _o("clutter"), _d("clutter"),
    _b("food", "food"), _b("first aid", "first_aid"), _b("ammo clip", "ammo"), _b("machine gun", "machine_gun"),
    _b("chaingun", "chaingun"), _b("cross", "cross"), _b("chalice", "chalice"), _b("chest", "chest"),
    _b("crown", "crown"), _b("one up", "one_up"), _b("gibs", "gibs"), _o("barrel"),
    _o("well"), _o("empty well"), _b("gibs", "gibs"), _o("flag"),
    _o("call apogee"), _d("junk"), _d("junk"), _d("junk"),
    _d("pots"), _o("stove"), _o("spears"), _d("vines"),
    _b("small clip", "small_ammo"),  # code 71: the clip enemies drop
)

# The pickup class of every bonus item, the vocabulary of WolfDetail.statics[*].kind.
PICKUP_CLASS = {
    "ammo": "ammo", "small_ammo": "ammo",
    "food": "health", "first_aid": "health", "dog_food": "health", "gibs": "health",
    "gold_key": "key", "silver_key": "key",
    "machine_gun": "weapon", "chaingun": "weapon",
    "cross": "treasure", "chalice": "treasure", "chest": "treasure", "crown": "treasure",
    "one_up": "extra_life",  # +99 health, +25 ammo, +1 life, and counted as treasure
}
TREASURE_ITEMS = frozenset({"cross", "chalice", "chest", "crown", "one_up"})
SMALL_CLIP_TYPE = len(STATIC_TYPES) - 1
MACHINE_GUN_TYPE = 27
GOLD_KEY_TYPE = 20


def static_type_of_code(code: int) -> int | None:
    """The static type index for a plane-1 code, or None when the code is not a static."""
    index = code - FIRST_STATIC_CODE
    return index if 0 <= index < len(STATIC_TYPES) else None
