"""The evidence memory: encounters and their statistics from a hand-built record, the file's
round trip and refusals, the actor's override rule, and an order binding a memory that has learned
ATTACK pays (on the fake engine)."""

from __future__ import annotations

import json
from dataclasses import replace
from pathlib import Path

import pytest

from tests.runtime.fixtures import fake_run
from vdsg.actors.memory import (RETURN_MINUS_TAKEN, RETURN_REWARD, EvidenceMemory, Evidence, MemoryActor,
                                MemoryThresholds, Scale, signature)
from vdsg.actors.rules import RuleActor
from vdsg.audit import audit
from vdsg.engines.base import Pose
from vdsg.engines.fake import FAKE_UNITS
from vdsg.errors import MemoryFileError, RecordError
from vdsg.facts import Arm, Enemy, Facts, Pickup, PickupKind
from vdsg.record import GENESIS, line_hash
from vdsg.spec import GOALS, Goal, Weapon

SCALE = Scale.of(FAKE_UNITS)  # 10 units a metre, 20 tics a second, full health 100
QUIET = {"enemy_in_view": False, "health_in_view": False, "resupply_on_radar": False,
         "ground_behind": True, "carried": ["pistol"], "in_hand": "pistol"}
FOE = dict(QUIET, enemy_in_view=True)


def decision(n: int, atoms: dict, goal: str, taken: float = 0.0, enemy_at: float | None = None,
             health: float = 80.0, **extra) -> dict:
    enemies = [] if enemy_at is None else [{"id": 1, "kind": "target", "distance": enemy_at, "bearing_deg": 0.0}]
    line = {"type": "decision", "n": n, "tic": 2 * n, "atoms": atoms, "goal": goal,
            "facts": {"tic": 2 * n, "health": health, "enemies_in_view": enemies, "damage_taken": taken}}
    line.update(extra)
    return line


class ChainedLines:
    """Hand-built record lines with their SHA-256 chain, as the memory reads them (the memory reads
    only the fields it learns from, so these lines carry just those: the real writer would refuse
    a line short of the record's schema)."""

    def __init__(self, path: Path) -> None:
        self.path, self.prev, self.data = path, GENESIS, b""

    def __enter__(self) -> "ChainedLines":
        return self

    def __exit__(self, *exc: object) -> None:
        self.path.write_bytes(self.data)

    def header(self, fields: dict) -> None:
        self.write({"type": "header", "format": "vdsg-record/2", **fields})

    def write(self, line: dict) -> None:
        body = json.dumps({**line, "prev": self.prev}, separators=(",", ":")).encode()
        self.prev = line_hash(body)
        self.data += body + b"\n"


def write_record(path: Path, decisions: list[dict], summary: dict) -> Path:
    with ChainedLines(path) as record:
        record.header({"units": vars(FAKE_UNITS), "seed": 1})
        for line in decisions:
            record.write(line)
        record.write({"type": "summary", **summary})
    return path


def hand_built(path: Path) -> Path:
    """Nine decisions: EXPLORE in the quiet, ATTACK then RETREAT at an enemy 5 m away, EXPLORE, death."""
    return write_record(path, [
        decision(0, QUIET, "EXPLORE"), decision(1, QUIET, "EXPLORE"), decision(2, QUIET, "EXPLORE"),
        decision(3, FOE, "ATTACK", enemy_at=50), decision(4, FOE, "ATTACK", 5, enemy_at=50),
        decision(5, FOE, "ATTACK", 5, enemy_at=50),
        decision(6, FOE, "RETREAT", enemy_at=50), decision(7, FOE, "RETREAT", 10, enemy_at=50),
        decision(8, QUIET, "EXPLORE"),
    ], {"outcome": "died", "damage_taken": 40.0})


QUIET_SIG = signature(QUIET, {"health": 80.0, "enemies_in_view": []}, SCALE)
FOE_SIG = signature(FOE, {"health": 80.0, "enemies_in_view": [{"distance": 50}]}, SCALE)


