"""What "only G" means, when G is admissible (its precondition): G is the executed goal, unless another
order in force forbids G (then the fallback applies, and it never engages).

"Forbids" and "admissible" are the independent definitions of proofs/meaning.py.
"""

from __future__ import annotations

from vdsg.spec import Goal, Kind, Logic

from . import meaning
from .obligation import Obligation, Parts
from .outcome import executed, quantify, shown
from .symbolic import Scenario, Symbols


def _quantify(sym: Symbols) -> Scenario:
    return quantify(sym, goal=True)


def parts(lg: Logic, sc: Scenario) -> Parts:
    a, g, orders = sc.atoms, sc.param("goal"), sc.orders
    standing = lg.and_(meaning.some_order(lg, orders, Kind.ONLY_GOAL, goal=g), meaning.admissible_at(lg, a, g))
    chosen = executed(lg, sc)
    allowed = meaning.permitted_mask(lg, a, orders)
    forbidden = lg.or_(*(lg.and_(g == int(goal), lg.not_(allowed[goal])) for goal in Goal))
    return {
        "G is the executed goal, unless an order in force forbids G": meaning.implies(
            lg, standing, lg.or_(chosen == g, forbidden)
        ),
        "when G cannot be honoured, the executed goal is not ATTACK": meaning.implies(
            lg, lg.and_(standing, lg.not_(chosen == g)), lg.not_(chosen == int(Goal.ATTACK))
        ),
    }


OBLIGATION = Obligation(
    id="o_only_goal",
    proposition="O",
    statement="with `only G` standing and G admissible, G is executed unless another order in force forbids it",
    quantify=_quantify,
    parts=parts,
    details=shown,
)
