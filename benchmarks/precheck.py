"""The pre-check: a causal plan to the exit on every map of Freedoom 1 and the first ten of Freedoom 2.

For each map (skill 3) it prints whether the exit is reachable, the plan's length (actions), the
keys it takes, whether it needed the secret exit, how many of its moves the navigator's grid does
not route (steps reached only on a relaxed grid, running jumps), and for an unreachable exit what
is missing.

    .venv/bin/python benchmarks/precheck.py [--maps E1M1,MAP01] [--skill 3] [--plans]
"""

from __future__ import annotations

import argparse
import os
import sys
import time

import vizdoom

from vdsg.doom.adapter import UNITS
from vdsg.doom.levelplan import RUN_UNITS_PER_TIC, fitting_time_limit_s, plan_walk_length, precheck
from vdsg.doom.wad import load_map

FREEDOOM1 = [f"E{e}M{m}" for e in range(1, 5) for m in range(1, 10)]
FREEDOOM2 = [f"MAP{n:02d}" for n in range(1, 11)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", default="", help="comma-separated map names (default: all 46)")
    parser.add_argument("--skill", type=int, default=3)
    parser.add_argument("--plans", action="store_true", help="print each plan's sentence")
    args = parser.parse_args(argv)
    folder = os.path.dirname(vizdoom.__file__)
    todo = [("freedoom1.wad", m) for m in FREEDOOM1] + [("freedoom2.wad", m) for m in FREEDOOM2]
    if args.maps:
        wanted = {m.strip().upper() for m in args.maps.split(",")}
        todo = [(w, m) for w, m in todo if m in wanted]
    print(f"{'wad':<14}{'map':<7}{'exit':<12}{'steps':>6}{'keys':>18}{'states':>8}{'s':>6}"
          f"{'walk m':>8}{'limit s':>8}{'off':>4}{'jumps':>6}  missing")
    unreachable = 0
    for wad, name in todo:
        t0 = time.perf_counter()
        doom_map = load_map(os.path.join(folder, wad), name)
        plan, planner = precheck(doom_map, args.skill)
        took = time.perf_counter() - t0
        cycles = [planner.machinery.cycle_tics(line) for line in planner.machinery.mechanisms]
        slowest = max((c for c in cycles if c is not None), default=0)
        walk_m = plan_walk_length(plan, planner.start_point) / UNITS.units_per_metre
        limit = fitting_time_limit_s(plan, planner.start_point, RUN_UNITS_PER_TIC * UNITS.tics_per_decision,
                                     UNITS.tics_per_decision, UNITS.tics_per_second, slowest)
        status = ("secret" if plan.secret else "reachable") if plan.reachable else "UNREACHABLE"
        status += "*" if plan.relaxed else ""
        unreachable += not plan.reachable
        keys = ",".join(plan.keys_needed) or "-"
        jumps = sum("running jump" in words for words in plan.unroutable)
        print(f"{wad:<14}{name:<7}{status:<12}{len(plan.steps):>6}{keys:>18}{plan.searched:>8}"
              f"{took:>6.1f}{walk_m:>8.0f}{limit:>8.0f}{len(plan.unroutable) - jumps:>4}{jumps:>6}"
              f"  {plan.missing}")
        if args.plans:
            print(f"    {plan.sentence()}")
        sys.stdout.flush()
    print(f"{len(todo) - unreachable}/{len(todo)} maps reachable at skill {args.skill}"
          " (* reachable only on the grid relaxed by half a cell); walk m: the plan's straight legs;"
          " limit s: the time limit that fits it (vdsg/doom/levelplan.py fitting_time_limit_s);"
          " off: steps the grid at the body's full radius does not reach; jumps: running jumps the"
          " plan needs (neither is on the navigator's grid: --plans names them)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
