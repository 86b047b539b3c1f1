"""Behaviour unchanged: a digest of every decision (goal, buttons, masked buttons, receipts) per episode.

A restructuring of the code must not change what the pilot does. This plays the episodes below with
the rule policy and the eye off (the eye does not steer), hashes each decision's goal, actuator
buttons, masked buttons and receipts in order, and compares the digests with the ones kept in
`benchmarks/baselines/behaviour.json` (written by `--write` from the code before the change).

    .venv/bin/python benchmarks/behaviour_digest.py              # compare with the baseline
    .venv/bin/python benchmarks/behaviour_digest.py --write      # record a new baseline
    .venv/bin/python benchmarks/behaviour_digest.py --only wolf  # one engine

Episodes: Freedoom E1M1 skill 3 seeds 1-10, the bundled Wolfenstein maps 1-3 seeds 1-10. Exit 0
when every digest matches, 1 otherwise (each differing episode is named, with its first differing
decision).
"""

from __future__ import annotations

import argparse
import hashlib
import io
import json
import sys
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

BASELINE = Path(__file__).with_name("baselines") / "behaviour.json"
EPISODES = [("doom", "E1M1", seed) for seed in range(1, 11)] + [
    ("wolf", str(m), seed) for m in (1, 2, 3) for seed in range(1, 11)
]


def decision_key(line) -> str:
    """The part of a decision line that is the pilot's behaviour, as canonical JSON."""
    data = line.to_json() if hasattr(line, "to_json") else line
    receipts = [[r["order"], r["status"], r.get("reason")] for r in data["receipts"]]
    kept = {"goal": data["goal"], "buttons": data["buttons"], "masked": data["masked"], "receipts": receipts}
    return json.dumps(kept, sort_keys=True, separators=(",", ":"))


def play(job: tuple[str, str, int]) -> dict:
    engine, map_name, seed = job
    try:
        from vdsg import Console, RunConfig, build_run
    except ImportError:  # the layout before the public surface existed
        from vdsg.console import Console
        from vdsg.session import RunConfig, build_run

    keys: list[str] = []
    config = RunConfig(engine=engine, map=map_name, seed=seed, eye=False,
                       skill=3 if engine == "doom" else None)
    run = build_run(config, record_path=None, console=Console("quiet", io.StringIO()))
    run.referee.hooks.on_decision.append(lambda obs, facts, line: keys.append(decision_key(line)))
    summary = run.play()
    digest = hashlib.sha256("\n".join(keys).encode()).hexdigest()
    # A short prefix of per-decision hashes locates the first difference without storing everything.
    steps = [hashlib.sha256(k.encode()).hexdigest()[:12] for k in keys]
    return {"episode": f"{engine}:{map_name}:{seed}", "decisions": len(keys), "digest": digest,
            "outcome": summary["outcome"], "steps": steps}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help="record these digests as the new baseline")
    parser.add_argument("--only", choices=("doom", "wolf"), help="play one engine's episodes only")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    jobs = [j for j in EPISODES if args.only in (None, j[0])]
    with ProcessPoolExecutor(args.workers) as pool:
        results = {r["episode"]: r for r in pool.map(play, jobs)}
    if args.write:
        BASELINE.parent.mkdir(exist_ok=True)
        BASELINE.write_text(json.dumps(results, indent=1) + "\n")
        print(f"wrote {len(results)} episode digests to {BASELINE}")
        return 0
    baseline = json.loads(BASELINE.read_text())
    same = 0
    for name, now in results.items():
        then = baseline.get(name)
        if then is None:
            print(f"{name}: not in the baseline")
            continue
        if now["digest"] == then["digest"]:
            same += 1
            continue
        first = next((i for i, (a, b) in enumerate(zip(now["steps"], then["steps"])) if a != b),
                     min(len(now["steps"]), len(then["steps"])))
        print(f"{name}: DIFFERS from decision {first} ({now['decisions']} decisions, outcome {now['outcome']}; "
              f"baseline {then['decisions']}, {then['outcome']})")
    print(f"{same}/{len(results)} episodes decide exactly as the baseline")
    return 0 if same == len(results) else 1


if __name__ == "__main__":
    sys.exit(main())
