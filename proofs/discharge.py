"""Discharge an obligation: assert its negation, time Z3, decode and replay any counterexample.

A model Z3 returns is decoded into concrete Atoms, Orders, scores and buttons, shrunk (orders
withdrawn, flags cleared, while the negation stays satisfiable) so a person can read it, and then
replayed through the concrete spec (`vdsg.spec.BOOL`). Only a replay that fails the same parts
is reported as a COUNTEREXAMPLE; anything else is an ENCODING ERROR, itself a failure.
"""

from __future__ import annotations

import json
import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Any, Iterable, Iterator

import z3

from vdsg.spec import BOOL, BUTTONS, GOALS, Goal, Kind
from vdsg.spec.weapons import NO_WEAPON, weapon_name

from .obligation import Obligation
from .symbolic import (
    LG,
    Scenario,
    Symbols,
    as_term,
    button_words,
    concretize,
    is_identity,
    order_words,
    score_words,
    spec_module,
)

PROVED = "proved"
COUNTEREXAMPLE = "COUNTEREXAMPLE"
ENCODING_ERROR = "ENCODING ERROR"
UNKNOWN = "UNKNOWN"

DEFAULT_TIMEOUT_S = 60.0


@dataclass(frozen=True)
class Query:
    """One obligation posed to Z3: the symbolic scenario, its domain, and the negated property."""

    obligation: Obligation
    scenario: Scenario
    domain: tuple[Any, ...]
    parts: dict[str, Any]
    build_seconds: float

    @property
    def vacuous(self) -> tuple[str, ...]:
        """The parts that are `true` before the solver runs (folded and z3-simplified): they prove nothing."""
        return tuple(name for name, term in self.parts.items() if z3.is_true(term))

    @property
    def negation(self) -> Any:
        return z3.Not(z3.And(*self.parts.values()))

    @property
    def assertions(self) -> tuple[Any, ...]:
        return (*self.domain, self.negation)


def pose(obligation: Obligation) -> Query:
    """Build the query from the spec functions as they are now (so a patched mutant is what is checked)."""
    started = time.perf_counter()
    sym = Symbols()
    scenario = obligation.quantify(sym)
    parts = obligation.parts(LG, scenario)
    simplified = {name: z3.simplify(as_term(term)) for name, term in parts.items()}
    return Query(obligation, scenario, tuple(sym.domain), simplified, time.perf_counter() - started)


@dataclass(frozen=True)
class Counterexample:
    """A decoded model: concrete values, which parts Z3 and the concrete replay each found false."""

    scenario: Scenario
    failed: tuple[str, ...]
    solver_failed: tuple[str, ...]
    details: dict[str, Any] = field(default_factory=dict)

    @property
    def reproduced(self) -> bool:
        """The concrete spec fails exactly the parts the solver said fail."""
        return bool(self.failed) and set(self.failed) == set(self.solver_failed)

    def standing(self) -> list[tuple[int, str]]:
        return [(i, order_words(o)) for i, o in enumerate(self.scenario.orders) if not is_identity(o)]

    def to_json(self) -> dict[str, Any]:
        sc = self.scenario
        return {
            "reproduced": self.reproduced,
            "failed": list(self.failed),
            "solver_failed": list(self.solver_failed),
            "situations": [a.to_json() for a in sc.situations],
            "orders": [
                {"position": i, "order": words, "kind": int(sc.orders[i].kind), "goal": int(sc.orders[i].goal),
                 "weapon": int(sc.orders[i].weapon)}
                for i, words in self.standing()
            ],
            "scores": [score_words(v) for v in sc.scores],
            "buttons": [[b.name.lower() for b in BUTTONS if v[b]] for v in sc.buttons],
            "domain": [g.name for g in GOALS if sc.domain[g]] if sc.domain else None,
            "params": {name: int(v) for name, v in sc.params},
            "details": _jsonable(self.details),
        }

    def lines(self) -> list[str]:
        """The counterexample as a person reads it."""
        sc = self.scenario
        verdict = "reproduced" if self.reproduced else "NOT reproduced: the encoding disagrees with the spec"
        out = [f"replayed through the concrete spec: {verdict}"]
        out += [f"fails: {name}" for name in (self.failed or self.solver_failed)]
        for i, a in enumerate(sc.situations, start=1):
            label = "situation" if len(sc.situations) == 1 else f"situation {i}"
            out.append(f"{label}: {json.dumps(a.to_json())}")
        standing = self.standing()
        out.append("orders: " + (", ".join(f"[{i}] `{w}`" for i, w in standing) if standing else "none"))
        if sc.scores:
            out.append("scores: " + ", ".join(f"{g.name}={score_words(sc.scores[g])}" for g in GOALS))
        for i, v in enumerate(sc.buttons, start=1):
            out.append(f"{'actuator' if len(sc.buttons) == 1 else f'actuator {i}'}: {button_words(v)}")
        if sc.domain:
            out.append("domain: {" + ", ".join(g.name for g in GOALS if sc.domain[g]) + "}")
        out += [f"{name} = {param_words(name, value)}" for name, value in sc.params]
        out += [f"{name}: {value}" for name, value in self.details.items()]
        return out


