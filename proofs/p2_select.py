"""P2, the chooser: select returns a member of highest score, ties go to the earlier goal of π_R's fixed
priority, and π_R (rule_choice) executes the highest-priority member.

Over any non-empty domain (seven free booleans) and free real scores. The priority is the
independent table proofs/meaning.PRIORITY, so reordering spec.goals.PRIORITY is a counterexample.
"""

from __future__ import annotations

from typing import Any

import z3

from vdsg.spec import GOALS, Goal, Logic
from vdsg.spec.logic import pick

from . import meaning
from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, goal_words, real_scores, spec_module


def quantify(sym: Symbols) -> Scenario:
    domain = tuple(sym.boolean(f"domain.{g.name.lower()}") for g in GOALS)
    sym.require(z3.Or(*domain))  # narrowing never gives an empty domain (l_domain_nonempty)
    return Scenario(scores=real_scores(sym), domain=domain)


def score_at(lg: Logic, scores: tuple, goal: Any) -> Any:
    result: Any = scores[0]
    for g in GOALS[1:]:
        result = lg.ite(goal == int(g), scores[g], result)
    return result


def parts(lg: Logic, sc: Scenario) -> Parts:
    policy = spec_module("policy")
    domain, scores = sc.domain, sc.scores
    chosen = policy.select(lg, domain, scores)
    best = score_at(lg, scores, chosen)
    rank = meaning.rank_at(lg, chosen)
    return {
        "select returns a member of the domain": pick(lg, domain, chosen),
        "no member scores higher than the one selected": lg.and_(
            *(meaning.implies(lg, domain[g], lg.not_(scores[g] > best)) for g in GOALS)
        ),
        "a member tied with the one selected comes later in π_R's priority": lg.and_(
            *(
                meaning.implies(lg, lg.and_(domain[g], lg.not_(best > scores[g])), lg.not_(meaning.rank_at(lg, int(g)) < rank))
                for g in GOALS
            )
        ),
        "π_R executes the highest-priority member": policy.rule_choice(lg, domain) == meaning.first_in_priority(lg, domain),
    }


def details(sc: Scenario) -> dict:
    from vdsg.spec import BOOL

    policy = spec_module("policy")
    chosen = policy.select(BOOL, sc.domain, sc.scores)
    rule = policy.rule_choice(BOOL, sc.domain)
    return {
        "domain": goal_words(sc.domain),
        "selected": Goal(chosen).name if chosen in set(GOALS) else str(chosen),
        "π_R's choice": Goal(rule).name if rule in set(GOALS) else str(rule),
    }


OBLIGATION = Obligation(
    id="p2_select",
    proposition="P2",
    statement="select takes a highest score, ties to the earlier goal of π_R's priority; π_R takes the highest-priority member",
    quantify=quantify,
    parts=parts,
    details=details,
)
