"""`vdsg bench --ray`: the same episodes as Ray tasks on a local Ray instance (started once for the
module: two CPUs, no dashboard, Ray's logging kept off the console), and by its address from a bench
in another process, as on a cluster.
Each record is gathered to the driver as bytes, lands in the bench's out folder and is audited
there; a bad address is one line."""

from __future__ import annotations

import json
import logging
import subprocess
import sys
from pathlib import Path

import pytest

from vdsg.audit import audit
from vdsg.cli import main


@pytest.fixture(scope="module")
def local_ray():
    import ray  # here, not at the top: every xdist worker imports each test module to collect it

    ray.init(num_cpus=2, include_dashboard=False, logging_level=logging.ERROR, log_to_driver=False)
    yield ray
    ray.shutdown()


def test_a_small_bench_runs_as_ray_tasks_and_every_record_is_audited_on_the_driver(local_ray, tmp_path, capsys):
    out, recordings = tmp_path / "bench", tmp_path / "rrd"
    code = main(["bench", "--engine", "wolf", "--seeds", "2", "--timeout", "3", "--ray", "--out", str(out),
                 "--rerun", str(recordings)])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    table = captured.out.splitlines()
    assert table[0].split()[:2] == ["seed", "outcome"]
    rows = [line for line in table if line.strip()[:1].isdigit()]
    assert len(rows) == 2 and all("passed" in line for line in rows), captured.out
    assert "audit: 2/2 records passed" in captured.out
    assert "as Ray tasks on a local Ray instance" in captured.err
    report = json.loads((out / "bench.json").read_text())
    assert report["ray"] == ""
    for row in report["rows"]:
        record = Path(row["record"])
        assert record.parent == out and record.is_file()
        audited = audit(record)
        assert audited.passed and audited.has_summary and audited.head == row["record_head"]
        # The worker wrote it in a folder of its own, gone now: the driver holds the only copy.
        written_at = Path(json.loads(record.read_bytes().splitlines()[-1])["record"])
        assert written_at != record and not written_at.parent.exists()
        # --rerun: the task's recording came back with the record, beside the driver's other recordings.
        assert (recordings / f"{record.stem}.rrd").stat().st_size > 0


@pytest.mark.parametrize("address, words", [
    ("127.0.0.1:1", "cannot reach a Ray cluster at `127.0.0.1:1`"),
    ("no-port-here", "`no-port-here` is not a Ray address"),
])
def test_a_bad_address_is_one_line_and_exit_2(tmp_path, address, words):
    out = tmp_path / "bench"
    result = subprocess.run([sys.executable, "-m", "vdsg.cli", "bench", "--engine", "wolf", "--seeds", "1",
                             "--ray", address, "--out", str(out)], capture_output=True, text=True, timeout=120)
    assert result.returncode == 2, result.stderr
    assert result.stderr.strip().splitlines() == [result.stderr.strip()] and words in result.stderr
    assert not out.exists()



def test_a_bench_in_another_process_joins_the_cluster_at_its_address(local_ray, tmp_path):
    # The module's local instance is a cluster like any other: its head answers at an address, and a
    # bench in a process of its own joins it there as a second driver (what `ray start --head` on a
    # cluster's first node, then `vdsg bench --ray HOST:PORT` on any machine, does).
    address = local_ray.get_runtime_context().gcs_address
    out = tmp_path / "bench"
    result = subprocess.run([sys.executable, "-m", "vdsg.cli", "bench", "--engine", "wolf", "--seeds", "1",
                             "--timeout", "2", "--ray", address, "--out", str(out), "--json"],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert f"as Ray tasks on the Ray cluster at {address}" in result.stderr
    report = json.loads((out / "bench.json").read_text())
    assert report["ray"] == address and len(report["rows"]) == 1
    assert audit(Path(report["rows"][0]["record"])).passed
