"""The tamper table: each rewrite an attacker with write access makes, the chain re-hashed after it,
and where `vdsg audit` catches it and why — unsigned, and with the record signed (`--key`).

    .venv/bin/python benchmarks/tamper_table.py            # markdown table, for the README
    .venv/bin/python benchmarks/tamper_table.py --doom     # on a short ViZDoom record instead

The base record: `hold fire` on the fake engine's arena (4 s of game time), or on DOOM E1M1 seed 1
(3 s, no eye). The tamperings are vdsg/tamper.py's catalogue, the one tests/audit/ asserts.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

from vdsg import tamper
from vdsg.audit import audit, printable
from vdsg.session import RunConfig, build_run
from vdsg.signing import generate, load_signer, load_verifier


def base_record(folder: Path, doom: bool, signer=None) -> Path:
    if not doom:
        return tamper.base_record(folder, signer=signer)
    path = folder / "record.jsonl"
    config = RunConfig(engine="doom", orders=("hold fire",), timeout_s=3.0, seed=1, eye=False)
    build_run(config, record_path=path, signer=signer).play()
    return path


def cell(text: str | None, limit: int = 110) -> str:
    text = printable(text or "")
    text = text if len(text) <= limit else text[:limit] + "…"
    return text.replace("|", "\\|")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--doom", action="store_true", help="tamper with a short ViZDoom record")
    args = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        private, public = generate(folder / "keys")
        (folder / "plain").mkdir()
        (folder / "signed").mkdir()
        plain = tamper.load(base_record(folder / "plain", args.doom))
        signed = tamper.load(base_record(folder / "signed", args.doom, load_signer(private)))
        key = load_verifier(public)
        print(f"base record: {len(plain)} lines, {len(tamper.decisions(plain))} decisions "
              f"({'ViZDoom E1M1 seed 1, 3 s' if args.doom else 'fake engine arena, 4 s'}, `hold fire`)\n")
        print("| tampering (chain re-hashed) | caught at line | cause | signed, with --key |")
        print("|---|---|---|---|")
        caught = 0
        rows = [(t.name, lambda p, lines, t=t: tamper.write_tampered(p, t, lines)) for t in tamper.TAMPERINGS]
        rows += [("a line nested 200,000 deep", tamper.write_nested),
                 ("a key written twice (`goal`)", tamper.write_duplicate_key)]
        for name, write in rows:
            path = folder / "t.jsonl"
            write(path, plain)
            report = audit(path)
            write(path, signed)
            with_key = audit(path, key=key)
            where = "not caught" if report.passed else str(report.first_bad_line)
            caught += not report.passed
            sealed = "caught" if not with_key.passed else "not caught"
            if not with_key.passed and report.passed:
                sealed += f" at line {with_key.first_bad_line}: {cell(with_key.problem, 60)}"
            print(f"| {cell(name)} | {where} | {cell(report.problem) if not report.passed else '—'} | {sealed} |")
        print(f"\n{caught} of {len(rows)} caught without a key; the rest rest on the head printed at the end of the run, "
              f"or on the signature.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
