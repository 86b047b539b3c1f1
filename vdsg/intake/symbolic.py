"""The Z3 side of intake: symbolic atoms, and a logic that folds Python constants before Z3 sees them.

Only intake's Z3 queries (conflicts.py, meaning.py) use this module; nothing on the per-decision
path imports it. z3 itself is imported here, so importing vdsg.intake does not load it.
"""

from __future__ import annotations

from typing import Any, Callable, Mapping

import z3

from vdsg.spec import WEAPONS, Atoms, z3_logic
from vdsg.spec.atoms import BOOLEAN_ATOMS
from vdsg.spec.weapons import NO_WEAPON


class FoldingZ3Logic:
    """spec's Z3 logic, with connectives over Python constants decided in Python.

    The spec evaluates every case of an order's kind, so over a concrete clause most connectives
    have a Python bool among their arguments. Z3Logic turns each into a solver term; folding them
    first builds the same formula (each rewrite is a Boolean identity) about ten times faster,
    which is what lets intake ask Z3 at all. Non-constant terms go to spec's own Z3Logic.
    """

    name = "z3"

    def __init__(self) -> None:
        self._z3 = z3_logic()

    def true(self) -> bool:
        return True

    def false(self) -> bool:
        return False

    def and_(self, *xs: Any) -> Any:
        if any(x is False for x in xs):
            return False
        rest = [x for x in xs if x is not True]
        return rest[0] if len(rest) == 1 else (self._z3.and_(*rest) if rest else True)

    def or_(self, *xs: Any) -> Any:
        if any(x is True for x in xs):
            return True
        rest = [x for x in xs if x is not False]
        return rest[0] if len(rest) == 1 else (self._z3.or_(*rest) if rest else False)

    def not_(self, x: Any) -> Any:
        return (not x) if isinstance(x, bool) else self._z3.not_(x)

    def ite(self, c: Any, a: Any, b: Any) -> Any:
        if isinstance(c, bool):
            return a if c else b
        if isinstance(a, bool) and isinstance(b, bool):
            return a if a == b else (c if a else self._z3.not_(c))
        return self._z3.ite(c, a, b)

    def cases(self, key: Any, cases: Mapping[Any, Callable[[], Any]], default: Callable[[], Any]) -> Any:
        if isinstance(key, int):  # a concrete clause's kind: the folded chain is that one case
            return cases.get(key, default)()
        result = default()
        for case, value in cases.items():
            result = self.ite(key == case, value(), result)
        return result


FOLD = FoldingZ3Logic()
WEAPON_OR_NONE: tuple[int, ...] = (NO_WEAPON, *(int(w) for w in WEAPONS))


def symbolic_atoms(prefix: str) -> tuple[Atoms, Any]:
    """Any situation (4 free booleans, 11 carried booleans, a weapon or none in hand) and its domain."""
    flags = {name: z3.Bool(f"{prefix}.{name}") for name in BOOLEAN_ATOMS}
    carried = tuple(z3.Bool(f"{prefix}.carried.{w.name.lower()}") for w in WEAPONS)
    in_hand = z3.Int(f"{prefix}.in_hand")
    domain = z3.And(in_hand >= NO_WEAPON, in_hand <= max(WEAPONS))
    return Atoms(carried=carried, in_hand=in_hand, **flags), domain


def concrete_from_model(model: Any, atoms: Atoms) -> Atoms:
    """The concrete situation a model chose for symbolic atoms."""

    def truth(term: Any) -> bool:
        return z3.is_true(model.eval(term, model_completion=True))

    return Atoms(
        carried=tuple(truth(c) for c in atoms.carried),
        in_hand=model.eval(atoms.in_hand, model_completion=True).as_long(),
        **{name: truth(getattr(atoms, name)) for name in BOOLEAN_ATOMS},
    )
