"""`vdsg fuzz-orders`: fuzz order intake in-process and count what happened.

`--phrases N` (the default, 20,000) draws phrases from vdsg/intake/phrasegen.py — derivations of
the grammar, mutations, token salad, arbitrary text — thousands a second; `--examples N` runs N
Hypothesis sessions instead (slower: it explores and shrinks). Either way each phrase is checked
for meaning, not only for crashes (vdsg.intake.fuzz.check_phrase). Prints how many phrases were
accepted, refused (by cause) and found contradictory, how many crashed, and the rate; exit 1 when
anything crashed. `--engine` takes the orders for that engine's weapons.
"""

from __future__ import annotations

import argparse
import json
import sys
import time

from vdsg.errors import VdsgError, printable

NAME = "fuzz-orders"
HELP = "fuzz order intake with generated, mutated and arbitrary phrases; check meaning; count outcomes and crashes"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--phrases", type=int, metavar="N", help="phrases to draw in-process (default 20000)")
    mode.add_argument("--examples", type=int, metavar="N", help="Hypothesis sessions instead (needs the test extra)")
    parser.add_argument("--seed", type=int, default=0, metavar="S", help="random seed (default 0)")
    parser.add_argument("--engine", choices=("doom", "wolf"), help="take the orders for this engine's weapons")
    parser.add_argument("--json", action="store_true", help="counts as one JSON object")


def run(args: argparse.Namespace) -> int:
    count = args.examples if args.examples is not None else (args.phrases if args.phrases is not None else 20_000)
    if count < 1:
        flag = "--examples" if args.examples is not None else "--phrases"
        raise VdsgError(f"{flag} must be at least 1, not `{count}`")
    try:
        from vdsg.intake import fuzz
    except ModuleNotFoundError as exc:
        raise VdsgError(f"fuzz-orders needs `{exc.name}` (install the test extra: pip install 'vdsg[test]')") from None
    from vdsg.progress import Progress

    started = time.perf_counter()
    if args.examples is not None:
        with Progress(count, "fuzzing orders", quiet=args.json, unit="session") as bar:
            counts = fuzz.run_fuzz(count, args.seed, on_session=bar.update)
    else:
        from vdsg.session import arsenal_of

        with Progress(count, "fuzzing orders", quiet=args.json, unit="phrase") as bar:
            counts = fuzz.run_phrases(count, args.seed, arsenal_of(args.engine) if args.engine else None,
                                      on_session=bar.update)
    elapsed = time.perf_counter() - started
    report = counts.to_json() | {"seconds": round(elapsed, 2), "phrases_per_s": round(counts.phrases / elapsed)}
    if args.json:
        print(json.dumps(report))
    else:
        causes = ", ".join(f"{n} {c.replace('_', ' ')}" for c, n in report["refused_by_cause"].items())
        print(
            f"sessions: {report['sessions']}  phrases: {report['phrases']}  accepted: {report['accepted']}  "
            f"refused: {report['refused']} ({causes})  contradictions: {report['contradictions']}  "
            f"crashes: {report['crashes']}  ({report['phrases_per_s']} phrases/s)"
        )
    if counts.crashes:
        print(f"vdsg: {counts.crashes} crash(es); first: {printable(counts.first_crash)}", file=sys.stderr)
        return 1
    return 0
