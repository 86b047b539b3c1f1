"""Atoms: the few facts the contract reasons over, abstracted from the situation report (docs/design.md §1)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from .weapons import NO_WEAPON, WEAPONS, Weapon, weapon_name

BOOLEAN_ATOMS: tuple[str, ...] = ("enemy_in_view", "health_in_view", "resupply_on_radar", "ground_behind")


@dataclass(frozen=True)
class Atoms:
    """One situation as the contract sees it. Fields are Python values or Z3 terms alike.

    carried has one boolean per Weapon (indexed by Weapon); in_hand is a Weapon or NO_WEAPON.
    """

    enemy_in_view: Any
    health_in_view: Any
    resupply_on_radar: Any
    ground_behind: Any
    carried: tuple
    in_hand: Any

    def to_json(self) -> dict:
        """Concrete atoms as plain JSON (weapons by name), for the record."""
        out: dict[str, Any] = {name: bool(getattr(self, name)) for name in BOOLEAN_ATOMS}
        out["carried"] = [weapon_name(w) for w in WEAPONS if self.carried[w]]
        out["in_hand"] = weapon_name(self.in_hand)
        return out

    @staticmethod
    def from_json(data: Mapping[str, Any]) -> "Atoms":
        """Inverse of to_json; raises ValueError naming the bad field."""
        by_name = {weapon_name(w): w for w in WEAPONS}
        try:
            flags = {name: data[name] for name in BOOLEAN_ATOMS}
            carried_names = list(data["carried"])
            hand = data["in_hand"]
        except (KeyError, TypeError) as exc:
            raise ValueError(f"atoms lack field {exc}") from None
        for name, value in flags.items():
            if not isinstance(value, bool):
                raise ValueError(f"atom `{name}` is not a boolean")
        unknown = [n for n in carried_names + [hand] if n != "none" and n not in by_name]
        if unknown:
            raise ValueError(f"unknown weapon `{unknown[0]}` in atoms")
        carried = tuple(weapon_name(w) in carried_names for w in WEAPONS)
        in_hand = NO_WEAPON if hand == "none" else int(by_name[hand])
        return Atoms(carried=carried, in_hand=in_hand, **flags)


def concrete_atoms(
    *,
    enemy_in_view: bool = False,
    health_in_view: bool = False,
    resupply_on_radar: bool = False,
    ground_behind: bool = False,
    carried: frozenset[Weapon] | set[Weapon] = frozenset(),
    in_hand: int = NO_WEAPON,
) -> Atoms:
    """Convenience constructor for concrete atoms from a set of carried weapons."""
    return Atoms(
        enemy_in_view=enemy_in_view,
        health_in_view=health_in_view,
        resupply_on_radar=resupply_on_radar,
        ground_behind=ground_behind,
        carried=tuple(w in carried for w in WEAPONS),
        in_hand=int(in_hand),
    )
