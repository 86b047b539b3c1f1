"""Phrases at speed, for fuzzing a million of them in-process: random derivations of orders.lark
itself, mutations of them, arbitrary text and token salad, from one `random.Random(seed)`.

Hypothesis (vdsg/intake/fuzz.py) explores and shrinks, at some milliseconds a phrase; this draws
a phrase in microseconds, so `vdsg fuzz-orders` and benchmarks/fuzz_orders_million.py can run 10⁶.
Derivations walk the grammar's own rules (the parser's rule table, so nothing here restates the
grammar); each terminal's regular expression is expanded by a small walker over Python's regex
parse tree; case-insensitive words come out in random case.
"""

from __future__ import annotations

import random
import re
from functools import cache

try:  # the regex parse tree: re._parser from Python 3.11, sre_parse before
    from re import _constants as sre_constants, _parser as sre_parse  # type: ignore[attr-defined]
except ImportError:  # pragma: no cover
    import sre_constants  # type: ignore[no-redef]
    import sre_parse  # type: ignore[no-redef]

from .parse import MAX_PHRASE, parser

MAX_DEPTH = 6  # deeper than this, a rule takes its shortest expansion (phrases of a few clauses)
SEPARATORS = (" ", "  ", ", ", ",", "; ", " and ", "\t", "", " , ")
# Characters a mutation or arbitrary text uses: printable ASCII, and the ones intake must refuse
# (controls, Unicode case-folding look-alikes, invisible and line-breaking spaces, lone surrogates).
HOSTILE = ("\x00", "\x07", "\x08", "\x1b", "\x1f", "\r", "\n", "\t", "\x7f", "\x85", "\u00a0", "\u2028",
           "\u2029", "\u200b", "\u202e", "\u0131", "\u017f", "\u212a", "\u2019", "\u2018", "\udcff",
           "\ufeff", "é", "ß", "\U0001f52b")
ASCII = tuple(chr(c) for c in range(0x20, 0x7F))


def _expand(tree, rng: random.Random, ignore_case: bool) -> str:
    out = []
    for op, arg in tree:
        if op is sre_constants.LITERAL:
            ch = chr(arg)
            out.append(ch.swapcase() if ignore_case and ch.isalpha() and rng.random() < 0.3 else ch)
        elif op is sre_constants.NOT_LITERAL:
            out.append(rng.choice([c for c in ASCII if ord(c) != arg]))
        elif op is sre_constants.IN:
            choices = []
            for kind, value in arg:
                if kind is sre_constants.LITERAL:
                    choices.append(chr(value))
                elif kind is sre_constants.RANGE:
                    choices.extend(chr(c) for c in range(value[0], value[1] + 1))
            out.append(rng.choice(choices or [" "]))
        elif op is sre_constants.ANY:
            out.append(rng.choice(ASCII))
        elif op is sre_constants.BRANCH:
            out.append(_expand(rng.choice(arg[1]), rng, ignore_case))
        elif op is sre_constants.SUBPATTERN:
            _, add_flags, _, sub = arg
            out.append(_expand(sub, rng, ignore_case or bool(add_flags & re.IGNORECASE)))
        elif op in (sre_constants.MAX_REPEAT, sre_constants.MIN_REPEAT):
            low, high, sub = arg
            count = rng.randint(low, min(high, low + 2))
            out.extend(_expand(sub, rng, ignore_case) for _ in range(count))
        # ASSERT_NOT (the word boundary _B), AT and the like match no characters
    return "".join(out)


@cache
def _terminal_trees() -> dict[str, tuple]:
    trees = {}
    for terminal in parser().terminals:
        pattern = terminal.pattern
        regexp = pattern.to_regexp()
        flags = re.IGNORECASE if "i" in getattr(pattern, "flags", ()) else 0
        trees[terminal.name] = (sre_parse.parse(regexp, flags), bool(flags))
    return trees


@cache
def _rules() -> dict[str, list[tuple[tuple[str, bool], ...]]]:
    """Rule name -> its expansions, each a tuple of (symbol name, is_terminal)."""
    table: dict[str, list] = {}
    for rule in parser().rules:
        table.setdefault(rule.origin.name, []).append(tuple((s.name, s.is_term) for s in rule.expansion))
    return table


SAMPLES = 64  # spellings drawn per terminal once (case, optional parts, spacing); then only picked


@cache
def _samples() -> dict[str, tuple[str, ...]]:
    rng = random.Random(0)
    table = {name: tuple(_expand(tree, rng, ignore_case) for _ in range(SAMPLES))
             for name, (tree, ignore_case) in _terminal_trees().items()}
    table["_WS"] = (" ",) * 6 + ("  ",) * 2
    return table


def terminal_text(name: str, rng: random.Random) -> str:
    return rng.choice(_samples()[name])


def _derive(symbol: str, rng: random.Random, depth: int, out: list[str]) -> None:
    expansions = _rules()[symbol]
    if depth >= MAX_DEPTH:
        options = [min(expansions, key=lambda e: sum(not t for _, t in e))]
    else:
        options = expansions
    for name, is_terminal in rng.choice(options):
        if is_terminal:
            out.append(terminal_text(name, rng))
        else:
            _derive(name, rng, depth + 1, out)


def grammar_phrase(rng: random.Random, start: str = "start") -> str:
    """One phrase of orders.lark (at most MAX_PHRASE characters): the parser must read it."""
    while True:
        out: list[str] = []
        _derive(start, rng, 0, out)
        text = "".join(out)
        if len(text) <= MAX_PHRASE:
            return text


def mutated(text: str, rng: random.Random) -> str:
    """One to three characters inserted, deleted or replaced."""
    for _ in range(rng.randint(1, 3)):
        at = rng.randint(0, len(text))
        char = rng.choice(HOSTILE) if rng.random() < 0.3 else rng.choice(ASCII)
        kind = rng.randint(0, 2)
        if kind == 0:
            text = text[:at] + char + text[at:]
        elif kind == 1:
            text = text[:at] + text[at + 1:]
        else:
            text = text[:at] + char + text[at + 1:]
    return text


def arbitrary(rng: random.Random) -> str:
    pool = ASCII + HOSTILE
    return "".join(rng.choice(pool) for _ in range(rng.randint(0, 80)))


def salad(rng: random.Random) -> str:
    """Real words of the vocabulary in an order the grammar does not allow, mostly refused."""
    names = [n for n in _terminal_trees() if not n.startswith("_")]
    return "".join(terminal_text(rng.choice(names), rng) + rng.choice(SEPARATORS) for _ in range(rng.randint(1, 8)))


def any_phrase(rng: random.Random) -> str:
    roll = rng.random()
    if roll < 0.4:
        return grammar_phrase(rng, "clause" if rng.random() < 0.5 else "start")
    if roll < 0.7:
        return mutated(grammar_phrase(rng), rng)
    if roll < 0.85:
        return salad(rng)
    if roll < 0.99:
        return arbitrary(rng)
    return grammar_phrase(rng) * rng.randint(20, 200)  # a paste far past the length limit


def session(rng: random.Random) -> list[str]:
    """One to four phrases taken in a row into one set of standing orders."""
    return [any_phrase(rng) for _ in range(rng.randint(1, 4))]
