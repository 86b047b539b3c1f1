"""The evidence memory under an order on the real engine: a memory that holds ATTACK pays in every
situation still never attacks while `hold fire` stands (a short episode of Freedoom E1M1, skill 3).

The memory is built by hand over every signature there is (each boolean atom, each weapon in
hand, each health and enemy band), so whatever the episode meets, the memory has an opinion: ATTACK
pays most; with an enemy in view SEARCH pays more than the rest, which costs (so away from enemies
the rules keep exploring and the pilot meets them). The witness keeps every command as
ViZDoom received it.
"""

from __future__ import annotations

import io
import itertools

import pytest

from vdsg.actors.memory import (ENEMY_BAND_NAMES, HEALTH_BAND_NAMES, RETURN_MINUS_TAKEN, Evidence,
                                EvidenceMemory, MemoryActor, Scale)
from vdsg.console import Console
from vdsg.doom.adapter import UNITS
from vdsg.session import build_run
from vdsg.spec import GOALS, WEAPONS, Button, Goal, weapon_name

from .helpers import Witness, read_record, short_config

pytestmark = pytest.mark.engine


def every_signature() -> list[str]:
    yes_no = ("yes", "no")
    hands = [weapon_name(w) for w in WEAPONS] + ["none"]
    out = []
    for enemy, pickup, resupply, behind, hand, hp in itertools.product(yes_no, yes_no, yes_no, yes_no, hands,
                                                                      HEALTH_BAND_NAMES):
        for foe in (ENEMY_BAND_NAMES if enemy == "yes" else ("none",)):
            out.append(f"enemy={enemy} health_pickup={pickup} resupply={resupply} behind={behind} "
                       f"hand={hand} hp={hp} foe={foe}")
    return out


def attack_pays_memory() -> EvidenceMemory:
    memory = EvidenceMemory(scale=Scale.of(UNITS), return_kind=RETURN_MINUS_TAKEN)
    for situation in every_signature():
        for goal in GOALS:
            facing = situation.startswith("enemy=yes")
            mean = 50.0 if goal == Goal.ATTACK else 10.0 if goal == Goal.SEARCH and facing else -20.0
            ev = Evidence()
            for k in range(30):
                ev.add(mean + (1.0 if k % 2 else -1.0), failed=False)
            memory.evidence[(situation, goal)] = ev
    return memory


def test_a_memory_that_learned_attack_pays_never_fires_under_hold_fire(tmp_path):
    record = tmp_path / "record.jsonl"
    actor = MemoryActor(UNITS, attack_pays_memory())
    run = build_run(short_config(["hold fire"]), record_path=record,
                    console=Console("quiet", io.StringIO()), actor=actor)
    witness = Witness(run.engine)
    run.referee.engine = witness
    summary = run.play()
    rows = [line for line in read_record(record) if line["type"] == "decision"]
    assert rows and all(r["actor"] == "memory" for r in rows)
    assert sum(r["atoms"]["enemy_in_view"] for r in rows) >= 5  # there were enemies to shoot at
    overridden = [r for r in rows if r["reason"].startswith("memory: ")]
    assert overridden and {r["goal"] for r in overridden} == {"SEARCH"}  # the memory acted, inside A_O
    assert all(r["goal"] != "ATTACK" and "ATTACK" not in r["A_O"] for r in rows)
    assert witness.presses(Button.TRIGGER) == []
    assert summary["trigger_decisions"] == 0 and summary["damage_dealt"] == 0
