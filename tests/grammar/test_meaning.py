"""What `vdsg orders` says an order means agrees with the spec, evaluated concretely, everywhere."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.intake import UNIVERSE, When, explain
from vdsg.spec import BOOL, BUTTONS, GOALS, Button, Goal, Weapon, hold_fire, names_weapon, permits, removes, use_only
from vdsg.spec.orders import precondition_words
from vdsg.spec.weapons import NO_WEAPON

from tests.strategies import atoms


@settings(max_examples=200, deadline=None)
@given(st.sampled_from(UNIVERSE), atoms())
def test_every_statement_holds_in_every_situation(order, situation):
    meaning = explain(order)
    permitted = permits(BOOL, order, situation)
    for goal, condition in meaning.goals:
        said = condition.holds(situation)
        assert said is None or said == bool(permitted[Goal[goal]]), (meaning.canonical, goal, condition)
    removed = removes(BOOL, order, situation)
    listed = dict(meaning.buttons_removed)
    for button in BUTTONS:
        condition = listed.get(button.name.lower())
        said = False if condition is None else condition.holds(situation)
        assert said is None or said == bool(removed[button]), (meaning.canonical, button, condition)


def test_weapon_and_precondition_come_from_the_spec():
    for order in UNIVERSE:
        meaning = explain(order)
        named = names_weapon(BOOL, order)
        assert meaning.weapon == (None if named == NO_WEAPON else Weapon(named).name.lower().replace("_", " "))
        assert meaning.precondition == precondition_words(order)


def test_dependence_on_the_weapon_in_hand_is_spelt_out():
    shotgun = explain(use_only(Weapon.SHOTGUN))
    attack = dict(shotgun.goals)["ATTACK"]
    assert attack.when == When.IN_HAND and attack.hands == (Weapon.SHOTGUN,)
    assert "ATTACK (only with the shotgun in hand)" in shotgun.lines()[0]
    assert dict(shotgun.buttons_removed)["trigger"].when == When.NOT_IN_HAND


def test_hold_fire_removes_attack_and_the_trigger_only():
    meaning = explain(hold_fire())
    assert meaning.goals_removed == ("ATTACK",)
    assert [b for b, _ in meaning.buttons_removed] == [Button.TRIGGER.name.lower()]
    assert len(meaning.goals) == len(GOALS)
