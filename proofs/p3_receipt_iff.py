"""P3, soundness and completeness: the receipt says in force ⇔ the precondition holds ⇔ the gate opens.

"The precondition holds" is the independent definition proofs/meaning.in_force (`only use W` needs W
carried, `only G` needs G admissible, every other order is always in force), not spec.precondition:
the receipt and the gate both *call* spec.precondition, so comparing them with it proved nothing
(the obligation simplified to `true` before the solver ran), and a wrong precondition went unseen.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, Logic

from . import meaning
from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, is_identity, order_words, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), orders=standing_orders(sym))


def parts(lg: Logic, scenario: Scenario) -> Parts:
    receipts, orders = spec_module("receipts"), spec_module("orders")
    a = scenario.atoms
    pre = [meaning.in_force(lg, o, a) for o in scenario.orders]
    return {
        "pre_O(s) is the precondition each order kind has": lg.and_(
            *(orders.precondition(lg, o, a) == p for o, p in zip(scenario.orders, pre))
        ),
        "the receipt reports in force ⇔ pre_O(s)": lg.and_(
            *(receipts.receipt_status(lg, o, a) == p for o, p in zip(scenario.orders, pre))
        ),
        "the gate (in_force) opens ⇔ pre_O(s)": lg.and_(
            *(receipts.in_force(lg, o, a) == p for o, p in zip(scenario.orders, pre))
        ),
    }


def details(scenario: Scenario) -> dict[str, Any]:
    receipts, orders = spec_module("receipts"), spec_module("orders")
    a = scenario.atoms
    shown = {}
    for i, o in enumerate(scenario.orders):
        row = {
            "precondition by its meaning": bool(meaning.in_force(BOOL, o, a)),
            "spec.precondition": bool(orders.precondition(BOOL, o, a)),
            "receipt in force": bool(receipts.receipt_status(BOOL, o, a)),
            "gate": bool(receipts.in_force(BOOL, o, a)),
        }
        if not is_identity(o) or len(set(row.values())) > 1:  # every clause, and any order that disagrees
            shown[f"order {i}: {order_words(o)}"] = row
    return shown


OBLIGATION = Obligation(
    id="p3_receipt_iff",
    proposition="P3",
    statement="an order is reported in force iff its precondition holds, and the gate agrees",
    quantify=quantify,
    parts=parts,
    details=details,
)
