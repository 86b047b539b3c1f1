"""Why order intake refused a phrase: one IntakeError subclass per cause, never one generic "refused".

A refusal is decided once, at intake, from the text and the standing orders; it never depends on the
situation. Whether a standing order is in force at a decision is a different question, answered by
the runtime's receipts (spec.receipts: `in force` or `refused: not applicable now ...`). A cancelled
order is neither: it was withdrawn. Keeping the three apart is docs/design.md's "one field, one meaning".
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Any

from vdsg.errors import IntakeError


class Cause(Enum):
    UNPARSEABLE = "unparseable"
    CONTRADICTORY = "contradictory"
    EXCLUDED = "excluded by an order"
    NOT_STANDING = "nothing to cancel"
    WEAPON_MISSING = "a weapon the engine lacks"
    AMBIGUOUS = "ambiguous"


def quoted(texts: tuple[str, ...] | list[str]) -> str:
    """`a`, `b` and `c`."""
    marked = [f"`{t}`" for t in texts]
    if not marked:
        return "the standing orders"
    return marked[0] if len(marked) == 1 else ", ".join(marked[:-1]) + " and " + marked[-1]


class IntakeRefusal(IntakeError):
    """A phrase refused whole: nothing in it was obeyed and the standing orders did not change."""

    cause: Cause

    def __init__(self, text: str, detail: str, where: str = "") -> None:
        super().__init__(f"{self.cause.value}{where}: {detail}")
        self.text = text
        self.detail = detail

    def to_json(self) -> dict[str, Any]:
        return {"cause": self.cause.name.lower(), "message": str(self), "text": self.text}


class UnparseableError(IntakeRefusal):
    """Text outside the vocabulary: where (1-based column) and what the grammar expected there."""

    cause = Cause.UNPARSEABLE

    def __init__(self, text: str, column: int, found: str | None, expected: tuple[str, ...]) -> None:
        self.column = column
        self.found = found
        self.expected = expected
        if not text.strip():
            problem = "the order is empty"
        elif found is None:
            problem = "the order ends too early"
        else:
            problem = f"`{found}` is not understood here"
        super().__init__(text, f"{problem}; expected {_either(expected)}", where=f" at column {column}")

    def to_json(self) -> dict[str, Any]:
        return {**super().to_json(), "column": self.column, "found": self.found, "expected": list(self.expected)}


@dataclass(frozen=True)
class NamedConflict:
    """Clauses of one phrase, as written, that no situation can meet together, and why."""

    clauses: tuple[str, ...]
    reason: str

    def sentence(self) -> str:
        together = " together" if len(self.clauses) > 1 else ""
        return f"{quoted(self.clauses)} can never be met{together}: {self.reason}"

    def to_json(self) -> dict[str, Any]:
        return {"clauses": list(self.clauses), "reason": self.reason}


class ContradictoryError(IntakeRefusal):
    """A phrase whose own clauses conflict; each conflict names exactly the clauses in it."""

    cause = Cause.CONTRADICTORY

    def __init__(self, text: str, conflicts: tuple[NamedConflict, ...]) -> None:
        self.conflicts = conflicts
        super().__init__(text, "; ".join(c.sentence() for c in conflicts))

    def to_json(self) -> dict[str, Any]:
        return {**super().to_json(), "conflicts": [c.to_json() for c in self.conflicts]}


@dataclass(frozen=True)
class Exclusion:
    """New clauses that cannot be met together with these standing orders (id, text), and why."""

    clauses: tuple[str, ...]
    standing: tuple[tuple[int, str], ...]
    reason: str

    def sentence(self) -> str:
        orders = " and ".join(f"standing order #{i} `{t}`" for i, t in self.standing)
        return f"{quoted(self.clauses)} cannot be met together with {orders}: {self.reason}"


class ExcludedByOrderError(IntakeRefusal):
    """A phrase that is consistent on its own but conflicts with orders already standing."""

    cause = Cause.EXCLUDED

    def __init__(self, text: str, exclusions: tuple[Exclusion, ...]) -> None:
        self.exclusions = exclusions
        super().__init__(text, "; ".join(e.sentence() for e in exclusions) + "; cancel the standing order first")

    @property
    def standing_ids(self) -> tuple[int, ...]:
        return tuple(sorted({i for e in self.exclusions for i, _ in e.standing}))

    def to_json(self) -> dict[str, Any]:
        return {
            **super().to_json(),
            "exclusions": [
                {
                    "clauses": list(e.clauses),
                    "standing": [{"id": i, "text": t} for i, t in e.standing],
                    "reason": e.reason,
                }
                for e in self.exclusions
            ],
        }


class NotStandingError(IntakeRefusal):
    """A cancellation naming an order that is not standing."""

    cause = Cause.NOT_STANDING

    def __init__(self, text: str, clauses: tuple[str, ...]) -> None:
        self.clauses = clauses
        verb = "is not a standing order" if len(clauses) == 1 else "are not standing orders"
        super().__init__(text, f"{quoted(clauses)} {verb}")

    def to_json(self) -> dict[str, Any]:
        return {**super().to_json(), "clauses": list(self.clauses)}


def _either(options: tuple[str, ...]) -> str:
    if not options:
        return "nothing more"
    return options[0] if len(options) == 1 else ", ".join(options[:-1]) + " or " + options[-1]


class CharacterError(UnparseableError):
    """A character orders are never written in (only ASCII and the typographic apostrophe are):
    its column and the character shown as a visible escape. The refusal keeps the phrase with
    every such character escaped, so a record never holds a control character or a lone surrogate."""

    def __init__(self, text: str, column: int, found: str) -> None:
        self.column = column
        self.found = found
        self.expected = ()
        IntakeRefusal.__init__(
            self, text,
            f"`{found}` is not a character orders are written in (ASCII letters, digits, spaces, "
            f"punctuation and `’`)",
            where=f" at column {column}",
        )


class TooLongError(UnparseableError):
    """A phrase longer than the limit; the refusal quotes only its start."""

    def __init__(self, start: str, length: int, limit: int) -> None:
        self.column = limit + 1
        self.found = None
        self.expected = ()
        self.length = length
        IntakeRefusal.__init__(
            self, start, f"the order is {length} characters long, more than {limit}; it starts `{start}…`",
            where=f" at column {limit + 1}",
        )

    def to_json(self) -> dict[str, Any]:
        return {**super().to_json(), "length": self.length}


class WeaponMissingError(IntakeRefusal):
    """A clause naming a weapon the engine the orders are for does not have."""

    cause = Cause.WEAPON_MISSING

    def __init__(self, text: str, clause: str, weapon: str, engine: str, arsenal: tuple[str, ...]) -> None:
        self.clause = clause
        self.weapon = weapon
        super().__init__(text, f"`{clause}` names the {weapon}, which {engine} does not have "
                               f"(its weapons: {', '.join(arsenal)})")

    def to_json(self) -> dict[str, Any]:
        return {**super().to_json(), "clause": self.clause, "weapon": self.weapon}


class AmbiguousError(IntakeRefusal):
    """A phrase two readers could take two ways; it is refused rather than guessed."""

    cause = Cause.AMBIGUOUS

    def __init__(self, text: str, cancel: str, order: str) -> None:
        self.cancel = cancel
        self.order = order
        super().__init__(
            text,
            f"`{cancel}` and `{order}` are joined by `and`, so `{order}` could be one more order to cancel "
            f"or a new order; say `cancel {order}` to cancel it too, or give `{order}` as a phrase of its own",
        )
