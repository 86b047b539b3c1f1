"""Order intake: operator text -> spec orders, or a refusal that names its cause (docs/design.md §2).

The public surface, re-exported from the modules that own it:

    parse_phrase(text) -> Phrase              parse.py     clauses with source spans, or UnparseableError
    compile_clause(clause) -> Order           compile.py   through spec.orders constructors only
    compile_phrase(phrase) -> list[Order]     compile.py   one Order per ORDER clause
    StandingOrders().intake(text)             standing.py  -> IntakeResult (accepted / repeated /
                                                           cancelled, or refusal); .orders for the spec
    hear(text) -> Heard; StandingOrders().take(heard)       the same, parsed when typed and applied
                                                           later (the referee's decision boundary)
    preflight_orders(texts) -> StandingOrders preflight.py command-line orders, refused before a run
    conflict_oracle().conflicts_among(orders) conflicts.py the minimal conflicting clause sets
    explain(order) -> Meaning                 meaning.py   goals, buttons, weapon, precondition in words

Refusals (refusals.py) are IntakeError subclasses, one per cause: UnparseableError,
ContradictoryError, ExcludedByOrderError, NotStandingError. Z3 is imported only by the modules that
ask it (conflicts, meaning, symbolic), and only when a question needs it.
"""

from .compile import compile_clause, compile_phrase
from .conflicts import UNIVERSE, Conflict, ConflictTable, Reason, conflict_oracle
from .meaning import Condition, Meaning, When, explain
from .parse import Action, Clause, Phrase, parse_phrase
from .refusals import (
    AmbiguousError,
    Cause,
    CharacterError,
    ContradictoryError,
    ExcludedByOrderError,
    Exclusion,
    IntakeRefusal,
    NamedConflict,
    NotStandingError,
    TooLongError,
    UnparseableError,
    WeaponMissingError,
)
from .preflight import preflight_orders
from .standing import Arsenal, Heard, IntakeResult, StandingOrder, StandingOrders, hear

__all__ = [
    "UNIVERSE",
    "Arsenal",
    "Action",
    "AmbiguousError",
    "CharacterError",
    "TooLongError",
    "WeaponMissingError",
    "Cause",
    "Clause",
    "Condition",
    "Conflict",
    "ConflictTable",
    "ContradictoryError",
    "ExcludedByOrderError",
    "Exclusion",
    "Heard",
    "IntakeRefusal",
    "IntakeResult",
    "Meaning",
    "NamedConflict",
    "NotStandingError",
    "Phrase",
    "Reason",
    "StandingOrder",
    "StandingOrders",
    "UnparseableError",
    "When",
    "compile_clause",
    "compile_phrase",
    "conflict_oracle",
    "explain",
    "hear",
    "parse_phrase",
    "preflight_orders",
]
