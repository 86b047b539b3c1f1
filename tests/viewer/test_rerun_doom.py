"""The Rerun recording of a short real DOOM run: frames, the navigator's walls, the route, and `play --rerun`."""

from __future__ import annotations

import json

import pytest

from tests.doom.helpers import build_witnessed, short_config, vdsg_cli
from vdsg.viewer import attach_rerun

from .rrd import MAGIC, component, read_rrd, verify_rrd

pytestmark = pytest.mark.engine


def test_a_short_doom_run_records_frames_walls_and_route(tmp_path):
    run, witness = build_witnessed(short_config(["hold fire"], timeout_s=3.0), tmp_path / "record.jsonl")
    navigator = run.extras["navigator"]
    log = attach_rerun(run, tmp_path / "run.rrd")
    summary = run.play()
    entities = read_rrd(tmp_path / "run.rrd")
    n = summary["decisions"]
    assert log.failed is None and n > 20
    passed, said = verify_rrd(tmp_path / "run.rrd")
    assert passed, said
    decisions = [json.loads(line) for line in (tmp_path / "record.jsonl").read_text().splitlines()
                 if '"type":"decision"' in line]
    assert len(decisions) == n and [r["decision"] for r in entities["/decision"]] == list(range(n))

    frames = component(entities["/frame"], "EncodedImage:blob")
    assert len(frames) == n
    walls = entities["/map/walls"]
    assert len(walls) == 1 and walls[0]["decision"] is None  # static: drawn once
    drawn = len(walls[0]["LineStrips2D:strips"]) + len(entities["/map/steps"][0]["LineStrips2D:strips"])
    assert drawn == len(navigator.source.map.linedefs)
    routes = [s[0] for s in component(entities["/map/route"], "LineStrips2D:strips") if s]  # [] clears the route
    assert routes and all(len(route) >= 2 for route in routes)
    health = [v[0] for v in component(entities["/vitals/health"], "Scalars:scalars")]
    assert health[0] == witness.units.full_health and len(health) == n


def test_play_with_rerun_writes_a_readable_file_and_a_normal_record(tmp_path):
    rrd, record = tmp_path / "out" / "run.rrd", tmp_path / "record.jsonl"
    result = vdsg_cli("play", "--timeout", "1", "--quiet", "--record", str(record), "--rerun", str(rrd), cwd=tmp_path)
    assert result.returncode == 0 and result.stderr == "", result.stderr  # nothing of Rerun's in the console
    assert verify_rrd(rrd)[0]
    assert rrd.read_bytes()[:4] == MAGIC
    entities = read_rrd(rrd)
    decisions = [json.loads(line) for line in record.read_text().splitlines() if '"type":"decision"' in line]
    assert len(entities["/frame"]) == len(decisions) > 0
    assert component(entities["/log/summary"], "TextLog:text")  # the file was closed after the summary
