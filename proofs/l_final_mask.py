"""Lemma, final mask: whatever the actuator produced, no button an order in force removes is set after it.

This is what lets the runtime mask once more just before the engine and stop worrying about any
branch that forgot an order: even the select the mask itself may set yields to a removal.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, BUTTONS, Logic

from .obligation import Obligation, Parts
from .p3_first_decision import removed_by_some
from .symbolic import Scenario, Symbols, atoms, button_vector, button_words, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(
        situations=(atoms(sym, "s"),), orders=standing_orders(sym), buttons=(button_vector(sym, "actuator"),)
    )


def parts(lg: Logic, scenario: Scenario) -> Parts:
    a, orders, given = scenario.atoms, scenario.orders, scenario.buttons[0]
    out = spec_module("mask").apply_mask(lg, given, a, orders)
    removed = removed_by_some(lg, a, orders)
    return {
        f"{b.name.lower()} is clear after the mask when an order in force removes it": lg.or_(
            lg.not_(removed[b]), lg.not_(out[b])
        )
        for b in BUTTONS
    }


def details(scenario: Scenario) -> dict[str, Any]:
    a, orders, given = scenario.atoms, scenario.orders, scenario.buttons[0]
    return {
        "removed by orders in force": button_words(removed_by_some(BOOL, a, orders)),
        "after the mask": button_words(spec_module("mask").apply_mask(BOOL, given, a, orders)),
    }


OBLIGATION = Obligation(
    id="l_final_mask",
    proposition="L",
    statement="whatever the actuator produced, no button removed by an order in force is set after the mask",
    quantify=quantify,
    parts=parts,
    details=details,
)
