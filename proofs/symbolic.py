"""Symbolic values for the obligations: atoms, orders of the whole algebra, scores, button vectors.

A `Symbols` table makes every Z3 variable an obligation quantifies over and remembers the domain
each must stay in. A `Scenario` groups them; the same Scenario shape holds the concrete values a
model decodes to (`concretize`), so a counterexample is replayed through the very spec functions
the runtime calls, evaluated on Python values (`vdsg.spec.BOOL`).

How many orders: `ORDER_COUNT` well-formed symbolic orders plus one opaque order (unconstrained
integers). Kind.NONE is the identity of conjunction, so they stand for every standing set of up to
ORDER_COUNT clauses; PROPOSITIONS.md ("How many orders") argues why that covers sets of any size.
"""

from __future__ import annotations

import dataclasses
import importlib
import math
from fractions import Fraction
from types import ModuleType
from typing import Any

import z3

from vdsg.spec import BUTTONS, GOALS, KINDS, WEAPONS, Atoms, Kind, Order
from vdsg.spec.logic import Z3Logic
from vdsg.spec.atoms import BOOLEAN_ATOMS
from vdsg.spec.goals import NO_GOAL
from vdsg.spec.weapons import NO_WEAPON

# 8 = 1 order the property is about + 7 `never G` clauses, which between them give the goals any
# standing set leaves (PROPOSITIONS.md, "How many orders").
ORDER_COUNT = 8



class ProofLogic(Z3Logic):
    """Z3Logic that folds the Python booleans spec code mixes in (`b == Button.TRIGGER`, `g in ...`).

    Z3Logic would build And(False, x) and throw it away later; folding them here keeps the terms
    small and the building fast. Nothing else changes: every non-constant operand still becomes the
    same Z3 connective (tests/differential checks this backend against BOOL and against Z3Logic).
    """

    def __init__(self) -> None:
        super().__init__()
        # Connectives already built, by their operands' addresses: Z3 shares equal terms, so
        # And(a, b) is the same term whenever it is built; the spec asks for the same connective of
        # the same operands over and over (every order's removes() in every obligation), and building
        # it again in Python was most of the time a query took to pose. The operands are kept alive
        # here, so an address is never reused for another term while it is a key.
        self._built: dict[tuple, Any] = {}

    def true(self) -> Any:
        return True

    def false(self) -> Any:
        return False

    def and_(self, *xs: Any) -> Any:
        kept = [x for x in xs if x is not True]
        if any(x is False for x in kept):
            return False
        return True if not kept else kept[0] if len(kept) == 1 else self._connective("and", self._z3.And, kept)

    def or_(self, *xs: Any) -> Any:
        kept = [x for x in xs if x is not False]
        if any(x is True for x in kept):
            return True
        return False if not kept else kept[0] if len(kept) == 1 else self._connective("or", self._z3.Or, kept)

    def not_(self, x: Any) -> Any:
        return (not x) if isinstance(x, bool) else self._connective("not", self._z3.Not, (x,))

    def ite(self, c: Any, a: Any, b: Any) -> Any:
        if isinstance(c, bool):
            return a if c else b
        return self._connective("ite", self._z3.If, (c, a, b))

    def _connective(self, name: str, build: Any, operands: Any) -> Any:
        key = _operand_key(name, operands)
        if key is None:
            return build(*operands)
        found = self._built.get(key)
        if found is None:
            found = self._built[key] = (build(*operands), operands)
        return found[0]


def _operand_key(name: str, operands: Any) -> tuple | None:
    """(name, one entry per operand): a Z3 term by its address (equal terms share one), a Python bool or
    int by its type and value; None when an operand is anything else (the connective is then built
    without being kept)."""
    key: list[Any] = [name]
    for x in operands:
        if isinstance(x, z3.AstRef):
            key.append(x.ast.value)
        elif isinstance(x, bool):
            key.append(("bool", x))
        elif isinstance(x, int):
            key.append(("int", x))
        else:
            return None
    return tuple(key)


LG = ProofLogic()


def as_term(value: Any) -> Any:
    """A Z3 term for a value the folding logic may have left as a Python bool or int."""
    if isinstance(value, bool):
        return z3.BoolVal(value)
    if isinstance(value, int):
        return z3.IntVal(value)
    return value


def spec_module(name: str) -> ModuleType:
    """A spec module by name, looked up at call time so a mutant patched onto it takes effect.

    Not `vdsg.spec.<name>` attribute access: spec/__init__ re-exports the function `narrow` under
    the same name as the module `narrow`, so only sys.modules gives the module reliably.
    """
    return importlib.import_module(f"vdsg.spec.{name}")


