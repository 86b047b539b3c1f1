"""Operator text -> Phrase: the Lark parse of grammar/orders.lark; a refusal carries column and expected.

The parser is LALR with Lark's contextual lexer over the closed vocabulary of orders.lark: it either
reads the whole text as clauses or raises UnparseableError at the first character it cannot place.
It never skips, repairs or guesses, so a phrase is obeyed whole or not at all.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from enum import Enum
from functools import cache

import lark
from lark import Token, Tree

from vdsg.grammar import grammar_text
from vdsg.spec import Goal, Weapon

from vdsg.errors import printable

from .refusals import CharacterError, TooLongError, UnparseableError
from .words import WHITESPACE, describe_expected

# The rule names of orders.lark that are clauses, each named after its spec.orders constructor.
ORDER_FORMS: tuple[str, ...] = ("hold_fire", "hold_position", "use_only", "forbid_weapon", "only_goal", "forbid_goal")
GOAL_NAMES = {g.name.lower(): g for g in Goal}
WEAPON_NAMES = {w.name.lower(): w for w in Weapon}

# The longest phrase intake reads, in characters (the longest phrase the grammar's own examples
# need is under 100); a longer one is refused whole, quoting only its start.
MAX_PHRASE = 200
QUOTED_START = 40
# Orders are written in printable ASCII and the typographic apostrophe, nothing else: Unicode case
# folding would otherwise read `ſtop` as `stop` or a Kelvin sign as `k`, and `\s` would read a
# control character, a no-break space or a line separator as a space.
TYPOGRAPHIC_APOSTROPHE = "’"
_OUTSIDE = re.compile(r"[^\x20-\x7e’]")

# What a refusal quotes as the word it could not read: a run of word characters, or one character.
_WORD_AT = re.compile(r"[\w'’-]+|\S")


class Action(Enum):
    ORDER = "order"
    CANCEL = "cancel"
    CANCEL_ALL = "cancel all"


@dataclass(frozen=True)
class Clause:
    """One clause of a phrase with its source span (0-based, end exclusive) in the phrase text.

    form is the spec.orders constructor the clause names (for ORDER and CANCEL), with its goal or
    weapon; order_text is the part that names the order (`hold fire` in `cancel hold fire`).
    """

    action: Action
    form: str | None
    goal: Goal | None
    weapon: Weapon | None
    text: str
    order_text: str
    start: int
    end: int

    @property
    def column(self) -> int:
        """1-based column of the clause's first character."""
        return self.start + 1


@dataclass(frozen=True)
class Phrase:
    """Everything one line of operator text says, clause by clause, in the order written."""

    text: str
    clauses: tuple[Clause, ...]

    def with_action(self, action: Action) -> tuple[Clause, ...]:
        return tuple(c for c in self.clauses if c.action == action)


@cache
def parser() -> lark.Lark:
    """The one parser, built once per process from the packaged grammar."""
    built = lark.Lark(grammar_text(), parser="lalr", lexer="contextual", propagate_positions=True)
    _compile_scanners(built)
    return built


def _compile_scanners(built: lark.Lark) -> None:
    """Compile every parser state's scanner now (about 60 ms) instead of at its first use.

    Lark builds a state's regular expression the first time the lexer is in that state, which made
    the first phrase through each state cost up to 15 ms. This reaches into Lark's ContextualLexer;
    if its internals ever change, the getattr defaults make this a no-op and only the first parses
    are slower.
    """
    lexer = getattr(getattr(built, "parser", None), "lexer", None)
    states = getattr(lexer, "lexers", {})
    for state_lexer in (*states.values(), getattr(lexer, "root_lexer", None)):
        getattr(state_lexer, "scanner", None)


def parse_phrase(text: str) -> Phrase:
    """Parse a whole phrase, or raise UnparseableError (column, what was found, what was expected)."""
    if not isinstance(text, str):
        raise TypeError("an order phrase is a string")
    check_characters(text)
    try:
        tree = parser().parse(text)
    except lark.UnexpectedInput as exc:
        raise _unparseable(text, exc) from None
    return Phrase(text, tuple(_clause(text, node) for node in tree.children if isinstance(node, Tree)))


