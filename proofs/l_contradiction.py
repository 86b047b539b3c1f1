"""Lemma, contradictions: can_be_met finds no situation for a contradictory conjunction, and finds one
for every single clause.

Together these say the unsat core of a contradictory conjunction names clauses that conflict with
each other: the pattern is unsatisfiable, yet each of its clauses alone is met somewhere, so a
minimal core holds both clauses (`unsat_core` computes it, as order intake does).
"""

from __future__ import annotations

from typing import Any, Sequence

import z3

from vdsg.spec import BOOL, GOALS, WEAPONS, Atoms, Goal, Kind, Logic, Order
from vdsg.spec.orders import HOLD_POSITION_PERMITS

from .obligation import Obligation, Parts
from .symbolic import LG, Scenario, Symbols, atoms, order, order_words, spec_module


def quantify(sym: Symbols) -> Scenario:
    goal_ids, weapon_ids = tuple(int(g) for g in GOALS), tuple(int(w) for w in WEAPONS)
    return Scenario(
        situations=(atoms(sym, "s"),),
        orders=(order(sym, "clause"),),
        params=(
            ("goal", sym.integer_in("goal", goal_ids)),
            ("weapon", sym.integer_in("weapon", weapon_ids)),
            ("other weapon", sym.integer_in("other_weapon", weapon_ids)),
        ),
    )


def patterns(lg: Logic, scenario: Scenario) -> dict[str, tuple[Any, list[Order]]]:
    """Contradictory conjunctions, each with the condition on its parameters under which it is one."""
    g, w, w2 = scenario.param("goal"), scenario.param("weapon"), scenario.param("other weapon")
    moves = lg.and_(*(lg.not_(g == p) for p in HOLD_POSITION_PERMITS))
    return {
        "only G, never G": (lg.true(), [Order(Kind.ONLY_GOAL, goal=g), Order(Kind.FORBID_GOAL, goal=g)]),
        "only use W, don't use W": (lg.true(), [Order(Kind.USE_ONLY, weapon=w), Order(Kind.FORBID_WEAPON, weapon=w)]),
        "only use W, only use another W′": (
            lg.not_(w == w2),
            [Order(Kind.USE_ONLY, weapon=w), Order(Kind.USE_ONLY, weapon=w2)],
        ),
        "hold fire, only attack": (lg.true(), [Order(Kind.HOLD_FIRE), Order(Kind.ONLY_GOAL, goal=Goal.ATTACK)]),
        "hold position, only G that needs movement": (
            moves,
            [Order(Kind.HOLD_POSITION), Order(Kind.ONLY_GOAL, goal=g)],
        ),
    }


def generous(lg: Logic, clause: Order) -> Atoms:
    """The situation most favourable to one clause: every object in view, every weapon carried,
    and the weapon the clause names (if any) already in hand."""
    names = spec_module("orders").names_weapon(lg, clause)
    flags = {name: lg.true() for name in ("enemy_in_view", "health_in_view", "resupply_on_radar", "ground_behind")}
    return Atoms(carried=tuple(lg.true() for _ in WEAPONS), in_hand=names, **flags)


def parts(lg: Logic, scenario: Scenario) -> Parts:
    met = spec_module("consistency").can_be_met
    a, clause = scenario.atoms, scenario.orders[0]
    found = {
        f"`{name}` is met in no situation": lg.or_(lg.not_(applies), lg.not_(met(lg, a, conj)))
        for name, (applies, conj) in patterns(lg, scenario).items()
    }
    found["every single clause is met in its most favourable situation"] = met(lg, generous(lg, clause), [clause])
    return found


def details(scenario: Scenario) -> dict[str, Any]:
    """The failing cases, spelled out with the decoded parameters."""
    met = spec_module("consistency").can_be_met
    a, clause = scenario.atoms, scenario.orders[0]
    shown: dict[str, Any] = {}
    for name, (applies, conj) in patterns(BOOL, scenario).items():
        if applies and met(BOOL, a, conj):
            shown[f"met although contradictory ({name})"] = ", ".join(f"`{order_words(o)}`" for o in conj)
    if not met(BOOL, generous(BOOL, clause), [clause]):
        shown["never met, even in its most favourable situation"] = f"`{order_words(clause)}`"
    return shown


def unsat_core(clauses: Sequence[Order]) -> tuple[int, ...]:
    """The positions of a minimal set of clauses no situation can meet together; () if all can be met.

    Each clause gets an assumption literal that withdraws it (kind → NONE) when false; Z3's core is
    then shrunk one clause at a time, so every clause it names is needed for the contradiction.
    """
    sym = Symbols()
    s = atoms(sym, "s")
    switches = [z3.Bool(f"clause{i}") for i in range(len(clauses))]
    gated = [
        Order(z3.If(on, z3.IntVal(int(c.kind)), z3.IntVal(int(Kind.NONE))), c.goal, c.weapon)
        for on, c in zip(switches, clauses)
    ]
    solver = z3.Solver()
    solver.add(*sym.domain, spec_module("consistency").can_be_met(LG, s, gated))
    if solver.check(*switches) == z3.sat:
        return ()
    core = [lit for lit in switches if any(lit.eq(c) for c in solver.unsat_core())]
    for lit in list(core):
        trial = [c for c in core if not c.eq(lit)]
        if solver.check(*trial) == z3.unsat:
            core = trial
    return tuple(i for i, lit in enumerate(switches) if any(lit.eq(c) for c in core))


OBLIGATION = Obligation(
    id="l_contradiction",
    proposition="L",
    statement="contradictory conjunctions are met in no situation; every single clause is met in some",
    quantify=quantify,
    parts=parts,
    details=details,
)
