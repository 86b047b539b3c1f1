"""A million order phrases through intake, in-process, with meaning checked: 0 crashes, and the rate.

    .venv/bin/python benchmarks/fuzz_orders_million.py                 # 10^6 phrases, seed 0
    .venv/bin/python benchmarks/fuzz_orders_million.py --phrases 100000 --seed 3

Phrases come from vdsg/intake/phrasegen.py (derivations of orders.lark, mutations with hostile
characters, token salad, arbitrary text, over-long pastes), in sessions of one to four phrases
into fresh standing orders; each is checked by vdsg.intake.fuzz.check_phrase (a refusal has a
reason and changes nothing; an accepted set can be met, narrows, and every clause's canonical
text parses back to the same clause). One session in three takes its orders for DOOM's weapons,
one in three for Wolfenstein's, one for every weapon of the spec. Prints the counts, the rate per
wall-clock second and per CPU second (the machine is shared: the CPU figure is the one that does
not depend on the other processes), and the load average. Exit 1 on any crash.
"""

from __future__ import annotations

import argparse
import json
import os
import random
import sys
import time

from vdsg.intake.fuzz import FuzzCounts, check_session
from vdsg.intake.phrasegen import session
from vdsg.session import arsenal_of


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--phrases", type=int, default=1_000_000)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--every", type=int, default=100_000, help="print progress every N phrases")
    args = parser.parse_args(argv)
    arsenals = (arsenal_of("doom"), arsenal_of("wolf"), None)
    rng = random.Random(args.seed)
    counts = FuzzCounts()
    check_session(["hold fire"], FuzzCounts())  # load the conflict table before the clock starts
    wall, cpu = time.perf_counter(), time.process_time()
    mark = args.every
    while counts.phrases < args.phrases:
        texts = session(rng)[: args.phrases - counts.phrases]
        check_session(texts, counts, arsenals[counts.sessions % 3])
        if counts.phrases >= mark:
            mark += args.every
            print(f"  {counts.phrases:>9,} phrases, {counts.crashes} crashes, "
                  f"{counts.phrases / (time.perf_counter() - wall):,.0f}/s", file=sys.stderr, flush=True)
    wall_s, cpu_s = time.perf_counter() - wall, time.process_time() - cpu
    report = counts.to_json() | {
        "seed": args.seed, "wall_s": round(wall_s, 1), "cpu_s": round(cpu_s, 1),
        "phrases_per_wall_s": round(counts.phrases / wall_s), "phrases_per_cpu_s": round(counts.phrases / cpu_s),
        "load_average": [round(x, 1) for x in os.getloadavg()], "cores": os.cpu_count(),
    }
    print(json.dumps(report))
    return 1 if counts.crashes else 0


if __name__ == "__main__":
    sys.exit(main())
