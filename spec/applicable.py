"""A(s): the goals whose object exists in this situation (docs/design.md §1; Propositions 1–3)."""

from __future__ import annotations

from dataclasses import dataclass

from .atoms import Atoms
from .goals import GOALS, Goal, GoalMask
from .logic import Logic


@dataclass(frozen=True)
class Rule:
    """A goal is admissible only when `atom` holds; `needs` says so in words."""

    atom: str | None  # None: always admissible
    needs: str


RULES: dict[Goal, Rule] = {
    Goal.HEAL: Rule("health_in_view", "a health pickup in view"),
    Goal.DODGE: Rule(None, "nothing"),
    Goal.RETREAT: Rule("ground_behind", "open ground behind"),
    Goal.ATTACK: Rule("enemy_in_view", "an enemy in view"),
    Goal.SEARCH: Rule(None, "nothing"),
    Goal.RESUPPLY: Rule("resupply_on_radar", "ammunition or a wanted weapon on the radar"),
    Goal.EXPLORE: Rule(None, "nothing"),
}


def goal_applicable(lg: Logic, atoms: Atoms, goal: Goal) -> object:
    """Whether `goal` ∈ A(s)."""
    rule = RULES[goal]
    return lg.true() if rule.atom is None else getattr(atoms, rule.atom)


def applicable(lg: Logic, atoms: Atoms) -> GoalMask:
    """A(s) as a GoalMask."""
    return tuple(goal_applicable(lg, atoms, g) for g in GOALS)


def applicable_at(lg: Logic, atoms: Atoms, goal: object) -> object:
    """Whether the (possibly symbolic) goal index is admissible."""
    return lg.or_(*(lg.and_(goal == g, goal_applicable(lg, atoms, g)) for g in GOALS))
