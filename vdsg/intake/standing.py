"""The standing orders: what the operator has ordered and not withdrawn, with their text and ids.

`StandingOrders.intake(text)` is the whole of order intake: parse, compile, contradiction check
against the phrase itself and against the orders already standing, then apply, all or nothing.
The two halves can be taken apart in time, and the phrase is still parsed once: `hear(text)` parses
it when it is typed (a phrase the grammar cannot read is refused at once), and
`StandingOrders.take(heard)` applies it at the next decision boundary.
The runtime reads `orders` (a tuple of spec Orders, in id order) at each decision; nothing here
runs per decision, and the tuple changes only when a phrase is accepted.

Rules, each kept by a test in tests/grammar/:
  * a phrase is obeyed whole or refused whole; a refusal changes nothing;
  * clauses are a set: their order in the phrase does not matter, a repeated clause (or a synonym
    of a standing one) changes nothing and keeps the standing order's id;
  * `cancel X` withdraws the standing order X (refused when X is not standing); `cancel all`
    withdraws every standing order not given again in the same phrase; a phrase may not both
    give and cancel the same order.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Iterable

from vdsg.spec import Order, Weapon, describe, weapon_name

from .compile import compile_clause
from .conflicts import Conflict, ConflictOracle, canonical_key, conflict_oracle
from .parse import Action, Clause, Phrase, parse_phrase
from .refusals import (
    AmbiguousError,
    CharacterError,
    ContradictoryError,
    ExcludedByOrderError,
    Exclusion,
    IntakeRefusal,
    NamedConflict,
    NotStandingError,
    TooLongError,
    WeaponMissingError,
)


@dataclass(frozen=True)
class StandingOrder:
    """One standing order: its id (1, 2, ... per StandingOrders), the spec Order and the words used."""

    id: int
    order: Order
    text: str

    @property
    def canonical(self) -> str:
        """The spec's own phrase for the order (`only use the shotgun` for `the ssg only`)."""
        return describe(self.order)

    def label(self) -> str:
        return f"#{self.id} `{self.text}`"

    def to_json(self) -> dict[str, Any]:
        return {"id": self.id, "text": self.text, "order": self.canonical}


@dataclass(frozen=True)
class IntakeResult:
    """What one phrase did: orders accepted, orders already standing, orders cancelled, or a refusal.

    `standing` is the whole standing set after the phrase (unchanged when refused).
    """

    text: str
    accepted: tuple[StandingOrder, ...] = ()
    repeated: tuple[StandingOrder, ...] = ()
    cancelled: tuple[StandingOrder, ...] = ()
    refusal: IntakeRefusal | None = None
    standing: tuple[StandingOrder, ...] = ()
    phrase: Phrase | None = None

    @property
    def ok(self) -> bool:
        return self.refusal is None

    @property
    def orders(self) -> tuple[Order, ...]:
        return tuple(s.order for s in self.standing)

    def sentences(self) -> list[str]:
        """One line per effect, for a console."""
        if self.refusal is not None:
            return [f"refused, {self.refusal}"]
        lines = [f"accepted {s.label()}" for s in self.accepted]
        lines += [f"already standing {s.label()}" for s in self.repeated]
        lines += [f"cancelled {s.label()}" for s in self.cancelled]
        return lines or ["nothing to change"]

    def to_json(self) -> dict[str, Any]:
        return {
            "text": self.text,
            "accepted": [s.to_json() for s in self.accepted],
            "repeated": [s.to_json() for s in self.repeated],
            "cancelled": [s.to_json() for s in self.cancelled],
            "refusal": None if self.refusal is None else self.refusal.to_json(),
            "standing": [s.to_json() for s in self.standing],
        }


    def verdicts(self) -> list[tuple[str, str, tuple[StandingOrder, ...]]]:
        """The phrase's effects as the record's intake lines name them: (verdict, detail, orders).

        `refused` with the refusal's words; else `accepted` (new orders), `accepted` / `already
        standing` (orders given again), `cancelled`, in that order; `accepted` / `nothing to change`
        when the phrase changed nothing.
        """
        if self.refusal is not None:
            return [("refused", str(self.refusal), ())]
        out = []
        if self.accepted:
            out.append(("accepted", "", self.accepted))
        if self.repeated:
            out.append(("accepted", "already standing", self.repeated))
        if self.cancelled:
            out.append(("cancelled", "", self.cancelled))
        return out or [("accepted", "nothing to change", ())]


