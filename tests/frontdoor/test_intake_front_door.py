"""Intake's front door: the engine's own weapons, `attack only`, no ambiguous cancel, only ASCII and
`’`, a length limit, nothing that could be stored as a lone surrogate."""

from __future__ import annotations

import pytest

from vdsg.cli import main
from vdsg.intake import (
    AmbiguousError,
    Cause,
    CharacterError,
    StandingOrders,
    TooLongError,
    WeaponMissingError,
    compile_phrase,
    parse_phrase,
)
from vdsg.intake.parse import MAX_PHRASE
from vdsg.session import arsenal_of
from vdsg.spec import Weapon


def _on(engine: str) -> StandingOrders:
    return StandingOrders(arsenal=arsenal_of(engine))


@pytest.mark.parametrize("engine, text, weapon", [
    ("doom", "only use the knife", "knife"),
    ("doom", "don't use the machine gun", "machine gun"),
    ("doom", "mp40 only", "machine gun"),
    ("wolf", "only use the bfg", "bfg"),
    ("wolf", "never use the shotgun", "shotgun"),
    ("wolf", "no plasma", "plasma rifle"),
])
def test_a_weapon_the_engine_lacks_is_refused_with_the_engine_s_weapons(engine, text, weapon):
    result = _on(engine).intake(text)
    assert isinstance(result.refusal, WeaponMissingError) and result.refusal.cause is Cause.WEAPON_MISSING
    assert f"names the {weapon}, which" in str(result.refusal) and "its weapons:" in str(result.refusal)


@pytest.mark.parametrize("engine, text", [
    ("doom", "only use the shotgun"), ("doom", "don't use the chainsaw"), ("doom", "only use the fist"),
    ("wolf", "only use the knife"), ("wolf", "don't use the machine gun"), ("wolf", "chaingun only"),
])
def test_the_engine_s_own_weapons_are_taken(engine, text):
    assert _on(engine).intake(text).ok


def test_the_doom_machine_gun_no_longer_removes_the_shotgun_slot():
    assert _on("doom").intake("don't use the machine gun").standing == ()


def test_play_refuses_a_weapon_of_the_other_engine_before_starting(capsys, monkeypatch):
    from vdsg import session

    monkeypatch.setattr(session, "build_engine", lambda *_: pytest.fail("engine started"))
    assert main(["play", "--order", "only use the knife"]) == 2
    assert "which DOOM does not have" in capsys.readouterr().err
    assert main(["play", "--engine", "wolf", "--order", "only use the bfg"]) == 2
    assert "which Wolfenstein 3D does not have" in capsys.readouterr().err


@pytest.mark.parametrize("text, same_as", [
    ("attack only", "only attack"), ("explore only", "only explore"), ("Heal only.", "only heal"),
    ("shotgun only", "only use the shotgun"),
])
def test_goal_only_is_taken_like_weapon_only(text, same_as):
    assert compile_phrase(parse_phrase(text)) == compile_phrase(parse_phrase(same_as))
    assert StandingOrders().intake(text).ok


@pytest.mark.parametrize("text", [
    "cancel hold position and never retreat",
    "cancel hold position , and never retreat",
    "cancel hold fire and only attack",
])
def test_a_cancel_followed_by_and_an_order_is_refused_as_ambiguous(text):
    standing = StandingOrders()
    assert standing.intake("hold position").ok and standing.intake("hold fire").ok
    before = standing.entries
    result = standing.intake(text)
    assert isinstance(result.refusal, AmbiguousError) and result.refusal.cause is Cause.AMBIGUOUS
    assert standing.entries == before  # nothing cancelled, nothing given


def test_two_cancels_and_a_cancel_then_a_new_phrase_still_work():
    standing = StandingOrders()
    assert standing.intake("hold position, never retreat").ok
    assert standing.intake("cancel hold position and cancel never retreat").ok
    assert standing.entries == ()


@pytest.mark.parametrize("text, column, shown", [
    ("hold f\u0131re", 7, "\u0131"),        # dotless i: folds to `i` under Unicode case-insensitivity
    ("\u017ftop \u017fhooting", 1, "\u017f"),  # long s
    ("only use the \u212anife", 14, "\u212a"),  # Kelvin sign
    ("hold\x1ffire", 5, "\\x1f"),
    ("hold\u00a0fire", 5, "\\xa0"),
    ("hold\u2028fire", 5, "\\u2028"),
    ("hold\rfire", 5, "\\r"),
    ("hold\tfire", 5, "\\t"),
    ("hold fire\x1b[2J", 10, "\\x1b"),
    ("hold \udcff fire", 6, "\\udcff"),   # an invalid byte, as surrogateescape decodes it
])
def test_characters_outside_ascii_and_the_apostrophe_are_refused_with_the_column(text, column, shown):
    result = StandingOrders().intake(text)
    assert isinstance(result.refusal, CharacterError)
    assert result.refusal.column == column and f"`{shown}` is not a character orders are written in" in str(result.refusal)
    assert result.text.isprintable() and "\udcff" not in result.text  # kept escaped
    result.text.encode("utf-8")  # never a lone surrogate


def test_the_typographic_apostrophe_is_taken():
    assert StandingOrders().intake("don\u2019t move").ok


def test_a_phrase_past_the_length_limit_is_refused_quoting_only_its_start():
    text = "hold fire, " * 100_000  # a 1.1 MB paste
    result = StandingOrders().intake(text)
    assert isinstance(result.refusal, TooLongError)
    message = str(result.refusal)
    assert f"more than {MAX_PHRASE}" in message and len(message) < 200 and len(result.text) < 100


def test_a_phrase_at_the_length_limit_is_read():
    text = "hold fire" + " " * (MAX_PHRASE - 9)
    assert len(text) == MAX_PHRASE
    result = StandingOrders().intake(text)
    assert result.ok, result.refusal
