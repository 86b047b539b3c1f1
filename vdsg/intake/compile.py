"""Clause -> spec Order, through the spec.orders constructors only (docs/design.md §2).

Intake never builds an Order itself: every clause form of orders.lark names one constructor, and
the table below is the whole of the translation.
"""

from __future__ import annotations

from typing import Callable

from vdsg.spec import (
    Goal,
    Order,
    Weapon,
    forbid_goal,
    forbid_weapon,
    hold_fire,
    hold_position,
    only_goal,
    use_only,
)

from .parse import Action, Clause, Phrase


def _weapon(clause: Clause) -> Weapon:
    if clause.weapon is None:
        raise ValueError(f"clause `{clause.text}` names no weapon")
    return clause.weapon


def _goal(clause: Clause) -> Goal:
    if clause.goal is None:
        raise ValueError(f"clause `{clause.text}` names no goal")
    return clause.goal


CONSTRUCTORS: dict[str, Callable[[Clause], Order]] = {
    "hold_fire": lambda c: hold_fire(),
    "hold_position": lambda c: hold_position(),
    "use_only": lambda c: use_only(_weapon(c)),
    "forbid_weapon": lambda c: forbid_weapon(_weapon(c)),
    "only_goal": lambda c: only_goal(_goal(c)),
    "forbid_goal": lambda c: forbid_goal(_goal(c)),
}


def compile_clause(clause: Clause) -> Order:
    """The order a clause gives (ORDER) or withdraws (CANCEL)."""
    if clause.action == Action.CANCEL_ALL or clause.form is None:
        raise ValueError(f"`{clause.text}` names no single order")
    return CONSTRUCTORS[clause.form](clause)


def compile_phrase(phrase: Phrase) -> list[Order]:
    """One order per ORDER clause, in the order written (cancellations are not orders)."""
    return [compile_clause(c) for c in phrase.with_action(Action.ORDER)]
