"""The pickup give-up memory: wanted pickups in, the ones still worth pursuing out, with reasons.

A pickup is given up for the rest of the episode when the grid cannot route to it, when it has
been pursued for `patience` decisions without being reached, or when the pilot has stood beside
it for `beside_patience` decisions without getting it. Both counts are kept per pickup and are
never reset, so a fight in the middle of a pursuit does not restart its patience.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Hashable, Iterable

PATIENCE_DECISIONS = 150
BESIDE_DECISIONS = 20


@dataclass(frozen=True)
class Pickup:
    """Something the runtime wants picked up: a stable id (the engine's object id), where, what."""

    id: Hashable
    x: float
    y: float
    name: str = "pickup"


@dataclass(frozen=True)
class GiveUp:
    """One entry of the memory's log."""

    decision: int
    pickup: Pickup
    reason: str


@dataclass
class _Count:
    pursued: int = 0
    beside: int = 0


class GiveUpMemory:
    """Per-pickup pursuit counts and the set of pickups given up, for one episode."""

    def __init__(self, beside_distance: float, patience: int = PATIENCE_DECISIONS,
                 beside_patience: int = BESIDE_DECISIONS):
        self.beside_distance = beside_distance  # map units: "beside" means this close
        self.patience = patience
        self.beside_patience = beside_patience
        self._counts: dict[Hashable, _Count] = {}
        self.given_up: dict[Hashable, str] = {}
        self.log: list[GiveUp] = []

    def filter(self, wanted: Iterable[Pickup]) -> list[Pickup]:
        """Wanted candidates in, the ones not given up out, in the order given (nearest-first)."""
        return [p for p in wanted if p.id not in self.given_up]

    def give_up(self, pickup: Pickup, decision: int, reason: str) -> GiveUp:
        """Remember `pickup` as unreachable for the episode."""
        self.given_up[pickup.id] = reason
        entry = GiveUp(decision, pickup, reason)
        self.log.append(entry)
        return entry

    def unroutable(self, pickup: Pickup, decision: int) -> GiveUp:
        return self.give_up(pickup, decision, f"gave up the {pickup.name}: no route to it on the grid")

    def pursue(self, pickup: Pickup, decision: int, pilot_x: float, pilot_y: float) -> GiveUp | None:
        """Count one decision spent pursuing `pickup`; the give-up entry if it is now given up."""
        count = self._counts.setdefault(pickup.id, _Count())
        count.pursued += 1
        if math.hypot(pickup.x - pilot_x, pickup.y - pilot_y) <= self.beside_distance:
            count.beside += 1
        if count.beside >= self.beside_patience:
            return self.give_up(pickup, decision, f"gave up the {pickup.name}: stood beside it for "
                                f"{count.beside} decisions without getting it")
        if count.pursued >= self.patience:
            return self.give_up(pickup, decision, f"gave up the {pickup.name}: not reached in "
                                f"{count.pursued} decisions of pursuit")
        return None

    def pursued(self, pickup_id: Hashable) -> int:
        """How many decisions this pickup has been pursued so far."""
        count = self._counts.get(pickup_id)
        return count.pursued if count else 0
