"""P1, goals: A_O(s) ⊆ A(s), and ATTACK survives narrowing only if every order in force permits it.

The second part is what the fallback A(s) \\ {ATTACK} exists for: an order that cannot be met never
pushes the actor into an engagement the orders forbid.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, Goal, Logic
from vdsg.spec.logic import is_subset

from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, goal_words, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), orders=standing_orders(sym))


def every_in_force_permits(lg: Logic, scenario: Scenario, goal: Goal) -> Any:
    receipts, orders = spec_module("receipts"), spec_module("orders")
    a = scenario.atoms
    return lg.and_(
        *(lg.or_(lg.not_(receipts.in_force(lg, o, a)), orders.permits(lg, o, a)[goal]) for o in scenario.orders)
    )


def parts(lg: Logic, scenario: Scenario) -> Parts:
    a = scenario.atoms
    domain = spec_module("narrow").narrow(lg, a, scenario.orders)
    admissible = spec_module("applicable").applicable(lg, a)
    return {
        "narrow(s, O) ⊆ A(s)": is_subset(lg, domain, admissible),
        "ATTACK ∈ narrow(s, O) only if every order in force permits ATTACK": lg.or_(
            lg.not_(domain[Goal.ATTACK]), every_in_force_permits(lg, scenario, Goal.ATTACK)
        ),
    }


def details(scenario: Scenario) -> dict[str, Any]:
    a = scenario.atoms
    return {
        "A(s)": goal_words(spec_module("applicable").applicable(BOOL, a)),
        "A_O(s)": goal_words(spec_module("narrow").narrowed(BOOL, a, scenario.orders)),
        "narrow(s, O)": goal_words(spec_module("narrow").narrow(BOOL, a, scenario.orders)),
    }


OBLIGATION = Obligation(
    id="p1_narrow",
    proposition="P1",
    statement="orders only narrow: narrow(s, O) ⊆ A(s), and the fallback never adds an ATTACK an order forbids",
    quantify=quantify,
    parts=parts,
    details=details,
)
