"""`vdsg audit RECORD`: re-verify a recorded run decision by decision against the spec."""

from __future__ import annotations

import argparse
import json
import sys

from vdsg.audit import audit

NAME = "audit"
HELP = "re-check every decision of a record against the spec; name the first broken line"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("records", nargs="+", metavar="RECORD", help="record.jsonl file(s) written by play or bench")
    parser.add_argument("--json", action="store_true", help="one JSON report per record")


def run(args: argparse.Namespace) -> int:
    failed = 0
    for path in args.records:
        report = audit(path)
        failed += not report.passed
        if args.json:
            print(json.dumps(report.to_json()))
        else:
            print(f"{path}: {report.sentence()}")
    if failed:
        print(f"vdsg: {failed} of {len(args.records)} record(s) failed the audit", file=sys.stderr)
        return 1
    return 0
