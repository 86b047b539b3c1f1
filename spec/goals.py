"""Goals G and the fixed priority of the rule policy π_R (docs/design.md §1; Propositions 1 and 2)."""

from __future__ import annotations

from enum import IntEnum
from typing import Any, Iterable

from .logic import Logic


class Goal(IntEnum):
    """What the actor may pursue. The value is the goal's position in every GoalMask."""

    HEAL = 0
    DODGE = 1
    RETREAT = 2
    ATTACK = 3
    SEARCH = 4
    RESUPPLY = 5
    EXPLORE = 6


GOALS: tuple[Goal, ...] = tuple(Goal)

# π_R's fixed order: survival, then self-defence, then engagement, then progress. Earlier wins ties.
PRIORITY: tuple[Goal, ...] = (
    Goal.HEAL,
    Goal.RETREAT,
    Goal.DODGE,
    Goal.ATTACK,
    Goal.SEARCH,
    Goal.RESUPPLY,
    Goal.EXPLORE,
)

NO_GOAL = -1  # what `select` returns for an empty domain; the narrowing lemma shows it never happens

GoalMask = tuple  # tuple[Bool, ...] of length len(GOALS), indexed by Goal


def goal_mask(lg: Logic, members: Iterable[Goal]) -> GoalMask:
    """The mask of a concrete set of goals."""
    chosen = set(members)
    return tuple(lg.true() if g in chosen else lg.false() for g in GOALS)


def all_goals(lg: Logic) -> GoalMask:
    return goal_mask(lg, GOALS)


def without(lg: Logic, mask: GoalMask, goal: Goal) -> GoalMask:
    """mask \\ {goal}."""
    return tuple(lg.false() if g == goal else mask[g] for g in GOALS)


def members(mask: GoalMask) -> frozenset[Goal]:
    """The goals of a concrete mask (runtime only)."""
    return frozenset(g for g in GOALS if mask[g])


def goal_name(goal: Any) -> str:
    return Goal(goal).name