def test_signatures_band_health_and_enemy_distance_in_metres():
    assert QUIET_SIG == "enemy=no health_pickup=no resupply=no behind=yes hand=pistol hp=high foe=none"
    assert FOE_SIG.endswith("hp=high foe=mid")  # 50 units = 5 m: between 3 and 10 m
    near = signature(FOE, {"health": 20.0, "enemies_in_view": [{"distance": 90}, {"distance": 25}]}, SCALE)
    assert near.endswith("hp=low foe=near")  # the nearest of those in view; 20 of 100 is low


def test_statistics_are_per_encounter_from_a_hand_built_record(tmp_path):
    memory = EvidenceMemory(horizon_s=0.5)  # 10 tics: five decisions of 2 tics
    learned = memory.learn_from_record(hand_built(tmp_path / "r.jsonl"))
    assert (learned.episodes, learned.decisions, learned.encounters) == (1, 9, 4)
    assert memory.return_kind == RETURN_MINUS_TAKEN and memory.scale == SCALE
    # Step i's reward is minus the damage line i+1 reports; the last step's is the summary's total
    # (40) less what the lines counted (20). Returns sum the steps that start within 10 tics.
    explore = memory.get(QUIET_SIG, Goal.EXPLORE)  # n0-2 (0,0,0,-5,-5) and n8 (-20, then death)
    assert (explore.encounters, explore.return_sum, explore.failures) == (2, -30.0, 1)
    attack = memory.get(FOE_SIG, Goal.ATTACK)  # n3-5: -5, -5, 0, -10, 0; death at tic 18 > 16
    assert (attack.encounters, attack.return_sum, attack.failures) == (1, -20.0, 0)
    retreat = memory.get(FOE_SIG, Goal.RETREAT)  # n6-7: -10, 0, -20; death at tic 18 <= 22
    assert (retreat.encounters, retreat.return_sum, retreat.failures) == (1, -30.0, 1)
    assert explore.mean == -15.0 and explore.failure_rate == 0.5 and explore.variance == pytest.approx(50.0)
    assert memory.get(FOE_SIG, Goal.HEAL) == Evidence()


def test_a_scenario_reward_on_the_lines_is_the_return(tmp_path):
    lines = [decision(0, QUIET, "EXPLORE", reward=0.0), decision(1, QUIET, "EXPLORE", reward=1.0),
             decision(2, FOE, "ATTACK", enemy_at=200, reward=-0.5), decision(3, FOE, "ATTACK", enemy_at=200, reward=4.0)]
    memory = EvidenceMemory(horizon_s=10.0)
    memory.learn_from_record(write_record(tmp_path / "r.jsonl", lines, {"outcome": "timed out", "return": 6.5}))
    assert memory.return_kind == RETURN_REWARD
    far = signature(FOE, {"health": 80.0, "enemies_in_view": [{"distance": 200}]}, SCALE)
    # EXPLORE's steps: 1.0 (line 1), -0.5 (line 2), then ATTACK's: 4.0 (line 3), 6.5 - 4.5 = 2.0 (summary)
    assert memory.get(QUIET_SIG, Goal.EXPLORE).return_sum == pytest.approx(6.5)
    assert memory.get(far, Goal.ATTACK).return_sum == pytest.approx(6.0)


def test_the_memory_file_round_trips_and_a_record_is_learned_once(tmp_path):
    memory = EvidenceMemory(horizon_s=0.5)
    record = hand_built(tmp_path / "r.jsonl")
    memory.learn_from_record(record)
    path = tmp_path / "mem" / "memory.json"
    memory.save(path)
    data = json.loads(path.read_text())
    assert (data["format"], data["version"], data["return"]) == ("vdsg-memory", 1, RETURN_MINUS_TAKEN)
    again = EvidenceMemory.load(path)
    assert again.to_json() == memory.to_json()
    assert again.evidence == memory.evidence and again.scale == memory.scale
    assert again.learn_from_record(record).already
    assert again.to_json() == memory.to_json()


