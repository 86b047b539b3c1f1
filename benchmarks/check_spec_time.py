"""How long `vdsg check-spec` takes: the median of several runs, each a fresh process (goal: < 3 s).

Prints the median per obligation (build = posing the query from the spec, solve = Z3), the median
of the command's own total (the sum the table reports) and of the whole process's wall time,
start-up and imports included.

    .venv/bin/python benchmarks/check_spec_time.py [--runs 5]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path

GOAL_S = 3.0


def one_run(vdsg: str) -> tuple[float, dict]:
    started = time.perf_counter()
    done = subprocess.run([vdsg, "check-spec", "--json"], capture_output=True, text=True, check=False)
    wall = time.perf_counter() - started
    if done.returncode != 0:
        sys.exit(f"check-spec failed (exit {done.returncode}):\n{done.stdout}{done.stderr}")
    return wall, json.loads(done.stdout)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    args = parser.parse_args()
    vdsg = str(Path(sys.executable).with_name("vdsg"))
    runs = [one_run(vdsg) for _ in range(args.runs)]
    walls = [w for w, _ in runs]
    totals = [doc["seconds"] for _, doc in runs]
    print(f"vdsg check-spec, {args.runs} runs, z3 {runs[0][1]['z3']}, {platform.processor() or platform.machine()}, "
          f"{os.cpu_count()} cores, load {os.getloadavg()[0]:.2f}")
    print(f"{'obligation':20} {'build ms':>9} {'solve ms':>9}")
    for i, row in enumerate(runs[0][1]["obligations"]):
        build = statistics.median(doc["obligations"][i]["build_seconds"] for _, doc in runs) * 1000
        solve = statistics.median(doc["obligations"][i]["solve_seconds"] for _, doc in runs) * 1000
        print(f"{row['obligation']:20} {build:9.0f} {solve:9.0f}")
    total, wall = statistics.median(totals), statistics.median(walls)
    print(f"median total (the table's sum): {total:.2f} s   median wall (whole process): {wall:.2f} s   "
          f"goal < {GOAL_S:.0f} s: {'met' if wall < GOAL_S else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
