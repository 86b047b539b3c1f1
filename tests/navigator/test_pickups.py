"""The pickup give-up memory: patience per pickup, the beside rule, and interruptions."""

from __future__ import annotations

from vdsg.navigator.pickups import GiveUpMemory, Pickup

CLIP = Pickup(id=7, x=1000.0, y=0.0, name="Clip")
SHELL = Pickup(id=8, x=0.0, y=0.0, name="Shell")


def test_not_reached_within_its_patience():
    memory = GiveUpMemory(beside_distance=56.0, patience=150, beside_patience=20)
    for decision in range(1, 150):
        assert memory.pursue(CLIP, decision, 0.0, 0.0) is None
    gave = memory.pursue(CLIP, 150, 0.0, 0.0)
    assert gave is not None and "not reached in 150 decisions" in gave.reason
    assert memory.filter([CLIP, SHELL]) == [SHELL]
    assert memory.log == [gave]


def test_patience_survives_an_interruption():
    memory = GiveUpMemory(beside_distance=56.0)
    for decision in range(100):
        memory.pursue(CLIP, decision, 0.0, 0.0)
    # A fight: 80 decisions in which the clip is not pursued. Nothing is counted or reset.
    assert memory.pursued(CLIP.id) == 100
    for decision in range(180, 229):
        assert memory.pursue(CLIP, decision, 0.0, 0.0) is None
    assert memory.pursue(CLIP, 229, 0.0, 0.0) is not None  # the 150th decision of pursuit


def test_standing_beside_it_without_getting_it():
    memory = GiveUpMemory(beside_distance=56.0)
    for decision in range(19):
        assert memory.pursue(SHELL, decision, 30.0, 20.0) is None
    gave = memory.pursue(SHELL, 19, 30.0, 20.0)
    assert gave is not None and "stood beside it for 20 decisions" in gave.reason


def test_patience_is_per_pickup():
    memory = GiveUpMemory(beside_distance=56.0)
    for decision in range(149):
        memory.pursue(CLIP, decision, 0.0, 500.0)
    assert memory.pursue(SHELL, 149, 0.0, 500.0) is None
    assert memory.pursued(SHELL.id) == 1 and memory.filter([CLIP, SHELL]) == [CLIP, SHELL]


def test_an_unroutable_pickup_is_given_up_at_once_with_its_reason():
    memory = GiveUpMemory(beside_distance=56.0)
    gave = memory.unroutable(CLIP, 3)
    assert gave.decision == 3 and "no route" in gave.reason and memory.given_up == {7: gave.reason}
    assert memory.filter([CLIP]) == []
