"""Dead waits in records: the longest run of decisions with no button pressed, per episode.

A decision counts as idle when the masked buttons (what the engine executed) are empty and no turn
was asked for. Runs under a standing order to hold position are counted apart (holding is then
what was asked). Also prints, per episode, the watchdog's firings and the level plan's steps done
(from the route sentences), the outcome, and whether the run stayed at or under the goal.

    .venv/bin/python benchmarks/dead_waits.py RECORDS_DIR_OR_FILES... [--goal 35]
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys


def episode(path: str) -> dict:
    longest = run = 0
    held_longest = held_run = 0
    fired = steps_done = decisions = 0
    outcome = "?"
    with open(path) as f:
        for raw in f:
            line = json.loads(raw)
            if line.get("type") == "decision":
                decisions += 1
                masked = line["masked"]
                idle = not masked["pressed"] and not masked.get("turn_deg")
                holding = any("hold position" in str(o.get("text", o)).lower() for o in line["orders"])
                route = line.get("route", "")
                fired += "no progress toward" in route
                steps_done += route.count("plan step") and route.count(" done:")
                if idle and holding:
                    held_run += 1
                    held_longest = max(held_longest, held_run)
                    run = 0
                elif idle:
                    run += 1
                    longest = max(longest, run)
                    held_run = 0
                else:
                    run = held_run = 0
            elif line.get("type") in ("end", "footer", "summary"):
                outcome = line.get("outcome", outcome)
    return {"record": os.path.basename(path), "decisions": decisions, "longest_idle": longest,
            "longest_idle_holding": held_longest, "watchdog": fired, "steps_done": steps_done,
            "outcome": outcome}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+")
    parser.add_argument("--goal", type=int, default=35)
    args = parser.parse_args(argv)
    files = []
    for p in args.paths:
        files += sorted(glob.glob(os.path.join(p, "*.jsonl"))) if os.path.isdir(p) else [p]
    if not files:
        print("error: no records found", file=sys.stderr)
        return 2
    worst = 0
    print(f"{'record':<24}{'decisions':>10}{'idle run':>10}{'held':>6}{'watchdog':>10}{'steps':>7}  outcome")
    for path in files:
        e = episode(path)
        worst = max(worst, e["longest_idle"])
        print(f"{e['record']:<24}{e['decisions']:>10}{e['longest_idle']:>10}{e['longest_idle_holding']:>6}"
              f"{e['watchdog']:>10}{e['steps_done']:>7}  {e['outcome']}")
    verdict = "met" if worst <= args.goal else "missed"
    print(f"longest idle run over {len(files)} episodes: {worst} decisions (goal ≤ {args.goal}: {verdict})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
