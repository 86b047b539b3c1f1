"""Plain words for the grammar's terminals, so a refusal says what was expected as a person would.

The naming rules are written down in grammar/orders.lark: W_* is a weapon, G_* a goal, GI_* a goal
in its -ing form, and any other word terminal is spelt as its name in lower case, except the few
listed in SPELLINGS.
"""

from __future__ import annotations

from functools import cache
from typing import Iterable

from vdsg.spec import GOALS, WEAPONS, weapon_name

SPELLINGS: dict[str, str] = {
    "DONT": "`don't`",
    "ALL_ORDERS": "`all orders`",
    "_COMMA": "`,`",
    "_SEMICOLON": "`;`",
    "_AND": "`and`",
}
END = "the end of the order"
END_TERMINALS = frozenset({"$END", "_END_MARK"})
WHITESPACE = "_WS"

WEAPON_WORDS = "a weapon (" + ", ".join(weapon_name(w) for w in WEAPONS) + " or a synonym)"
GOAL_WORDS = "a goal (" + ", ".join(g.name.lower() for g in GOALS) + " or a synonym)"
GOAL_ING_WORDS = (
    "a goal in its -ing form (healing, dodging, retreating, attacking, searching, resupplying, exploring or a synonym)"
)

CATEGORIES: tuple[tuple[str, str], ...] = (("GI_", GOAL_ING_WORDS), ("G_", GOAL_WORDS), ("W_", WEAPON_WORDS))


def spelling(terminal: str) -> str:
    """How a single-word terminal is written, in backticks (`hold`, `don't`, `,`)."""
    return SPELLINGS.get(terminal, f"`{terminal.lower().replace('_', ' ')}`")


def describe_expected(terminals: Iterable[str]) -> tuple[str, ...]:
    """The distinct plain-word descriptions of some terminals: words, then kinds of word, then ends."""
    return _describe(frozenset(terminals))


@cache
def _describe(terminals: frozenset[str]) -> tuple[str, ...]:
    names = set(terminals) - {WHITESPACE}
    words: set[str] = set()
    kinds: list[str] = []
    for name in names - END_TERMINALS:
        category = next((words_ for prefix, words_ in CATEGORIES if name.startswith(prefix)), None)
        if category is None:
            words.add(spelling(name))
        elif category not in kinds:
            kinds.append(category)
    separators = [w for w in (spelling("_COMMA"), spelling("_SEMICOLON"), spelling("_AND")) if w in words]
    plain = sorted(words - set(separators))
    ordered_kinds = [c for _, c in CATEGORIES[::-1] if c in kinds]
    ending = [END] if names & END_TERMINALS else []
    return tuple(plain + ordered_kinds + separators + ending)
