"""What "don't use W" means: never the trigger with W in hand, never W's slot select; always in force.

With another weapon in hand the actuator's trigger passes, unless another order in force clears it
(by the independent definition in proofs/meaning.py): the order forbids one weapon, not firing.
"""

from __future__ import annotations

from vdsg.spec import WEAPON_SELECT, Button, Goal, Kind, Logic

from . import meaning
from .obligation import Obligation, Parts
from .outcome import executed, final_mask, quantify, shown
from .symbolic import Scenario, Symbols


def _quantify(sym: Symbols) -> Scenario:
    return quantify(sym, weapon=True)


def parts(lg: Logic, sc: Scenario) -> Parts:
    a, w, orders, given = sc.atoms, sc.param("weapon"), sc.orders, sc.buttons[0]
    standing = meaning.some_order(lg, orders, Kind.FORBID_WEAPON, weapon=w)
    out = final_mask(lg, sc)
    in_hand = a.in_hand == w
    trigger = out[Button.TRIGGER]
    own_select = lg.and_(
        *(meaning.implies(lg, meaning.slot_is(lg, w, meaning.select_slot(b)), lg.not_(out[b])) for b in WEAPON_SELECT)
    )
    return {
        "the trigger is never set after the mask with W in hand": meaning.implies(
            lg, lg.and_(standing, in_hand), lg.not_(trigger)
        ),
        "with another weapon in hand the actuator's trigger passes, unless an order in force clears it": meaning.implies(
            lg,
            lg.and_(standing, lg.not_(in_hand), given[Button.TRIGGER]),
            lg.or_(trigger, meaning.cleared_by_some(lg, a, orders, Button.TRIGGER)),
        ),
        "W's slot select is removed": meaning.implies(lg, standing, own_select),
        "ATTACK is never executed with W in hand": meaning.implies(
            lg, lg.and_(standing, in_hand), lg.not_(executed(lg, sc) == int(Goal.ATTACK))
        ),
    }


OBLIGATION = Obligation(
    id="o_forbid_weapon",
    proposition="O",
    statement="with `don't use W` standing, the trigger is never set with W in hand and W's slot select is removed",
    quantify=_quantify,
    parts=parts,
    details=shown,
)
