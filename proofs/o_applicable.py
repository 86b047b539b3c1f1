"""A(s) itself: each goal is admissible exactly when its rule holds (HEAL: a health pickup in view,
RETREAT: open ground behind, ATTACK: an enemy in view, RESUPPLY: something on the radar; DODGE,
SEARCH, EXPLORE: always), seen where it matters — in the domain the actor chooses in.

The rules are the independent table proofs/meaning.NEEDS. Stated as `spec.applicable(s)[G] ⇔ rule`
alone the obligation is true by rewriting (both sides are the same atom), so it is stated over the
domain under any standing orders: G is there only when its rule holds, and whenever its rule holds
and every order in force permits it; and the executed goal's rule holds.
"""

from __future__ import annotations

from vdsg.spec import BOOL, GOALS, Logic
from vdsg.spec.logic import pick

from . import meaning
from .obligation import Obligation, Parts
from .outcome import executed, quantify as quantify_outcome
from .symbolic import Scenario, Symbols, goal_words, spec_module


def quantify(sym: Symbols) -> Scenario:
    return quantify_outcome(sym, goal=True)


def parts(lg: Logic, sc: Scenario) -> Parts:
    a, g, orders = sc.atoms, sc.param("goal"), sc.orders
    domain = spec_module("narrow").narrow(lg, a, orders)
    rule = meaning.admissible_at(lg, a, g)
    permitted = pick(lg, meaning.permitted_mask(lg, a, orders), g)
    return {
        "G is in the domain only when G's rule holds": meaning.implies(lg, pick(lg, domain, g), rule),
        "G is in the domain whenever its rule holds and every order in force permits it": meaning.implies(
            lg, lg.and_(rule, permitted), pick(lg, domain, g)
        ),
        "the executed goal's rule holds": meaning.admissible_at(lg, a, executed(lg, sc)),
    }


def details(sc: Scenario) -> dict:
    return {
        "A(s)": goal_words(spec_module("applicable").applicable(BOOL, sc.atoms)),
        "narrow(s, O)": goal_words(spec_module("narrow").narrow(BOOL, sc.atoms, sc.orders)),
    }


OBLIGATION = Obligation(
    id="o_applicable",
    proposition="O",
    statement="each goal is admissible exactly when its rule holds: in the domain only then, and always then unless an order forbids it",
    quantify=quantify,
    parts=parts,
    details=details,
)
