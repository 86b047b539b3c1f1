"""Refusals: unknown text refused with its column, never partially obeyed; each cause named apart."""

from __future__ import annotations

import pytest
from hypothesis import given, settings

from vdsg.errors import IntakeError
from vdsg.intake import (
    Cause,
    ContradictoryError,
    ExcludedByOrderError,
    NotStandingError,
    StandingOrders,
    UnparseableError,
    parse_phrase,
)
from vdsg.intake.fuzz import FuzzCounts, arbitrary_text, check_phrase, check_session, mutated_phrases, sessions

MODEST = settings(max_examples=100, deadline=None)

# (text, 1-based column of the refusal, the word quoted there or None for "ends too early")
UNPARSEABLE = [
    ("donotattack", 1, "donotattack"),
    ("holdfire", 1, "holdfire"),
    ("dontfire", 1, "dontfire"),
    ("hold fire,onlyattack", 11, "onlyattack"),
    ("onlyuse the shotgun", 1, "onlyuse"),
    ("don't fire unless fired upon", 12, "unless"),
    ("hold fire now", 11, "now"),
    ("only use the shotgun please", 22, "please"),
    ("never retreat!!", 15, "!"),
    ("don't jump", 7, "jump"),
    ("don't dance around", 7, "dance"),
    ("never", 6, None),
    ("don't", 6, None),
    ("don't ", 7, None),
    ("hold fire,", 11, None),
    ("only use the shotgn", 14, "shotgn"),
    ("only use the fired", 14, "fired"),
    ("hold fire and", 14, None),
    ("nothing", 1, "nothing"),
    ("fire", 1, "fire"),
    ("don't fighting", 7, "fighting"),
    ("stop attack", 6, "attack"),
    ("no the shotgun", 4, "the"),
    ("use the shotgun", 16, None),
    ("cancel", 7, None),
    ("cancel cancel all", 8, "cancel"),
    ("hold    fire;;", 14, ";"),
    ("", 1, None),
    ("   ", 4, None),
]


@pytest.mark.parametrize(("text", "column", "found"), UNPARSEABLE)
def test_unknown_text_is_refused_with_its_column(text, column, found):
    with pytest.raises(UnparseableError) as caught:
        parse_phrase(text)
    refusal = caught.value
    assert (refusal.column, refusal.found) == (column, found)
    assert refusal.expected, "a refusal says what was expected"
    assert f"column {column}" in str(refusal) and str(refusal).startswith("unparseable")
    assert isinstance(refusal, IntakeError)


@pytest.mark.parametrize(("text", "column", "found"), UNPARSEABLE)
def test_refused_text_is_not_partially_obeyed(text, column, found):
    standing = StandingOrders()
    standing.intake("never explore")
    before = standing.entries
    result = standing.intake(text)
    assert result.refusal is not None and result.refusal.cause == Cause.UNPARSEABLE
    assert result.accepted == () and result.cancelled == ()
    assert standing.entries == before


def test_expected_words_are_plain():
    with pytest.raises(UnparseableError) as caught:
        parse_phrase("hold")
    assert caught.value.expected == ("`fire`", "`ground`", "`position`", "`still`", "`your`")
    with pytest.raises(UnparseableError) as caught:
        parse_phrase("don't fire unless")
    assert caught.value.expected == ("`,`", "`;`", "`and`", "the end of the order")
    with pytest.raises(UnparseableError) as caught:
        parse_phrase("only use the")
    assert caught.value.expected[0].startswith("a weapon (fist, chainsaw")


# --- contradictions, exclusions, cancellations --------------------------------------------------


