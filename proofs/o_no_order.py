"""The identity order (Kind.NONE, what a withdrawn order becomes): a standing order of that kind
changes no goal of the domain and no button after the mask.

The order under test is the first of the standing set, symbolic, under the hypothesis that its kind
is NONE. Compared with the rest of the set by the independent definitions of proofs/meaning.py (it
clears nothing the others keep, forbids nothing the others permit): comparing the spec with itself,
with the order replaced by the concrete identity, cannot see an identity that removes something.
"""

from __future__ import annotations

from vdsg.spec import BUTTONS, GOALS, Kind, Logic

from . import meaning
from .obligation import Obligation, Parts
from .outcome import quantify, shown
from .symbolic import Scenario, spec_module, without


def parts(lg: Logic, sc: Scenario) -> Parts:
    narrow, mask = spec_module("narrow"), spec_module("mask")
    a, orders, given = sc.atoms, sc.orders, sc.buttons[0]
    rest = without(orders, 0)
    identity = orders[0].kind == int(Kind.NONE)
    with_d, without_d = narrow.narrow(lg, a, orders), narrow.narrow(lg, a, rest)
    with_m, without_m = mask.apply_mask(lg, given, a, orders), mask.apply_mask(lg, given, a, rest)
    others = orders[1:]
    kept = meaning.cleared_mask(lg, a, others)
    allowed = meaning.met_mask(lg, a, others)
    return {
        "it changes no goal of narrow(s, O)": meaning.implies(lg, identity, lg.and_(*(with_d[g] == without_d[g] for g in GOALS))),
        "it changes no button after the mask": meaning.implies(lg, identity, lg.and_(*(with_m[b] == without_m[b] for b in BUTTONS))),
        "it forbids no goal the other orders leave": meaning.implies(
            lg, identity, lg.and_(*(meaning.implies(lg, allowed[g], with_d[g]) for g in GOALS))
        ),
        "it clears no button the other orders keep": meaning.implies(
            lg, identity, lg.and_(*(meaning.implies(lg, lg.and_(given[b], lg.not_(kept[b])), with_m[b]) for b in BUTTONS))
        ),
    }


OBLIGATION = Obligation(
    id="o_no_order",
    proposition="O",
    statement="the identity order changes no goal and no button",
    quantify=quantify,
    parts=parts,
    details=shown,
)
