"""Record, then audit: play a short run into a record, re-check it, then show the audit catch an edit.

What it shows
  * the record is one JSON line per decision (atoms, A(s), orders and receipts, A_O(s), the
    actor's scores, goal, reason, buttons before and after the mask), between a header and a
    summary, each line carrying the SHA-256 of the line before it;
  * `vdsg.audit.audit` (the library behind `vdsg audit RECORD`) re-derives every decision from what
    the line recorded — without replaying the game — and passes an honest record;
  * change one byte anywhere and the audit fails, naming the line that was changed.

Run it
  python examples/record_audit.py                  DOOM: embedded Freedoom E1M1, skill 3
  python examples/record_audit.py --engine fake    the scripted test engine (no game needed)
  python examples/record_audit.py --record PATH    write the record there (default runs/<timestamp>/)
"""

from __future__ import annotations

import argparse
import json
import tempfile
from pathlib import Path

from vdsg import Console, RunConfig, Thing, Weapon, audit, build_run, default_path

ORDERS = ("only use the shotgun",)
FAKE_WORLD = (
    Thing(1, "enemy", 100, 0),
    Thing(2, "weapon", -60, 20, weapon=Weapon.SHOTGUN),
    Thing(3, "health", -50, 30),
)


def play_into(path: Path, engine_name: str, timeout_s: float) -> dict:
    """Play one episode with a record at `path`; return its summary."""
    world = FAKE_WORLD if engine_name == "fake" else ()
    run = build_run(RunConfig(engine=engine_name, orders=ORDERS, timeout_s=timeout_s, world=world),
                    record_path=path, console=Console("quiet"))
    return run.play()


def describe(path: Path) -> None:
    lines = [json.loads(line) for line in path.read_bytes().splitlines()]
    kinds = [line["type"] for line in lines]
    print(f"record {path}: {len(lines)} lines — 1 header, {kinds.count('decision')} decisions, "
          f"{kinds.count('intake')} intake events, {kinds.count('end')} end (the engine's last report), "
          f"{kinds.count('summary')} summary")
    middle = next(line for line in lines if line["type"] == "decision" and line["n"] == kinds.count("decision") // 2)
    receipts = "; ".join(f"`{r['order']}` {r['status']}" + (f" ({r['reason']})" if r["reason"] else "")
                         for r in middle["receipts"])
    print(f"decision {middle['n']}: A(s) = {middle['A']}, A_O(s) = {middle['A_O']}, goal {middle['goal']} "
          f"because {middle['reason']}; receipts: {receipts}")


def edit_one_byte(src: Path, dest: Path) -> int:
    """Copy the record with one digit changed in the middle decision's `tic`; return that line's number.

    The copy is still valid JSON line by line: only the hash chain can tell.
    """
    lines = src.read_bytes().split(b"\n")
    decisions = [i for i, line in enumerate(lines) if line.startswith(b'{"type":"decision"')]
    number = decisions[len(decisions) // 2]
    line = lines[number]
    at = line.index(b'"tic":') + len(b'"tic":')
    lines[number] = line[:at] + (b"7" if line[at:at + 1] != b"7" else b"8") + line[at + 1:]
    dest.write_bytes(b"\n".join(lines))
    return number + 1  # 1-based, as the audit counts


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--engine", choices=("doom", "fake"), default="doom")
    parser.add_argument("--timeout", type=float, default=12.0, metavar="SECONDS", help="game time (default 12)")
    parser.add_argument("--record", metavar="PATH",
                        help="where to write the record (default runs/<timestamp>/record.jsonl)")
    args = parser.parse_args(argv)

    path = Path(args.record) if args.record else default_path()
    with tempfile.TemporaryDirectory() as scratch:
        summary = play_into(path, args.engine, args.timeout)
        print(f"played: {summary['outcome']} after {summary['decisions']} decisions")
        describe(path)

        honest = audit(path)
        print(f"audit of the record as written: {honest.sentence()}")

        edited_path = Path(scratch) / "edited.jsonl"
        edited_line = edit_one_byte(path, edited_path)
        edited = audit(edited_path)
        print(f"one byte changed on line {edited_line}; audit: {edited.sentence()}")
        return 0 if honest.passed and edited.first_bad_line == edited_line else 1


if __name__ == "__main__":
    raise SystemExit(main())
