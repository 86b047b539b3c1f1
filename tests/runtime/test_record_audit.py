"""The record's chain and the audit: an edit anywhere is found at the right line."""

from __future__ import annotations

import errno
import json
import os

import pytest

from vdsg.audit import audit
from vdsg.errors import RecordError
from vdsg.record import GENESIS, RecordWriter, header_identity, line_hash
from vdsg.record_lines import HeaderLine, NoteLine

from .fixtures import fake_run


def header_line() -> HeaderLine:
    return HeaderLine(**header_identity(), engine={"engine": "test"}, units={}, seed=1, orders=(), actor="none",
                      stages=(), max_decisions=None)


def rechain(path, lines) -> None:
    """Write edited lines back with a consistent chain (a forger who rewrites every hash)."""
    out, prev = [], GENESIS
    for body in lines:
        body["prev"] = prev
        data = json.dumps(body, separators=(",", ":")).encode()
        out.append(data)
        prev = line_hash(data)
    path.write_bytes(b"\n".join(out) + b"\n")


def test_every_line_carries_the_hash_of_the_one_before(tmp_path):
    _, path = fake_run(tmp_path, max_decisions=30)
    raw = path.read_bytes().split(b"\n")[:-1]
    assert json.loads(raw[0])["prev"] == GENESIS
    for before, line in zip(raw, raw[1:]):
        assert json.loads(line)["prev"] == line_hash(before)


@pytest.mark.parametrize("victim", [3, 7, 15])
def test_one_changed_byte_fails_the_audit_at_that_line(tmp_path, victim):
    _, path = fake_run(tmp_path, ["hold fire"], max_decisions=30)
    raw = path.read_bytes().split(b"\n")
    line = bytearray(raw[victim - 1])
    at = line.index(b'"tic":') + 6
    line[at] = ord("9") if line[at] != ord("9") else ord("8")  # one digit of the tic changed
    raw[victim - 1] = bytes(line)
    path.write_bytes(b"\n".join(raw))
    report = audit(path)
    assert not report.passed and report.first_bad_line == victim
    assert "changed after it was written" in report.problem


def test_a_consistent_forgery_is_caught_by_the_spec_check(tmp_path):
    """Rewriting the chain does not help: a decision the spec would not make is named by its line."""
    _, path = fake_run(tmp_path, ["hold fire"], max_decisions=30)
    lines = [json.loads(l) for l in path.read_text().splitlines()]
    n = next(i for i, l in enumerate(lines) if l["type"] == "decision" and l["atoms"]["enemy_in_view"])
    lines[n]["masked"]["pressed"] = sorted(set(lines[n]["masked"]["pressed"]) | {"trigger"})
    out, prev = [], GENESIS
    for body in lines:
        body["prev"] = prev
        data = json.dumps(body, separators=(",", ":")).encode()
        out.append(data)
        prev = line_hash(data)
    path.write_bytes(b"\n".join(out) + b"\n")
    report = audit(path)
    assert report.first_bad_line == n + 1 and "mask" in report.problem


def test_goal_outside_the_domain_is_named(tmp_path):
    _, path = fake_run(tmp_path, ["never explore"], max_decisions=20)
    lines = [json.loads(l) for l in path.read_text().splitlines()]
    n = next(i for i, l in enumerate(lines) if l["type"] == "decision")
    lines[n]["goal"] = "EXPLORE"
    out, prev = [], GENESIS
    for body in lines:
        body["prev"] = prev
        data = json.dumps(body, separators=(",", ":")).encode()
        out.append(data)
        prev = line_hash(data)
    path.write_bytes(b"\n".join(out) + b"\n")
    report = audit(path)
    assert report.first_bad_line == n + 1 and "outside the domain" in report.problem


