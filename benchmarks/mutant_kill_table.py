"""The mutant kill table: every deliberately broken spec (proofs/mutants.py) against every obligation.

For each mutant: the obligations that answer COUNTEREXAMPLE under it, and whether check-spec alone
kills it (any obligation does). Equivalent mutants (no obligation can tell them from the spec, with
the reason in mutants.py) are listed apart. `--proofs-ref REF` runs the obligations of another
commit (its proofs/ read with `git show`) against the same mutants: the "before" column.

    .venv/bin/python benchmarks/mutant_kill_table.py [--proofs-ref main] [--jobs 2] [--json | --markdown]

Every obligation is asked of every mutant (so the table says which obligations kill it, not only
whether one does); a counterexample is replayed through the concrete spec as check-spec does, but
not shrunk first (`discharge(readable=False)`: the same verdict, without the readable form no one
reads here).
"""

from __future__ import annotations

import argparse
import inspect
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def use_proofs_from(ref: str | None) -> None:
    """Point vdsg.proofs at the proofs/ of another commit (before any obligation module is imported)."""
    if ref is None:
        return
    import vdsg.proofs

    folder = Path(tempfile.mkdtemp(prefix="proofs-")) / "proofs"
    folder.mkdir()
    names = subprocess.run(["git", "-C", str(ROOT), "ls-tree", "--name-only", f"{ref}:proofs"],
                           capture_output=True, text=True, check=True).stdout.split()
    for name in names:
        blob = subprocess.run(["git", "-C", str(ROOT), "show", f"{ref}:proofs/{name}"], capture_output=True, check=True)
        (folder / name).write_bytes(blob.stdout)
    vdsg.proofs.__path__ = [str(folder)]


from vdsg.proofs.mutants import MUTANTS  # noqa: E402  (this tree's mutants, whatever --proofs-ref names)


def kills(args: tuple[int, str | None]) -> tuple[int, list[str], float]:
    """The obligations that find a counterexample under mutant `index`."""
    index, ref = args
    use_proofs_from(ref)
    from vdsg.proofs.discharge import COUNTEREXAMPLE, discharge
    from vdsg.proofs.registry import OBLIGATIONS

    started = time.process_time()
    with MUTANTS[index].applied():
        killed = [ob.id for ob in OBLIGATIONS if _discharge(discharge, ob).status == COUNTEREXAMPLE]
    return index, killed, time.process_time() - started


def _discharge(discharge, obligation):
    if "readable" in inspect.signature(discharge).parameters:
        return discharge(obligation, readable=False)
    return discharge(obligation)  # the proofs of an older commit (--proofs-ref) shrink every counterexample


def markdown(real, equivalent, killed_n: int, header: str) -> None:
    print(header + "\n")
    print("| mutant of spec/ | killed by check-spec | obligations that kill it |")
    print("|---|---|---|")
    for m, k in real:
        print(f"| {m.name.replace('|', chr(92) + '|')} | {'yes' if k else '**no**'} | {len(k)}: {', '.join(k) or '—'} |")
    for m, k in equivalent:
        print(f"| {m.name} | equivalent: {m.equivalent} | {len(k)}{': ' + ', '.join(k) if k else ''} |")
    print(f"\nkilled by check-spec alone: {killed_n} of {len(real)} non-equivalent mutants; {len(equivalent)} equivalent")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--proofs-ref", metavar="REF", help="the obligations of this commit instead of the working tree's")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--markdown", action="store_true", help="the table as markdown, for the README")
    parser.add_argument("--mutant", metavar="I", type=int, action="append", default=[],
                        help="only the mutant at this index of proofs/mutants.py MUTANTS (repeatable; to time one)")
    args = parser.parse_args()

    started = time.perf_counter()
    rows = []
    with ProcessPoolExecutor(max_workers=args.jobs) as pool:
        for index, killed, seconds in pool.map(kills, [(i, args.proofs_ref) for i in (args.mutant or range(len(MUTANTS)))]):
            rows.append((index, killed, seconds))
            if not (args.json or args.markdown):  # progress on stderr: a full table takes minutes on a busy machine
                print(f"[{len(rows)}/{len(args.mutant) or len(MUTANTS)}] {MUTANTS[index].name}: {', '.join(killed) or '-'} ({seconds:.0f} s CPU)",
                      file=sys.stderr, flush=True)
    rows.sort()
    wall = time.perf_counter() - started
    cpu = sum(seconds for _, _, seconds in rows)
    real = [(MUTANTS[i], killed) for i, killed, _ in rows if MUTANTS[i].equivalent is None]
    equivalent = [(MUTANTS[i], killed) for i, killed, _ in rows if MUTANTS[i].equivalent is not None]
    killed_n = sum(bool(k) for _, k in real)
    if args.json:
        json.dump({"proofs": args.proofs_ref or "working tree", "mutants": [
            {"mutant": m.name, "killed_by": k, "killed": bool(k), "equivalent": m.equivalent} for m, k in real + equivalent
        ], "killed": killed_n, "non_equivalent": len(real), "seconds": round(wall, 1), "cpu_seconds": round(cpu, 1)}, sys.stdout, indent=2, ensure_ascii=False)
        print()
        return 0
    header = (f"mutant kill table: obligations of {args.proofs_ref or 'the working tree'}; "
              f"{platform.machine()}, {os.cpu_count()} cores, load {os.getloadavg()[0]:.1f}, {wall:.0f} s wall, "
              f"{cpu:.0f} s CPU, {args.jobs} jobs")
    if args.markdown:
        markdown(real, equivalent, killed_n, header)
        return 0
    print(header)
    width = max(len(m.name) for m in MUTANTS)
    print(f"{'mutant':{width}}  killed by check-spec  obligations that kill it")
    for m, k in real:
        print(f"{m.name:{width}}  {'yes' if k else 'NO ':20}  {', '.join(k) or '-'}")
    for m, k in equivalent:
        print(f"{m.name:{width}}  {'equivalent':20}  {', '.join(k) or '-'} ({m.equivalent})")
    print(f"\nkilled by check-spec alone: {killed_n} of {len(real)} non-equivalent mutants "
          f"({100 * killed_n / max(1, len(real)):.0f}%); {len(equivalent)} equivalent")
    return 0


if __name__ == "__main__":
    sys.exit(main())
