"""P2: for all atoms, orders and real scores, select(narrow(s, O), scores) ∈ narrow(s, O).

Also pins the domain itself to the contract: narrow(s, O) is A_O(s), or A(s) \\ {ATTACK} when A_O(s)
is empty. So whatever any actor has learned, the executed goal is in A_O(s) or the fallback set.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, GOALS, Goal, Logic
from vdsg.spec.goals import without
from vdsg.spec.logic import is_empty, pick

from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, goal_words, real_scores, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), orders=standing_orders(sym), scores=real_scores(sym))


def parts(lg: Logic, scenario: Scenario) -> Parts:
    a = scenario.atoms
    narrow = spec_module("narrow")
    domain = narrow.narrow(lg, a, scenario.orders)
    met = narrow.narrowed(lg, a, scenario.orders)
    backup = without(lg, spec_module("applicable").applicable(lg, a), Goal.ATTACK)  # docs/design.md's A(s) \ {ATTACK}
    expected = tuple(lg.ite(is_empty(lg, met), backup[g], met[g]) for g in GOALS)
    chosen = spec_module("policy").select(lg, domain, scenario.scores)
    return {
        "narrow(s, O) is A_O(s), or A(s) \\ {ATTACK} when A_O(s) is empty": lg.and_(
            *(domain[g] == expected[g] for g in GOALS)
        ),
        "select(narrow(s, O), scores) ∈ narrow(s, O)": pick(lg, domain, chosen),
    }


def details(scenario: Scenario) -> dict[str, Any]:
    domain = spec_module("narrow").narrow(BOOL, scenario.atoms, scenario.orders)
    chosen = spec_module("policy").select(BOOL, domain, scenario.scores)
    return {
        "narrow(s, O)": goal_words(domain),
        "selected": Goal(chosen).name if chosen in set(GOALS) else str(chosen),
    }


OBLIGATION = Obligation(
    id="p2_bounded",
    proposition="P2",
    statement="for any real scores, the selected goal is in A_O(s), or in A(s) \\ {ATTACK} when A_O(s) is empty",
    quantify=quantify,
    parts=parts,
    details=details,
)
