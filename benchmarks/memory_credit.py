"""Which credit rule makes the evidence memory the better pilot: the window (an encounter's return
counts the rewards within horizon_s of its start) or the discounted return-to-go (every later reward
to the episode's end, halved every half_life_s)? Measured on seeds of its own — never the evaluation
seeds `vdsg compare` reports (docs/measurements.md, "The deathmatch arena").

Usage: .venv/bin/python benchmarks/memory_credit.py [--scenario deathmatch] [--train 33 48]
                                                    [--validate 49 60] [--half-life S] [--workers N] [--out DIR]

The rules play the training seeds (an empty memory proposes exactly what the rules propose, so
this is what `vdsg compare --train-rounds 1` plays). Two memories learn from the same records, one
per credit rule. The rules and each memory then play the validation seeds. Printed: each one's
mean return and the paired differences (t, p, 95% CI), as `vdsg compare` prints them; written:
credit.json beside the records. Every record is audited; an episode that did not run to an audited
return is left out of the pairs and counted.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

from vdsg.actors.memory import CREDIT_DISCOUNTED, CREDIT_WINDOW, EvidenceMemory
from vdsg.bench.paired import mean_and_spread, paired
from vdsg.bench.runner import episodes_for, run_bench
from vdsg.commands.bench import RAN
from vdsg.session import RunConfig


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="deathmatch")
    parser.add_argument("--train", type=int, nargs=2, default=(33, 48), metavar=("FIRST", "LAST"))
    parser.add_argument("--validate", type=int, nargs=2, default=(49, 60), metavar=("FIRST", "LAST"))
    parser.add_argument("--half-life", type=float, default=EvidenceMemory.half_life_s, metavar="S",
                        help="the discounted rule's half-life in game seconds (default: the memory's own)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    train = list(range(args.train[0], args.train[1] + 1))
    validate = list(range(args.validate[0], args.validate[1] + 1))
    if set(train) & set(validate):
        sys.exit("memory_credit: the training and validation seeds overlap")
    out = Path(args.out or tempfile.mkdtemp(prefix="memory-credit-"))
    out.mkdir(parents=True, exist_ok=True)
    base = RunConfig(engine="doom", scenario=args.scenario, timeout_s=None, eye=False, actor="rules")
    started = time.perf_counter()
    audited = failed = 0

    def play(label: str, config: RunConfig, seeds: list[int]) -> tuple[dict[int, float], list[str]]:
        nonlocal audited, failed
        folder = out / label
        folder.mkdir(parents=True, exist_ok=True)
        result = run_bench(episodes_for(config, seeds, folder), workers=args.workers)
        returns, records = {}, []
        for row in result.rows:
            audited += row.audit_passed is not None
            failed += row.audit_passed is False
            if row.outcome in RAN and row.audit_passed and row.episode_return is not None:
                returns[row.seed] = row.episode_return
                records.append(row.record)
        print(f"memory_credit: {label}: {len(returns)}/{len(seeds)} episodes ran to an audited return "
              f"({time.perf_counter() - started:.0f} s so far)", file=sys.stderr, flush=True)
        return returns, sorted(records)

    _, records = play("train-rules", base, train)
    memories = {}
    for name, credit in (("memory, window", CREDIT_WINDOW), ("memory, discounted", CREDIT_DISCOUNTED)):
        memory = EvidenceMemory(credit=credit, half_life_s=args.half_life)
        for record in records:
            memory.learn_from_record(record)
        path = out / f"memory-{credit}.json"
        memory.save(path)
        memories[name] = path
    returns = {"rules": play("validate-rules", base, validate)[0]}
    for name, path in memories.items():
        # bench's driver would learn the validation records into the file; this plays a copy.
        frozen = out / f"{path.stem}-frozen.json"
        frozen.write_bytes(path.read_bytes())
        returns[name] = play(f"validate-{path.stem}", replace(base, actor="memory", memory=str(frozen)), validate)[0]
        os.replace(frozen, path.with_name(path.stem + "-played.json"))
    wall = time.perf_counter() - started
    load = os.getloadavg()
    print(f"{args.scenario}: the memory trained on seeds {train[0]}..{train[-1]} (the rules' play), "
          f"validated on seeds {validate[0]}..{validate[-1]}; half-life {args.half_life:g} s; "
          f"{wall:.0f} s wall on {args.workers} workers, load average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")
    report = {"train": train, "validate": validate, "half_life_s": args.half_life, "wall_s": round(wall, 1),
              "load": load, "returns": {k: {str(s): v for s, v in r.items()} for k, r in returns.items()},
              "means": {}, "paired": []}
    for name, by_seed in returns.items():
        mean, sd = mean_and_spread(list(by_seed.values())) if by_seed else (float("nan"), 0.0)
        report["means"][name] = {"n": len(by_seed), "mean": mean, "sd": sd}
        print(f"  {name:<22} mean {mean:7.2f}  sd {sd:6.2f}  n {len(by_seed)}  "
              + " ".join(f"{by_seed[s]:g}" for s in sorted(by_seed)))
    for a, b in (("memory, window", "rules"), ("memory, discounted", "rules"), ("memory, discounted", "memory, window")):
        result = paired(a, returns[a], b, returns[b])
        report["paired"].append(result.to_json())
        print(result.sentence())
    print(f"audit: {audited - failed}/{audited} records passed; records in {out}/")
    (out / "credit.json").write_text(json.dumps(report, indent=1) + "\n")


if __name__ == "__main__":
    main()
