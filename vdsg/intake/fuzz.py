"""Phrase fuzzing, shared by tests/grammar/ and `vdsg fuzz-orders`: strategies and the one check.

Phrases come from four sources: the grammar itself (hypothesis.extra.lark.from_lark, so every one
must be accepted or refused only for a contradiction), valid phrases with characters inserted,
deleted or replaced, arbitrary text, and "token salad" (real words of the vocabulary in an order
the grammar does not allow). `check_session` takes a few phrases into one StandingOrders and
checks what every outcome must satisfy; anything else it meets is a crash.

Hypothesis is a test extra, not a runtime dependency: importing this module needs it installed.
"""

from __future__ import annotations

import re
import traceback
from collections import Counter
from dataclasses import dataclass, field
from typing import Any, Callable

from hypothesis import HealthCheck, Phase, given, seed, settings
from hypothesis import strategies as st
from hypothesis.extra.lark import from_lark

from vdsg.spec import BOOL, WEAPONS, Atoms, applicable, members, narrow

from .meaning import explain
from .parse import parser
from .refusals import Cause, IntakeRefusal
from .standing import StandingOrders

SEPARATORS = (" ", "  ", ", ", ",", "; ", " and ", "\t", "")


# --- strategies --------------------------------------------------------------------------------


def _from_grammar(start: str) -> st.SearchStrategy[str]:
    # Whitespace is mostly one plain space (so failures read easily) and otherwise anything `\s+`
    # matches, exotic Unicode spaces included.
    spaces = st.one_of(st.just(" "), st.from_regex(re.compile(r"\s+"), fullmatch=True))
    return from_lark(parser(), start=start, explicit={"_WS": spaces})


def valid_phrases() -> st.SearchStrategy[str]:
    """Phrases generated from orders.lark itself; the parser must read every one."""
    return _from_grammar("start")


def valid_clauses() -> st.SearchStrategy[str]:
    """Single clauses generated from orders.lark (its `clause` rule)."""
    return _from_grammar("clause")


def _terminal_words() -> st.SearchStrategy[str]:
    words = [
        st.from_regex(re.compile(t.pattern.to_regexp()), fullmatch=True)
        for t in parser().terminals
        if not t.name.startswith("_")
    ]
    return st.one_of(words)


def token_salad() -> st.SearchStrategy[str]:
    """Real words of the vocabulary, in any order, with any separators (mostly refused)."""
    piece = st.tuples(_terminal_words(), st.sampled_from(SEPARATORS)).map("".join)
    return st.lists(piece, min_size=1, max_size=8).map("".join)


def _mutate(text: str, edits: list[tuple[int, int, str]]) -> str:
    for kind, where, char in edits:
        at = where % (len(text) + 1)
        if kind == 0:
            text = text[:at] + char + text[at:]
        elif kind == 1:
            text = text[:at] + text[at + 1 :]
        else:
            text = text[:at] + char + text[at + 1 :]
    return text


def mutated_phrases() -> st.SearchStrategy[str]:
    """Valid phrases with one to three characters inserted, deleted or replaced."""
    edit = st.tuples(st.integers(0, 2), st.integers(0, 10_000), st.characters(codec="utf-8"))
    return st.builds(_mutate, valid_phrases(), st.lists(edit, min_size=1, max_size=3))


def arbitrary_text() -> st.SearchStrategy[str]:
    return st.text(max_size=80)


def any_phrase() -> st.SearchStrategy[str]:
    return st.one_of(valid_phrases(), mutated_phrases(), arbitrary_text(), token_salad())


def sessions() -> st.SearchStrategy[list[str]]:
    """One to four phrases taken in a row; single clauses are frequent so that later phrases are
    often excluded by, repeat or cancel earlier ones."""
    return st.lists(st.one_of(valid_clauses(), any_phrase()), min_size=1, max_size=4)


def atoms_strategy() -> st.SearchStrategy[Atoms]:
    """Any concrete situation (a small local strategy; tests/strategies.py has the shared one)."""
    flag = st.booleans()
    return st.builds(
        Atoms,
        enemy_in_view=flag,
        health_in_view=flag,
        resupply_on_radar=flag,
        ground_behind=flag,
        carried=st.tuples(*(flag for _ in WEAPONS)),
        in_hand=st.sampled_from((-1, *(int(w) for w in WEAPONS))),
    )


