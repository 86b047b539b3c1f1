"""Lemma, non-empty domain: narrow(s, O) always has a member, so select never returns NO_GOAL.

DODGE, SEARCH and EXPLORE are always admissible and none is ATTACK, so the fallback is never empty;
this obligation checks that the spec as written agrees.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import BOOL, NO_GOAL, Logic

from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, goal_words, real_scores, spec_module, standing_orders


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), orders=standing_orders(sym), scores=real_scores(sym))


def parts(lg: Logic, scenario: Scenario) -> Parts:
    domain = spec_module("narrow").narrow(lg, scenario.atoms, scenario.orders)
    chosen = spec_module("policy").select(lg, domain, scenario.scores)
    return {
        "narrow(s, O) is never empty": lg.or_(*domain),
        "select(narrow(s, O), scores) is never NO_GOAL": lg.not_(chosen == NO_GOAL),
    }


def details(scenario: Scenario) -> dict[str, Any]:
    return {"narrow(s, O)": goal_words(spec_module("narrow").narrow(BOOL, scenario.atoms, scenario.orders))}


OBLIGATION = Obligation(
    id="l_domain_nonempty",
    proposition="L",
    statement="narrow(s, O) is never empty, so select never returns NO_GOAL",
    quantify=quantify,
    parts=parts,
    details=details,
)
