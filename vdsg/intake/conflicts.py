"""Contradictions at intake: which clause sets no situation can meet, and exactly which clauses conflict.

The contract says when orders can be met (spec.consistency.can_be_met); a conjunction is
contradictory when no situation meets it. Z3 decides that here, over the whole finite clause
algebra at once: every clause the grammar can produce (UNIVERSE, 38 of them) is switched on or off
by an indicator literal, an off clause being Kind.NONE, the identity of conjunction.

From that one solver, MARCO enumerates every minimal conflicting set (every set that cannot be met
while each of its proper subsets can). Because can_be_met is monotone (more orders never make a
situation easier to meet; `Z3Judge.is_monotone` proves it before any table is trusted), a clause
set is contradictory exactly when it contains one of them, and the ones it contains are exactly
the clauses that conflict. The table is shipped precomputed (conflict_table.py, stamped with a
fingerprint of the spec's code) so intake answers with a subset test, in microseconds; if the spec changed since, the
table is recomputed with Z3 at first use. Z3 is never on the per-decision path.

Regenerate the shipped table after a spec change with `python -m vdsg.intake.build_table --write`.
"""

from __future__ import annotations

import ast
import hashlib
import warnings
from dataclasses import dataclass
from enum import Enum
from functools import cache
from importlib import resources
from typing import Iterable, Protocol, Sequence

from vdsg.spec import (
    GOALS,
    WEAPONS,
    Atoms,
    Kind,
    Order,
    describe,
    forbid_goal,
    forbid_weapon,
    hold_fire,
    hold_position,
    only_goal,
    use_only,
)

# Every clause orders.lark can compile to: the finite algebra the table is exact over.
UNIVERSE: tuple[Order, ...] = (
    hold_fire(),
    hold_position(),
    *(use_only(w) for w in WEAPONS),
    *(forbid_weapon(w) for w in WEAPONS),
    *(only_goal(g) for g in GOALS),
    *(forbid_goal(g) for g in GOALS),
)


def canonical_key(order: Order) -> tuple[int, int, int]:
    """A total order on clauses, so that sets print and number the same whatever order they came in."""
    return (int(order.kind), int(order.goal), int(order.weapon))


def sorted_orders(orders: Iterable[Order]) -> tuple[Order, ...]:
    return tuple(sorted(set(orders), key=canonical_key))


class Reason(Enum):
    """Which part of can_be_met a conflicting set fails, in words."""

    NO_GOAL = "no goal would be left to pursue"
    NO_WEAPON = "no single weapon could be selected and used as they say"
    NEITHER = "no goal would be left, and no single weapon could be selected and used as they say"
    TOGETHER = "no situation meets them all at once"


@dataclass(frozen=True)
class Conflict:
    """A minimal set of clauses that no situation can meet, and why."""

    orders: frozenset[Order]
    reason: Reason


class ConflictOracle(Protocol):
    def conflicts_among(self, orders: Iterable[Order]) -> tuple[Conflict, ...]:
        """The minimal conflicts among `orders`; empty exactly when they can be met."""
        ...


def conflict_reason(orders: Iterable[Order]) -> Reason:
    """Which conjunct of can_be_met already fails for a conflicting set (asked of Z3)."""
    import z3

    from vdsg.spec.consistency import weapons_agree
    from vdsg.spec.narrow import orders_met
    from vdsg.spec.receipts import in_force

    from .symbolic import FOLD, symbolic_atoms

    given = list(orders)
    atoms, domain = symbolic_atoms("reason")
    forced = [in_force(FOLD, o, atoms) for o in given]

    def possible(part: object) -> bool:
        query = z3.Solver()
        query.add(domain, *(z3.BoolVal(x) if isinstance(x, bool) else x for x in (*forced, part)))
        return query.check() == z3.sat

    goals_ok = possible(orders_met(FOLD, atoms, given))
    weapons_ok = possible(weapons_agree(FOLD, atoms, given))
    if goals_ok and weapons_ok:
        return Reason.TOGETHER
    if weapons_ok:
        return Reason.NO_GOAL
    return Reason.NO_WEAPON if goals_ok else Reason.NEITHER


# --- the decider ---------------------------------------------------------------------------------


