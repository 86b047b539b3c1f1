"""`vdsg audit RECORD…`: re-verify recorded runs decision by decision against the spec.

Every path given is audited, in order: one that cannot be read (missing, a folder, empty) is
reported on its own line and the others are still audited. Exit 0 when every record passed,
1 when one failed the audit, 2 when one could not be read at all.
"""

from __future__ import annotations

import argparse
import json
import sys

from vdsg.audit import audit
from vdsg.errors import RecordError, printable

NAME = "audit"
HELP = "re-check every decision of a record against the spec; name the first broken line"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("records", nargs="+", metavar="RECORD", help="record.jsonl file(s) written by play or bench")
    parser.add_argument("--json", action="store_true", help="one JSON report per record")


def run(args: argparse.Namespace) -> int:
    failed, unreadable = 0, 0
    for path in args.records:
        try:
            report = audit(path)
        except RecordError as exc:
            unreadable += 1
            if args.json:
                print(json.dumps({"record": path, "passed": False, "error": str(exc)}))
            print(f"vdsg: {printable(exc)}", file=sys.stderr)
            continue
        failed += not report.passed
        if args.json:
            print(json.dumps(report.to_json()))
        else:
            print(printable(f"{path}: {report.sentence()}"))
    total = len(args.records)
    if unreadable:
        print(f"vdsg: {unreadable} of {total} record(s) could not be read", file=sys.stderr)
    if failed:
        print(f"vdsg: {failed} of {total} record(s) failed the audit", file=sys.stderr)
    if unreadable:
        return 2
    return 1 if failed else 0