def test_a_full_disk_is_a_clear_error_and_keeps_what_was_written(tmp_path, monkeypatch):
    path = tmp_path / "r.jsonl"
    writer = RecordWriter(path)
    writer.write(header_line())
    writer.write(NoteLine("one"))

    real_write = os.write
    calls = []

    def full(fd, data):  # the first write lands half of the line, the next finds the disk full
        calls.append(len(data))
        if len(calls) == 1:
            return real_write(fd, bytes(data[: len(data) // 2]))
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr("vdsg.record.os.write", full)
    with pytest.raises(RecordError, match="disk full"):
        writer.write(NoteLine("two"))
    monkeypatch.setattr("vdsg.record.os.write", real_write)
    with pytest.raises(RecordError, match="disk full"):  # and the writer takes no line after it
        writer.write(NoteLine("three"))
    writer.close()
    assert path.read_bytes().endswith(b"\n"), "the half-written line was cut off again"
    assert len(path.read_bytes().splitlines()) == 2
    assert audit(path).passed


def test_an_existing_record_is_never_overwritten(tmp_path):
    path = tmp_path / "r.jsonl"
    path.write_text("keep me\n")
    with pytest.raises(RecordError, match="already exists"):
        RecordWriter(path)
    assert path.read_text() == "keep me\n"


def test_the_last_line_is_covered_by_the_head_the_run_reports(tmp_path):
    """No line follows the summary to carry its hash; the run reports the record's head instead, and
    the audit gives the head of what is on disk, so an edit of the last line shows as a changed head."""
    summary, path = fake_run(tmp_path, max_decisions=20)
    raw = path.read_bytes().split(b"\n")[:-1]
    assert summary["record_head"] == line_hash(raw[-1])
    report = audit(path)
    assert report.passed and report.head == summary["record_head"]
    assert summary["record_head"] in report.sentence()
    last = json.loads(raw[-1])
    last["kills_map"] = 99.0  # the engine's own count, which no decision shows: the chain alone cannot see it
    raw[-1] = json.dumps(last, separators=(",", ":")).encode()
    path.write_bytes(b"\n".join(raw) + b"\n")
    edited = audit(path)
    assert edited.passed, "the chain holds: nothing follows the edited line"
    assert edited.head != summary["record_head"], "but its head is not the one the run reported"


def test_the_console_prints_the_head_beside_the_record(tmp_path):
    from vdsg.console import format_summary

    summary, path = fake_run(tmp_path, max_decisions=5)
    assert f"record: {path} (head SHA-256 {summary['record_head']})" in format_summary(summary)


def test_a_record_of_another_format_is_refused_in_one_line(tmp_path):
    _, path = fake_run(tmp_path, max_decisions=5)
    lines = [json.loads(l) for l in path.read_text().splitlines()]
    lines[0]["format"] = "vdsg-record/1"
    rechain(path, lines)
    report = audit(path)
    assert report.first_bad_line == 1
    assert report.problem == "the record is of format `vdsg-record/1`; this audit reads `vdsg-record/2` and `vdsg-record/3` only"


@pytest.mark.parametrize("edit, named", [
    (lambda d: d.pop("tic"), "`tic` is missing"),
    (lambda d: d.update(extra=1), "`extra` is not a field of a decision line"),
    (lambda d: d.update(met="yes"), "`met` is not a boolean"),
    (lambda d: d["buttons"]["pressed"].append("jump"), "`buttons.pressed["),
    (lambda d: d.update(scores=[None] * len(d["scores"])), "`scores[0]` is null but `scores_nonfinite` gives no value"),
])
def test_a_malformed_decision_line_is_named_by_its_field(tmp_path, edit, named):
    _, path = fake_run(tmp_path, max_decisions=8)
    lines = [json.loads(l) for l in path.read_text().splitlines()]
    n = next(i for i, l in enumerate(lines) if l["type"] == "decision")
    edit(lines[n])
    rechain(path, lines)
    report = audit(path)
    assert report.first_bad_line == n + 1
    assert report.problem.startswith("malformed decision line: ") and named in report.problem
