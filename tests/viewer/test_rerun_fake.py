"""The Rerun recording over the fake engine: what it writes, that Rerun reads it back, that it decides nothing."""

from __future__ import annotations

import io
import json
import os
from pathlib import Path
from dataclasses import dataclass

import numpy as np
import pytest

from tests.runtime.fixtures import ARENA
from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator
from vdsg.console import Console
from vdsg.engines.base import Observation
from vdsg.engines.fake import FakeEngine
from vdsg.errors import RecordError
from vdsg.intake import StandingOrders
from vdsg.record import RecordWriter
from vdsg.referee import Referee
from vdsg.session import Run, RunConfig
from vdsg.engines.fake_situation import FakeSituation
from vdsg.viewer import TRAIL_POINTS, RerunLog, Trail, attach_rerun

from .rrd import MAGIC, component, read_rrd, verify_rrd

DECISIONS = 60


@dataclass
class FramedFake(FakeEngine):
    """The fake engine, rendering a tiny frame whose brightness follows the heading."""

    def _observe(self, outcome, shot: bool = False) -> Observation:
        obs = super()._observe(outcome, shot)
        if not obs.terminal:
            obs.frame = np.full((24, 32, 3), int(obs.pose.angle_deg * 255 / 360), dtype=np.uint8)
        return obs


def fake_run(tmp_path, orders=("hold fire",), engine_type=FramedFake) -> Run:
    """A Run over the fake engine built by hand, as tests/runtime/fixtures.py builds its referee."""
    engine = engine_type(things=ARENA)
    record = RecordWriter(tmp_path / "record.jsonl")
    referee = Referee(engine, FakeSituation(engine.units), RuleActor(engine.units), Actuator(engine.units), StandingOrders(),
                      record=record, console=Console("quiet", io.StringIO()), max_decisions=DECISIONS)
    return Run(RunConfig(engine="fake", orders=tuple(orders)), engine, referee, record)


def decision_lines(path):
    return [line for line in path.read_bytes().splitlines() if json.loads(line)["type"] == "decision"]


