"""The logic interface the contract is written over: one spec, evaluated in two worlds (docs/design.md §1).

`BOOL` evaluates on Python booleans and numbers inside the runtime; `Z3` builds solver terms inside
proofs/. Spec code never branches on a value it was given (it could be symbolic): it calls `lg.ite`,
and it compares with `==`, `<` and `>`, which mean the same thing on Python integers and on Z3
terms. Scores are compared only with `>` (never `==`): on floating point, Z3's `=` holds for
NaN = NaN where Python's `==` does not.
"""

from __future__ import annotations

from typing import Any, Protocol, Sequence


class Logic(Protocol):
    """The five connectives the spec may use; `lg` is always passed explicitly, never global."""

    name: str

    def true(self) -> Any: ...
    def false(self) -> Any: ...
    def and_(self, *xs: Any) -> Any: ...
    def or_(self, *xs: Any) -> Any: ...
    def not_(self, x: Any) -> Any: ...
    def ite(self, c: Any, a: Any, b: Any) -> Any: ...


class BoolLogic:
    """Concrete evaluation: the runtime's world. Every value is a Python bool, int or float."""

    name = "bool"

    def true(self) -> bool:
        return True

    def false(self) -> bool:
        return False

    def and_(self, *xs: Any) -> bool:
        return all(bool(x) for x in xs)

    def or_(self, *xs: Any) -> bool:
        return any(bool(x) for x in xs)

    def not_(self, x: Any) -> bool:
        return not x

    def ite(self, c: Any, a: Any, b: Any) -> Any:
        return a if c else b


class Z3Logic:
    """Symbolic evaluation: the proofs' world. z3 is imported here and only here in spec/."""

    name = "z3"

    def __init__(self) -> None:
        import z3

        self._z3 = z3

    def true(self) -> Any:
        return self._z3.BoolVal(True)

    def false(self) -> Any:
        return self._z3.BoolVal(False)

    def and_(self, *xs: Any) -> Any:
        return self._z3.And(*xs) if xs else self.true()

    def or_(self, *xs: Any) -> Any:
        return self._z3.Or(*xs) if xs else self.false()

    def not_(self, x: Any) -> Any:
        return self._z3.Not(x)

    def ite(self, c: Any, a: Any, b: Any) -> Any:
        if isinstance(c, bool):  # a concrete condition inside a symbolic evaluation
            return a if c else b
        return self._z3.If(c, a, b)


BOOL = BoolLogic()


def z3_logic() -> Z3Logic:
    """The symbolic backend (built on demand so the runtime's per-decision path never imports z3)."""
    return Z3Logic()


# --- masks: a fixed-length tuple of booleans, one per member of an enum -------------------------

Mask = tuple  # tuple[Bool, ...]; never a Python set, so it can hold symbolic booleans


def meet(lg: Logic, a: Sequence[Any], b: Sequence[Any]) -> Mask:
    """Member-wise conjunction (set intersection)."""
    return tuple(lg.and_(x, y) for x, y in zip(a, b, strict=True))


def join(lg: Logic, a: Sequence[Any], b: Sequence[Any]) -> Mask:
    """Member-wise disjunction (set union)."""
    return tuple(lg.or_(x, y) for x, y in zip(a, b, strict=True))


def is_empty(lg: Logic, a: Sequence[Any]) -> Any:
    """True when no member is set."""
    return lg.not_(lg.or_(*a))


def is_subset(lg: Logic, a: Sequence[Any], b: Sequence[Any]) -> Any:
    """a ⊆ b."""
    return lg.and_(*(lg.or_(lg.not_(x), y) for x, y in zip(a, b, strict=True)))


def pick(lg: Logic, vector: Sequence[Any], index: Any) -> Any:
    """vector[index] for a possibly symbolic index; false when the index is out of range."""
    return lg.or_(*(lg.and_(index == i, v) for i, v in enumerate(vector)))
