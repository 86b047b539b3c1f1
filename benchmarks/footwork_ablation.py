"""Ablation of the attack and dodge footwork on Freedoom E1M1: how many seeds each variant clears.

Variants switch off, inside each worker process only, one part of the actuator's footwork:
  base          everything on: back-pedal within BACKPEDAL_WITHIN_M (straight back, or toward open
                ground when a wall is behind), the aim led by the pilot's own drift, the dodge
                stepping toward open ground;
  nolead        the aim at the enemy's bearing now;
  nobp          no back-pedal;
  nolead_nobp_nododgewall   all three off (the dodge straight off the projectile's line);
  backpedal=M   everything on, backing off from an enemy within M metres instead of BACKPEDAL_WITHIN_M.
The eye is off (it does not steer); the pipeline is deterministic per seed, so two variants on one
seed differ only by the footwork.

Run from the checkout:  .venv/bin/python benchmarks/footwork_ablation.py [--variants base,nolead] [--seeds 1 80] [--skill 3]
"""

from __future__ import annotations

import argparse
import io
import json
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

VARIANTS = ("base", "nolead", "nobp", "nolead_nobp_nododgewall")


def _switch_off(variant: str) -> None:
    import vdsg.actuator as actuator

    if "nolead" in variant:
        actuator.Actuator._lead = lambda self, f, e: e.bearing_deg
    if "nobp" in variant:
        actuator.BACKPEDAL_WITHIN_M = 0.0
    if "nododgewall" in variant:
        actuator.Actuator._dodge_heading = lambda self, f, away: away
    if variant.startswith("backpedal="):
        actuator.BACKPEDAL_WITHIN_M = float(variant.split("=", 1)[1])


def _episode(job: tuple[str, int, int]) -> tuple[int, str, float | None]:
    variant, seed, skill = job
    _switch_off(variant)
    from vdsg.console import Console
    from vdsg.session import RunConfig, build_run

    with tempfile.TemporaryDirectory() as d:
        config = RunConfig(seed=seed, skill=skill, eye=False)
        summary = build_run(config, record_path=Path(d) / "record.jsonl",
                            console=Console("quiet", io.StringIO())).play()
    return seed, str(summary.get("outcome")), summary.get("game_time_s")


def _backpedal_variant(variant: str) -> bool:
    if not variant.startswith("backpedal="):
        return False
    try:
        return float(variant.split("=", 1)[1]) >= 0.0
    except ValueError:
        return False


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", default=",".join(VARIANTS))
    parser.add_argument("--seeds", nargs=2, type=int, default=(1, 80), metavar=("FIRST", "LAST"))
    parser.add_argument("--skill", type=int, default=3)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args()
    first, last = args.seeds
    for variant in args.variants.split(","):
        if variant not in VARIANTS and not _backpedal_variant(variant):
            parser.error(f"unknown variant `{variant}` (one of {', '.join(VARIANTS)}, or backpedal=METRES)")
        # one process per episode: a variant's switches never leak into another's episodes
        with ProcessPoolExecutor(args.workers, max_tasks_per_child=1) as pool:
            rows = list(pool.map(_episode, [(variant, s, args.skill) for s in range(first, last + 1)]))
        lost = [seed for seed, outcome, _ in rows if outcome != "exit reached"]
        print(json.dumps({"variant": variant, "skill": args.skill, "seeds": [first, last],
                          "cleared": len(rows) - len(lost), "episodes": len(rows), "not_cleared": lost}), flush=True)


if __name__ == "__main__":
    main()