@pytest.mark.parametrize(
    ("text", "named"),
    [
        ("only use the shotgun, don't use the shotgun", [{"only use the shotgun", "don't use the shotgun"}]),
        ("only attack, never attack", [{"only attack", "never attack"}]),
        ("hold position, only attack, never attack", [{"only attack", "never attack"}]),
        ("the ssg only and only use the pistol; never retreat", [{"the ssg only", "only use the pistol"}]),
        ("hold fire and only engage", [{"hold fire", "only engage"}]),
        ("hold fire, don't shoot, only attack", [{"hold fire", "don't shoot", "only attack"}]),
        ("stand still, hold fire, stop searching", [{"stand still", "hold fire", "stop searching"}]),
        ("only use the shotgun, no super shotgun", [{"only use the shotgun", "no super shotgun"}]),
        (
            "only heal, only dodge, never explore",
            [{"only heal", "only dodge"}],
        ),
        ("hold fire, cancel hold fire", [{"hold fire", "cancel hold fire"}]),
    ],
)
def test_contradictions_name_exactly_the_clauses_that_conflict(text, named):
    result = StandingOrders().intake(text)
    assert isinstance(result.refusal, ContradictoryError), result.sentences()
    assert [set(c.clauses) for c in result.refusal.conflicts] == named
    assert all(c.reason for c in result.refusal.conflicts)


def test_every_conflict_of_a_phrase_is_named():
    result = StandingOrders().intake("only attack, never attack, only use the bfg, no bfg")
    assert {frozenset(c.clauses) for c in result.refusal.conflicts} == {
        frozenset({"only attack", "never attack"}),
        frozenset({"only use the bfg", "no bfg"}),
    }


def test_a_new_phrase_excluded_by_a_standing_order_names_it():
    standing = StandingOrders()
    standing.intake("hold fire, never retreat")
    standing.intake("only use the pistol")
    result = standing.intake("only attack, only use the shotgun")
    assert isinstance(result.refusal, ExcludedByOrderError)
    assert result.refusal.standing_ids == (1, 3)
    pairs = {(frozenset(e.clauses), e.standing) for e in result.refusal.exclusions}
    assert pairs == {
        (frozenset({"only attack"}), ((1, "hold fire"),)),
        (frozenset({"only use the shotgun"}), ((3, "only use the pistol"),)),
    }
    assert [e.order for e in standing.entries] == [e.order for e in result.standing]


def test_cancelling_first_lets_the_excluded_order_in():
    standing = StandingOrders()
    standing.intake("hold fire")
    assert standing.intake("cancel don't shoot, only attack").ok
    assert [e.text for e in standing.entries] == ["only attack"]


def test_cancelling_what_does_not_stand_is_its_own_refusal():
    standing = StandingOrders()
    standing.intake("hold fire")
    result = standing.intake("cancel never retreat, cancel hold fire")
    assert isinstance(result.refusal, NotStandingError)
    assert result.refusal.clauses == ("never retreat",)
    assert [e.text for e in standing.entries] == ["hold fire"]
    assert isinstance(standing.cancel(99).refusal, NotStandingError)


def test_causes_are_distinct():
    standing = StandingOrders()
    standing.intake("hold fire")
    causes = {
        standing.intake(text).refusal.cause
        for text in ("hold fire unless", "only attack, never attack", "only attack", "cancel never retreat")
    }
    assert causes == {Cause.UNPARSEABLE, Cause.CONTRADICTORY, Cause.EXCLUDED, Cause.NOT_STANDING}


def test_refusal_json_carries_the_cause_and_details():
    document = StandingOrders().intake("hold fire unless").refusal.to_json()
    assert document["cause"] == "unparseable" and document["column"] == 11 and document["found"] == "unless"


# --- nothing crashes ---------------------------------------------------------------------------


@MODEST
@given(arbitrary_text())
def test_arbitrary_text_is_accepted_with_a_meaning_or_refused_with_a_reason(text):
    check_phrase(StandingOrders(), text)


@MODEST
@given(mutated_phrases())
def test_mutated_phrases_are_accepted_with_a_meaning_or_refused_with_a_reason(text):
    check_phrase(StandingOrders(), text)


@MODEST
@given(sessions())
def test_sessions_never_crash(texts):
    counts = FuzzCounts()
    check_session(texts, counts)
    assert counts.crashes == 0, counts.first_crash
