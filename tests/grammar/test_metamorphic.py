"""Metamorphic checks of intake: clause order, repetition, case and spacing change nothing, and
"don't use X" is never confused with "only use X", for any weapon and any of its words."""

from __future__ import annotations

import re

from hypothesis import assume, given, settings
from hypothesis import strategies as st

from vdsg.intake import (
    Action,
    ContradictoryError,
    IntakeResult,
    NotStandingError,
    StandingOrders,
    compile_clause,
    compile_phrase,
    parse_phrase,
)
from vdsg.intake.fuzz import any_phrase, valid_clauses, valid_phrases
from vdsg.intake.parse import MAX_PHRASE, parser
from vdsg.spec import Weapon, forbid_weapon, use_only

MODEST = settings(max_examples=100, deadline=None)
SEPARATORS = st.sampled_from([", ", "; ", " and ", ",", " , and "])


def meaning_of(clause_text: str) -> frozenset:
    """A quoted clause, by what it says rather than how it is spelt."""
    clauses = parse_phrase(clause_text).clauses
    return frozenset((c.action, None if c.action == Action.CANCEL_ALL else compile_clause(c)) for c in clauses)


def outcome(result: IntakeResult) -> tuple:
    """What a result means, independent of the words and positions used to say it."""
    if result.ok:
        return ("accepted", tuple((e.id, e.order) for e in result.standing))
    refusal = result.refusal
    if isinstance(refusal, ContradictoryError):
        named = (frozenset(meaning_of(t) for t in c.clauses) for c in refusal.conflicts)
        return (refusal.cause, frozenset(named))
    if isinstance(refusal, NotStandingError):
        return (refusal.cause, frozenset(meaning_of(t) for t in refusal.clauses))
    return (refusal.cause,)


def after(setup: str, text: str) -> IntakeResult:
    standing = StandingOrders()
    standing.intake(setup)
    return standing.intake(text)


@MODEST
@given(valid_phrases(), st.lists(valid_clauses(), min_size=2, max_size=5), SEPARATORS, st.randoms())
def test_clause_order_does_not_matter(setup, clauses, separator, rng):
    shuffled = list(clauses)
    rng.shuffle(shuffled)
    assert outcome(after(setup, separator.join(clauses))) == outcome(after(setup, separator.join(shuffled)))


@MODEST
@given(valid_phrases(), valid_phrases(), st.data())
def test_a_repeated_clause_changes_nothing(setup, text, data):
    clause = data.draw(st.sampled_from(parse_phrase(text).clauses))
    # In front: a phrase may end in `.`, after which nothing can follow.
    repeated = f"{clause.text}, {text}"
    assume(len(repeated) <= MAX_PHRASE)  # past the length limit a phrase is refused whole, as it should be
    assert outcome(after(setup, repeated)) == outcome(after(setup, text))


@MODEST
@given(valid_phrases())
def test_giving_the_same_orders_twice_changes_nothing(text):
    if any(c.action != Action.ORDER for c in parse_phrase(text).clauses):
        return  # a cancellation cannot be repeated: the second time there is nothing to cancel
    standing = StandingOrders()
    first = standing.intake(text)
    second = standing.intake(text)
    assert second.accepted == () and second.cancelled == ()
    assert second.standing == first.standing
    if first.ok:
        assert {e.order for e in second.repeated} == set(compile_phrase(parse_phrase(text)))


def flip_ascii_case(text: str, flips: list[bool]) -> str:
    # Only ASCII letters: some Unicode letters change length when their case changes.
    return "".join(
        (c.swapcase() if c.isascii() and c.isalpha() and flips[i % len(flips)] else c) for i, c in enumerate(text)
    )


@MODEST
@given(any_phrase(), st.lists(st.booleans(), min_size=1, max_size=16))
def test_case_does_not_matter(text, flips):
    flipped = flip_ascii_case(text, flips)
    plain, other = StandingOrders().intake(text), StandingOrders().intake(flipped)
    assert outcome(plain) == outcome(other)
    if not plain.ok:
        assert getattr(plain.refusal, "column", None) == getattr(other.refusal, "column", None)


@MODEST
@given(valid_phrases(), st.lists(st.sampled_from([" ", "  ", "   "]), min_size=1))
def test_spacing_does_not_matter(text, spaces):
    # Runs of spaces only: a tab, a line break or a Unicode space is refused with its column
    # (tests/frontdoor/test_intake_front_door.py), whatever the phrase around it.
    runs = iter(spaces * (len(text) + 1))
    respaced = re.sub(r" +", lambda _: next(runs), text)
    assert outcome(StandingOrders().intake(text)) == outcome(StandingOrders().intake(respaced))


# --- never confuse "don't use X" with "only use X" ----------------------------------------------


def weapon_words() -> st.SearchStrategy[tuple[Weapon, str]]:
    """Every word of the grammar for every weapon, in any case and spacing its terminal allows."""
    pairs = sorted(
        {(Weapon[r.alias.upper()], r.expansion[0].name) for r in parser().rules if r.origin.name == "weapon"}
    )
    patterns = {t.name: t.pattern.to_regexp() for t in parser().terminals}
    return st.sampled_from(pairs).flatmap(
        lambda pair: st.from_regex(re.compile(patterns[pair[1]]), fullmatch=True).map(lambda w: (pair[0], w))
    )


FORBID_FORMS = ("don't use {}", "do not use {}", "never use {}", "stop using {}", "DON’T USE {}", "dont use {}")
ONLY_FORMS = ("only use {}", "use only {}", "use {} only", "{} only", "only {}")


@settings(max_examples=200, deadline=None)
@given(weapon_words(), st.sampled_from(["", "the ", "your ", "The "]))
def test_dont_use_and_only_use_are_never_confused(weapon_word, determiner):
    weapon, word = weapon_word
    named = determiner + word
    for form in FORBID_FORMS:
        assert compile_phrase(parse_phrase(form.format(named))) == [forbid_weapon(weapon)], form
    for form in ONLY_FORMS:
        assert compile_phrase(parse_phrase(form.format(named))) == [use_only(weapon)], form
    assert compile_phrase(parse_phrase(f"no {word}")) == [forbid_weapon(weapon)]