@dataclass(frozen=True)
class Heard:
    """A phrase as typed, parsed once: its clauses, or the refusal of a phrase the grammar cannot read."""

    text: str
    phrase: Phrase | None = None
    refusal: IntakeRefusal | None = None


def hear(text: str) -> Heard:
    """Parse a phrase now, so an unreadable one is answered at once; `StandingOrders.take` applies it later."""
    try:
        return Heard(text, phrase=parse_phrase(text))
    except (CharacterError, TooLongError) as refusal:
        # Kept as the refusal quotes it: escaped, and only the start of a phrase too long to read.
        return Heard(refusal.text, refusal=refusal)
    except IntakeRefusal as refusal:
        return Heard(text, refusal=refusal)


class StandingOrders:
    """The operator's standing orders; intake takes a fraction of a millisecond (no Z3 runs).

    For docs/design.md's "orders apply at a decision boundary": call `preview(text)` when the text is typed
    (the refusal, if any, is answered at once) and `intake(text)` at the start of the next decision;
    the outcome is the same unless another phrase was taken in between.
    """

    def __init__(self, oracle: ConflictOracle | None = None, arsenal: Arsenal | None = None) -> None:
        """`arsenal`: the weapons of the engine the orders are for (None: every weapon of the spec);
        a clause naming a weapon outside it is refused."""
        self._oracle = oracle
        self.arsenal = arsenal
        self._entries: tuple[StandingOrder, ...] = ()
        self._orders: tuple[Order, ...] = ()
        self._next_id = 1

    @property
    def entries(self) -> tuple[StandingOrder, ...]:
        return self._entries

    @property
    def orders(self) -> tuple[Order, ...]:
        """The spec orders the runtime conjoins at each decision, in id order (kept, not rebuilt)."""
        return self._orders

    def __len__(self) -> int:
        return len(self._entries)

    def oracle(self) -> ConflictOracle:
        if self._oracle is None:
            self._oracle = conflict_oracle()
        return self._oracle

    def preview(self, text: str | Heard) -> IntakeResult:
        """What `intake(text)` would do now, without changing anything."""
        heard = text if isinstance(text, Heard) else hear(text)
        if heard.phrase is None:
            return IntakeResult(heard.text, refusal=heard.refusal, standing=self._entries)
        return _decide(self._entries, self._next_id, heard.phrase, self.oracle(), self.arsenal)

    def intake(self, text: str) -> IntakeResult:
        """Take one phrase: apply it whole when accepted; when refused, nothing changes."""
        return self.take(hear(text))

    def take(self, heard: Heard) -> IntakeResult:
        """Apply a phrase already heard (parsed when it was typed); when refused, nothing changes."""
        return self._apply(self.preview(heard))

    def cancel(self, order_id: int) -> IntakeResult:
        """Withdraw one standing order by id."""
        text = f"cancel #{order_id}"
        kept = tuple(e for e in self._entries if e.id != order_id)
        if len(kept) == len(self._entries):
            return IntakeResult(text, refusal=NotStandingError(text, (f"#{order_id}",)), standing=self._entries)
        gone = tuple(e for e in self._entries if e.id == order_id)
        return self._apply(IntakeResult(text, cancelled=gone, standing=kept))

    def cancel_all(self) -> IntakeResult:
        """Withdraw every standing order."""
        return self._apply(IntakeResult("cancel all", cancelled=self._entries, standing=()))

    def _apply(self, result: IntakeResult) -> IntakeResult:
        if result.ok:
            self._entries = result.standing
            self._orders = result.orders
            self._next_id = max([self._next_id - 1, *(e.id for e in result.standing)]) + 1
        return result


# --- the decision, a pure function of the standing set and the phrase --------------------------


@dataclass(frozen=True)
class Arsenal:
    """The weapons one engine has, by the spec's names, and the engine's name for a refusal."""

    engine: str
    weapons: frozenset[Weapon]

    def names(self) -> tuple[str, ...]:
        return tuple(weapon_name(w) for w in sorted(self.weapons))


