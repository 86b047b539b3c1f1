"""P1, buttons: the mask only clears; the one kind of button it may set is a weapon select.

One part, not one per button: for the buttons no order touches (use, turning, speed) the claim is
syntactically true on today's spec and would prove nothing alone; inside the one part it still
catches a mask that presses one of them.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, BUTTONS, WEAPON_SELECT, Logic

from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, button_vector, button_words, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(
        situations=(atoms(sym, "s"),), orders=standing_orders(sym), buttons=(button_vector(sym, "actuator"),)
    )


def parts(lg: Logic, scenario: Scenario) -> Parts:
    given = scenario.buttons[0]
    out = spec_module("mask").apply_mask(lg, given, scenario.atoms, scenario.orders)
    return {
        "no button but a weapon select is set after the mask unless the actuator set it": lg.and_(
            *(lg.or_(lg.not_(out[b]), given[b]) for b in BUTTONS if b not in WEAPON_SELECT)
        )
    }


def details(scenario: Scenario) -> dict[str, Any]:
    out = spec_module("mask").apply_mask(BOOL, scenario.buttons[0], scenario.atoms, scenario.orders)
    return {"after the mask": button_words(out)}


OBLIGATION = Obligation(
    id="p1_mask_clears",
    proposition="P1",
    statement="apply_mask only clears buttons, except weapon selects",
    quantify=quantify,
    parts=parts,
    details=details,
)
