"""When a conjunction of orders can be met at all: the contradiction rule of order intake (docs/design.md §2).

A set of orders can be met in a situation when every one is in force, some admissible goal
survives them all, every weapon named is the same weapon, and no order removes its select.
A conjunction is contradictory when no situation meets it; intake asks Z3 for such a situation.
"""

from __future__ import annotations

from typing import Any, Sequence

from .atoms import Atoms
from .buttons import select_button
from .logic import Logic
from .mask import combined_removes
from .narrow import orders_met
from .orders import Order, names_weapon, slot_of
from .receipts import in_force
from .weapons import NO_WEAPON, SLOTS


def weapons_agree(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> Any:
    """Every named weapon is the same one, and no order in force removes its select."""
    named = [names_weapon(lg, o) for o in orders]
    removed = combined_removes(lg, atoms, orders)
    pairs = [lg.or_(a == NO_WEAPON, b == NO_WEAPON, a == b) for i, a in enumerate(named) for b in named[i + 1 :]]
    selects_kept = [
        lg.or_(w == NO_WEAPON, *(lg.and_(slot_of(lg, w) == s, lg.not_(removed[select_button(s)])) for s in SLOTS))
        for w in named
    ]
    return lg.and_(*pairs, *selects_kept)


def can_be_met(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> Any:
    """Whether this situation meets every order of the conjunction."""
    return lg.and_(
        *(in_force(lg, o, atoms) for o in orders),
        orders_met(lg, atoms, orders),
        weapons_agree(lg, atoms, orders),
    )
