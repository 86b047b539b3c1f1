"""A_O(s) = A(s) ∩ Γ_O(s), with the fallback A(s) \\ {ATTACK} when that is empty (Propositions 1, 2)."""

from __future__ import annotations

from typing import Any, Sequence

from .applicable import applicable
from .atoms import Atoms
from .goals import GOALS, Goal, GoalMask, without
from .logic import Logic, is_empty, meet
from .orders import Order, permits
from .receipts import in_force


def combined_permits(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> GoalMask:
    """Γ of the conjunction: what every order in force still permits (refused orders permit all)."""
    each = [(in_force(lg, o, atoms), permits(lg, o, atoms)) for o in orders]  # once per order, not per goal
    return tuple(lg.and_(*(lg.or_(lg.not_(on), allowed[g]) for on, allowed in each)) for g in GOALS)


def fallback(lg: Logic, admissible: GoalMask) -> GoalMask:
    """The set used when the orders cannot be met: never enter an engagement because of an order."""
    return without(lg, admissible, Goal.ATTACK)


def narrowed(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> GoalMask:
    """A(s) ∩ Γ_O(s) before any fallback (may be empty)."""
    return meet(lg, applicable(lg, atoms), combined_permits(lg, atoms, orders))


def orders_met(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> Any:
    """Whether the orders leave some admissible goal (so no fallback is needed)."""
    return lg.not_(is_empty(lg, narrowed(lg, atoms, orders)))


def narrow(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> GoalMask:
    """The domain the actor chooses in: A_O(s), or the fallback when A_O(s) is empty."""
    inside = narrowed(lg, atoms, orders)
    empty = is_empty(lg, inside)
    backup = fallback(lg, applicable(lg, atoms))
    return tuple(lg.ite(empty, backup[g], inside[g]) for g in GOALS)
