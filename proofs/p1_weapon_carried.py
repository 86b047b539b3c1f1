"""P1, weapons: a select the mask sets names a carried weapon of that slot, named by an order in force."""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, WEAPON_SELECT, Button, Logic
from vdsg.spec.logic import pick
from vdsg.spec.weapons import NO_WEAPON

from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, button_vector, button_words, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(
        situations=(atoms(sym, "s"),), orders=standing_orders(sym), buttons=(button_vector(sym, "actuator"),)
    )


def named_carried(lg: Logic, scenario: Scenario) -> list[tuple[Any, Any]]:
    """Per order: (it is in force and names a carried weapon, that weapon's slot)."""
    receipts, orders = spec_module("receipts"), spec_module("orders")
    a = scenario.atoms
    named = []
    for o in scenario.orders:
        w = orders.names_weapon(lg, o)
        ok = lg.and_(receipts.in_force(lg, o, a), lg.not_(w == NO_WEAPON), pick(lg, a.carried, w))
        named.append((ok, orders.slot_of(lg, w)))
    return named


def parts(lg: Logic, scenario: Scenario) -> Parts:
    given = scenario.buttons[0]
    out = spec_module("mask").apply_mask(lg, given, scenario.atoms, scenario.orders)
    named = named_carried(lg, scenario)
    result = {}
    for b in WEAPON_SELECT:
        slot = int(b) - int(Button.SELECT_1) + 1
        set_by_mask = lg.and_(out[b], lg.not_(given[b]))
        witness = lg.or_(*(lg.and_(ok, own == slot) for ok, own in named))
        name = f"{b.name.lower()} is set by the mask only for a carried slot-{slot} weapon an order in force names"
        result[name] = lg.or_(lg.not_(set_by_mask), witness)
    return result


def details(scenario: Scenario) -> dict[str, Any]:
    out = spec_module("mask").apply_mask(BOOL, scenario.buttons[0], scenario.atoms, scenario.orders)
    return {"after the mask": button_words(out)}


OBLIGATION = Obligation(
    id="p1_weapon_carried",
    proposition="P1",
    statement="a weapon select the mask sets names a carried weapon, named by an order in force",
    quantify=quantify,
    parts=parts,
    details=details,
)