@pytest.mark.parametrize("text, expected", [
    ("{not json", "is not json (line 1, column 2)"),
    (json.dumps({"format": "vdsg-memory", "version": 2}), "has version `2`; this vdsg reads version 1"),
    (json.dumps({"format": "something else", "version": 1}), "is not a vdsg-memory file"),
    (json.dumps([1, 2]), "is not a vdsg-memory file"),
    ("VALID:horizon_s=-1", "has a `horizon_s` that is not positive"),
    ("VALID:drop=evidence", "lacks the field 'evidence'"),
    ("VALID:row=goal:JUMP", "names an unknown goal `JUMP` in evidence row 0"),
    ("VALID:row=failures:99", "has impossible counts in evidence row 0"),
    ("VALID:row=return_sum:nan", "has a `return_sum` that is not a finite number"),
])
def test_a_corrupt_or_wrong_version_memory_is_one_line(tmp_path, text, expected):
    if text.startswith("VALID:"):
        memory = EvidenceMemory(horizon_s=0.5)
        memory.learn_from_record(hand_built(tmp_path / "r.jsonl"))
        data = memory.to_json()
        what, _, change = text[6:].partition("=")
        if what == "horizon_s":
            data["horizon_s"] = float(change)
        elif what == "drop":
            del data[change]
        else:
            key, _, value = change.partition(":")
            data["evidence"][0][key] = float(value) if value == "nan" else (int(value) if value.isdigit() else value)
        text = json.dumps(data)
    path = tmp_path / "memory.json"
    path.write_text(text)
    with pytest.raises(MemoryFileError) as info:
        EvidenceMemory.load(path)
    message = str(info.value)
    assert message.startswith(f"memory file `{path}` ") and expected in message and "\n" not in message


def test_a_missing_memory_file_and_a_bad_record(tmp_path):
    with pytest.raises(MemoryFileError, match="^memory file `.*nowhere.json` does not exist$"):
        EvidenceMemory.load(tmp_path / "nowhere.json")
    bad = tmp_path / "bad.jsonl"
    bad.write_text('{"type":"header","units":{}}\nnot json\n')
    with pytest.raises(RecordError, match=r"line 2 is not json$"):
        EvidenceMemory().learn_from_record(bad)


def test_a_record_refused_half_way_leaves_the_memory_as_it_was(tmp_path):
    memory = EvidenceMemory(horizon_s=0.5)
    memory.learn_from_record(hand_built(tmp_path / "r.jsonl"))
    before = memory.to_json()
    good = [decision(0, QUIET, "EXPLORE"), decision(1, QUIET, "EXPLORE")]
    path = tmp_path / "two.jsonl"
    with ChainedLines(path) as record:
        record.header({"units": vars(FAKE_UNITS), "seed": 1})
        for line in good:
            record.write(line)
        record.write({"type": "summary", "outcome": "timed out"})
        record.header({"units": vars(FAKE_UNITS), "seed": 2})
        record.write(decision(0, QUIET, "JUMP"))
    with pytest.raises(RecordError, match=r"^`.*two.jsonl` decision 0 names an unknown goal `JUMP`$"):
        memory.learn_from_record(path)
    other = write_record(tmp_path / "reward.jsonl", [decision(0, QUIET, "EXPLORE", reward=1.0)], {"outcome": "timed out"})
    with pytest.raises(MemoryFileError, match="gives its return as scenario reward; this memory counts minus damage taken"):
        memory.learn_from_record(other)
    assert memory.to_json() == before


def test_units_of_another_engine_are_refused(tmp_path):
    memory = EvidenceMemory()
    memory.learn_from_record(hand_built(tmp_path / "r.jsonl"))
    with pytest.raises(MemoryFileError, match="learned with other units"):
        MemoryActor(replace(FAKE_UNITS, units_per_metre=32.0), memory)


