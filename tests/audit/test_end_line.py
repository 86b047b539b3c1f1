"""The engine's last report (the `end` line, vdsg-record/3): the referee writes it before the summary,
and the audit derives the summary's outcome, health and game time from it, so an outcome rewritten
in the summary alone, the chain re-hashed, fails without a key. Records of vdsg-record/2 (before the
end line) are still read, and the audit says their outcome is not derived."""

from __future__ import annotations

from pathlib import Path

import pytest

from vdsg import tamper
from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator
from vdsg.audit import FAILED, PASSED, audit
from vdsg.console import Console
from vdsg.engines.fake import FakeEngine
from vdsg.engines.fake_situation import FakeSituation
from vdsg.errors import EngineError
from vdsg.intake import StandingOrders
from vdsg.record import RecordWriter
from vdsg.record_lines import FORMAT, READABLE_FORMATS
from vdsg.referee import Referee
from vdsg.signing import generate, load_signer, load_verifier


def referee_record(path: Path, engine: FakeEngine, *, max_decisions: int | None = None, signer=None) -> dict:
    with RecordWriter(path, signer=signer) as record:
        referee = Referee(engine, FakeSituation(engine.units), RuleActor(engine.units), Actuator(engine.units),
                          StandingOrders(), record=record, console=Console("quiet"), max_decisions=max_decisions)
        return referee.run(1, [])


def rewritten(path: Path, out: Path, change) -> Path:
    lines = tamper.load(path)
    change(lines)
    tamper.save(out, lines)
    return out


@pytest.fixture(scope="module")
def record(tmp_path_factory) -> Path:
    return tamper.base_record(tmp_path_factory.mktemp("end"))


def test_the_engines_last_report_comes_before_the_summary(record):
    lines = tamper.load(record)
    assert lines[0]["format"] == FORMAT == "vdsg-record/3"
    end, summary = lines[-2], lines[-1]
    assert end["type"] == "end" and summary["type"] == "summary"
    assert end["terminal"] is True and end["outcome"] == summary["outcome"] == "timed out"
    assert end["n"] == summary["decisions"] == len(tamper.decisions(lines))
    assert end["health"] == summary["health_end"]
    assert audit(record).exit_code == PASSED


@pytest.mark.parametrize("outcome", ["exit reached", "died", "scenario ended", "interrupted"])
def test_the_summarys_outcome_alone_rewritten_fails_at_the_summary(record, tmp_path, outcome):
    def change(lines):
        s = lines[-1]
        s["outcome"] = outcome
        if outcome == "died":  # everything else a death needs, fitted
            hits = [lines[i]["damage"] for i in tamper.decisions(lines) if lines[i].get("damage")]
            s["death"] = {"goal_at_death": lines[tamper.decisions(lines)[-1]]["goal"], "last_hit": hits[-1],
                          "by_source": s["damage_by_source"]}
            s["health_end"] = 0
        if outcome == "interrupted":
            s["error"] = "interrupted by the operator"

    report = audit(rewritten(record, tmp_path / "t.jsonl", change))
    assert report.exit_code == FAILED and report.first_bad_line == report.lines, report.sentence()
    assert "(the end line)" in report.problem


@pytest.mark.parametrize("field, value, cause", [
    ("health_end", 100.0, "health at the end is 100"),
    ("game_time_s", 4.05, "the end line) is at tic"),
])
def test_the_summarys_health_and_game_time_are_the_end_lines(record, tmp_path, field, value, cause):
    def change(lines):
        lines[-1][field] = value

    report = audit(rewritten(record, tmp_path / "t.jsonl", change))
    assert report.exit_code == FAILED and cause in report.problem, report.sentence()


@pytest.mark.parametrize("change, cause", [
    (lambda e: e.update(n=e["n"] - 1), "the end line follows 39 decisions; the record holds 40"),
    (lambda e: e.update(outcome=None), "says the engine ended the episode but gives no outcome"),
    (lambda e: e.update(terminal=False), "but says the episode went on"),
    (lambda e: e.update(tic=0), "before the last decision's tic"),
])
def test_an_end_line_that_does_not_fit_the_decisions_fails_at_its_line(record, tmp_path, change, cause):
    def edit(lines):
        change(lines[-2])

    report = audit(rewritten(record, tmp_path / "t.jsonl", edit))
    assert report.exit_code == FAILED and report.first_bad_line == report.lines - 1, report.sentence()
    assert cause in report.problem


