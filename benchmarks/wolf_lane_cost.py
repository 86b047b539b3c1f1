"""What the Wolfenstein lane costs per decision: the situation report, the navigator's plan, and the whole decision.

Usage: .venv/bin/python benchmarks/wolf_lane_cost.py [--map N] [--seeds N]

Plays the seeds one after another in this process (the same runs `vdsg play` builds), timing with
perf_counter the lane's situation report (WolfLaneSituation.report: navigator update + facts), the
router's steer (NavigatorRouter.steer: one plan), and the referee's whole decision (engine step
excluded). Prints the median and the 95th percentile in milliseconds.
"""

from __future__ import annotations

import argparse
import io
import statistics
import time

from vdsg.console import Console
from vdsg.navigator.steering import NavigatorRouter
from vdsg.wolf.lane import WolfLaneSituation
from vdsg.referee import Referee
from vdsg.session import RunConfig, build_run


def timed(cls, name: str, into: list[float]) -> None:
    original = getattr(cls, name)

    def wrapper(self, *args, **kwargs):
        started = time.perf_counter()
        try:
            return original(self, *args, **kwargs)
        finally:
            into.append((time.perf_counter() - started) * 1000.0)

    setattr(cls, name, wrapper)


def summary(label: str, values: list[float]) -> str:
    ordered = sorted(values)
    p95 = ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))]
    return f"{label:28s} n={len(values):5d}  p50 {statistics.median(values):6.3f} ms  p95 {p95:6.3f} ms"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default="1")
    parser.add_argument("--seeds", type=int, default=5)
    args = parser.parse_args()
    report, steer, decide = [], [], []
    timed(WolfLaneSituation, "report", report)
    timed(NavigatorRouter, "steer", steer)
    timed(Referee, "_decide", decide)
    for seed in range(1, args.seeds + 1):
        run = build_run(RunConfig(engine="wolf", map=args.map, seed=seed), record_path=None,
                        console=Console("quiet", io.StringIO()))
        run.play()
    print(f"map {args.map}, {args.seeds} seeds")
    print(summary("situation report", report))
    print(summary("plan (router steer)", steer))
    print(summary("whole decision (no engine)", decide))


if __name__ == "__main__":
    main()
