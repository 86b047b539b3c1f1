"""`vdsg view RECORD [-o FILE.rrd]`: a Rerun recording built from a record, without replaying the game."""

from __future__ import annotations

import argparse
from pathlib import Path

from vdsg.commands.play import check_writable

NAME = "view"
HELP = "turn a record into a Rerun recording (.rrd): map, trail, goals, receipts, vitals, hits; no replay"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("record", metavar="RECORD", help="a record.jsonl written by play, bench or the Gymnasium wrapper")
    parser.add_argument("-o", "--out", metavar="FILE.rrd", help="where to write it (default: beside the record, .rrd)")


def run(args: argparse.Namespace) -> int:
    from vdsg.viewer_record import read_record, record_to_rrd

    record = Path(args.record)
    out = Path(args.out) if args.out else record.with_suffix(".rrd")
    run_ = read_record(record)
    check_writable(out)
    viewed = record_to_rrd(run_, out)
    if run_.button_level:
        episodes = len(run_.episodes())
        print(f"{viewed.path}: {viewed.steps} button-level steps over {episodes} episode{'s' * (episodes != 1)} "
              f"of a {run_.engine} run (seed {run_.header.seed}): the buttons asked, masked and sent, the atoms, "
              f"the receipts, the operator's phrases")
    else:
        print(f"{viewed.path}: {viewed.decisions} decisions of a {run_.engine} run (seed {run_.header.seed})")
    print(f"  frames: {viewed.frames}")
    print(f"  map: {viewed.map}")
    if viewed.lacks:
        print(f"  not drawn: {viewed.lacks}")
    print(f"open it with `rerun {viewed.path}` on a machine with a display")
    return 0
