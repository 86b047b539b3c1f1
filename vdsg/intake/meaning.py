"""What one order means, in words: goals it still permits, buttons it removes, weapon, precondition.

Every statement is computed from the spec's own functions (permits, removes, names_weapon,
precondition_words), never written by hand: Z3 decides whether each goal and button is affected
always, never or only in some situations, and whether that depends on nothing but the weapon in
hand, in which case the weapons are listed. Used by `vdsg orders`; not on the per-decision path.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Any, Callable

from vdsg.spec import BOOL, BUTTONS, GOALS, Atoms, Order, describe, names_weapon, permits, removes, weapon_name
from vdsg.spec.atoms import concrete_atoms
from vdsg.spec.orders import precondition_words


ALWAYS = "always"
NEVER = "never"


@dataclass(frozen=True)
class Meaning:
    """An order's effect while it is in force; `precondition` says when that is."""

    order: Order
    canonical: str
    goals_permitted: tuple[tuple[str, str], ...]  # (GOAL, "always" or the condition)
    goals_removed: tuple[str, ...]
    buttons_removed: tuple[tuple[str, str], ...]  # (button, "always" or the condition)
    weapon: str | None
    precondition: str

    def lines(self) -> list[str]:
        permitted = ", ".join(g if when == ALWAYS else f"{g} ({when})" for g, when in self.goals_permitted)
        removed = ", ".join(b if when == ALWAYS else f"{b} ({when})" for b, when in self.buttons_removed)
        return [
            f"goals permitted: {permitted or 'none'}",
            f"goals removed: {', '.join(self.goals_removed) or 'none'}",
            f"buttons removed: {removed or 'none'}",
            f"weapon named: {self.weapon or 'none'}",
            f"in force when: {self.precondition}",
        ]

    def to_json(self) -> dict[str, Any]:
        return {
            "order": self.canonical,
            "goals_permitted": [{"goal": g, "when": w} for g, w in self.goals_permitted],
            "goals_removed": list(self.goals_removed),
            "buttons_removed": [{"button": b, "when": w} for b, w in self.buttons_removed],
            "weapon": self.weapon,
            "precondition": self.precondition,
        }


@cache
def explain(order: Order) -> Meaning:
    """The meaning of one concrete order (memoised: the algebra has 38 clauses)."""
    goal_terms = [_condition(lambda lg, a, g=g: permits(lg, order, a)[g]) for g in GOALS]
    button_terms = [_condition(lambda lg, a, b=b: removes(lg, order, a)[b]) for b in BUTTONS]
    named = names_weapon(BOOL, order)
    return Meaning(
        order=order,
        canonical=describe(order),
        goals_permitted=tuple((g.name, w) for g, w in zip(GOALS, goal_terms) if w != NEVER),
        goals_removed=tuple(g.name for g, w in zip(GOALS, goal_terms) if w == NEVER),
        buttons_removed=tuple((b.name.lower(), w) for b, w in zip(BUTTONS, button_terms) if w != NEVER),
        weapon=None if named == -1 else weapon_name(named),
        precondition=precondition_words(order),
    )


def _condition(value: Callable[[Any, Atoms], Any]) -> str:
    """ALWAYS, NEVER, or the situations in which `value` holds, in words."""
    import z3

    from .symbolic import FOLD, WEAPON_OR_NONE, symbolic_atoms

    atoms, domain = symbolic_atoms("a")
    term = value(FOLD, atoms)
    if isinstance(term, bool):
        return ALWAYS if term else NEVER
    if not _possible(domain, z3.Not(term)):
        return ALWAYS
    if not _possible(domain, term):
        return NEVER
    other, other_domain = symbolic_atoms("b")
    other_term = value(FOLD, other)
    other_term = z3.BoolVal(other_term) if isinstance(other_term, bool) else other_term
    if _possible(domain, other_domain, atoms.in_hand == other.in_hand, term != other_term):
        return "depending on the situation"
    # It depends on the weapon in hand alone, so one concrete situation per weapon tells all.
    holds = [h for h in WEAPON_OR_NONE if value(BOOL, concrete_atoms(in_hand=h))]
    fails = [h for h in WEAPON_OR_NONE if h not in holds]
    if len(holds) <= len(fails):
        return f"only with {_hands(holds)} in hand"
    return f"unless {_hands(fails)} is in hand"


def _possible(*constraints: Any) -> bool:
    import z3

    query = z3.Solver()
    query.add(*constraints)
    return query.check() == z3.sat


def _hands(weapons: list[int]) -> str:
    names = ["nothing" if w == -1 else f"the {weapon_name(w)}" for w in weapons]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]
