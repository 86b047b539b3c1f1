"""What `--rerun` costs a run: the same DOOM episode with and without the Rerun recording, in one process.

    .venv/bin/python benchmarks/rerun_overhead.py [--pairs N] [--timeout S] [--seed S] [--engine doom|wolf] [--json]

Each pair plays the same seed twice, once plain and once with `attach_rerun` (frames JPEG-compressed,
map, trail, route, words, vitals, the footer written at the end), the order inside a pair
alternating so drift on a shared machine falls on both alike. Timed: the whole `run.play()`,
closing the .rrd included (the building of the run is not timed), two ways: wall clock, and CPU
time — this process's (every thread, the SDK's own included) plus the engine's (ViZDoom runs the
game in a child process: its utime + stime from /proc). On a loaded shared machine the wall clock
swings with the neighbours' load; the CPU time is what the recording itself costs. Both runs of a pair decide
the same (the viewer changes no decision), which is checked: the decision counts must agree.
Prints the medians, the overhead of the median ratio, the machine and its load; asserts nothing.

Goal (issue 13): the recording slows a run by no more than 20 %.
"""

from __future__ import annotations

import argparse
import io
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from runtime_cost import machine  # noqa: E402

from vdsg import Console, RunConfig, build_run  # noqa: E402
from vdsg.viewer import attach_rerun  # noqa: E402

GOAL = 0.20


def children() -> list[int]:
    pid = os.getpid()
    out: list[int] = []
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            out += [int(c) for c in Path(f"/proc/{pid}/task/{task}/children").read_text().split()]
        except OSError:
            pass
    return out


def child_cpu(pids: list[int]) -> float:
    """utime + stime of these (living) processes, seconds."""
    total = 0
    for pid in pids:
        try:
            fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
        except OSError:
            continue
        total += int(fields[11]) + int(fields[12])  # utime, stime (fields 14 and 15 of stat)
    return total / os.sysconf("SC_CLK_TCK")


def one(config: RunConfig, folder: Path, rerun: bool) -> tuple[float, float, int, int]:
    """(wall seconds of play, CPU seconds of play, decisions, .rrd bytes) for one episode."""
    run = build_run(config, record_path=folder / "record.jsonl", console=Console("quiet", io.StringIO()))
    rrd = folder / "run.rrd"
    log = attach_rerun(run, rrd) if rerun else None
    engine = children()
    started, cpu, engine_cpu = time.perf_counter(), time.process_time(), child_cpu(engine)
    play = run.play  # closes the engine at the end: its CPU is read from the last decision's hook
    seen = {"engine": engine_cpu}
    run.referee.hooks.on_decision.append(lambda obs, facts, line: seen.__setitem__("engine", child_cpu(engine)))
    summary = play()
    wall = time.perf_counter() - started
    spent = (time.process_time() - cpu) + (seen["engine"] - engine_cpu)
    if log is not None and log.failed:
        raise SystemExit(f"the recording failed: {log.failed}")
    return wall, spent, int(summary["decisions"]), rrd.stat().st_size if rerun else 0


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pairs", type=int, default=5)
    parser.add_argument("--timeout", type=float, default=20.0, help="game seconds per episode (default 20)")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--engine", default="doom", choices=("doom", "wolf"))
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    config = RunConfig(engine=args.engine, seed=args.seed, timeout_s=args.timeout)
    plain, recorded, sizes, decisions = [], [], [], []
    cpu = {False: [], True: []}
    load_before = os.getloadavg()
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(args.pairs):
            order = (False, True) if i % 2 == 0 else (True, False)
            counts = {}
            for rerun in order:
                folder = Path(tmp) / f"{i}-{'rerun' if rerun else 'plain'}"
                folder.mkdir()
                wall, spent, n, size = one(config, folder, rerun)
                cpu[rerun].append(spent)
                counts[rerun] = n
                (recorded if rerun else plain).append(wall)
                if rerun:
                    sizes.append(size)
            if counts[True] != counts[False]:
                raise SystemExit(f"pair {i}: {counts[False]} decisions plain, {counts[True]} recorded: not the same episode")
            decisions.append(counts[False])
            print(f"pair {i + 1}/{args.pairs}: plain {plain[-1]:.2f} s ({cpu[False][-1]:.2f} s CPU), recorded "
                  f"{recorded[-1]:.2f} s ({cpu[True][-1]:.2f} s CPU), {decisions[-1]} decisions", file=sys.stderr)
    ratios = [r / p for r, p in zip(recorded, plain)]
    cpu_ratios = [r / p for r, p in zip(cpu[True], cpu[False])]
    result = {
        "engine": args.engine, "seed": args.seed, "timeout_s": args.timeout, "pairs": args.pairs,
        "decisions": decisions[0],
        "plain_median_s": round(statistics.median(plain), 3),
        "recorded_median_s": round(statistics.median(recorded), 3),
        "overhead_of_medians": round(statistics.median(recorded) / statistics.median(plain) - 1, 3),
        "median_ratio_overhead": round(statistics.median(ratios) - 1, 3),
        "ratios": [round(r, 3) for r in ratios],
        "plain_cpu_median_s": round(statistics.median(cpu[False]), 3),
        "recorded_cpu_median_s": round(statistics.median(cpu[True]), 3),
        "cpu_median_ratio_overhead": round(statistics.median(cpu_ratios) - 1, 3),
        "cpu_ratios": [round(r, 3) for r in cpu_ratios],
        "rrd_bytes_median": int(statistics.median(sizes)),
        "goal": GOAL,
        "machine": machine(),
        "load_before": [round(x, 2) for x in load_before],
        "load_after": [round(x, 2) for x in os.getloadavg()],
    }
    if args.json:
        print(json.dumps(result))
        return
    print(f"{args.engine}, seed {args.seed}, {result['decisions']} decisions per episode, {args.pairs} pairs (alternating)")
    print(f"  play without --rerun: median {result['plain_median_s']:.2f} s wall, {result['plain_cpu_median_s']:.2f} s CPU")
    print(f"  play with --rerun:    median {result['recorded_median_s']:.2f} s wall, {result['recorded_cpu_median_s']:.2f} s CPU "
          f"(.rrd median {result['rrd_bytes_median'] / 1e6:.1f} MB)")
    print(f"  overhead, CPU (ours + the engine's): {100 * result['cpu_median_ratio_overhead']:+.1f} % "
          f"(median of the pair ratios); goal ≤ {100 * GOAL:.0f} %")
    print(f"  overhead, wall clock: {100 * result['median_ratio_overhead']:+.1f} % (median of the pair ratios; "
          f"{100 * result['overhead_of_medians']:+.1f} % between the medians)")
    print(f"  machine: {result['machine']}; load average {result['load_before']} before, {result['load_after']} after")


if __name__ == "__main__":
    main()
