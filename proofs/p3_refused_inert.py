"""P3, inertness: an order whose receipt says refused changes no goal and no button.

The order under test is the first of the standing set; conjunction is commutative, so that is no
loss of generality. "Without it" means replaced by the identity order, Kind.NONE.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, BUTTONS, GOALS, Logic

from .obligation import Obligation, Parts
from .symbolic import (
    Scenario,
    Symbols,
    atoms,
    button_vector,
    button_words,
    goal_words,
    order_words,
    spec_module,
    standing_orders,
    without,
)


def quantify(sym: Symbols) -> Scenario:
    return Scenario(
        situations=(atoms(sym, "s"),), orders=standing_orders(sym), buttons=(button_vector(sym, "actuator"),)
    )


def inert(lg: Logic, atoms_: Any, orders: tuple, given: tuple, index: int) -> Parts:
    """Withdrawing orders[index] changes neither the domain nor the masked buttons."""
    narrow, mask = spec_module("narrow"), spec_module("mask")
    rest = without(orders, index)
    with_d, without_d = narrow.narrow(lg, atoms_, orders), narrow.narrow(lg, atoms_, rest)
    with_m, without_m = mask.apply_mask(lg, given, atoms_, orders), mask.apply_mask(lg, given, atoms_, rest)
    return {
        "goals": lg.and_(*(with_d[g] == without_d[g] for g in GOALS)),
        "buttons": lg.and_(*(with_m[b] == without_m[b] for b in BUTTONS)),
    }


def parts(lg: Logic, scenario: Scenario) -> Parts:
    a = scenario.atoms
    refused = lg.not_(spec_module("receipts").receipt_status(lg, scenario.orders[0], a))
    same = inert(lg, a, scenario.orders, scenario.buttons[0], 0)
    return {
        "a refused order changes no goal of narrow(s, O)": lg.or_(lg.not_(refused), same["goals"]),
        "a refused order changes no button after the mask": lg.or_(lg.not_(refused), same["buttons"]),
    }


def details(scenario: Scenario) -> dict[str, Any]:
    narrow, mask = spec_module("narrow"), spec_module("mask")
    a, orders, given = scenario.atoms, scenario.orders, scenario.buttons[0]
    rest = without(orders, 0)
    return {
        "refused order": order_words(orders[0]),
        "narrow with it": goal_words(narrow.narrow(BOOL, a, orders)),
        "narrow without it": goal_words(narrow.narrow(BOOL, a, rest)),
        "mask with it": button_words(mask.apply_mask(BOOL, given, a, orders)),
        "mask without it": button_words(mask.apply_mask(BOOL, given, a, rest)),
    }


OBLIGATION = Obligation(
    id="p3_refused_inert",
    proposition="P3",
    statement="an order reported refused changes no goal and no button (with it = without it)",
    quantify=quantify,
    parts=parts,
    details=details,
)
