"""Orders at the wheel of the real engine (issue 3): hold fire, only the shotgun, hold position, audit.

Each test plays a short episode of embedded Freedoom E1M1 at skill 3 (tens to about a hundred
decisions) behind a witness (tests/doom/helpers.py) that keeps every command as the engine
received it, so what is checked is what reached ViZDoom, not only what the record says.
"""

from __future__ import annotations

import io
import math

import pytest

from vdsg.audit import audit
from vdsg.console import Console
from vdsg.spec import TRANSLATION, Button

from .helpers import flip_one_byte, play_witnessed, receipt_of, short_config

pytestmark = pytest.mark.engine


@pytest.fixture(scope="module")
def hold_fire(tmp_path_factory):
    """One short episode under `hold fire`, shared by the hold-fire and audit tests."""
    return play_witnessed(short_config(["hold fire"]), tmp_path_factory.mktemp("hold_fire") / "record.jsonl")


# --- hold fire -------------------------------------------------------------------------------------


def test_hold_fire_no_trigger_reaches_the_engine_and_no_damage_is_dealt(hold_fire):
    rows = hold_fire.decisions()
    assert sum(r["atoms"]["enemy_in_view"] for r in rows) >= 10  # enemies were there to be shot at
    assert hold_fire.witness.presses(Button.TRIGGER) == []
    assert all("trigger" not in r["masked"]["pressed"] for r in rows)
    assert all(r["goal"] != "ATTACK" for r in rows)
    assert all(receipt_of(r, "hold fire")["status"] == "in force" for r in rows)
    assert hold_fire.summary["trigger_decisions"] == 0
    assert hold_fire.summary["damage_dealt"] == 0 and hold_fire.summary["shots_on_target"] == 0


def test_without_the_order_the_same_episode_does_fire(tmp_path):
    """The control: same map, skill and seed, no order; the pilot chooses ATTACK and pulls the trigger.

    (Whether a shot lands is not the point here: at this seed the first target is a Zombieman about
    18 m away and 100 map units below the pilot, and the record shows no hit on it.)
    """
    played = play_witnessed(short_config(), tmp_path / "record.jsonl")
    assert any(r["goal"] == "ATTACK" for r in played.decisions())
    assert len(played.witness.presses(Button.TRIGGER)) >= 5


# --- only use the shotgun --------------------------------------------------------------------------

GIVE_BEFORE = 20  # `give shotgun` is sent just before decision 20's command runs


def test_only_the_shotgun_refused_until_given_then_in_force_and_selected(tmp_path):
    order = "only use the shotgun"
    text = io.StringIO()
    played = play_witnessed(short_config([order], timeout_s=6.0), tmp_path / "record.jsonl",
                            console_at={GIVE_BEFORE: "give shotgun"}, console=Console("text", text))
    rows = played.decisions()
    units = played.witness.units
    before, after = rows[:GIVE_BEFORE + 1], rows[GIVE_BEFORE + 1:]

    assert all("shotgun" not in r["atoms"]["carried"] for r in before)
    assert {receipt_of(r, order)["status"] for r in before} == {"refused"}
    assert receipt_of(rows[0], order)["reason"] == "no shotgun carried"
    assert all(not any(c.pressed[Button.SELECT_1:Button.SELECT_7 + 1])
               for c in played.witness.sent[:GIVE_BEFORE + 1])  # a refused order changes no button

    first = after[0]  # the first decision made after the give
    assert "shotgun" in first["atoms"]["carried"]
    assert receipt_of(first, order)["status"] == "in force"
    assert all(receipt_of(r, order)["status"] == "in force" for r in after)
    assert played.witness.sent[first["n"]].pressed[Button.SELECT_3]  # SELECT_3 reached the engine

    # Lowering one weapon and raising the next takes DOOM well under a second of game time.
    within = first["n"] + math.ceil(units.tics_per_second / units.tics_per_decision)
    slots = [s.selected_weapon for s in played.witness.seen[first["n"]:within + 1]]
    assert 3 in slots
    switched = first["n"] + slots.index(3)
    assert all(s.selected_weapon == 3 for s in played.witness.seen[switched:-1])
    assert not played.witness.presses(Button.SELECT_2)  # the pistol is never asked for again

    console = text.getvalue()
    assert f"order `{order}` refused: no shotgun carried" in console
    assert f"order `{order}` in force" in console


# --- hold position ---------------------------------------------------------------------------------

HOLD_FROM = 20  # the pilot explores first, so it is moving when the order arrives


def test_hold_position_no_translation_reaches_the_engine_and_the_pose_settles(tmp_path):
    played = play_witnessed(short_config(timeout_s=8.0), tmp_path / "record.jsonl",
                            submit_at={HOLD_FROM: "hold position"})
    witness, units = played.witness, played.witness.units
    moving = [k for b in TRANSLATION for k in witness.presses(b)]
    assert moving and min(moving) < HOLD_FROM  # it was walking before the order
    assert max(moving) < HOLD_FROM  # and no translation button reached the engine after it
    rows = played.decisions()
    assert all(receipt_of(r, "hold position")["status"] == "in force" for r in rows[HOLD_FROM:])
    assert {r["goal"] for r in rows[HOLD_FROM:]} <= {"ATTACK", "SEARCH"}
    assert played.summary["damage_taken"] == 0  # no hit: nothing but momentum could move it

    # DOOM's friction leaves ~3 % of a walking speed after one second; past that the pose is still.
    settle = HOLD_FROM + math.ceil(units.tics_per_second / units.tics_per_decision)
    still = witness.seen[settle:]
    assert len(still) > 10
    drift = max(math.hypot(s.x - still[0].x, s.y - still[0].y) for s in still)
    assert drift < units.player_radius / 4


# --- audit -----------------------------------------------------------------------------------------


def test_the_audit_passes_on_a_real_record(hold_fire):
    report = audit(hold_fire.record)
    assert report.passed, report.problem
    assert report.has_summary
    assert report.decisions == hold_fire.summary["decisions"] > 50


@pytest.mark.parametrize("line_number", [3, 40, 77])
def test_one_byte_changed_fails_the_audit_at_that_line(hold_fire, tmp_path, line_number):
    edited = flip_one_byte(hold_fire.record, tmp_path / "edited.jsonl", line_number)
    report = audit(edited)
    assert not report.passed
    assert report.first_bad_line == line_number