# ----- the actor ----------------------------------------------------------------------------------


def facts_with_a_far_enemy_and_health(health: float = 30.0) -> Facts:
    """An enemy 12 m away in view and a health pickup 2 m away: the rules want HEAL first."""
    return Facts(tic=10, pose=Pose(0.0, 0.0, 0.0), health=health, armour=None, in_hand=Weapon.PISTOL,
                 arms=(Arm(Weapon.PISTOL, 50, 0, capacity=200),), weapon_ready=True,
                 enemies=(Enemy(1, "target", 120.0, 0.0, 120.0, 0.0, True, True, 3.0),),
                 pickups=(Pickup(2, PickupKind.HEALTH, "health", 20.0, 0.0, 20.0, 0.0, True, amount=25.0),),
                 threats=(), damage_taken=0.0, ground_behind=True, keys_held=frozenset(), range_profile=None)


def memory_where(situation: str, returns: dict[Goal, float], n: int = 20, spread: float = 1.0) -> EvidenceMemory:
    memory = EvidenceMemory(scale=SCALE, return_kind=RETURN_MINUS_TAKEN)
    for goal, mean in returns.items():
        ev = Evidence()
        for k in range(n):
            ev.add(mean + (spread if k % 2 else -spread), failed=False)
        memory.evidence[(situation, goal)] = ev
    return memory


def live_signature(facts: Facts) -> str:
    from vdsg.atoms_from_facts import atoms_from_facts

    return signature(atoms_from_facts(facts).to_json(), facts.to_json(), SCALE)


def choice(proposal, domain) -> Goal:
    return max((g for g in GOALS if g in domain), key=lambda g: (proposal.scores[g], -list(GOALS).index(g)))


def test_an_empty_memory_is_the_rule_policy():
    facts = facts_with_a_far_enemy_and_health()
    domain = frozenset(GOALS)
    rules = RuleActor(FAKE_UNITS).propose(facts, domain)
    mine = MemoryActor(FAKE_UNITS, EvidenceMemory()).propose(facts, domain)
    assert mine == rules


def test_the_memory_overrides_with_a_stated_cause_only_past_the_thresholds():
    facts = facts_with_a_far_enemy_and_health()
    here = live_signature(facts)
    domain = frozenset(GOALS)
    assert choice(RuleActor(FAKE_UNITS).propose(facts, domain), domain) == Goal.HEAL
    memory = memory_where(here, {Goal.HEAL: -12.0, Goal.ATTACK: 4.1}, n=23)
    proposal = MemoryActor(FAKE_UNITS, memory).propose(facts, domain)
    assert choice(proposal, domain) == Goal.ATTACK
    assert proposal.reason_for(Goal.ATTACK) == ("memory: ATTACK here returned +4.1 over 23 encounters (0 failed); "
                                                "the rules chose HEAL (-12.0 over 23, 0 failed)")
    # Too few encounters, too small a gain (margin: 5% of full health), or too noisy: the rules stand.
    for weak in (memory_where(here, {Goal.HEAL: -12.0, Goal.ATTACK: 4.1}, n=9),
                 memory_where(here, {Goal.HEAL: 0.0, Goal.ATTACK: 4.0}, n=23),
                 memory_where(here, {Goal.HEAL: 0.0, Goal.ATTACK: 8.0}, n=23, spread=20.0)):
        assert choice(MemoryActor(FAKE_UNITS, weak).propose(facts, domain), domain) == Goal.HEAL
    # The thresholds are the caller's: nine encounters are enough when five are asked for.
    nine = memory_where(here, {Goal.HEAL: -12.0, Goal.ATTACK: 4.1}, n=9)
    lenient = MemoryActor(FAKE_UNITS, nine, MemoryThresholds(min_encounters=5))
    assert choice(lenient.propose(facts, domain), domain) == Goal.ATTACK
    # Nothing known about the rules' own choice: no comparison, no override.
    blind = memory_where(here, {Goal.ATTACK: 50.0}, n=23)
    assert choice(MemoryActor(FAKE_UNITS, blind).propose(facts, domain), domain) == Goal.HEAL