class Z3Judge:
    """One Z3 solver over the whole clause algebra; each check switches clauses on by assumption."""

    def __init__(self, universe: Sequence[Order] = UNIVERSE) -> None:
        self.universe = tuple(universe)
        self._index = {o: i for i, o in enumerate(self.universe)}
        self._built = False

    def _build(self) -> None:
        import z3

        from vdsg.spec import can_be_met

        from .symbolic import FOLD, symbolic_atoms

        self._z3 = z3
        self.atoms, domain = symbolic_atoms("s")
        self.switches = [z3.Bool(f"clause.{i}") for i in range(len(self.universe))]
        switched = [
            Order(kind=FOLD.ite(on, int(o.kind), int(Kind.NONE)), goal=o.goal, weapon=o.weapon)
            for on, o in zip(self.switches, self.universe)
        ]
        self.domain = domain
        self.met = can_be_met(FOLD, self.atoms, switched)
        self.solver = z3.Solver()
        self.solver.add(domain, self.met)
        self._built = True

    def _indices(self, orders: Iterable[Order]) -> frozenset[int]:
        try:
            return frozenset(self._index[o] for o in orders if o.kind != Kind.NONE)
        except KeyError as exc:
            raise ValueError(f"order {exc} is not a clause the grammar can produce") from None

    def _check(self, chosen: frozenset[int]) -> bool:
        if not self._built:
            self._build()
        z3 = self._z3
        assumptions = [on if i in chosen else z3.Not(on) for i, on in enumerate(self.switches)]
        return self.solver.check(*assumptions) == z3.sat

    def can_be_met(self, orders: Iterable[Order]) -> bool:
        """Whether some situation meets every one of these orders."""
        return self._check(self._indices(orders))

    def witness(self, orders: Iterable[Order]) -> Atoms | None:
        """A situation that meets the orders, or None when none does."""
        from .symbolic import concrete_from_model

        if not self._check(self._indices(orders)):
            return None
        return concrete_from_model(self.solver.model(), self.atoms)

    def _shrink(self, chosen: frozenset[int]) -> frozenset[int]:
        """A minimal conflicting subset of an unmet set: Z3's unsat core, then one deletion pass."""
        core_names = {str(lit) for lit in self.solver.unsat_core()}
        core = [i for i in sorted(chosen) if str(self.switches[i]) in core_names] or sorted(chosen)
        for i in list(core):
            trial = frozenset(core) - {i}
            if not self._check(trial):
                core.remove(i)
        return frozenset(core)

    def _grow(self, chosen: frozenset[int], among: frozenset[int]) -> frozenset[int]:
        grown = set(chosen)
        for i in sorted(among - chosen):
            if self._check(frozenset(grown | {i})):
                grown.add(i)
        return frozenset(grown)

    def conflicts_among(self, orders: Iterable[Order]) -> tuple[Conflict, ...]:
        """One minimal conflict when the orders cannot be met (used only without a table)."""
        chosen = self._indices(orders)
        if self._check(chosen):
            return ()
        core = frozenset(self.universe[i] for i in self._shrink(chosen))
        return (Conflict(core, conflict_reason(core)),)

    def minimal_conflicts(self, orders: Iterable[Order] | None = None) -> tuple[frozenset[Order], ...]:
        """Every minimal conflicting subset (MARCO: alternately grow satisfiable seeds, shrink the rest).

        Exact only for a monotone can_be_met, which is_monotone proves.
        """
        if not self._built:
            self._build()
        z3 = self._z3
        among = self._indices(self.universe if orders is None else orders)
        picks = {i: z3.Bool(f"pick.{i}") for i in among}
        seeds = z3.Solver()
        found: list[frozenset[int]] = []
        while seeds.check() == z3.sat:
            model = seeds.model()
            seed = frozenset(i for i in among if not z3.is_false(model.eval(picks[i])))
            if self._check(seed):
                kept = self._grow(seed, among)
                seeds.add(z3.Or(*(picks[i] for i in among - kept)) if among - kept else z3.BoolVal(False))
            else:
                conflict = self._shrink(seed)
                found.append(conflict)
                seeds.add(z3.Or(*(z3.Not(picks[i]) for i in conflict)))
        return _sorted_sets(frozenset(self.universe[i] for i in c) for c in found)

    def is_monotone(self) -> bool:
        """Proof that met(S) implies met(S') for every S' ⊆ S, in the same situation."""
        if not self._built:
            self._build()
        z3 = self._z3
        fewer = [z3.Bool(f"fewer.{i}") for i in range(len(self.universe))]
        met_fewer = z3.substitute(self.met, *zip(self.switches, fewer))
        query = z3.Solver()
        query.add(self.domain, self.met, z3.Not(met_fewer))
        query.add(*(z3.Implies(f, on) for f, on in zip(fewer, self.switches)))
        return query.check() == z3.unsat


