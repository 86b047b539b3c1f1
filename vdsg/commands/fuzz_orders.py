"""`vdsg fuzz-orders --examples N`: the phrase fuzzing of tests/grammar/, run from the command line.

Prints how many phrases were accepted, refused (by cause) and found contradictory (on their own or
against the standing orders), and how many crashed; exit 1 when anything crashed. Needs Hypothesis
(a test extra: `pip install 'vdsg[test]'`).
"""

from __future__ import annotations

import argparse
import json
import sys

from vdsg.errors import VdsgError

NAME = "fuzz-orders"
HELP = "fuzz order intake with generated, mutated and arbitrary phrases; count outcomes and crashes"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--examples", type=int, default=500, metavar="N", help="sessions to generate (default 500)")
    parser.add_argument("--seed", type=int, default=0, metavar="S", help="Hypothesis seed (default 0)")
    parser.add_argument("--json", action="store_true", help="counts as one JSON object")


def run(args: argparse.Namespace) -> int:
    if args.examples < 1:
        raise VdsgError(f"--examples must be at least 1, not `{args.examples}`")
    try:
        from vdsg.intake.fuzz import run_fuzz
    except ModuleNotFoundError as exc:
        raise VdsgError(f"fuzz-orders needs `{exc.name}` (install the test extra: pip install 'vdsg[test]')") from None
    from vdsg.progress import Progress

    with Progress(args.examples, "fuzzing orders", quiet=args.json, unit="session") as bar:
        counts = run_fuzz(args.examples, args.seed, on_session=bar.update)
    report = counts.to_json()
    if args.json:
        print(json.dumps(report))
    else:
        causes = ", ".join(f"{n} {c.replace('_', ' ')}" for c, n in report["refused_by_cause"].items())
        print(
            f"sessions: {report['sessions']}  phrases: {report['phrases']}  accepted: {report['accepted']}  "
            f"refused: {report['refused']} ({causes})  contradictions: {report['contradictions']}  "
            f"crashes: {report['crashes']}"
        )
    if counts.crashes:
        print(f"vdsg: {counts.crashes} crash(es); first: {counts.first_crash}", file=sys.stderr)
        return 1
    return 0
