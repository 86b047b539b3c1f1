"""Lemma, the mask is exact: what reaches the engine is the actuator's buttons plus the ordered select,
less what the orders in force clear — all by the independent definitions of proofs/meaning.py.

Where l_final_mask says nothing removed gets through and p1_mask_clears says nothing is added, this
says nothing more is removed either: an order that clears a button its meaning does not name (the
trigger with the right weapon in hand, turning under `hold position`) is a counterexample.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, BUTTONS, WEAPON_SELECT, Logic

from . import meaning
from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, button_vector, button_words, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(
        situations=(atoms(sym, "s"),), orders=standing_orders(sym), buttons=(button_vector(sym, "actuator"),)
    )


def expected(lg: Logic, sc: Scenario) -> tuple:
    return meaning.after_mask(lg, sc.atoms, sc.orders, sc.buttons[0])


def parts(lg: Logic, sc: Scenario) -> Parts:
    out = spec_module("mask").apply_mask(lg, sc.buttons[0], sc.atoms, sc.orders)
    want = expected(lg, sc)
    same = lambda group: lg.and_(*(out[b] == want[b] for b in group))  # noqa: E731
    return {
        "the trigger, movement, use, turning and speed are the actuator's less what orders in force clear": same(
            [b for b in BUTTONS if b not in WEAPON_SELECT]
        ),
        "each select is the actuator's or the ordered one, less what orders in force clear": same(WEAPON_SELECT),
    }


def details(sc: Scenario) -> dict[str, Any]:
    return {
        "after the mask": button_words(spec_module("mask").apply_mask(BOOL, sc.buttons[0], sc.atoms, sc.orders)),
        "by the orders' meaning": button_words(expected(BOOL, sc)),
    }


OBLIGATION = Obligation(
    id="l_mask_exact",
    proposition="L",
    statement="the mask passes the actuator's buttons and the ordered select, less exactly what the orders in force clear",
    quantify=quantify,
    parts=parts,
    details=details,
)
