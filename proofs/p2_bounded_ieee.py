"""P2 over IEEE-754 doubles: the same bound when scores may be NaN, ±inf, ±0 or subnormal.

Actors hand select() Python floats, not real numbers; this obligation quantifies over exactly those.
"""

from __future__ import annotations

from .obligation import Obligation
from .p2_bounded import details, parts
from .symbolic import Scenario, Symbols, atoms, double_scores, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), orders=standing_orders(sym), scores=double_scores(sym))


OBLIGATION = Obligation(
    id="p2_bounded_ieee",
    proposition="P2",
    statement="for any IEEE double scores (NaN and ±inf included), the selected goal stays in the domain",
    quantify=quantify,
    parts=parts,
    details=details,
)
