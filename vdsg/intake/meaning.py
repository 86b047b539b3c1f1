"""What one order means, in words: goals it still permits, buttons it removes, weapon, precondition.

Every statement is computed from the spec's own functions (permits, removes, names_weapon,
precondition_words), never written by hand: Z3 decides whether each goal and button is affected
always, never or only in some situations, and whether that depends on nothing but the weapon in
hand, in which case the weapons are listed. Used by `vdsg orders`; not on the per-decision path.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from functools import cache
from typing import Any, Callable

from vdsg.spec import BOOL, BUTTONS, GOALS, Atoms, Order, describe, names_weapon, permits, removes, weapon_name
from vdsg.spec.atoms import concrete_atoms
from vdsg.spec.orders import precondition_words
from vdsg.spec.weapons import NO_WEAPON


class When(Enum):
    ALWAYS = "always"
    NEVER = "never"
    IN_HAND = "only with"  # holds exactly when one of `hands` is in hand
    NOT_IN_HAND = "unless"  # holds exactly when none of `hands` is in hand
    SOMETIMES = "depending on the situation"


@dataclass(frozen=True)
class Condition:
    """When a statement about an order holds (while the order is in force)."""

    when: When
    hands: tuple[int, ...] = ()

    def holds(self, atoms: Atoms) -> bool | None:
        """Whether it holds in a concrete situation (None for SOMETIMES, which says no more)."""
        return {
            When.ALWAYS: True,
            When.NEVER: False,
            When.IN_HAND: atoms.in_hand in self.hands,
            When.NOT_IN_HAND: atoms.in_hand not in self.hands,
            When.SOMETIMES: None,
        }[self.when]

    def words(self) -> str:
        if self.when == When.IN_HAND:
            return f"only with {_hands(self.hands)} in hand"
        if self.when == When.NOT_IN_HAND:
            return f"unless {_hands(self.hands)} is in hand"
        return self.when.value


@dataclass(frozen=True)
class Meaning:
    """An order's effect while it is in force; `precondition` says when that is."""

    order: Order
    canonical: str
    goals: tuple[tuple[str, Condition], ...]  # (GOAL, when the order permits it), every goal
    buttons_removed: tuple[tuple[str, Condition], ...]  # (button, when removed), never-removed left out
    weapon: str | None
    precondition: str

    @property
    def goals_removed(self) -> tuple[str, ...]:
        return tuple(g for g, c in self.goals if c.when == When.NEVER)

    def lines(self) -> list[str]:
        permitted = ", ".join(_with(g, c) for g, c in self.goals if c.when != When.NEVER)
        removed = ", ".join(_with(b, c) for b, c in self.buttons_removed)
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
            "goals_permitted": [{"goal": g, "when": c.words()} for g, c in self.goals if c.when != When.NEVER],
            "goals_removed": list(self.goals_removed),
            "buttons_removed": [{"button": b, "when": c.words()} for b, c in self.buttons_removed],
            "weapon": self.weapon,
            "precondition": self.precondition,
        }


@cache
def explain(order: Order) -> Meaning:
    """The meaning of one concrete order (memoised: the algebra has 38 clauses)."""
    goals = tuple((g.name, _condition(lambda lg, a, g=g: permits(lg, order, a)[g])) for g in GOALS)
    buttons = tuple((b.name.lower(), _condition(lambda lg, a, b=b: removes(lg, order, a)[b])) for b in BUTTONS)
    named = names_weapon(BOOL, order)
    return Meaning(
        order=order,
        canonical=describe(order),
        goals=goals,
        buttons_removed=tuple((b, c) for b, c in buttons if c.when != When.NEVER),
        weapon=None if named == NO_WEAPON else weapon_name(named),
        precondition=precondition_words(order),
    )


def _condition(value: Callable[[Any, Atoms], Any]) -> Condition:
    """When `value` (a spec term over the atoms) holds: asked of Z3, listed per weapon if it can be."""
    import z3

    from .symbolic import FOLD, WEAPON_OR_NONE, symbolic_atoms

    atoms, domain = symbolic_atoms("a")
    term = value(FOLD, atoms)
    if isinstance(term, bool):
        return Condition(When.ALWAYS if term else When.NEVER)
    if not _possible(domain, z3.Not(term)):
        return Condition(When.ALWAYS)
    if not _possible(domain, term):
        return Condition(When.NEVER)
    other, other_domain = symbolic_atoms("b")
    other_term = value(FOLD, other)
    other_term = z3.BoolVal(other_term) if isinstance(other_term, bool) else other_term
    if _possible(domain, other_domain, atoms.in_hand == other.in_hand, term != other_term):
        return Condition(When.SOMETIMES)
    # It depends on the weapon in hand alone, so one concrete situation per weapon tells all.
    holds = tuple(h for h in WEAPON_OR_NONE if value(BOOL, concrete_atoms(in_hand=h)))
    fails = tuple(h for h in WEAPON_OR_NONE if h not in holds)
    return Condition(When.IN_HAND, holds) if len(holds) <= len(fails) else Condition(When.NOT_IN_HAND, fails)


def _possible(*constraints: Any) -> bool:
    import z3

    query = z3.Solver()
    query.add(*constraints)
    return query.check() == z3.sat


def _with(name: str, condition: Condition) -> str:
    return name if condition.when == When.ALWAYS else f"{name} ({condition.words()})"


def _hands(weapons: tuple[int, ...]) -> str:
    names = ["nothing" if w == NO_WEAPON else f"the {weapon_name(w)}" for w in weapons]
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " or " + names[-1]
