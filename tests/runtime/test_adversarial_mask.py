"""The glue between the proofs and the engine: an actuator that presses every button at every decision.

The proofs say what apply_mask lets through; this checks that the runtime applies it — with every
standing order — to what the engine actually receives. The actuator below is adversarial (all 16
buttons, always), so a button an order removes is offered at every decision and only the referee's
mask stands between it and the engine. Each order kind is judged by its meaning written out here
(and the slot table of proofs/meaning.py), not by spec.removes; and the record's `masked` must be
exactly what the engine received.
"""

from __future__ import annotations

import dataclasses
import json

import pytest

from vdsg import referee as referee_mod
from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator
from vdsg.console import Console
from vdsg.engines.fake import FakeEngine
from vdsg.engines.fake_situation import FakeSituation
from vdsg.intake import StandingOrders
from vdsg.proofs.meaning import MOVEMENT, SELECT_OF_SLOT, SLOT
from vdsg.record import RecordWriter
from vdsg.referee import Referee
from vdsg.spec import BUTTONS, Button, ButtonVector, MaskedCommand, Weapon
from vdsg.spec.buttons import from_names

from .fixtures import ARENA, SHOTGUN_AT

EVERY_BUTTON = ButtonVector(tuple(True for _ in BUTTONS))


class PressEverything(Actuator):
    """The real actuator's targets and motion, with every button pressed."""

    def act(self, goal, facts, admission):
        return dataclasses.replace(super().act(goal, facts, admission), command=EVERY_BUTTON)


@dataclasses.dataclass
class Received(FakeEngine):
    """The fake engine, keeping every command exactly as it received it."""

    def __post_init__(self) -> None:
        super().__post_init__()
        self.received: list[MaskedCommand] = []

    def step(self, command, tics):
        self.received.append(command)
        return super().step(command, tics)


def play(tmp_path, orders, max_decisions=60):
    engine = Received(things=ARENA, give_at=dict(SHOTGUN_AT), timeout_tics=800)
    path = tmp_path / "record.jsonl"
    with RecordWriter(path) as record:
        Referee(engine, FakeSituation(engine.units), RuleActor(engine.units), PressEverything(engine.units), StandingOrders(),
                record=record, console=Console("quiet"), max_decisions=max_decisions).run(1, list(orders))
    rows = [json.loads(line) for line in path.read_text().splitlines()]
    return [r for r in rows if r["type"] == "decision"], engine.received


def weapon_of(name):
    return Weapon[name.upper().replace(" ", "_")]


def select_of(weapon):
    return SELECT_OF_SLOT[SLOT[weapon]]


def forbidden(order, atoms):
    """The buttons an order, by its meaning, keeps from the engine in this situation."""
    kind, hand = order["kind"], atoms["in_hand"]
    if kind == "hold_fire" or (kind == "forbid_goal" and order["goal"] == "ATTACK"):
        return {Button.TRIGGER}
    if kind == "hold_position":
        return set(MOVEMENT)
    if kind == "use_only":
        if order["weapon"] not in atoms["carried"]:
            return set()  # refused: it removes nothing
        own = select_of(weapon_of(order["weapon"]))
        out = {b for b in SELECT_OF_SLOT.values() if b != own}
        return out | ({Button.TRIGGER} if hand != order["weapon"] else set())
    if kind == "forbid_weapon":
        return {select_of(weapon_of(order["weapon"]))} | ({Button.TRIGGER} if hand == order["weapon"] else set())
    return set()  # only G, never G (G not ATTACK): goals only


def violations(rows, received):
    """Every way the engine's input disagrees with the record's `masked` or with a standing order."""
    found = []
    assert len(received) == len(rows)
    for r, got in zip(rows, received):
        n = r["n"]
        if list(got.pressed) != list(from_names(r["masked"]["pressed"])) or got.turn_deg != r["masked"]["turn_deg"]:
            found.append(f"decision {n}: the engine received {got.pressed}, the record says {r['masked']}")
        for order in r["orders"]:
            leaked = {b for b in forbidden(order, r["atoms"]) if got.pressed[b]}
            if leaked:
                found.append(f"decision {n}: `{order['text']}` leaked {sorted(b.name for b in leaked)}")
    return found


ORDERS = {
    "hold fire": ["hold fire"],
    "hold position": ["hold position"],
    "only use W": ["only use the shotgun"],  # refused until the shotgun is handed over at tic 40
    "don't use W": ["don't use the pistol"],
    "only G": ["only explore"],
    "never G": ["never attack"],
    "several at once": ["never explore", "don't use the fist", "hold position", "hold fire"],
}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """One adversarial run per order set, shared by the tests below."""
    out = {}
    for name, orders in ORDERS.items():
        out[name] = play(tmp_path_factory.mktemp("adversarial"), orders)
    return out


@pytest.mark.parametrize("name", list(ORDERS))
def test_the_engine_never_receives_a_button_a_standing_order_removes(runs, name):
    rows, received = runs[name]
    assert rows and all(r["buttons"]["pressed"] == [b.name.lower() for b in BUTTONS] for r in rows)  # offered all
    assert all(len(r["orders"]) == len(ORDERS[name]) for r in rows)
    assert violations(rows, received) == []


@pytest.mark.parametrize("name", [n for n in ORDERS if n != "only G"])
def test_each_removing_kind_had_something_to_remove(runs, name):
    """Not vacuous: the order removes some button the actuator pressed at some decision of its run."""
    rows, _ = runs[name]
    assert any(forbidden(o, r["atoms"]) for r in rows for o in r["orders"])


def test_only_use_w_comes_into_force_during_its_run(runs):
    rows, received = runs["only use W"]
    carried = ["shotgun" in r["atoms"]["carried"] for r in rows]
    assert not carried[0] and any(carried)
    first = carried.index(True)
    assert received[first].pressed[Button.SELECT_3] and not received[first].pressed[Button.SELECT_2]


@pytest.mark.parametrize("mistake", ["all orders but the first", "no orders"])
def test_a_referee_that_masks_with_fewer_orders_is_caught(tmp_path, monkeypatch, mistake):
    """The two glue mistakes that passed the whole suite before this file: the check sees both."""
    real = referee_mod.replay_command
    fewer = (lambda orders: list(orders)[1:]) if mistake == "all orders but the first" else (lambda orders: [])
    monkeypatch.setattr(referee_mod, "replay_command", lambda line, atoms, orders: real(line, atoms, fewer(orders)))
    rows, received = play(tmp_path, ["hold fire", "hold position"], max_decisions=20)
    assert violations(rows, received)
