"""How long `vdsg view` takes on a 400-decision record (and `vdsg report`, for the same record).

    .venv/bin/python benchmarks/view_speed.py [RECORD] [--decisions 400] [--engine doom|wolf] [--repeats 3] [--json]

Without RECORD, a record is made first: one episode of the chosen engine (seed 1, rule actor)
capped at `--decisions` decisions, with a game-time limit long enough not to stop it earlier
(the engine's own exit or a death can still end it sooner; the count used is printed). Then
`vdsg view RECORD -o FILE.rrd` runs `--repeats` times as a fresh process each (the import of the
Rerun SDK is part of what a user waits for), timed by wall clock and by the child's CPU time;
likewise `vdsg report RECORD -o FILE.png`. Prints medians, the machine and its load; asserts nothing.

Goal (issue 13): `vdsg view` of a 400-decision record in under 5 s.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from runtime_cost import machine  # noqa: E402

GOAL_S = 5.0
VDSG = [sys.executable, "-m", "vdsg.cli"]


def make_record(path: Path, engine: str, decisions: int) -> int:
    from vdsg import Console, RunConfig, build_run

    run = build_run(RunConfig(engine=engine, seed=1, timeout_s=3600.0), record_path=path,
                    console=Console("quiet", io.StringIO()))
    run.referee.max_decisions = decisions
    return int(run.play()["decisions"])


def timed(command: list[str]) -> tuple[float, float]:
    """(wall seconds, the child's user+system CPU seconds) of one command, which must succeed."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    done = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - started
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        raise SystemExit(f"`{' '.join(command)}` failed: {done.stderr.strip()}")
    return wall, (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("record", nargs="?", type=Path)
    parser.add_argument("--decisions", type=int, default=400)
    parser.add_argument("--engine", default="doom", choices=("doom", "wolf"))
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        record = args.record
        if record is None:
            record = Path(tmp) / "record.jsonl"
            make_record(record, args.engine, args.decisions)
        count = sum(1 for line in record.read_text().splitlines() if '"type":"decision"' in line)
        load_before = os.getloadavg()
        view = [timed(VDSG + ["view", str(record), "-o", str(Path(tmp) / f"v{i}.rrd")]) for i in range(args.repeats)]
        report = [timed(VDSG + ["report", str(record), "-o", str(Path(tmp) / f"r{i}.png")]) for i in range(args.repeats)]
        load_after = os.getloadavg()
    result = {
        "record": str(args.record) if args.record else f"{args.engine}, seed 1, made here",
        "decisions": count, "repeats": args.repeats,
        "view_wall_median_s": round(statistics.median(w for w, _ in view), 2),
        "view_cpu_median_s": round(statistics.median(c for _, c in view), 2),
        "report_wall_median_s": round(statistics.median(w for w, _ in report), 2),
        "report_cpu_median_s": round(statistics.median(c for _, c in report), 2),
        "goal_s": GOAL_S, "machine": machine(),
        "load_before": [round(x, 2) for x in load_before], "load_after": [round(x, 2) for x in load_after],
    }
    if args.json:
        print(json.dumps(result))
        return
    print(f"{result['record']}: {count} decisions, {args.repeats} runs each, fresh processes")
    print(f"  vdsg view:   median {result['view_wall_median_s']:.2f} s wall, {result['view_cpu_median_s']:.2f} s CPU "
          f"(goal < {GOAL_S:.0f} s)")
    print(f"  vdsg report: median {result['report_wall_median_s']:.2f} s wall, {result['report_cpu_median_s']:.2f} s CPU")
    print(f"  machine: {result['machine']}; load average {result['load_before']} before, {result['load_after']} after")


if __name__ == "__main__":
    main()