def _decide(entries: tuple[StandingOrder, ...], next_id: int, phrase: Phrase, oracle: ConflictOracle,
            arsenal: Arsenal | None = None) -> IntakeResult:
    def refuse(refusal: IntakeRefusal) -> IntakeResult:
        return IntakeResult(phrase.text, refusal=refusal, standing=entries, phrase=phrase)

    for clause in phrase.clauses:
        if arsenal is not None and clause.weapon is not None and clause.weapon not in arsenal.weapons:
            return refuse(WeaponMissingError(phrase.text, clause.text, weapon_name(clause.weapon),
                                             arsenal.engine, arsenal.names()))
    # "cancel hold position and never retreat": an English reader cancels both, so a phrase that
    # joins a cancellation and an order with `and` is refused rather than read one way; where the
    # clauses stand does not matter (clauses are a set), and `,` or `;` still sequence them.
    cancels, orders = phrase.with_action(Action.CANCEL), phrase.with_action(Action.ORDER)
    joins = [phrase.text[a.end:b.start].strip(" ,;").lower() for a, b in zip(phrase.clauses, phrase.clauses[1:])]
    if cancels and orders and "and" in joins:
        return refuse(AmbiguousError(phrase.text, cancels[0].text, orders[0].text))
    given = [(c, compile_clause(c)) for c in phrase.with_action(Action.ORDER)]
    withdrawn = [(c, compile_clause(c)) for c in phrase.with_action(Action.CANCEL)]
    cancel_all = bool(phrase.with_action(Action.CANCEL_ALL))

    given_orders = {o for _, o in given}
    both = [c.text for c, o in given + withdrawn if o in given_orders & {w for _, w in withdrawn}]
    if both:
        both_ways = NamedConflict(tuple(both), "a phrase cannot both give and cancel an order")
        return refuse(ContradictoryError(phrase.text, (both_ways,)))
    standing_orders = {e.order for e in entries}
    missing = tuple(dict.fromkeys(c.order_text for c, o in withdrawn if o not in standing_orders))
    if missing:
        return refuse(NotStandingError(phrase.text, missing))
    own = oracle.conflicts_among(given_orders)
    if own:
        return refuse(ContradictoryError(phrase.text, tuple(_named(c, given) for c in own)))
    cancelled_orders = {o for _, o in withdrawn}
    kept = tuple(
        e for e in entries if e.order in given_orders or (not cancel_all and e.order not in cancelled_orders)
    )
    # INVARIANT: the standing set can be met, so every conflict here involves a new clause.
    clash = oracle.conflicts_among({e.order for e in kept} | given_orders)
    if clash:
        return refuse(ExcludedByOrderError(phrase.text, tuple(_exclusion(c, given, kept) for c in clash)))
    return _accepted(entries, next_id, phrase, given, kept)


def _accepted(
    entries: tuple[StandingOrder, ...],
    next_id: int,
    phrase: Phrase,
    given: list[tuple[Clause, Order]],
    kept: tuple[StandingOrder, ...],
) -> IntakeResult:
    kept_orders = {e.order for e in kept}
    first_text = {}
    for clause, order in given:
        first_text.setdefault(order, clause.text)
    # New ids follow the canonical order of clauses, so a permuted phrase numbers them the same.
    fresh = [o for o in sorted(first_text, key=canonical_key) if o not in kept_orders]
    accepted = tuple(StandingOrder(next_id + i, o, first_text[o]) for i, o in enumerate(fresh))
    return IntakeResult(
        phrase.text,
        accepted=accepted,
        repeated=tuple(e for e in kept if e.order in first_text),
        cancelled=tuple(e for e in entries if e not in kept),
        standing=kept + accepted,
        phrase=phrase,
    )


def _texts(conflict: Conflict, given: Iterable[tuple[Clause, Order]]) -> tuple[str, ...]:
    return tuple(dict.fromkeys(c.text for c, o in given if o in conflict.orders))


def _named(conflict: Conflict, given: list[tuple[Clause, Order]]) -> NamedConflict:
    return NamedConflict(_texts(conflict, given), conflict.reason.value)


def _exclusion(conflict: Conflict, given: list[tuple[Clause, Order]], kept: tuple[StandingOrder, ...]) -> Exclusion:
    standing = tuple((e.id, e.text) for e in kept if e.order in conflict.orders)
    return Exclusion(_texts(conflict, given), standing, conflict.reason.value)

