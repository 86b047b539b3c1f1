"""What reaches the engine and what is executed, through the spec functions the runtime calls.

The order obligations (o_*.py) speak of two outcomes of one decision: the executed goal,
`select(narrow(s, O), scores)` (any actor: the scores are free reals), and the final mask,
`apply_mask(actuator, s, O)` (any actuator: the buttons are free). Both are computed here from spec/
as it is at call time, so a patched mutant is what is checked.
"""

from __future__ import annotations

from typing import Any

from vdsg.spec import GOALS, WEAPONS, Logic

from .symbolic import Scenario, Symbols, atoms, button_vector, real_scores, spec_module, standing_orders


def quantify(sym: Symbols, *, goal: bool = False, weapon: bool = False) -> Scenario:
    """One situation, the standing orders, free real scores, a free actuator vector, and a goal or weapon."""
    params = []
    if goal:
        params.append(("goal", sym.integer_in("goal", tuple(int(g) for g in GOALS))))
    if weapon:
        params.append(("weapon", sym.integer_in("weapon", tuple(int(w) for w in WEAPONS))))
    return Scenario(
        situations=(atoms(sym, "s"),),
        orders=standing_orders(sym),
        scores=real_scores(sym),
        buttons=(button_vector(sym, "actuator"),),
        params=tuple(params),
    )


def executed(lg: Logic, sc: Scenario) -> Any:
    """The goal the actor ends up pursuing: spec.select inside spec.narrow."""
    domain = spec_module("narrow").narrow(lg, sc.atoms, sc.orders)
    return spec_module("policy").select(lg, domain, sc.scores)


def final_mask(lg: Logic, sc: Scenario) -> tuple:
    """The buttons that reach the engine."""
    return spec_module("mask").apply_mask(lg, sc.buttons[0], sc.atoms, sc.orders)


def shown(sc: Scenario) -> dict[str, Any]:
    """Both outcomes of a concrete scenario, for a counterexample's report."""
    from vdsg.spec import BOOL, Goal

    from .symbolic import button_words

    chosen = executed(BOOL, sc)
    return {
        "executed goal": Goal(chosen).name if chosen in set(GOALS) else str(chosen),
        "after the mask": button_words(final_mask(BOOL, sc)),
    }