def test_a_line_between_the_end_line_and_the_summary_fails(record, tmp_path):
    def change(lines):
        lines.insert(len(lines) - 1, {"type": "note", "text": "slipped in"})

    report = audit(rewritten(record, tmp_path / "t.jsonl", change))
    assert report.exit_code == FAILED and "a note line after the end line" in report.problem


def test_a_run_stopped_by_the_budget_ends_with_a_report_of_an_episode_going_on(tmp_path):
    path = tmp_path / "budget.jsonl"
    summary = referee_record(path, FakeEngine(things=tamper.arena(), timeout_tics=800), max_decisions=7)
    end = tamper.load(path)[-2]
    assert summary["outcome"] == "timed out" and end["terminal"] is False and end["outcome"] is None
    assert audit(path).exit_code == PASSED

    def claim_exit(lines):
        lines[-1]["outcome"] = "exit reached"

    report = audit(rewritten(path, tmp_path / "t.jsonl", claim_exit))
    assert report.exit_code == FAILED and "the engine reported the episode going on" in report.problem

    def raise_budget(lines):  # timed out with the engine going on: only the budget can say that
        lines[0]["max_decisions"] = 70

    report = audit(rewritten(path, tmp_path / "t.jsonl", raise_budget))
    assert report.exit_code == FAILED and "within the budget of 70" in report.problem, report.sentence()


def test_an_engine_that_fails_leaves_a_report_of_its_last_answer(tmp_path):
    class Failing(FakeEngine):
        steps = 0

        def step(self, command, tics):
            self.steps += 1
            if self.steps == 5:
                raise EngineError("the engine process died")
            return super().step(command, tics)

    path = tmp_path / "failed.jsonl"
    summary = referee_record(path, Failing(things=tamper.arena(), timeout_tics=800))
    lines = tamper.load(path)
    assert summary["outcome"] == "engine failed" and lines[-2]["terminal"] is False
    assert lines[-2]["tic"] == lines[tamper.decisions(lines)[-1]]["tic"]  # the observation the last decision saw
    assert audit(path).exit_code == PASSED

    def drop_error(lines):
        lines[-1]["error"] = None

    report = audit(rewritten(path, tmp_path / "t.jsonl", drop_error))
    assert report.exit_code == FAILED and "gives no `error`" in report.problem


def test_an_engine_that_fails_at_reset_leaves_no_end_line_and_no_decision(tmp_path):
    class Unstartable(FakeEngine):
        def reset(self, seed):
            raise EngineError("the engine would not start")

    path = tmp_path / "unstarted.jsonl"
    summary = referee_record(path, Unstartable(things=tamper.arena()))
    assert summary["outcome"] == "engine failed"
    assert [line["type"] for line in tamper.load(path)] == ["header", "summary"]
    assert audit(path).exit_code == PASSED


def as_format_2(lines: list[dict]) -> None:
    """What a vdsg-record/2 record of the same run holds: no end line."""
    lines[0]["format"] = "vdsg-record/2"
    del lines[tamper.index_of(lines, "end")]


def test_a_format_2_record_is_still_audited_and_the_audit_says_what_it_cannot_derive(record, tmp_path):
    assert READABLE_FORMATS == ("vdsg-record/2", "vdsg-record/3")
    old = rewritten(record, tmp_path / "old.jsonl", as_format_2)
    report = audit(old)
    assert report.exit_code == PASSED, report.sentence()
    assert "`vdsg-record/2` record, written before the end line" in report.sentence()

    def with_an_end_line(lines):
        lines[0]["format"] = "vdsg-record/2"

    report = audit(rewritten(record, tmp_path / "mixed.jsonl", with_an_end_line))
    assert report.exit_code == FAILED and "an end line in a `vdsg-record/2` record" in report.problem

    from vdsg.viewer_record import read_record

    assert len(read_record(old).decisions) == report.decisions


def test_a_signed_format_2_record_still_verifies(record, tmp_path):
    """The signed statement names the record's own format, so a vdsg-record/2 signature still checks."""
    private, public = generate(tmp_path / "keys")
    signer = load_signer(private)
    lines = tamper.load(record)
    as_format_2(lines)
    data = tamper.rehash(lines)
    head = tamper.hashlib.sha256(data[-1]).hexdigest()
    line = signer.signature_line(head, len(data), sum(len(d) + 1 for d in data), "vdsg-record/2").to_json()
    line["prev"] = head
    path = tmp_path / "old-signed.jsonl"
    path.write_bytes(b"".join(d + b"\n" for d in data) + tamper.dump(line) + b"\n")
    report = audit(path, key=load_verifier(public))
    assert report.exit_code == PASSED and report.signature_checked, report.sentence()
