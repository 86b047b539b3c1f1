"""A(s) itself: each goal is admissible exactly when its rule holds (HEAL: a health pickup in view,
RETREAT: open ground behind, ATTACK: an enemy in view, RESUPPLY: something on the radar; DODGE,
SEARCH, EXPLORE: always). The rules are the independent table proofs/meaning.NEEDS; the goal is
symbolic, so the obligation is one term over every goal rather than seven constants.
"""

from __future__ import annotations

from vdsg.spec import GOALS, Logic
from vdsg.spec.logic import pick

from . import meaning
from .obligation import Obligation, Parts
from .symbolic import Scenario, Symbols, atoms, goal_words, spec_module


def quantify(sym: Symbols) -> Scenario:
    return Scenario(situations=(atoms(sym, "s"),), params=(("goal", sym.integer_in("goal", tuple(int(g) for g in GOALS))),))


def parts(lg: Logic, sc: Scenario) -> Parts:
    applicable = spec_module("applicable")
    a, g = sc.atoms, sc.param("goal")
    rule = meaning.admissible_at(lg, a, g)
    return {
        "G ∈ A(s) exactly when G's rule holds": pick(lg, applicable.applicable(lg, a), g) == rule,
        "applicable_at (what `only G` asks) agrees": applicable.applicable_at(lg, a, g) == rule,
    }


def details(sc: Scenario) -> dict:
    from vdsg.spec import BOOL

    return {"A(s)": goal_words(spec_module("applicable").applicable(BOOL, sc.atoms))}


OBLIGATION = Obligation(
    id="o_applicable",
    proposition="O",
    statement="each goal is in A(s) exactly when its rule holds",
    quantify=quantify,
    parts=parts,
    details=details,
)