@pytest.fixture(scope="module")
def recorded(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("rerun")
    run = fake_run(tmp)
    log = attach_rerun(run, tmp / "run.rrd")
    summary = run.play()
    return tmp, summary, log, read_rrd(tmp / "run.rrd")


def test_the_file_is_an_rrd_rerun_reads_back(recorded):
    tmp, summary, log, entities = recorded
    data = (tmp / "run.rrd").read_bytes()
    assert data[:4] == MAGIC and len(data) > 1000
    assert log.failed is None and log.decisions == summary["decisions"] == DECISIONS
    for entity in ("/frame", "/map/pilot/position", "/map/pilot/heading", "/decision", "/log/goal",
                   "/vitals/health", "/damage/dealt", "/damage/taken"):
        assert [r["decision"] for r in entities[entity]] == list(range(DECISIONS)), entity


def test_the_file_passes_rerun_verification_and_printed_nothing(recorded, capfd):
    tmp, summary, log, entities = recorded
    passed, said = verify_rrd(tmp / "run.rrd")
    assert passed, said
    assert log.finalised()


def test_a_recorded_run_prints_nothing_of_reruns(tmp_path):
    """In a fresh process (the SDK reads RUST_LOG once, at its first import): no line on stderr."""
    import subprocess
    import sys

    script = (
        "import sys; from pathlib import Path; sys.path.insert(0, sys.argv[1])\n"
        "from tests.viewer.test_rerun_fake import fake_run\n"
        "from vdsg.viewer import attach_rerun\n"
        "run = fake_run(Path(sys.argv[2])); attach_rerun(run, Path(sys.argv[2]) / 'run.rrd'); run.play()\n"
    )
    root = Path(__file__).resolve().parents[2]
    env = {k: v for k, v in os.environ.items() if k != "RUST_LOG"}
    done = subprocess.run([sys.executable, "-c", script, str(root), str(tmp_path)], capture_output=True, text=True,
                          env=env, timeout=120)
    assert done.returncode == 0 and done.stderr == "" and done.stdout == "", done.stderr
    assert verify_rrd(tmp_path / "run.rrd")[0]


def test_scalars_and_words_match_the_record(recorded):
    tmp, summary, log, entities = recorded
    rows = [json.loads(line) for line in decision_lines(tmp / "record.jsonl")]
    health = [v[0] for v in component(entities["/vitals/health"], "Scalars:scalars")]
    assert health == [r["vitals"]["health"] for r in rows]
    goals = [t[0] for t in component(entities["/log/goal"], "TextLog:text")]
    said = []
    for r in rows:
        where = " ".join(x for x in (r["target"], r["route"]) if x)
        said.append(f"{r['goal']}: {r['reason']}" + (f"; {where}" if where else ""))
    assert goals == said
    pages = [t[0] for t in component(entities["/decision"], "TextDocument:text")]
    assert len(pages) == len(rows)
    for r, page in zip(rows, pages):
        assert f"**decision {r['n']}** — {r['goal']}" in page and "`hold fire` in force" in page
    assert component(entities["/log/orders"], "TextLog:text") == [["`hold fire` in force"]]  # said once
    assert component(entities["/log/summary"], "TextLog:text")[0][0].startswith(summary["outcome"])


def test_pose_is_drawn_north_up(recorded):
    tmp, summary, log, entities = recorded
    rows = [json.loads(line) for line in decision_lines(tmp / "record.jsonl")]
    drawn = [p[0] for p in component(entities["/map/pilot/position"], "Points2D:positions")]
    expected = [(r["pose"]["x"], -r["pose"]["y"]) for r in rows]
    assert np.allclose(drawn, expected, atol=0.01)
    trail = component(entities["/map/trail"], "LineStrips2D:strips")[-1][0]
    assert np.allclose(trail[0], expected[0], atol=0.01)


def test_frames_are_the_engine_frames(recorded):
    tmp, summary, log, entities = recorded
    blobs = component(entities["/frame"], "EncodedImage:blob")
    assert len(blobs) == DECISIONS and all(bytes(b[0][:2]) == b"\xff\xd8" for b in blobs)  # JPEG


def test_no_walls_without_a_navigator(recorded):
    tmp, summary, log, entities = recorded
    assert "/map/walls" not in entities and "/map/route" not in entities


def test_the_viewer_changes_no_decision(tmp_path):
    (tmp_path / "plain").mkdir()
    (tmp_path / "viewed").mkdir()
    fake_run(tmp_path / "plain").play()
    run = fake_run(tmp_path / "viewed")
    attach_rerun(run, tmp_path / "viewed" / "run.rrd")
    run.play()
    plain = decision_lines(tmp_path / "plain" / "record.jsonl")
    viewed = decision_lines(tmp_path / "viewed" / "record.jsonl")
    assert len(plain) == DECISIONS and viewed == plain  # byte for byte, hash chain included


def test_an_engine_without_frames_is_recorded_without_them(tmp_path):
    run = fake_run(tmp_path, engine_type=FakeEngine)
    attach_rerun(run, tmp_path / "run.rrd")
    run.play()
    entities = read_rrd(tmp_path / "run.rrd")
    assert "/frame" not in entities and len(entities["/map/pilot/position"]) == DECISIONS


def test_a_viewer_failure_stops_the_viewer_not_the_run(tmp_path, capsys):
    run = fake_run(tmp_path)
    log = attach_rerun(run, tmp_path / "run.rrd")
    broken_at = 5

    def break_the_viewer(obs, facts, line):  # runs before the viewer's own hook
        if line["n"] == broken_at:
            line.pop("receipts")

    run.referee.hooks.on_decision.insert(0, break_the_viewer)
    summary = run.play()
    assert summary["decisions"] == DECISIONS and summary["error"] is None
    assert log.failed is not None and log.decisions == broken_at
    err = capsys.readouterr().err.splitlines()
    assert len(err) == 1 and err[0].startswith("vdsg: the Rerun recording") and "decision 5" in err[0]


def test_an_unwritable_path_is_a_one_line_record_error(tmp_path):
    blocker = tmp_path / "a-file"
    blocker.write_text("")
    run = fake_run(tmp_path)
    with pytest.raises(RecordError, match="cannot write a Rerun recording at `.*a-file/run.rrd`") as info:
        attach_rerun(run, blocker / "run.rrd")
    assert "\n" not in str(info.value)
    run.record.close()


def test_finish_twice_is_harmless(tmp_path):
    log = RerunLog(tmp_path / "x.rrd", FakeEngine().units)
    log.finish()
    log.finish()
    assert (tmp_path / "x.rrd").read_bytes()[:4] == MAGIC


def test_the_trail_is_bounded_and_keeps_both_ends():
    trail = Trail(spacing=1.0)
    assert trail.add(0, 0) and not trail.add(0.5, 0)  # closer than the spacing: not kept
    for i in range(1, 5 * TRAIL_POINTS):
        trail.add(float(i), 0.0)
    points = trail.points()
    assert len(points) <= TRAIL_POINTS
    assert points[0] == (0.0, 0.0)
    assert points[-1][0] >= 5 * TRAIL_POINTS - 1 - trail.spacing
