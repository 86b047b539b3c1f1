"""What the navigator's `plan()` costs over a window of decisions of one DOOM episode.

Plays the episode (rule policy, eye off: the same decisions as `vdsg bench --no-eye`) up to the
window's end and prints the CPU time `plan()` took over the window, its median per decision, and
how many wavefront searches the router ran there. Run it at two commits for a before and after on
the same trajectory.

    .venv/bin/python benchmarks/plan_window.py --map E1M2 --seed 1 --from 2600 --to 2700
"""

from __future__ import annotations

import argparse
import statistics
import time

from vdsg.navigator import navigator as navigator_module
from vdsg.session import RunConfig, build_run


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", default="E1M1")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--skill", type=int, default=3)
    parser.add_argument("--from", dest="start", type=int, required=True, help="first decision of the window")
    parser.add_argument("--to", dest="stop", type=int, required=True, help="the decision that ends it")
    args = parser.parse_args(argv)
    if not 0 <= args.start < args.stop:
        parser.error("the window must have --from < --to, both at least 0")
    seen: dict = {"cpu": []}
    plan = navigator_module.Navigator.plan

    def timed(self, *a, **k):
        began = time.process_time()
        result = plan(self, *a, **k)
        seen["cpu"].append(time.process_time() - began)
        seen["nav"] = self
        return result

    navigator_module.Navigator.plan = timed
    run = build_run(RunConfig(engine="doom", map=args.map, seed=args.seed, skill=args.skill, eye=False,
                              fit_timeout=True), record_path=None)

    def hook(obs, facts, line):
        if line["n"] == args.start:
            seen["cpu"], seen["searches"] = [], seen["nav"].router.searches
        if line["n"] == args.stop:
            raise KeyboardInterrupt  # the referee closes the episode as interrupted

    run.referee.hooks.on_decision.append(hook)
    run.play()
    if "searches" not in seen:
        print(f"the episode ended before decision {args.start}")
        return 1
    cpu = seen["cpu"] or [0.0]  # plan() runs only for the goals the route moves (EXPLORE, HEAL, RESUPPLY)
    print(f"{args.map} seed {args.seed}, decisions {args.start}-{args.stop}: plan() {sum(cpu):.2f} s of CPU "
          f"in {len(seen['cpu'])} calls, median {statistics.median(cpu) * 1000:.1f} ms a call, "
          f"{seen['nav'].router.searches - seen['searches']} searches")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
