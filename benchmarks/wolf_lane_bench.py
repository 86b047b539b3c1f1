"""The Wolfenstein lane's acceptance figures: clear rate, median time, door share, deaths and their causes.

Usage: .venv/bin/python benchmarks/wolf_lane_bench.py [--map N] [--seeds N] [--seed-base S] [--skill D]
                                                      [--workers N] [--out DIR]

Runs the same episodes `vdsg bench --engine wolf --map N --seeds N` runs (the same runner, worker
processes and audit), then reads every record back and counts, per episode, the decisions spent at
doors (vdsg.wolf.lane.DOOR_DEFINITION: the decision's route sentence says the pilot is turning to,
opening, or waiting for a door its route's next step enters) and the USE presses made on doors,
and the engine's floor: each passage through a door (one opening of it) takes the 64 tics a door
needs to open (vdsg.wolf.lane.DOOR_OPEN_TICS), so no pilot spends fewer decisions at doors than
passages × 64 / tics per decision. Prints a row per episode and the summary; the door share is the
sum of door decisions over the sum of all decisions (and the median of the per-episode shares
beside it); "over the floor" is the sum of door decisions over the sum of the floors (goal ≤ 1.1).
"""

from __future__ import annotations

import argparse
import json
import statistics
import tempfile
import time
from pathlib import Path

from vdsg.bench.runner import episodes_for, run_bench
from vdsg.wolf.lane import DOOR_OPEN_TICS, door_tally_of_record
from vdsg.session import RunConfig


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default="1")
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--seed-base", type=int, default=1)
    parser.add_argument("--skill", type=int, default=None)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--timeout", type=float, default=180.0)
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    out = Path(args.out or tempfile.mkdtemp(prefix="wolf-lane-bench-"))
    out.mkdir(parents=True, exist_ok=True)
    config = RunConfig(engine="wolf", map=args.map, skill=args.skill, timeout_s=args.timeout)
    episodes = episodes_for(config, range(args.seed_base, args.seed_base + args.seeds), out)
    started = time.perf_counter()
    result = run_bench(episodes, workers=args.workers)
    wall = time.perf_counter() - started
    rows = sorted(result.rows, key=lambda r: r.seed)
    print(f"map {args.map}, skill {args.skill if args.skill is not None else 'default'}, {len(rows)} episodes, "
          f"{args.workers} workers, {wall:.0f} s wall; records in {out}/")
    print("seed  outcome       game s  decisions  at doors  share  passages  floor  x floor  USE on doors  audit   death")
    tallies = []
    for row in rows:
        tally = door_tally_of_record(row.record) if row.record else None
        tallies.append(tally)
        death = row.death.cause() if row.death else ""
        share = f"{tally.share:5.1%}" if tally else "    -"
        over = f"{tally.over_floor:7.2f}" if tally and tally.over_floor is not None else "      -"
        floor = f"{tally.floor:5.0f}" if tally and tally.floor is not None else "    -"
        print(f"{row.seed:4d}  {row.outcome:12s}  {row.game_time_s or 0:6.1f}  {row.decisions or 0:9d}  "
              f"{tally.at_doors if tally else 0:8d}  {share}  {tally.passages if tally else 0:8d}  {floor}  {over}  "
              f"{tally.door_presses if tally else 0:12d}  "
              f"{'passed' if row.audit_passed else 'FAILED':6s}  {death}")
    cleared = [r for r in rows if r.cleared]
    counted = [t for t in tallies if t and t.decisions]
    total = sum(t.decisions for t in counted)
    at_doors = sum(t.at_doors for t in counted)
    print(f"\ncleared {len(cleared)}/{len(rows)}")
    if cleared:
        print(f"median game time over the cleared runs: {statistics.median(r.game_time_s for r in cleared):.1f} s")
    if counted:
        print(f"door share: {at_doors}/{total} decisions = {at_doors / total:.1%} "
              f"(median per episode {statistics.median(t.share for t in counted):.1%}); "
              f"USE presses on doors: {sum(t.door_presses for t in counted)}")
        floors = sum(t.floor or 0.0 for t in counted)
        if floors:
            print(f"at doors over the engine's floor: {at_doors}/{floors:.0f} decisions = {at_doors / floors:.2f}x "
                  f"({sum(t.passages for t in counted)} passages x {DOOR_OPEN_TICS} tics; goal <= 1.1x)")
    deaths = [r for r in rows if r.death]
    print(f"deaths: {len(deaths)}" + "".join(f"\n  seed {r.seed}: {r.death.cause()}" for r in deaths))
    (out / "wolf_lane_bench.json").write_text(json.dumps({
        "rows": [r.to_json() | {"doors": t.to_json() if t else None} for r, t in zip(rows, tallies)],
        "door_share": at_doors / total if total else None,
        "over_floor": at_doors / sum(t.floor or 0.0 for t in counted) if any(t.floor for t in counted) else None,
    }, indent=1) + "\n")


if __name__ == "__main__":
    main()