# --- the check ---------------------------------------------------------------------------------

# Situations every accepted order set is narrowed in: each atom alone, and each weapon in hand.
PROBE_SITUATIONS: tuple[Atoms, ...] = tuple(
    Atoms(
        enemy_in_view=bool(i & 1),
        health_in_view=bool(i & 2),
        resupply_on_radar=bool(i & 4),
        ground_behind=bool(i & 8),
        carried=tuple(bool((i + int(w)) % 2) for w in WEAPONS),
        in_hand=(-1, *(int(w) for w in WEAPONS))[i % (len(WEAPONS) + 1)],
    )
    for i in range(16)
)


class FuzzViolation(Exception):
    """An outcome that breaks an intake rule (counted as a crash)."""


@dataclass
class FuzzCounts:
    sessions: int = 0
    phrases: int = 0
    accepted: int = 0
    refused: Counter = field(default_factory=Counter)
    crashes: int = 0
    first_crash: str | None = None

    @property
    def contradictions(self) -> int:
        return self.refused[Cause.CONTRADICTORY] + self.refused[Cause.EXCLUDED]

    def to_json(self) -> dict[str, Any]:
        return {
            "sessions": self.sessions,
            "phrases": self.phrases,
            "accepted": self.accepted,
            "refused": sum(self.refused.values()),
            "refused_by_cause": {c.name.lower(): self.refused[c] for c in Cause},
            "contradictions": self.contradictions,
            "crashes": self.crashes,
            "first_crash": self.first_crash,
        }


def check_phrase(standing: StandingOrders, text: str) -> Cause | None:
    """Take one phrase; return its refusal cause (None when accepted), or raise FuzzViolation."""
    before = standing.entries
    result = standing.intake(text)
    if result.refusal is not None:
        if not isinstance(result.refusal, IntakeRefusal) or not str(result.refusal):
            raise FuzzViolation(f"refusal of {text!r} gives no reason")
        if standing.entries != before:
            raise FuzzViolation(f"refused {text!r} changed the standing orders")
        return result.refusal.cause
    if not standing.oracle().conflicts_among(standing.orders) == ():
        raise FuzzViolation(f"accepted {text!r} left a contradictory standing set")
    for order in standing.orders:
        if not explain(order).precondition:
            raise FuzzViolation(f"accepted {text!r} has an order without a meaning")
    for atoms in PROBE_SITUATIONS:
        if not members(narrow(BOOL, atoms, standing.orders)) <= members(applicable(BOOL, atoms)):
            raise FuzzViolation(f"accepted {text!r} widened A(s) at {atoms}")
    return None


def check_session(texts: list[str], counts: FuzzCounts) -> None:
    """Take phrases in a row into fresh standing orders, counting outcomes; never raises."""
    counts.sessions += 1
    standing = StandingOrders()
    for text in texts:
        counts.phrases += 1
        try:
            cause = check_phrase(standing, text)
        except Exception:  # noqa: BLE001 - a crash of any kind is what is being counted
            counts.crashes += 1
            if counts.first_crash is None:
                counts.first_crash = f"{text!r}: {traceback.format_exc(limit=3).strip().splitlines()[-1]}"
            continue
        if cause is None:
            counts.accepted += 1
        else:
            counts.refused[cause] += 1


def run_fuzz(examples: int, seed_value: int, on_session: Callable[[], None] | None = None) -> FuzzCounts:
    """Hypothesis-driven sessions, `examples` of them, reproducible from `seed_value`; `on_session`
    is called after each one (a progress bar)."""
    counts = FuzzCounts()

    @seed(seed_value)
    @settings(
        max_examples=examples,
        database=None,
        deadline=None,
        phases=(Phase.generate,),
        suppress_health_check=list(HealthCheck),
    )
    @given(sessions())
    def fuzz(texts: list[str]) -> None:
        check_session(texts, counts)
        if on_session is not None:
            on_session()

    fuzz()
    return counts


__all__ = [
    "FuzzCounts",
    "any_phrase",
    "arbitrary_text",
    "atoms_strategy",
    "check_phrase",
    "check_session",
    "mutated_phrases",
    "run_fuzz",
    "sessions",
    "token_salad",
    "valid_clauses",
    "valid_phrases",
]
