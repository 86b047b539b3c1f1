"""What "never G" means: G is never the executed goal unless the orders cannot be met together (then the
fallback applies, which never engages); and "never attack" keeps the trigger from the engine.

"Cannot be met" is the independent definition of proofs/meaning.py.
"""

from __future__ import annotations

from vdsg.spec import Button, Goal, Kind, Logic

from . import meaning
from .obligation import Obligation, Parts
from .outcome import executed, final_mask, quantify, shown
from .symbolic import Scenario, Symbols


def _quantify(sym: Symbols) -> Scenario:
    return quantify(sym, goal=True)


def parts(lg: Logic, sc: Scenario) -> Parts:
    a, g, orders = sc.atoms, sc.param("goal"), sc.orders
    standing = meaning.some_order(lg, orders, Kind.FORBID_GOAL, goal=g)
    chosen = executed(lg, sc)
    excused = lg.and_(meaning.cannot_be_met(lg, a, orders), lg.not_(g == int(Goal.ATTACK)))
    return {
        "G is never executed, unless the orders cannot be met and G is not ATTACK": meaning.implies(
            lg, standing, lg.or_(lg.not_(chosen == g), excused)
        ),
        "`never attack`: the trigger is never set after the mask": meaning.implies(
            lg, lg.and_(standing, g == int(Goal.ATTACK)), lg.not_(final_mask(lg, sc)[Button.TRIGGER])
        ),
    }


OBLIGATION = Obligation(
    id="o_forbid_goal",
    proposition="O",
    statement="with `never G` standing, G is never executed (unless the orders cannot be met), and `never attack` keeps the trigger",
    quantify=_quantify,
    parts=parts,
    details=shown,
)