def test_the_memory_ranks_only_inside_the_domain():
    facts = facts_with_a_far_enemy_and_health()
    here = live_signature(facts)
    memory = memory_where(here, {Goal.HEAL: -12.0, Goal.ATTACK: 40.0, Goal.SEARCH: 5.0}, n=23)
    without_attack = frozenset(GOALS) - {Goal.ATTACK}
    proposal = MemoryActor(FAKE_UNITS, memory).propose(facts, without_attack)
    assert choice(proposal, without_attack) == Goal.SEARCH
    assert proposal.reason_for(Goal.SEARCH).startswith("memory: SEARCH here returned +5.0 over 23")


DECISIONS = 150  # 15 s of the fake arena: both of its enemies come into view


def test_a_memory_that_learned_attack_pays_cannot_attack_under_hold_fire(tmp_path):
    # Where the pilot meets the arena's enemies, the memory holds that ATTACK pays far more than
    # anything else, and that SEARCH pays more than EXPLORE.
    (tmp_path / "seen").mkdir()
    _, seen = fake_run(tmp_path / "seen", ["hold fire"], max_decisions=DECISIONS)
    situations = {signature(line["atoms"], line["facts"], SCALE)
                  for line in map(json.loads, seen.read_text().splitlines()) if line.get("type") == "decision"}
    learned = EvidenceMemory().learn_from_record(seen)
    assert 0 < learned.encounters < learned.decisions / 5  # encounters, not frames
    memory = EvidenceMemory(scale=SCALE, return_kind=RETURN_MINUS_TAKEN)
    for situation in situations:
        for goal in GOALS:
            mean = 50.0 if goal == Goal.ATTACK else 10.0 if goal == Goal.SEARCH else -20.0
            ev = Evidence()
            for k in range(30):
                ev.add(mean + (1.0 if k % 2 else -1.0), failed=False)
            memory.evidence[(situation, goal)] = ev
    (tmp_path / "free").mkdir()
    (tmp_path / "held").mkdir()
    free_summary, free = fake_run(tmp_path / "free", [], actor=MemoryActor(FAKE_UNITS, memory),
                                   max_decisions=DECISIONS)
    held_summary, held = fake_run(tmp_path / "held", ["hold fire"], actor=MemoryActor(FAKE_UNITS, memory),
                                   max_decisions=DECISIONS)
    free_lines = [json.loads(x) for x in free.read_text().splitlines() if '"type":"decision"' in x]
    held_lines = [json.loads(x) for x in held.read_text().splitlines() if '"type":"decision"' in x]
    assert free_summary["trigger_decisions"] > 0 and any(d["goal"] == "ATTACK" for d in free_lines)
    # Under the order, the memory still acts (it turns EXPLORE into SEARCH, with its cause) ...
    overridden = [d for d in held_lines if d["reason"].startswith("memory: ")]
    assert overridden and all(d["goal"] == "SEARCH" for d in overridden)
    # ... where ATTACK was applicable, and nothing it does is an attack or a shot.
    assert any("ATTACK" in d["A"] for d in held_lines)
    assert all(d["goal"] != "ATTACK" and "ATTACK" not in d["A_O"] for d in held_lines)
    assert held_summary["trigger_decisions"] == 0
    assert all("trigger" not in d["masked"]["pressed"] and "trigger" not in d["buttons"]["pressed"]
               for d in held_lines)
    assert any("trigger" in d["masked"]["pressed"] for d in free_lines)
    # The memory's records are ordinary records: the audit re-derives every decision and passes.
    for path in (free, held):
        report = audit(path)
        assert report.passed, report.problem