def _sorted_sets(sets: Iterable[frozenset[Order]]) -> tuple[frozenset[Order], ...]:
    return tuple(sorted(sets, key=lambda s: (len(s), [canonical_key(o) for o in sorted_orders(s)])))


# --- the table ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class ConflictTable:
    """Every minimal conflicting clause set of the algebra; `source` says where it came from."""

    minimal_conflicts: tuple[Conflict, ...]
    source: str

    def conflicts_among(self, orders: Iterable[Order]) -> tuple[Conflict, ...]:
        given = frozenset(o for o in orders if o.kind != Kind.NONE)
        return tuple(c for c in self.minimal_conflicts if c.orders <= given)

    def can_be_met(self, orders: Iterable[Order]) -> bool:
        return not self.conflicts_among(orders)


def spec_fingerprint() -> str:
    """SHA-256 over the spec's code and the clause universe: what the table was computed from.

    The code is each spec module's syntax tree without docstrings, so editing a comment or a
    docstring in spec/ does not make the table stale; any change to what the code does does.
    """
    digest = hashlib.sha256()
    spec_files = sorted(
        (f for f in resources.files("vdsg.spec").iterdir() if f.name.endswith(".py")), key=lambda f: f.name
    )
    for source in spec_files:
        tree = _without_docstrings(ast.parse(source.read_text(encoding="utf-8")))
        digest.update(source.name.encode() + b"\0" + ast.dump(tree).encode() + b"\0")
    for order in UNIVERSE:
        digest.update(describe(order).encode() + b"\0")
    return digest.hexdigest()


def _without_docstrings(tree: ast.Module) -> ast.Module:
    for node in ast.walk(tree):
        body = getattr(node, "body", None)
        if isinstance(body, list) and body and isinstance(body[0], ast.Expr):
            value = body[0].value
            if isinstance(value, ast.Constant) and isinstance(value.value, str):
                node.body = body[1:] or [ast.Pass()]  # type: ignore[attr-defined]
    return tree


def compute_oracle(judge: Z3Judge | None = None) -> ConflictOracle:
    """The table computed now with Z3, or Z3 itself per set should can_be_met ever stop being monotone."""
    judge = judge or Z3Judge()
    if not judge.is_monotone():
        warnings.warn("spec.can_be_met is not monotone: intake asks z3 for every clause set", stacklevel=2)
        return judge
    return ConflictTable(explained(judge.minimal_conflicts()), "computed")


def explained(sets: Iterable[frozenset[Order]]) -> tuple[Conflict, ...]:
    return tuple(Conflict(s, conflict_reason(s)) for s in sets)


def decode(rows: Sequence[tuple[str, Sequence[str]]]) -> tuple[Conflict, ...]:
    """Shipped rows (reason name, canonical clause phrases) back to conflicts."""
    by_words = {describe(o): o for o in UNIVERSE}
    return tuple(Conflict(frozenset(by_words[w] for w in words), Reason[reason]) for reason, words in rows)


def encode(conflicts: Iterable[Conflict]) -> list[tuple[str, tuple[str, ...]]]:
    return [(c.reason.name, tuple(describe(o) for o in sorted_orders(c.orders))) for c in conflicts]


@cache
def conflict_oracle() -> ConflictOracle:
    """The oracle intake uses: the shipped table when it matches this spec, else one computed now."""
    from . import conflict_table as shipped

    if shipped.FINGERPRINT == spec_fingerprint():
        return ConflictTable(decode(shipped.MINIMAL_CONFLICTS), "shipped")
    warnings.warn(
        "vdsg/intake/conflict_table.py predates the spec; computing it with z3 "
        "(regenerate with `python -m vdsg.intake.build_table --write`)",
        stacklevel=2,
    )
    return compute_oracle()
