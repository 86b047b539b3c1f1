"""Per DOOM record: the longest run of decisions with no button pressed, and the explored share.

A decision counts as idle when the masked buttons (what the engine executed) are empty and no turn
was asked for. Runs under a standing order to hold position are counted apart (holding is then
what was asked). The explored share is the part of the reachable area (the open cells of the
navigator's grid a route reaches from the player start with every key on the map) within the
navigator's visited radius of some decision's pose (both from vdsg/bench/survey.py, the bench's own
columns). Also prints, per episode, the watchdog's firings and the level plan's steps done
(from the route sentences), the outcome, and whether the run stayed at or under the goal.

    .venv/bin/python benchmarks/episode_report.py RECORDS_DIR_OR_FILES... [--goal 35]
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import re
import sys

from vdsg.bench.survey import survey
from vdsg.errors import VdsgError


def episode(path: str) -> dict:
    """The survey of one record (vdsg/bench/survey.py, as `vdsg bench` reports it), with the
    watchdog's firings and the plan steps done read from its route sentences, and its outcome."""
    fired = steps_done = 0
    outcome = "?"
    with open(path) as f:
        for raw in f:
            try:
                line = json.loads(raw)
            except ValueError:
                continue
            if line.get("type") == "decision":
                route = line.get("route", "")
                fired += "no progress toward" in route
                steps_done += len(re.findall(r"plan step \d+ done", route))
            elif line.get("type") == "summary":
                outcome = line.get("outcome", outcome)
    try:
        found = survey(path)
    except VdsgError as exc:  # the map the record names is not readable here
        print(f"{os.path.basename(path)}: no explored share ({exc})", file=sys.stderr)
        return {"record": os.path.basename(path), "decisions": 0, "longest_idle": 0, "longest_idle_holding": 0,
                "watchdog": fired, "steps_done": steps_done, "outcome": outcome, "explored": None}
    return {"record": os.path.basename(path), "decisions": found.decisions, "longest_idle": found.longest_idle,
            "longest_idle_holding": found.longest_idle_holding, "watchdog": fired, "steps_done": steps_done,
            "outcome": outcome, "explored": found.explored}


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
    print(f"{'record':<24}{'decisions':>10}{'idle run':>10}{'held':>6}{'watchdog':>10}{'steps':>7}"
          f"{'explored':>10}  outcome")
    for path in files:
        e = episode(path)
        worst = max(worst, e["longest_idle"])
        explored = "-" if e["explored"] is None else f"{100 * e['explored']:.0f}%"
        print(f"{e['record']:<24}{e['decisions']:>10}{e['longest_idle']:>10}{e['longest_idle_holding']:>6}"
              f"{e['watchdog']:>10}{e['steps_done']:>7}{explored:>10}  {e['outcome']}")
    verdict = "met" if worst <= args.goal else "missed"
    print(f"longest idle run over {len(files)} episodes: {worst} decisions (goal ≤ {args.goal}: {verdict})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
