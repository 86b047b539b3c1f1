"""`vdsg audit RECORD…`: re-verify recorded runs line by line against the spec and the replayed orders.

Every path given is audited, in order: one that cannot be read (missing, a folder, empty) is
reported on its own line and the others are still audited. The exit code ranks a failed record
above an unreadable one above a torn one (see EPILOG).
"""

from __future__ import annotations

import argparse
import json
import sys

from vdsg.audit import FAILED, PASSED, TORN, UNREADABLE, audit, audit_exit_code
from vdsg.errors import RecordError, printable

NAME = "audit"
HELP = "re-check every decision of a record against the spec and the replayed orders; name the first broken line"
EPILOG = f"""exit codes:
  {PASSED}  every record passed (with --key: its signature verified)
  {FAILED}  a record failed: a line was changed, is malformed, or contradicts the replay (tampering)
  {UNREADABLE}  bad input: a record or the key could not be read
  {TORN}  a record's last line is torn (a full disk or a kill mid-write); the whole lines before it passed"""


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.formatter_class = argparse.RawDescriptionHelpFormatter
    parser.epilog = EPILOG
    parser.add_argument("records", nargs="+", metavar="RECORD", help="record.jsonl file(s) written by play or bench")
    parser.add_argument("--json", action="store_true", help="one JSON report per record")
    parser.add_argument("--key", metavar="PUBLIC",
                        help="the public key (vdsg keygen's .pub): each record must end with a signature it verifies")


def run(args: argparse.Namespace) -> int:
    key = None
    if args.key is not None:
        from vdsg.signing import load_verifier

        key = load_verifier(args.key)
    reports, unreadable = [], 0
    for path in args.records:
        try:
            report = audit(path, key=key)
        except RecordError as exc:
            unreadable += 1
            if args.json:
                print(json.dumps({"record": path, "passed": False, "error": str(exc)}))
            print(f"vdsg: {printable(exc)}", file=sys.stderr)
            continue
        reports.append(report)
        if args.json:
            print(json.dumps(report.to_json()))
        else:
            print(printable(f"{path}: {report.sentence()}"))
    total = len(args.records)
    failed = sum(r.exit_code == FAILED for r in reports)
    torn = sum(r.exit_code == TORN for r in reports)
    if unreadable and total > 1:  # one path: its own line said it all
        print(f"vdsg: {unreadable} of {total} record(s) could not be read", file=sys.stderr)
    if failed:
        print(f"vdsg: {failed} of {total} record(s) failed the audit", file=sys.stderr)
    if torn:
        print(f"vdsg: {torn} of {total} record(s) end in a torn line", file=sys.stderr)
    return audit_exit_code(reports, unreadable)