@dataclass(frozen=True)
class Result:
    obligation: Obligation
    status: str
    build_seconds: float
    solve_seconds: float
    counterexample: Counterexample | None = None
    vacuous: tuple[str, ...] = ()  # parts true before solving (Query.vacuous)

    @property
    def proved(self) -> bool:
        return self.status == PROVED

    @property
    def seconds(self) -> float:
        return self.build_seconds + self.solve_seconds

    def to_json(self) -> dict[str, Any]:
        ob = self.obligation
        return {
            "obligation": ob.id,
            "proposition": ob.proposition,
            "statement": ob.statement,
            "result": self.status,
            "seconds": round(self.seconds, 4),
            "build_seconds": round(self.build_seconds, 4),
            "solve_seconds": round(self.solve_seconds, 4),
            "counterexample": self.counterexample.to_json() if self.counterexample else None,
            "vacuous_parts": list(self.vacuous),
        }


def make_solver(timeout_s: float) -> Any:
    """A solver that simplifies first: the ite chains of the spec collapse before the search."""
    solver = z3.Then("simplify", "propagate-values", "solve-eqs", "smt").solver()
    solver.set("timeout", int(timeout_s * 1000))
    return solver


def discharge(obligation: Obligation, timeout_s: float = DEFAULT_TIMEOUT_S, query: Query | None = None, *,
              readable: bool = True) -> Result:
    """Prove one obligation or return its replayed counterexample (`query`: one already posed).

    `readable`: shrink a counterexample before replaying it (a person reads it). Without, the first
    model the solver finds is replayed as it is: the same verdict (a counterexample is reported only
    when its replay fails the same parts), found faster, for callers that count kills."""
    query = query or pose(obligation)
    started = time.perf_counter()
    solver = make_solver(timeout_s)
    solver.add(*query.assertions)
    answer = solver.check()
    build_s, solve_s = query.build_seconds, time.perf_counter() - started
    if answer == z3.unsat:
        return Result(obligation, PROVED, build_s, solve_s, vacuous=query.vacuous)
    if answer != z3.sat:
        return Result(obligation, UNKNOWN, build_s, solve_s, vacuous=query.vacuous)
    example = replay(query, shrink(query, timeout_s) if readable else solver.model())
    status = COUNTEREXAMPLE if example.reproduced else ENCODING_ERROR
    return Result(obligation, status, build_s, solve_s, example, vacuous=query.vacuous)


def discharge_all(obligations: Iterable[Obligation], timeout_s: float = DEFAULT_TIMEOUT_S) -> list[Result]:
    return [discharge(ob, timeout_s) for ob in obligations]


