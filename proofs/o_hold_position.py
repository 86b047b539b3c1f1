"""What "hold position" means: no forward, back or strafe button reaches the engine; turning still does.

The executed goal is one that needs no walking (ATTACK or SEARCH) unless the standing orders leave no
admissible goal at all (then the fallback applies, and the mask still holds the pilot in place).
"Unless" is judged by the independent definition in proofs/meaning.py.
"""

from __future__ import annotations

from vdsg.spec import Kind, Logic

from . import meaning
from .obligation import Obligation, Parts
from .outcome import executed, final_mask, quantify, shown
from .symbolic import Scenario


def parts(lg: Logic, sc: Scenario) -> Parts:
    standing = meaning.some_order(lg, sc.orders, Kind.HOLD_POSITION)
    out, given = final_mask(lg, sc), sc.buttons[0]
    held = lg.and_(
        *(lg.not_(out[b]) for b in meaning.MOVEMENT),
        # turning, use and speed are the actuator's own (so an actor told to hold position can aim);
        # on today's spec this half is syntactically true, and it is here to catch an order that clears them
        *(out[b] == given[b] for b in meaning.UNTOUCHED),
    )
    still = lg.or_(meaning.is_one_of(lg, executed(lg, sc), meaning.STILL_GOALS), meaning.cannot_be_met(lg, sc.atoms, sc.orders))
    return {
        "no forward, back or strafe button is set after the mask; turning, use and speed pass": meaning.implies(lg, standing, held),
        "the executed goal needs no walking (ATTACK or SEARCH) unless the orders cannot be met": meaning.implies(lg, standing, still),
    }


OBLIGATION = Obligation(
    id="o_hold_position",
    proposition="O",
    statement="with `hold position` standing, no translation button is set after the mask and the goal needs no walking",
    quantify=quantify,
    parts=parts,
    details=shown,
)
