"""`vdsg check-spec`: discharge Propositions 1–3 and the lemmas with Z3, one table row per obligation.

Exit code 0 only when every obligation is proved; 1 when any has a counterexample (or the solver
could not decide, or a counterexample did not replay); 2 for bad arguments. Z3 is imported by this
command only, never on a per-decision path.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any, Sequence, TextIO

from vdsg.errors import VdsgError

NAME = "check-spec"
HELP = "prove the contract's propositions with Z3; each obligation is proved or gets a counterexample"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument(
        "--smt2", metavar="DIR", type=Path, help="also write each obligation as an SMT-LIB 2 file into DIR"
    )
    parser.add_argument("--json", action="store_true", help="print one JSON document instead of the table")
    parser.add_argument(
        "--only", metavar="ID", action="append", default=[], help="check this obligation only (repeatable)"
    )
    parser.add_argument("--timeout", metavar="SECONDS", type=float, default=60.0, help="solver timeout per obligation")


def run(args: argparse.Namespace) -> int:
    import z3

    from vdsg.proofs.discharge import discharge, pose

    if args.timeout <= 0:
        raise VdsgError(f"--timeout must be positive, not `{args.timeout:g}`")
    queries = [pose(ob) for ob in selected(args.only)]
    if args.smt2 is not None:
        write_smt2(queries, args.smt2)
        print(f"smt2: {len(queries)} file(s) in {args.smt2}/ (one per obligation, `<id>.smt2`; unsat = holds)",
              file=sys.stderr if args.json else sys.stdout)
    from vdsg.progress import tracked

    results = [discharge(q.obligation, timeout_s=args.timeout, query=q)
               for q in tracked(queries, len(queries), "proving", quiet=args.json, unit="obligation")]
    if args.json:
        json.dump(report(results, z3.get_version_string()), sys.stdout, indent=2, ensure_ascii=False)
        print()
    else:
        print_table(results, z3.get_version_string(), sys.stdout)
    return 0 if all(r.proved for r in results) else 1


def selected(ids: Sequence[str]) -> list:
    """The obligations asked for with --only, in registry order; all of them by default."""
    from vdsg.proofs.registry import BY_ID, OBLIGATIONS

    unknown = [i for i in ids if i not in BY_ID]
    if unknown:
        raise VdsgError(f"no obligation `{unknown[0]}` (known: {', '.join(BY_ID)})")
    return [ob for ob in OBLIGATIONS if not ids or ob.id in ids]


def write_smt2(queries: Sequence[Any], directory: Path) -> None:
    """One `<id>.smt2` per obligation; each says unsat when the obligation holds."""
    from vdsg.proofs.discharge import smt2

    try:
        directory.mkdir(parents=True, exist_ok=True)
        for q in queries:
            (directory / f"{q.obligation.id}.smt2").write_text(smt2(q), encoding="utf-8")
    except OSError as exc:
        raise VdsgError(f"cannot write smt2 files into `{directory}`: {exc.strerror or exc}") from None


def report(results: Sequence[Any], z3_version: str) -> dict[str, Any]:
    from vdsg.proofs.symbolic import ORDER_COUNT

    return {
        "z3": z3_version,
        "symbolic_orders": ORDER_COUNT,
        "opaque_orders": 1,
        "proved": all(r.proved for r in results),
        "seconds": round(sum(r.seconds for r in results), 4),
        "vacuous_parts": sum(len(r.vacuous) for r in results),
        "obligations": [r.to_json() for r in results],
    }


def print_table(results: Sequence[Any], z3_version: str, out: TextIO) -> None:
    rows = [("obligation", "proposition", "result", "time", "vacuous")]
    rows += [
        (r.obligation.id, r.obligation.proposition, r.status, f"{r.seconds * 1000:.0f} ms", str(len(r.vacuous)))
        for r in results
    ]
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    for row in rows:
        print("  ".join(cell.ljust(w) for cell, w in zip(row, widths)).rstrip(), file=out)
    proved = sum(r.proved for r in results)
    total = sum(r.seconds for r in results)
    from vdsg.proofs.symbolic import ORDER_COUNT

    print(f"\n{proved} of {len(results)} obligations proved in {total:.2f} s (z3 {z3_version})", file=out)
    print(
        f"over every situation, {ORDER_COUNT} symbolic orders of the whole algebra plus one opaque order "
        "(standing sets of any size: proofs/PROPOSITIONS.md)",
        file=out,
    )
    print("vacuous: parts of the obligation that are `true` before the solver runs, so prove nothing", file=out)
    for r in results:
        for name in r.vacuous:
            print(f"WARNING: {r.obligation.id}: part `{name}` simplifies to true before solving", file=out)
    for r in results:
        if r.counterexample is not None:
            print(f"\n{r.status} to {r.obligation.id} ({r.obligation.proposition}: {r.obligation.statement})", file=out)
            for line in r.counterexample.lines():
                print(f"  {line}", file=out)
        elif not r.proved:
            print(f"\n{r.status}: z3 could not decide {r.obligation.id} within the timeout", file=out)