class RecallingInt(z3.ArithRef):
    """A Z3 Int variable that remembers its equalities: spec code asks `order.kind == Kind.X` for
    every kind, for every goal and button, so the same comparison term would be rebuilt hundreds of
    times per query. The term returned is the one Z3 would build; only the Python work is saved."""

    def __init__(self, name: str) -> None:
        var = z3.Int(name)
        super().__init__(var.as_ast(), var.ctx)
        self._equalities: dict[Any, Any] = {}

    def __eq__(self, other: Any) -> Any:  # type: ignore[override]
        if isinstance(other, int):
            key: Any = other
        elif isinstance(other, z3.AstRef):
            key = ("term", other.get_id())
        else:
            return super().__eq__(other)
        found = self._equalities.get(key)
        if found is None:
            found = self._equalities[key] = super().__eq__(other)
        return found

    __hash__ = z3.ArithRef.__hash__


class Symbols:
    """The variables of one query and the domain constraints they live under."""

    def __init__(self) -> None:
        self.domain: list[Any] = []

    def boolean(self, name: str) -> Any:
        return z3.Bool(name)

    def integer_in(self, name: str, values: tuple[int, ...]) -> Any:
        var = RecallingInt(name)
        self.domain.append(z3.Or(*(var == v for v in values)))
        return var

    def free_integer(self, name: str) -> Any:
        return RecallingInt(name)

    def real(self, name: str) -> Any:
        return z3.Real(name)

    def double(self, name: str) -> Any:
        return z3.FP(name, z3.Float64())

    def require(self, *constraints: Any) -> None:
        self.domain.extend(constraints)


@dataclasses.dataclass(frozen=True)
class Scenario:
    """What one obligation quantifies over: symbolic in the query, concrete after decoding.

    situations holds one Atoms per decision (two for the first-decision obligation); buttons holds
    one actuator vector per situation; domain, when given, is a goal mask the obligation chooses in
    directly (p2_select); params holds named extra values (a goal, a weapon).
    """

    situations: tuple[Atoms, ...] = ()
    orders: tuple[Order, ...] = ()
    scores: tuple[Any, ...] = ()
    buttons: tuple[tuple[Any, ...], ...] = ()
    domain: tuple[Any, ...] = ()
    params: tuple[tuple[str, Any], ...] = ()

    @property
    def atoms(self) -> Atoms:
        return self.situations[0]

    def param(self, name: str) -> Any:
        return dict(self.params)[name]


# --- makers ------------------------------------------------------------------------------------

WEAPON_OR_NONE: tuple[int, ...] = (NO_WEAPON, *(int(w) for w in WEAPONS))


def atoms(sym: Symbols, prefix: str) -> Atoms:
    """Any situation: four free booleans, any carried set, any weapon (or none) in hand."""
    flags = {name: sym.boolean(f"{prefix}.{name}") for name in BOOLEAN_ATOMS}
    carried = tuple(sym.boolean(f"{prefix}.carried.{w.name.lower()}") for w in WEAPONS)
    in_hand = sym.integer_in(f"{prefix}.in_hand", WEAPON_OR_NONE)
    return Atoms(carried=carried, in_hand=in_hand, **flags)


def order(sym: Symbols, prefix: str) -> Order:
    """Any clause of the algebra: symbolic kind, goal and weapon under `well_formed`."""
    made = opaque_order(sym, prefix)
    sym.require(spec_module("orders").well_formed(LG, made))
    return made


def opaque_order(sym: Symbols, prefix: str) -> Order:
    """Three unconstrained integers: every well-formed clause and every malformed one too."""
    return Order(
        kind=sym.free_integer(f"{prefix}.kind"),
        goal=sym.free_integer(f"{prefix}.goal"),
        weapon=sym.free_integer(f"{prefix}.weapon"),
    )


def standing_orders(sym: Symbols, prefix: str = "order", count: int = ORDER_COUNT) -> tuple[Order, ...]:
    """`count` well-formed symbolic orders followed by one opaque order."""
    made = tuple(order(sym, f"{prefix}{i}") for i in range(count))
    return (*made, opaque_order(sym, f"{prefix}.opaque"))


def real_scores(sym: Symbols, prefix: str = "score") -> tuple[Any, ...]:
    return tuple(sym.real(f"{prefix}.{g.name.lower()}") for g in GOALS)


def double_scores(sym: Symbols, prefix: str = "score") -> tuple[Any, ...]:
    """IEEE-754 doubles, NaN and both infinities included: what actors actually hand over."""
    return tuple(sym.double(f"{prefix}.{g.name.lower()}") for g in GOALS)


