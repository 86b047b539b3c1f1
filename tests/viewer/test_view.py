"""`vdsg view RECORD`: a Rerun recording from a record alone, for the fake engine and Wolfenstein 3D; bad input."""

from __future__ import annotations

import io
import json

import pytest

from tests.runtime.fixtures import fake_run
from vdsg.cli import main
from vdsg.viewer_record import read_record, record_to_rrd

from .rrd import component, read_rrd, verify_rrd

DECISION_ENTITIES = ("/map/pilot/position", "/map/pilot/heading", "/decision", "/log/goal", "/vitals/health")


def decisions_of(path):
    return [json.loads(line) for line in path.read_text().splitlines() if json.loads(line)["type"] == "decision"]


def check_recording(rrd, record):
    passed, said = verify_rrd(rrd)
    assert passed, said
    entities = read_rrd(rrd)
    rows = decisions_of(record)
    steps = [r["n"] for r in rows]
    for entity in DECISION_ENTITIES:
        assert [r["decision"] for r in entities[entity]] == steps, entity
    assert [v[0] for v in component(entities["/vitals/health"], "Scalars:scalars")] == [r["vitals"]["health"] for r in rows]
    goals = [t[0].split(":")[0] for t in component(entities["/log/goal"], "TextLog:text")]
    assert goals == [r["goal"] for r in rows]
    assert "/frame" not in entities  # a record holds no frames
    return entities


def test_a_fake_engine_record_becomes_a_recording_rerun_verifies(tmp_path, capsys):
    summary, record = fake_run(tmp_path, ["hold fire", "only use the shotgun"], max_decisions=80)
    rrd = tmp_path / "view.rrd"
    assert main(["view", str(record), "-o", str(rrd)]) == 0
    out = capsys.readouterr().out
    assert f"{summary['decisions']} decisions of a fake run" in out and "frames: none" in out and "map:" in out
    entities = check_recording(rrd, record)
    orders = [t[0] for t in component(entities["/log/orders"], "TextLog:text")]
    assert any("in force" in o for o in orders)
    assert "/map/extent" in entities and "/log/summary" in entities
    hits = [r for r in decisions_of(record) if r.get("damage")]
    assert len(entities.get("/log/damage", [])) == len(hits)


def test_the_default_output_is_beside_the_record(tmp_path, capsys):
    _, record = fake_run(tmp_path, max_decisions=10)
    assert main(["view", str(record)]) == 0
    assert (tmp_path / "record.rrd").exists() and verify_rrd(tmp_path / "record.rrd")[0]


@pytest.mark.engine
def test_a_wolf_record_becomes_a_recording_rerun_verifies(tmp_path):
    from vdsg.console import Console
    from vdsg.session import RunConfig, build_run

    record = tmp_path / "wolf.jsonl"
    run = build_run(RunConfig(engine="wolf", map="1", orders=("hold fire",), timeout_s=3.0, seed=1),
                    record_path=record, console=Console("quiet", io.StringIO()))
    summary = run.play()
    viewed = record_to_rrd(read_record(record), tmp_path / "wolf.rrd")
    assert viewed.decisions == summary["decisions"] > 0
    check_recording(tmp_path / "wolf.rrd", record)


def one_line_error(capsys, *argv) -> str:
    assert main(list(argv)) == 2
    err = capsys.readouterr().err
    assert err.startswith("vdsg: ") and err.count("\n") == 1 and "Traceback" not in err
    return err


def test_a_record_of_another_format_is_one_line(tmp_path, capsys):
    _, record = fake_run(tmp_path, max_decisions=3)
    lines = record.read_text().splitlines()
    header = json.loads(lines[0])
    header["format"] = "vdsg-record/1"
    old = tmp_path / "old.jsonl"
    old.write_text("\n".join([json.dumps(header), *lines[1:]]) + "\n")
    err = one_line_error(capsys, "view", str(old), "-o", str(tmp_path / "x.rrd"))
    assert "`vdsg-record/1` record" in err and "vdsg-record/2" in err
    assert not (tmp_path / "x.rrd").exists()


def test_malformed_records_are_one_line(tmp_path, capsys):
    _, record = fake_run(tmp_path, max_decisions=3)
    lines = record.read_text().splitlines()
    bad = json.loads(lines[1])
    bad["pose"]["x"] = "east"
    broken = tmp_path / "broken.jsonl"
    broken.write_text("\n".join([lines[0], json.dumps(bad), *lines[2:]]) + "\n")
    err = one_line_error(capsys, "view", str(broken))
    assert "line 2" in err and "`pose.x`" in err
    (tmp_path / "text.jsonl").write_text("hello\n")
    assert "not JSON" in one_line_error(capsys, "view", str(tmp_path / "text.jsonl"))
    (tmp_path / "empty.jsonl").write_text("")
    assert "empty" in one_line_error(capsys, "view", str(tmp_path / "empty.jsonl"))
    assert "cannot read" in one_line_error(capsys, "view", str(tmp_path / "missing.jsonl"))
