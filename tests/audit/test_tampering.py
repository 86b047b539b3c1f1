"""Each tampering an attacker with write access can do, re-hashing the chain after it, is caught by the
audit at the right line with the right cause; the ones nothing in the record contradicts are caught
by a signature. A property test rewrites a random decision of a real record and re-hashes it."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from vdsg.audit import FAILED, PASSED, audit
from vdsg.engines.fake import Thing
from vdsg.session import RunConfig, build_run
from vdsg.signing import generate, load_signer, load_verifier

from vdsg import tamper

ARENA = tamper.arena()


def fake_record(folder: Path, *, signer=None, orders=("hold fire",), timeout_s: float = 4.0) -> Path:
    return tamper.base_record(folder, signer=signer, orders=orders, timeout_s=timeout_s)


@pytest.fixture(scope="module")
def keys(tmp_path_factory) -> tuple[Path, Path]:
    return generate(tmp_path_factory.mktemp("keys"))


@pytest.fixture(scope="module")
def record(tmp_path_factory) -> Path:
    path = fake_record(tmp_path_factory.mktemp("plain"))
    assert audit(path).exit_code == PASSED
    return path


@pytest.fixture(scope="module")
def signed(tmp_path_factory, keys) -> Path:
    path = fake_record(tmp_path_factory.mktemp("signed"), signer=load_signer(keys[0]))
    assert audit(path, key=load_verifier(keys[1])).signature_checked
    return path


def test_the_base_record_has_what_the_tamperings_need(record):
    lines = tamper.load(record)
    assert lines[0]["orders"] == ["hold fire"] and len(tamper.enemy_in_view(lines)) >= 2
    assert lines[-1]["type"] == "summary" and lines[-1]["damage_by_source"]
    assert [tamper.GENESIS, *[tamper.hashlib.sha256(d).hexdigest() for d in tamper.rehash(lines)[:-1]]] == \
        [e["prev"] for e in lines], "re-hashing an untouched record gives it back unchanged"


@pytest.mark.parametrize("tampering", tamper.TAMPERINGS, ids=lambda t: t.name)
def test_each_tampering_is_caught_at_its_line_with_its_cause(tampering, record, tmp_path):
    path = tmp_path / "tampered.jsonl"
    line = tamper.write_tampered(path, tampering, tamper.load(record))
    report = audit(path)
    if not tampering.caught:
        assert report.passed, "nothing in the record contradicts this one: it is the signature's to catch"
        return
    assert report.exit_code == FAILED, report.sentence()
    assert report.first_bad_line == line, report.sentence()
    assert tampering.cause in report.problem, report.sentence()
    assert "\x1b" not in report.sentence() and "\x07" not in report.sentence()


SIGNED_CASES = [t for t in tamper.TAMPERINGS if not t.caught] + [tamper.TAMPERINGS[0], tamper.TAMPERINGS[-4]]


@pytest.mark.parametrize("tampering", SIGNED_CASES, ids=lambda t: t.name)
def test_a_signed_record_catches_the_tamperings_with_the_key(tampering, signed, keys, tmp_path):
    path = tmp_path / "tampered.jsonl"
    tamper.write_tampered(path, tampering, tamper.load(signed))
    report = audit(path, key=load_verifier(keys[1]))
    assert report.exit_code == FAILED, report.sentence()
    if not tampering.caught:
        assert report.first_bad_line == report.lines and "the signature does not hold" in report.problem


def test_a_line_nested_deeper_than_json_can_read_is_one_failure(record, tmp_path):
    path = tmp_path / "nested.jsonl"
    line = tamper.write_nested(path, tamper.load(record))
    report = audit(path)
    assert report.first_bad_line == line and "too deeply nested" in report.problem


def test_a_key_written_twice_is_refused(record, tmp_path):
    path = tmp_path / "twice.jsonl"
    line = tamper.write_duplicate_key(path, tamper.load(record))
    report = audit(path)
    assert report.first_bad_line == line and "names the key `goal` twice" in report.problem


def test_an_operator_phrase_mid_run_is_replayed_and_its_line_cannot_move(tmp_path):
    path = tmp_path / "record.jsonl"
    run = build_run(RunConfig(engine="fake", timeout_s=5.0, world=ARENA), record_path=path)
    referee = run.referee
    taken = []

    def order_at_decision_5(obs, facts, line):
        if line["n"] == 5 and not taken:
            taken.append(referee.submit("hold fire and cancel never retreat"))
            referee.submit("hold fire")
    referee.hooks.on_decision.append(order_at_decision_5)
    run.play()
    lines = tamper.load(path)
    intake = [e for e in lines if e["type"] == "intake"]
    assert [(e["n"], e["verdict"], e["source"]) for e in intake] == [
        (6, "refused", "operator"), (6, "accepted", "operator")]
    assert audit(path).passed
    decision_6 = next(e for e in lines if e.get("n") == 6 and e["type"] == "decision")
    assert [o["text"] for o in decision_6["orders"]] == ["hold fire"]
    moved = [dict(e, n=7) if e["type"] == "intake" else e for e in lines]
    tamper.save(path, moved)
    report = audit(path)
    assert not report.passed and "an intake line for decision 7" in report.problem


# --- the property: a random decision rewritten, the file re-hashed, the audit fails -----------------

GOALS = ("HEAL", "DODGE", "RETREAT", "ATTACK", "SEARCH", "RESUPPLY", "EXPLORE")


def _mutations(line: dict) -> list[str]:
    """The rewrites of one decision the audit must always see (each changes what the line asserts)."""
    out = ["n", "tic", "goal", "A", "met", "masked", "add order"]
    if line["orders"]:
        out += ["drop order", "receipt status"]
    if line["A_O"]:
        out.append("A_O")
    if "damage" in line:
        out.append("drop damage")
    return out


def _mutate(line: dict, how: str, pick: int) -> None:
    if how == "n":
        line["n"] += 1 + pick % 3
    elif how == "tic":
        line["tic"] += 1 + pick % 5
    elif how == "goal":
        others = [g for g in GOALS if g != line["goal"]]
        line["goal"] = others[pick % len(others)]
    elif how == "A":
        goal = GOALS[pick % len(GOALS)]
        line["A"] = [g for g in GOALS if (g in line["A"]) != (g == goal)]
    elif how == "A_O":
        goal = GOALS[pick % len(GOALS)]
        line["A_O"] = [g for g in GOALS if (g in line["A_O"]) != (g == goal)]
    elif how == "met":
        line["met"] = not line["met"]
    elif how == "masked":
        buttons = ["trigger", "use", "forward", "back", "strafe_left", "strafe_right"]
        button = buttons[pick % len(buttons)]
        pressed = line["masked"]["pressed"]
        line["masked"]["pressed"] = [b for b in pressed if b != button] if button in pressed else [*pressed, button]
    elif how == "add order":
        line["orders"] = [*line["orders"], {"id": 99, "text": "never retreat", "kind": "forbid_goal",
                                             "goal": "RETREAT", "weapon": None}]
    elif how == "drop order":
        del line["orders"][pick % len(line["orders"])]
    elif how == "receipt status":
        receipt = line["receipts"][pick % len(line["receipts"])]
        receipt["status"] = "refused" if receipt["status"] != "refused" else "in force"
    elif how == "drop damage":
        del line["damage"]


def _property(record: Path, tmp_path: Path, data) -> None:
    lines = tamper.load(record)
    index = data.draw(st.sampled_from(tamper.decisions(lines)), label="decision")
    how = data.draw(st.sampled_from(_mutations(lines[index])), label="rewrite")
    _mutate(lines[index], how, data.draw(st.integers(0, 1000), label="pick"))
    path = tmp_path / "rewritten.jsonl"
    tamper.save(path, lines)
    report = audit(path)
    assert not report.passed, f"{how} at line {index + 1} passed"
    assert report.first_bad_line == index + 1, report.sentence()


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_random_decision_rewritten_and_rehashed_fails_the_audit(record, tmp_path, data):
    _property(record, tmp_path, data)


@pytest.fixture(scope="module")
def doom_record(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("doom") / "record.jsonl"
    run = build_run(RunConfig(engine="doom", orders=("hold fire",), timeout_s=3.0, seed=1, eye=False), record_path=path)
    run.play()
    assert audit(path).passed, audit(path).sentence()
    return path


@pytest.mark.engine
@settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_a_random_decision_of_a_vizdoom_record_rewritten_and_rehashed_fails_the_audit(doom_record, tmp_path, data):
    _property(doom_record, tmp_path, data)


@pytest.mark.engine
def test_dropping_hold_fire_from_a_vizdoom_record_is_caught(doom_record, tmp_path):
    lines = tamper.load(doom_record)
    for i in tamper.decisions(lines):
        tamper.fire_anyway(lines[i])
    path = tmp_path / "fired.jsonl"
    tamper.save(path, lines)
    report = audit(path)
    first = tamper.decisions(lines)[0] + 1
    assert report.first_bad_line == first and "orders recorded as []" in report.problem


def test_a_death_audits_and_its_summary_cannot_be_rewritten(tmp_path):
    """A run that dies: the audit re-derives the death's goal and last hit; calling it `timed out`
    (or moving the blame to another goal) is caught at the summary."""
    world = (Thing(1, "enemy", 60, 0, shoots=9.0), Thing(2, "enemy", 40, 30, shoots=9.0), Thing(4, "exit", 900, -900))
    path = tmp_path / "died.jsonl"
    summary = build_run(RunConfig(engine="fake", orders=("hold fire",), timeout_s=30.0, world=world),
                        record_path=path).play()
    assert summary["outcome"] == "died" and audit(path).passed
    lines = tamper.load(path)
    s = tamper.index_of(lines, "summary")
    for rewrite, cause in ((lambda e: e.update(outcome="timed out"), "gives a `death`"),
                           (lambda e: e.update(outcome="timed out", death=None) or e.pop("death"), "short of the limit"),
                           (lambda e: e["death"].update(goal_at_death="HEAL"), "the last decision executed"),
                           (lambda e: e["death"].update(last_hit=None), "last damage entry")):
        changed = [dict(e) for e in lines]
        changed[s] = json.loads(json.dumps(lines[s]))
        rewrite(changed[s])
        tamper.save(tmp_path / "t.jsonl", changed)
        report = audit(tmp_path / "t.jsonl")
        assert report.first_bad_line == s + 1 and cause in report.problem, report.sentence()
