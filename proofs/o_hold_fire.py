"""What "hold fire" means: while it stands, ATTACK is never executed and the trigger never reaches the engine.

The hypothesis is that *some* standing order is `hold fire`, at any position of the set; the
guarantee is over the executed goal and the final mask, whatever the actor scores and the actuator
presses. Its precondition is `always` (proofs/meaning.py), so no gate is assumed.
"""

from __future__ import annotations

from vdsg.spec import Button, Goal, Kind, Logic

from . import meaning
from .obligation import Obligation, Parts
from .outcome import executed, final_mask, quantify, shown
from .symbolic import Scenario


def parts(lg: Logic, sc: Scenario) -> Parts:
    standing = meaning.some_order(lg, sc.orders, Kind.HOLD_FIRE)
    return {
        "ATTACK is never the executed goal": meaning.implies(lg, standing, lg.not_(executed(lg, sc) == int(Goal.ATTACK))),
        "the trigger is never set after the mask": meaning.implies(lg, standing, lg.not_(final_mask(lg, sc)[Button.TRIGGER])),
    }


OBLIGATION = Obligation(
    id="o_hold_fire",
    proposition="O",
    statement="with `hold fire` standing, ATTACK is never executed and the trigger is never set after the mask",
    quantify=quantify,
    parts=parts,
    details=shown,
)