def button_vector(sym: Symbols, prefix: str) -> tuple[Any, ...]:
    """Whatever an actuator produced: one free boolean per button."""
    return tuple(sym.boolean(f"{prefix}.{b.name.lower()}") for b in BUTTONS)


def without(orders: tuple[Order, ...], index: int) -> tuple[Order, ...]:
    """The standing set with one order withdrawn (replaced by the identity, Kind.NONE)."""
    return tuple(Order(Kind.NONE) if i == index else o for i, o in enumerate(orders))


# --- decoding a model --------------------------------------------------------------------------


def concrete_value(model: Any, term: Any) -> Any:
    """One Z3 variable's value in `model`: bool, int, Fraction (exact) or float (IEEE)."""
    value = model.eval(term, model_completion=True)
    if z3.is_bool(term):
        return z3.is_true(value)
    if z3.is_int(term):
        return value.as_long()
    if z3.is_real(term):
        return Fraction(value.numerator_as_long(), value.denominator_as_long())
    if z3.is_fp(term):
        return math.nan if value.isNaN() else float(value.py_value())
    raise TypeError(f"cannot decode a term of sort {term.sort()}")


def concretize(model: Any, value: Any) -> Any:
    """The same structure with every Z3 term replaced by its value in `model`."""
    if isinstance(value, z3.ExprRef):
        return concrete_value(model, value)
    if isinstance(value, tuple):
        return tuple(concretize(model, v) for v in value)
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        fields = {f.name: concretize(model, getattr(value, f.name)) for f in dataclasses.fields(value)}
        return type(value)(**fields)
    return value


def bindings(symbolic: Any, concrete: Any) -> list[tuple[Any, Any]]:
    """(variable, constant) pairs that put a concrete point into a symbolic structure (z3.substitute)."""
    if isinstance(symbolic, z3.ExprRef):
        return [(symbolic, constant(symbolic, concrete))]
    if isinstance(symbolic, tuple):
        return [pair for s, c in zip(symbolic, concrete, strict=True) for pair in bindings(s, c)]
    if dataclasses.is_dataclass(symbolic) and not isinstance(symbolic, type):
        return [
            pair
            for f in dataclasses.fields(symbolic)
            for pair in bindings(getattr(symbolic, f.name), getattr(concrete, f.name))
        ]
    return []


def constant(term: Any, value: Any) -> Any:
    """A Z3 constant of `term`'s sort holding a Python value."""
    if z3.is_bool(term):
        return z3.BoolVal(bool(value))
    if z3.is_int(term):
        return z3.IntVal(int(value))
    if z3.is_real(term):
        return z3.RealVal(Fraction(value))
    if z3.is_fp(term):
        return z3.FPVal(float(value), z3.Float64())
    raise TypeError(f"no constant of sort {term.sort()}")


# --- words -------------------------------------------------------------------------------------


def order_words(o: Order) -> str:
    """A concrete order as a person reads it; malformed (opaque) orders show their raw fields."""
    orders = spec_module("orders")
    if int(o.kind) in {int(k) for k in KINDS} and orders.well_formed(spec_module("logic").BOOL, o):
        return orders.describe(o)
    return f"malformed order (kind={o.kind}, goal={o.goal}, weapon={o.weapon})"


def is_identity(o: Order) -> bool:
    """Whether a concrete order is Kind.NONE or a kind outside the algebra (both change nothing)."""
    return int(o.kind) == Kind.NONE or int(o.kind) not in {int(k) for k in KINDS}


def goal_words(mask: tuple) -> str:
    """A concrete GoalMask as `{HEAL, DODGE}`."""
    return "{" + ", ".join(g.name for g in GOALS if mask[g]) + "}"


def button_words(mask: tuple) -> str:
    """A concrete ButtonMask as `trigger, forward` (or `none`)."""
    return ", ".join(b.name.lower() for b in BUTTONS if mask[b]) or "none"


def score_words(value: Any) -> str:
    if isinstance(value, Fraction):
        return str(value) if value.denominator == 1 else f"{value} (≈{float(value):.6g})"
    return repr(value)


__all__ = [
    "LG",
    "NO_GOAL",
    "ProofLogic",
    "as_term",
    "ORDER_COUNT",
    "Scenario",
    "Symbols",
    "atoms",
    "bindings",
    "button_vector",
    "button_words",
    "concretize",
    "double_scores",
    "goal_words",
    "is_identity",
    "opaque_order",
    "order",
    "order_words",
    "real_scores",
    "score_words",
    "spec_module",
    "standing_orders",
    "without",
]