def check_characters(text: str) -> None:
    """Refuse a phrase longer than MAX_PHRASE, or holding a character outside printable ASCII and `’`.

    The refusal's text has every such character escaped (printable), so neither the console nor a
    record ever receives a control character or a lone surrogate from an order."""
    if len(text) > MAX_PHRASE:
        raise TooLongError(printable(text[:QUOTED_START]), len(text), MAX_PHRASE)
    bad = _OUTSIDE.search(text)
    if bad is not None:
        raise CharacterError(printable(text), bad.start() + 1, printable(bad.group(0)))


# --- from the tree to clauses ------------------------------------------------------------------


def _clause(text: str, node: Tree) -> Clause:
    start, end = node.meta.start_pos, node.meta.end_pos
    whole = text[start:end]
    if node.data == "cancel_all":
        return Clause(Action.CANCEL_ALL, None, None, None, whole, whole, start, end)
    if node.data == "cancel":
        inner = next(child for child in node.children if isinstance(child, Tree))
        named = text[inner.meta.start_pos : inner.meta.end_pos]
        return Clause(Action.CANCEL, str(inner.data), _goal(inner), _weapon(inner), whole, named, start, end)
    if node.data not in ORDER_FORMS:
        raise ValueError(f"orders.lark has a clause `{node.data}` that intake does not know")
    return Clause(Action.ORDER, str(node.data), _goal(node), _weapon(node), whole, whole, start, end)


def _named(node: Tree, names: dict) -> object | None:
    for sub in node.iter_subtrees():
        if sub.data in names:
            return names[sub.data]
    return None


def _goal(node: Tree) -> Goal | None:
    return _named(node, GOAL_NAMES)  # type: ignore[return-value]


def _weapon(node: Tree) -> Weapon | None:
    return _named(node, WEAPON_NAMES)  # type: ignore[return-value]


# --- refusals ----------------------------------------------------------------------------------


def _unparseable(text: str, exc: lark.UnexpectedInput) -> UnparseableError:
    if isinstance(exc, lark.UnexpectedToken) and exc.token.type == "$END":
        position, found = len(text), None
    elif isinstance(exc, lark.UnexpectedToken):
        position, found = exc.token.start_pos, str(exc.token)
    else:
        position = exc.pos_in_stream
        match = _WORD_AT.match(text, position)
        found = match.group(0) if match else text[position:position + 1]
    # Columns count characters of the whole text (not Lark's per-line columns): phrases are one line.
    return UnparseableError(text, position + 1, found, describe_expected(_expected_terminals(exc)))


def _expected_terminals(exc: lark.UnexpectedInput) -> set[str]:
    """What the parser could have taken here; where a space fits, also what may follow the space."""
    state = getattr(exc, "interactive_parser", None)
    if state is None:  # not raised by the LALR parser itself: fall back to Lark's own list
        return set(getattr(exc, "expected", None) or getattr(exc, "allowed", None) or ())
    stack = getattr(getattr(state, "parser_state", None), "state_stack", None)
    key = tuple(stack) if stack is not None else None
    known = _EXPECTED.get(key) if key is not None else None
    if known is not None:
        return set(known)
    here = set(state.accepts())
    if WHITESPACE in here:
        after_space = state.copy()
        after_space.feed_token(Token(WHITESPACE, " "))
        here |= set(after_space.accepts())
    if key is not None and len(_EXPECTED) < _EXPECTED_MAX:
        _EXPECTED[key] = frozenset(here)
    return here


# What the parser accepts depends only on its LALR state stack, and asking (Lark's `accepts`, one
# trial parse per terminal) costs milliseconds, so each stack's answer is kept: refusals stay as
# informative and cost microseconds once seen (the stacks a phrase can reach are few).
_EXPECTED: dict[tuple, frozenset[str]] = {}
_EXPECTED_MAX = 4096
