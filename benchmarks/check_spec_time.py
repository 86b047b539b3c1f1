"""How long `vdsg check-spec` takes: the median of several runs, each a fresh process (goal: < 3 s).

Prints the median per obligation (build = posing the query from the spec, solve = Z3), the median
of the command's own total (the sum the table reports), and of the whole process's wall time and
CPU time (user + system, start-up and imports included), with the load average before and after:
on a shared machine the wall time depends on the other processes, the CPU time much less.

    .venv/bin/python benchmarks/check_spec_time.py [--runs 5]
    .venv/bin/python benchmarks/check_spec_time.py --pose-ab 3   # the proofs' term keeping, on and off

`--pose-ab N`: in this one process, pose every obligation with the proofs' logic keeping the
connectives it builds (proofs/symbolic.py ProofLogic) and without (each built afresh), alternating,
N rounds; prints the CPU seconds of each and their ratio (side by side, so the load weighs on both).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import subprocess
import sys
import time
from pathlib import Path

GOAL_S = 3.0


def children_cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def one_run(vdsg: str) -> tuple[float, float, dict]:
    cpu = children_cpu()
    started = time.perf_counter()
    done = subprocess.run([vdsg, "check-spec", "--json"], capture_output=True, text=True, check=False)
    wall = time.perf_counter() - started
    cpu = children_cpu() - cpu
    if done.returncode != 0:
        sys.exit(f"check-spec failed (exit {done.returncode}):\n{done.stdout}{done.stderr}")
    return wall, cpu, json.loads(done.stdout)


def pose_ab(rounds: int) -> int:
    from vdsg.proofs import symbolic
    from vdsg.proofs.discharge import pose
    from vdsg.proofs.registry import OBLIGATIONS

    keeping = symbolic.ProofLogic._connective

    def afresh(self, name, build, operands):
        return build(*operands)

    seconds: dict[str, list[float]] = {"kept": [], "afresh": []}
    load_before = os.getloadavg()[0]
    for _ in range(rounds):
        for label, connective in (("afresh", afresh), ("kept", keeping)):
            symbolic.ProofLogic._connective = connective
            symbolic.LG._built.clear()
            started = time.process_time()
            for ob in OBLIGATIONS:
                pose(ob)
            seconds[label].append(time.process_time() - started)
    symbolic.ProofLogic._connective = keeping
    kept, afresh_s = statistics.median(seconds["kept"]), statistics.median(seconds["afresh"])
    print(f"posing {len(OBLIGATIONS)} obligations, {rounds} rounds, load {load_before:.2f} before, "
          f"{os.getloadavg()[0]:.2f} after: connectives kept {kept:.2f} s of CPU (median; "
          f"{', '.join(f'{x:.2f}' for x in seconds['kept'])}), built afresh {afresh_s:.2f} s "
          f"({', '.join(f'{x:.2f}' for x in seconds['afresh'])}): {afresh_s / kept:.1f} times less")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--pose-ab", type=int, metavar="ROUNDS", help="compare posing with and without the term keeping")
    args = parser.parse_args()
    if args.pose_ab:
        return pose_ab(args.pose_ab)
    vdsg = str(Path(sys.executable).with_name("vdsg"))
    load_before = os.getloadavg()[0]
    measured = [one_run(vdsg) for _ in range(args.runs)]
    load_after = os.getloadavg()[0]
    walls = [w for w, _, _ in measured]
    cpus = [c for _, c, _ in measured]
    runs = [(w, doc) for w, _, doc in measured]
    totals = [doc["seconds"] for _, doc in runs]
    print(f"vdsg check-spec, {args.runs} runs, {len(runs[0][1]['obligations'])} obligations, z3 {runs[0][1]['z3']}, "
          f"{platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"load {load_before:.2f} before, {load_after:.2f} after")
    print(f"{'obligation':20} {'build ms':>9} {'solve ms':>9}")
    for i, row in enumerate(runs[0][1]["obligations"]):
        build = statistics.median(doc["obligations"][i]["build_seconds"] for _, doc in runs) * 1000
        solve = statistics.median(doc["obligations"][i]["solve_seconds"] for _, doc in runs) * 1000
        print(f"{row['obligation']:20} {build:9.0f} {solve:9.0f}")
    total, wall, cpu = statistics.median(totals), statistics.median(walls), statistics.median(cpus)
    print(f"median total (the table's sum): {total:.2f} s   median wall (whole process): {wall:.2f} s   "
          f"median CPU (whole process): {cpu:.2f} s")
    print(f"goal < {GOAL_S:.0f} s: {'met' if wall < GOAL_S else 'NOT met'} on the wall clock, "
          f"{'met' if cpu < GOAL_S else 'NOT met'} in CPU time")
    return 0


if __name__ == "__main__":
    sys.exit(main())
