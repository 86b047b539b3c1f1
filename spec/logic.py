"""The logic interface the contract is written over: one spec, evaluated in two worlds (docs/design.md §1).

`BOOL` evaluates on Python booleans and numbers inside the runtime; `Z3` builds solver terms inside
proofs/. Spec code never branches on a value it was given (it could be symbolic): it calls `lg.ite`
(or `lg.cases`, a chain of them on one key), and it compares with `==`, `<` and `>`, which mean the same thing on Python integers and on Z3
terms. Scores are compared only with `>` (never `==`): on floating point, Z3's `=` holds for
NaN = NaN where Python's `==` does not.
"""

from __future__ import annotations

from typing import Any, Callable, Mapping, Protocol, Sequence


class Logic(Protocol):
    """The connectives the spec may use; `lg` is always passed explicitly, never global.

    `cases(key, cases, default)` is the value of the case whose key equals `key` (else `default`),
    each value a thunk: `ite(key == k1, v1(), ite(key == k2, v2(), ... default()))`. Concrete
    evaluation computes only the case that holds; symbolic evaluation builds the whole chain.
    """

    name: str

    def true(self) -> Any: ...
    def false(self) -> Any: ...
    def and_(self, *xs: Any) -> Any: ...
    def or_(self, *xs: Any) -> Any: ...
    def not_(self, x: Any) -> Any: ...
    def ite(self, c: Any, a: Any, b: Any) -> Any: ...
    def cases(self, key: Any, cases: Mapping[Any, Callable[[], Any]], default: Callable[[], Any]) -> Any: ...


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

    def cases(self, key: Any, cases: Mapping[Any, Callable[[], Any]], default: Callable[[], Any]) -> Any:
        # The keys are distinct members of one enum, so at most one equals `key`: the chain of
        # ite's has that case's value, and only that one needs computing.
        return cases.get(key, default)()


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

    def cases(self, key: Any, cases: Mapping[Any, Callable[[], Any]], default: Callable[[], Any]) -> Any:
        if isinstance(key, int):  # a concrete key: every condition of the chain is a Python bool,
            return cases.get(key, default)()  # so the chain's term is that one case's term
        result = default()
        for case, value in cases.items():
            result = self.ite(key == case, value(), result)
        return result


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
