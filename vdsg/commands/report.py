"""`vdsg report RECORD.jsonl | BENCH_DIR [-o FILE.png]`: one page of pictures of a run or of a bench."""

from __future__ import annotations

import argparse
from pathlib import Path

from vdsg.errors import VdsgError

NAME = "report"
HELP = "draw one page (PNG) of a run from its record, or of a bench from its folder"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("source", metavar="RECORD|BENCH_DIR", help="a record.jsonl, or a folder `vdsg bench` wrote")
    parser.add_argument("-o", "--out", metavar="FILE.png",
                        help="where to write the page (default: the record's name with .png, or BENCH_DIR/bench.png)")


def run(args: argparse.Namespace) -> int:
    from vdsg.report import report_bench, report_record

    source = Path(args.source)
    out = Path(args.out) if args.out else None
    if out is not None and out.is_dir():
        raise VdsgError(f"`{out}` is a folder, not a file")
    if source.is_dir():
        written = report_bench(source, out)
    elif source.exists():
        written = report_record(source, out)
    else:
        raise VdsgError(f"`{source}` does not exist")
    print(f"report: {written}")
    return 0
