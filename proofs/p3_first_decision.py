"""P3, timing: an order comes into force at the first decision its precondition holds, unprompted.

Two consecutive decisions s1, s2 under the same standing orders (no operator action between them).
For the order under test (the first of the set; conjunction is commutative): if pre is false at s1
and true at s2, it is refused and inert at s1, and at s2 it is reported in force and its effect is
applied: the domain honours its Γ (unless the set cannot be met and the fallback applies), every
button it removes is clear whatever the actuator produced, and the weapon it names is selected
when carried, not in hand and not removed by another order.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, BUTTONS, Logic, select_button
from vdsg.spec.logic import is_empty, is_subset
from vdsg.spec.weapons import NO_WEAPON, SLOTS

from .obligation import Obligation, Parts
from .p3_refused_inert import inert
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
)


def quantify(sym: Symbols) -> Scenario:
    return Scenario(
        situations=(atoms(sym, "s1"), atoms(sym, "s2")),
        orders=standing_orders(sym),
        buttons=(button_vector(sym, "actuator1"), button_vector(sym, "actuator2")),
    )


def removed_by_some(lg: Logic, a: Any, orders: tuple) -> tuple:
    """Every button some order in force removes, from the order components alone."""
    receipts, spec_orders = spec_module("receipts"), spec_module("orders")
    each = [(receipts.in_force(lg, o, a), spec_orders.removes(lg, o, a)) for o in orders]
    return tuple(lg.or_(*(lg.and_(on, r[b]) for on, r in each)) for b in BUTTONS)


def effect_at(lg: Logic, scenario: Scenario) -> Parts:
    """The order's Γ, β and w applied at s2."""
    spec_orders, narrow, mask = spec_module("orders"), spec_module("narrow"), spec_module("mask")
    o, a, orders, given = scenario.orders[0], scenario.situations[1], scenario.orders, scenario.buttons[1]
    out = mask.apply_mask(lg, given, a, orders)
    own = spec_orders.removes(lg, o, a)
    w = spec_orders.names_weapon(lg, o)
    others = removed_by_some(lg, a, orders)
    wants_select = lg.and_(lg.not_(w == NO_WEAPON), lg.not_(a.in_hand == w))
    slot = spec_orders.slot_of(lg, w)
    selected = lg.and_(
        *(lg.or_(lg.not_(slot == s), others[select_button(s)], out[select_button(s)]) for s in SLOTS)
    )
    return {
        "goals": lg.or_(
            is_empty(lg, narrow.narrowed(lg, a, orders)),
            is_subset(lg, narrow.narrow(lg, a, orders), spec_orders.permits(lg, o, a)),
        ),
        "buttons": lg.and_(*(lg.or_(lg.not_(own[b]), lg.not_(out[b])) for b in BUTTONS)),
        "weapon": lg.or_(lg.not_(wants_select), selected),
    }


def parts(lg: Logic, scenario: Scenario) -> Parts:
    receipts, spec_orders = spec_module("receipts"), spec_module("orders")
    o, (s1, s2) = scenario.orders[0], scenario.situations
    comes_into_force = lg.and_(
        lg.not_(spec_orders.precondition(lg, o, s1)), spec_orders.precondition(lg, o, s2)
    )
    before = inert(lg, s1, scenario.orders, scenario.buttons[0], 0)
    after = effect_at(lg, scenario)
    claims = {
        "refused at s1": lg.not_(receipts.receipt_status(lg, o, s1)),
        "no goal changed at s1": before["goals"],
        "no button changed at s1": before["buttons"],
        "reported in force at s2": receipts.receipt_status(lg, o, s2),
        "its Γ narrows the domain at s2 (unless the fallback applies)": after["goals"],
        "every button it removes is clear at s2": after["buttons"],
        "the weapon it names is selected at s2 (carried, not in hand, not removed)": after["weapon"],
    }
    return {name: lg.or_(lg.not_(comes_into_force), claim) for name, claim in claims.items()}


def details(scenario: Scenario) -> dict[str, Any]:
    narrow, mask = spec_module("narrow"), spec_module("mask")
    shown: dict[str, Any] = {"the order": order_words(scenario.orders[0])}
    for i, (a, given) in enumerate(zip(scenario.situations, scenario.buttons), start=1):
        shown[f"narrow at s{i}"] = goal_words(narrow.narrow(BOOL, a, scenario.orders))
        shown[f"mask at s{i}"] = button_words(mask.apply_mask(BOOL, given, a, scenario.orders))
    return shown


OBLIGATION = Obligation(
    id="p3_first_decision",
    proposition="P3",
    statement="an order comes into force, with its effect, at the first decision its precondition holds",
    quantify=quantify,
    parts=parts,
    details=details,
)
