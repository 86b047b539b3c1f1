"""Lemma, final mask: whatever the actuator produced, no button an order in force removes is set after it.

This is what lets the runtime mask once more just before the engine and stop worrying about any
branch that forgot an order: even the select the mask itself may set yields to a removal.

"Removes" is what each order kind clears by its meaning (proofs/meaning.clears, with its independent
precondition), not spec.removes: checked against the mask's own removal term, every part was true by
rewriting. The buttons no order clears (use, turning, speed) have no part: l_mask_exact pins them.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, BUTTONS, Logic

from .obligation import Obligation, Parts
from . import meaning
from .symbolic import Scenario, Symbols, atoms, button_vector, button_words, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(
        situations=(atoms(sym, "s"),), orders=standing_orders(sym), buttons=(button_vector(sym, "actuator"),)
    )


def parts(lg: Logic, scenario: Scenario) -> Parts:
    a, orders, given = scenario.atoms, scenario.orders, scenario.buttons[0]
    out = spec_module("mask").apply_mask(lg, given, a, orders)
    cleared = meaning.cleared_mask(lg, a, orders)
    return {
        f"{b.name.lower()} is clear after the mask when an order in force clears it": lg.or_(
            lg.not_(cleared[b]), lg.not_(out[b])
        )
        for b in BUTTONS
        if b not in meaning.UNTOUCHED
    }


def details(scenario: Scenario) -> dict[str, Any]:
    a, orders, given = scenario.atoms, scenario.orders, scenario.buttons[0]
    return {
        "cleared by orders in force": button_words(meaning.cleared_mask(BOOL, a, orders)),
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
