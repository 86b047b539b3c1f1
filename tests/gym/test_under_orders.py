"""The Gymnasium wrapper: a random policy under "hold fire" and "hold position" on two of ViZDoom's
registered environments. No button an order in force removes reaches the game (what the game
receives is captured at `make_action`), `info["action_mask"]` is the mask's own verdict on each
action, orders given mid-episode bind from the next step, and the record audits."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from vdsg.audit import audit
from vdsg.doom.gymnasium_wrapper import ACTS_AS, UnderOrders, make_under_orders
from vdsg.errors import EngineError, IntakeError
from vdsg.spec import Button
from vdsg.spec.buttons import TRANSLATION

pytestmark = pytest.mark.engine

STEPS = 200
REMOVES = {"hold fire": {Button.TRIGGER}, "hold position": set(TRANSLATION)}


class CapturingGame:
    """Stands in for the wrapped DoomGame: passes every call on, and keeps what make_action receives."""

    def __init__(self, game) -> None:
        self._game = game
        self.received: list[list[float]] = []

    def make_action(self, action, tics=1):
        self.received.append([float(x) for x in action])
        return self._game.make_action(action, tics)

    def __getattr__(self, name):
        return getattr(self._game, name)


def wrapped(env_id: str, orders, record: Path) -> tuple[UnderOrders, CapturingGame]:
    env = make_under_orders(env_id, orders=orders, record=record)
    capture = CapturingGame(env.unwrapped.game)
    env.unwrapped.game = capture
    return env, capture


def reaching(env: UnderOrders, action) -> set[Button]:
    """The contract buttons one game action vector acts as."""
    names = [b.name for b in env.game.get_available_buttons()]
    return {b for name, x in zip(names, action) if x != 0 for b in ACTS_AS[name]}


@pytest.mark.parametrize("env_id", ["VizdoomBasic-v1", "VizdoomDeathmatch-v1"])
@pytest.mark.parametrize("order", ["hold fire", "hold position"])
def test_a_random_policy_under_an_order_sends_no_removed_button(env_id, order, tmp_path) -> None:
    record = tmp_path / "record.jsonl"
    env, capture = wrapped(env_id, [order], record)
    env.action_space.seed(7)
    try:
        _, info = env.reset(seed=7)
        removed_tried = 0
        for _ in range(STEPS):
            action = env.action_space.sample()
            mask = info["action_mask"]
            binary = action["binary"] if isinstance(action, dict) else action
            rows = env.unwrapped.button_map
            asked = {b for name, on in zip(env.binaries, rows[int(binary)]) if on for b in ACTS_AS[name]}
            # the mask says no exactly when the action asks for a button the order removes
            assert bool(mask[int(binary)]) == (not asked & REMOVES[order])
            removed_tried += not mask[int(binary)]
            _, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                _, info = env.reset()
    finally:
        env.close()
    assert removed_tried > 0  # the random policy did ask for removed buttons
    assert len(capture.received) == STEPS
    leaked = [a for a in capture.received if reaching(env, a) & REMOVES[order]]
    assert leaked == []
    report = audit(record)
    assert report.passed and report.has_summary, report.sentence()
    assert report.actions == STEPS and report.decisions == 0


def test_an_order_given_mid_episode_binds_from_the_next_step_and_a_cancel_lifts_it(tmp_path) -> None:
    record = tmp_path / "record.jsonl"
    env, capture = wrapped("VizdoomBasic-v1", [], record)
    attack = next(i for i, row in enumerate(env.unwrapped.button_map)
                  if [n for n, on in zip(env.binaries, row) if on] == ["ATTACK"])
    try:
        env.reset(seed=3)
        env.step(attack)
        env.order("hold fire")
        assert not env.action_masks()[attack]
        _, _, _, _, info = env.step(attack)
        assert not info["action_mask"][attack]
        assert info["vdsg"]["removed"] == ["trigger"] and info["vdsg"]["sent"] == []
        env.cancel("hold fire")
        _, _, _, _, info = env.step(attack)
        assert info["vdsg"]["sent"] == ["ATTACK"] and info["action_mask"][attack]
    finally:
        env.close()
    fired = [bool(reaching(env, a) & {Button.TRIGGER}) for a in capture.received]
    assert fired == [True, False, True]
    report = audit(record)
    assert report.passed, report.sentence()
    assert report.events >= 3  # the start of the episode, the order and its cancellation


def test_an_unreadable_order_is_refused_before_anything_starts() -> None:
    with pytest.raises(IntakeError):
        make_under_orders("VizdoomBasic-v1", orders=["hold your horses"])


def test_an_unknown_environment_is_one_line() -> None:
    with pytest.raises(EngineError, match="no Gymnasium environment `VizdoomNoSuch-v1`"):
        make_under_orders("VizdoomNoSuch-v1")


def test_the_audit_catches_a_sent_button_the_mask_removed(tmp_path) -> None:
    record = tmp_path / "record.jsonl"
    env = make_under_orders("VizdoomBasic-v1", orders=["hold fire"], record=record)
    try:
        env.reset(seed=1)
        for _ in range(3):
            env.step(0)
    finally:
        env.close()
    from vdsg.tamper import load, save

    # The forger rewrites the chain too (every later `prev`), so only the replay can catch the step.
    lines = load(record)
    number = next(i for i, l in enumerate(lines) if l["type"] == "action")
    lines[number]["sent"], lines[number]["sent_as"] = ["ATTACK"], ["trigger"]
    forged = tmp_path / "forged.jsonl"
    save(forged, lines)
    report = audit(forged)
    assert not report.passed and report.first_bad_line == number + 1, report.sentence()
    assert "did not leave reached the engine" in report.problem


def test_the_wrapper_record_is_replayed_like_a_referee_record(tmp_path) -> None:
    from vdsg.tamper import load, save

    record = tmp_path / "record.jsonl"
    env = make_under_orders("VizdoomBasic-v1", orders=["hold fire"], record=record)
    try:
        env.reset(seed=2)
        for _ in range(3):
            env.step(0)
    finally:
        env.close()
    lines = load(record)
    assert [l["type"] for l in lines[:2]] == ["header", "intake"] and lines[1]["source"] == "header"
    summary = lines[-1]
    assert summary["type"] == "summary" and summary["outcome"] == "closed"
    assert summary["decisions"] == 0 and summary["actions"] == 3 and summary["episodes"] == 1
    assert audit(record).passed

    def forged(name: str, change) -> "object":
        copy = [dict(l) for l in lines]
        change(copy)
        path = tmp_path / name
        save(path, copy)
        return audit(path)

    counted = forged("counted.jsonl", lambda ls: ls[-1].update(actions=2))
    assert counted.first_bad_line == len(lines) and "action lines" in counted.problem
    no_intake = forged("no_intake.jsonl", lambda ls: ls.pop(1))
    assert no_intake.first_bad_line == 3 and "header's order" in no_intake.problem
    unheld = forged("unheld.jsonl", lambda ls: [l.update(orders=[]) for l in ls if l["type"] == "action"][:0])
    assert not unheld.passed and "orders recorded as []" in unheld.problem


def test_view_and_report_draw_a_wrapper_record_and_say_what_it_lacks(tmp_path, capsys) -> None:
    from vdsg.cli import main
    from vdsg.viewer_record import read_record

    record = tmp_path / "record.jsonl"
    env = make_under_orders("VizdoomBasic-v1", record=record)
    env.action_space.seed(3)
    try:
        env.reset(seed=4)
        for k in range(12):
            if k == 4:
                env.order("hold fire")
            env.step(env.action_space.sample())
    finally:
        env.close()
    run = read_record(record)
    assert run.button_level and len(run.actions) == 12 and run.episodes()[0][:2] == (0, 4)
    assert any("trigger" in a.removed for a in run.actions[5:])  # the order bound from the step after it
    assert main(["view", str(record), "-o", str(tmp_path / "v.rrd")]) == 0
    out = capsys.readouterr().out
    assert "12 button-level steps over 1 episode" in out and "not drawn: a Gymnasium wrapper's record" in out
    assert (tmp_path / "v.rrd").stat().st_size > 0
    assert main(["report", str(record), "-o", str(tmp_path / "r.png")]) == 0
    assert (tmp_path / "r.png").read_bytes()[:4] == b"\x89PNG"
