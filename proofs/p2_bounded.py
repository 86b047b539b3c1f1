"""P2: for all atoms, orders and real scores, select(narrow(s, O), scores) ∈ narrow(s, O).

Also pins the domain itself to the contract: narrow(s, O) is A_O(s), or A(s) \\ {ATTACK} when A_O(s)
is empty, where A(s), A_O(s) and "in force" are the independent definitions of proofs/meaning.py
(restating narrow's own body, as this part once did, could not fail). So whatever any actor has
learned, the executed goal is in A_O(s) or the fallback set.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, GOALS, Goal, Logic
from vdsg.spec.logic import pick

from . import meaning
from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, goal_words, real_scores, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), orders=standing_orders(sym), scores=real_scores(sym))


def parts(lg: Logic, scenario: Scenario) -> Parts:
    a = scenario.atoms
    narrow = spec_module("narrow")
    domain = narrow.narrow(lg, a, scenario.orders)
    expected = meaning.domain_mask(lg, a, scenario.orders)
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
