"""The glue test on ViZDoom: an actuator pressing all 16 buttons at every decision of a short E1M1
episode under several standing orders; what the engine received (the witness) never holds a button
a standing order removes, and equals the record's `masked` (tests/runtime/test_adversarial_mask.py
is the same check on the fake engine, one run per order kind)."""

from __future__ import annotations

import dataclasses

import pytest

from tests.runtime.test_adversarial_mask import EVERY_BUTTON, forbidden, violations

from .helpers import build_witnessed, read_record, short_config

pytestmark = pytest.mark.engine

ORDERS = ["hold fire", "hold position", "don't use the shotgun"]


class PressEverything:
    """Wraps the run's own actuator: its targets and motion, every button pressed."""

    def __init__(self, inner) -> None:
        self.inner = inner

    def reset(self) -> None:
        self.inner.reset()

    def act(self, goal, facts, admission):
        return dataclasses.replace(self.inner.act(goal, facts, admission), command=EVERY_BUTTON)


def test_every_button_pressed_none_a_standing_order_removes_reaches_vizdoom(tmp_path):
    record = tmp_path / "record.jsonl"
    run, witness = build_witnessed(short_config(ORDERS, timeout_s=4.0), record)
    run.referee.actuator = PressEverything(run.referee.actuator)
    run.play()
    rows = [line for line in read_record(record) if line["type"] == "decision"]
    assert len(rows) >= 10 and all(len(r["orders"]) == len(ORDERS) for r in rows)
    assert any(forbidden(o, r["atoms"]) for r in rows for o in r["orders"])
    assert violations(rows, witness.sent) == []
