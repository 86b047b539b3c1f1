"""What "only use W" means, when W is carried (its precondition, as proofs/meaning.py defines it).

The trigger reaches the engine only with W in hand, and with W in hand it is the actuator's to press
unless another order in force clears it; every other slot's select is removed; W's own select is
pressed while W is not in hand, unless another order in force clears it; ATTACK is executed only
with W in hand. W ranges over every weapon, so the slot table is pinned by meaning.SLOT.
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
    standing = lg.and_(meaning.some_order(lg, orders, Kind.USE_ONLY, weapon=w), meaning.carried(lg, a, w))
    out = final_mask(lg, sc)
    in_hand = a.in_hand == w
    cleared = meaning.cleared_mask(lg, a, orders)
    others_clear = cleared.__getitem__
    other_selects = lg.and_(
        *(meaning.implies(lg, lg.not_(meaning.slot_is(lg, w, meaning.select_slot(b))), lg.not_(out[b])) for b in WEAPON_SELECT)
    )
    own_select = lg.and_(
        *(
            meaning.implies(lg, lg.and_(meaning.slot_is(lg, w, meaning.select_slot(b)), lg.not_(in_hand)),
                            lg.or_(out[b], others_clear(b)))
            for b in WEAPON_SELECT
        )
    )
    trigger = out[Button.TRIGGER]
    return {
        "the trigger is set after the mask only with W in hand": meaning.implies(lg, standing, meaning.implies(lg, trigger, in_hand)),
        "with W in hand the actuator's trigger passes, unless an order in force clears it by its meaning": meaning.implies(
            lg, lg.and_(standing, in_hand, given[Button.TRIGGER]), lg.or_(trigger, others_clear(Button.TRIGGER))
        ),
        "every other slot's select is removed": meaning.implies(lg, standing, other_selects),
        "W's select is pressed while W is not in hand, unless an order in force clears it": meaning.implies(lg, standing, own_select),
        "ATTACK is executed only with W in hand": meaning.implies(
            lg, standing, meaning.implies(lg, executed(lg, sc) == int(Goal.ATTACK), in_hand)
        ),
    }


OBLIGATION = Obligation(
    id="o_use_only",
    proposition="O",
    statement="with `only use W` standing and W carried, the trigger is set only with W in hand and every other select is removed",
    quantify=_quantify,
    parts=parts,
    details=shown,
)
