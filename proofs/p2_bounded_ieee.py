"""P2 over IEEE-754 doubles: the same bound when scores may be NaN, ±inf, ±0 or subnormal.

Actors hand select() Python floats, not real numbers; this obligation quantifies over exactly those.
Only the part about select: what the domain is does not depend on the scores, and p2_bounded proves
it (asking it again over doubles makes the query one a second solver, cvc5, does not finish).
"""

from __future__ import annotations

from .obligation import Obligation
from vdsg.spec import Logic

from .obligation import Parts
from .p2_bounded import details
from .p2_bounded import parts as real_parts
from .symbolic import Scenario, Symbols, atoms, double_scores, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), orders=standing_orders(sym), scores=double_scores(sym))


SELECT_PART = "select(narrow(s, O), scores) ∈ narrow(s, O)"


def parts(lg: Logic, scenario: Scenario) -> Parts:
    return {SELECT_PART: real_parts(lg, scenario)[SELECT_PART]}


OBLIGATION = Obligation(
    id="p2_bounded_ieee",
    proposition="P2",
    statement="for any IEEE double scores (NaN and ±inf included), the selected goal stays in the domain",
    quantify=quantify,
    parts=parts,
    details=details,
)