def shrink(query: Query, timeout_s: float) -> Any:
    """A model of the negation with as many orders withdrawn and flags false as stays possible."""
    solver = z3.Solver()
    solver.set("timeout", int(timeout_s * 1000))
    solver.add(*query.assertions)
    if solver.check() != z3.sat:  # the simplifying solver said sat; a second opinion must too
        raise RuntimeError(f"z3 disagrees with itself on {query.obligation.id}")
    model = solver.model()
    for candidate in _simplifications(query.scenario):
        solver.push()
        solver.add(candidate)
        if solver.check() == z3.sat:
            model = solver.model()  # keep the constraint: still a counterexample, and simpler
        else:
            solver.pop()
    return model


def _simplifications(scenario: Scenario) -> Iterator[Any]:
    """Constraints that make a counterexample easier to read, tried in this order."""
    orders = spec_module("orders")
    for o in scenario.orders:
        yield orders.well_formed(LG, o)  # real clauses rather than malformed ones where possible
    for o in scenario.orders:
        yield o.kind == int(Kind.NONE)
    for a in scenario.situations:
        yield a.in_hand == NO_WEAPON
    for term in _boolean_leaves((scenario.situations, scenario.buttons, scenario.domain)):
        yield z3.Not(term)


def _boolean_leaves(value: Any) -> Iterator[Any]:
    if isinstance(value, z3.ExprRef):
        if z3.is_bool(value) and z3.is_const(value) and not z3.is_true(value) and not z3.is_false(value):
            yield value
    elif isinstance(value, tuple):
        for v in value:
            yield from _boolean_leaves(v)
    elif hasattr(value, "__dataclass_fields__"):
        for name in value.__dataclass_fields__:
            yield from _boolean_leaves(getattr(value, name))


def replay(query: Query, model: Any) -> Counterexample:
    """Decode `model` and evaluate the obligation's parts again on Python values."""
    concrete = concretize(model, query.scenario)
    solver_failed = tuple(name for name, term in query.parts.items() if not z3.is_true(model.eval(term, True)))
    replayed = query.obligation.parts(BOOL, concrete)
    failed = tuple(name for name, value in replayed.items() if not value)
    details = query.obligation.details(concrete) if query.obligation.details else {}
    return Counterexample(concrete, failed, solver_failed, details)


def smt2(query: Query) -> str:
    """A posed obligation as an SMT-LIB 2 script: domain and negated property; `(check-sat)` must say unsat."""
    obligation = query.obligation
    solver = z3.Solver()
    solver.add(*query.assertions)
    header = (
        f"; vdsg check-spec obligation {obligation.id} ({obligation.proposition})\n"
        f"; {obligation.statement}\n"
        "; the assertions are the variables' domain and the NEGATED property: the expected answer is unsat\n"
        f"(set-logic {logic_of(query)})\n"
    )
    return header + solver.to_smt2()


def logic_of(query: Query) -> str:
    """The SMT-LIB logic of a query, from the sorts of its variables: quantifier-free, with integers,
    reals or IEEE doubles as used. Naming it matters: without it cvc5 assumes every theory and
    p3_first_decision takes it minutes instead of seconds."""
    sorts: set[str] = set()
    seen: set[int] = set()
    todo = list(query.assertions)
    while todo:
        term = todo.pop()
        if term.get_id() in seen:
            continue
        seen.add(term.get_id())
        sorts.add(term.sort().kind())
        todo.extend(term.children())
    if z3.Z3_FLOATING_POINT_SORT in sorts:
        return "QF_FPLIA" if z3.Z3_REAL_SORT not in sorts else "QF_FPLIRA"
    if z3.Z3_REAL_SORT in sorts:
        return "QF_LIRA" if z3.Z3_INT_SORT in sorts else "QF_LRA"
    return "QF_LIA" if z3.Z3_INT_SORT in sorts else "QF_UF"


def param_words(name: str, value: int) -> str:
    """A decoded parameter by name: goals and weapons are shown as such."""
    if "goal" in name:
        return Goal(value).name
    if "weapon" in name:
        return weapon_name(value)
    return str(value)


def _jsonable(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_jsonable(v) for v in value]
    if isinstance(value, Fraction):
        return score_words(value)
    if isinstance(value, float) and (value != value or value in (float("inf"), float("-inf"))):
        return repr(value)
    return value
