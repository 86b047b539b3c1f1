"""The eye's agreement with its teacher during real play, read back from the records of a bench.

Each decision line of a record carries `senses.eye.agreement`, the agreement over every look of the
episode so far; the last one is the episode's. Prints it per record, with the median and range.

Run from the checkout, after `vdsg bench` (which names its directory):
    .venv/bin/python benchmarks/eye_in_play.py runs/bench-YYYYMMDD-HHMMSS/
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vdsg.errors import RecordError  # noqa: E402
from vdsg.record import read_lines  # noqa: E402


def last_agreement(record: Path) -> tuple[float | None, int]:
    """The last decision's eye agreement in a record, and how many decisions carried one."""
    last, looks = None, 0
    for line in read_lines(record):
        entry = json.loads(line)
        if entry.get("type") != "decision":
            continue
        agreement = ((entry.get("senses") or {}).get("eye") or {}).get("agreement")
        if agreement is not None:
            last, looks = float(agreement), looks + 1
    return last, looks


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bench_dir", type=Path)
    args = parser.parse_args()
    if not args.bench_dir.is_dir():
        print(f"`{args.bench_dir}` is not a directory", file=sys.stderr)
        return 2
    records = sorted(args.bench_dir.glob("*.jsonl"), key=lambda p: (len(p.stem), p.stem))
    if not records:
        print(f"no records (*.jsonl) in `{args.bench_dir}`", file=sys.stderr)
        return 2
    found = []
    for record in records:
        try:
            agreement, looks = last_agreement(record)
        except (RecordError, json.JSONDecodeError) as exc:
            print(f"{record.name}: cannot read it ({exc})")
            continue
        if agreement is None:
            print(f"{record.name}: no eye agreement recorded (played with --no-eye, or no teacher)")
            continue
        found.append(agreement)
        print(f"{record.name}: {100 * agreement:.1f}% over {looks} looks")
    if found:
        print(f"eye agreement in play: median {100 * statistics.median(found):.1f}%, "
              f"{100 * min(found):.1f}–{100 * max(found):.1f}% over {len(found)} episodes")
    return 0


if __name__ == "__main__":
    sys.exit(main())
