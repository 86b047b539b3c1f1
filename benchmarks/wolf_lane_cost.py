"""What a Wolfenstein decision costs: the situation report, the actuator (the navigator's plan), the eye, the whole.

Usage: .venv/bin/python benchmarks/wolf_lane_cost.py [--map N] [--seeds N] [--no-eye]

Plays the seeds one after another in this process (the same runs `vdsg play` builds, eye on unless
--no-eye), timing each stage through the referee's StageTimer (`build_run(..., timer=...)`; see
benchmarks/runtime_cost.py's LapTimer): the situation report (navigator update + facts), the
actuator (the router's plan and the command), each sense, and the whole decision with and without
the engine's step. The first decision of each episode is left out. Prints the median and the 95th
percentile in milliseconds, and the machine. Goal (issue 10): the whole decision with the eye
≤ 3 ms (the engine's step excluded).
"""

from __future__ import annotations

import argparse
import io
import os
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.runtime_cost import LapTimer, machine  # noqa: E402
from vdsg import Console, RunConfig, build_run  # noqa: E402


def summary(label: str, values: list[float]) -> str:
    ordered = sorted(values)
    p95 = ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))]
    return f"{label:40s} n={len(values):5d}  p50 {1e3 * statistics.median(values):6.3f} ms  p95 {1e3 * p95:6.3f} ms"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default="1")
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--no-eye", action="store_true")
    args = parser.parse_args()
    timer = LapTimer()
    senses: list[str] = []
    for seed in range(1, args.seeds + 1):
        run = build_run(RunConfig(engine="wolf", map=args.map, seed=seed, eye=not args.no_eye),
                        console=Console("quiet", io.StringIO()), timer=timer)
        senses = [s.name for s in run.referee.senses]
        run.play()
    d = timer.decisions
    load = os.getloadavg()
    print(f"machine: {machine()}; load average {load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f}")
    print(f"map {args.map}, seeds 1-{args.seeds}, senses: {', '.join(senses)}")
    print(summary("situation report", [x.get("situation", 0.0) for x in d]))
    print(summary("actuator (navigator plan)", [x.get("actuator", 0.0) for x in d]))
    for name in senses:
        print(summary(f"sense: {name}", [x.get(f"sense:{name}", 0.0) for x in d]))
    print(summary("record", [x.get("record", 0.0) for x in d]))
    print(summary("engine step", [x.get("engine", 0.0) for x in d]))
    whole = [sum(v for k, v in x.items() if k != "engine") for x in d]
    print(summary("whole decision (no engine step)", whole))
    print(summary("whole decision with the engine step", [sum(x.values()) for x in d]))
    verdict = "met" if statistics.median(whole) <= 3e-3 else "missed"
    print(f"goal: whole decision{'' if args.no_eye else ' with the eye'} ≤ 3 ms (median, no engine step): {verdict}")


if __name__ == "__main__":
    main()
