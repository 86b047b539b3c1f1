"""Ablation of the attack and dodge footwork on Freedoom maps: how many seeds each variant clears.

Variants switch off, inside each worker process only, one part of the actuator's footwork:
  base          everything on: back-pedal within BACKPEDAL_WITHIN_M (straight back, or toward open
                ground when a wall is behind), the aim led by the pilot's own drift, the dodge
                stepping toward open ground;
  nolead        the aim at the enemy's bearing now;
  nobp          no back-pedal;
  nolead_nobp_nododgewall   all three off (the back-off straight away, not toward open ground);
  nomeleekeep   a melee-only enemy (Demon, Spectre) not kept beyond its reach plus MELEE_LEAD_S of its walk;
  nostepfire    no firing while dodging or retreating;
  noacross      the dodge and the retreat free to step along an incoming projectile's line;
  nohalfturn    the dodge's and the retreat's step aimed from the heading now, not half-way through the turn;
  nocover       no cover: the facts never hold a place the hitscanners shooting now could not see
                (so the pilot is never sent back to one, nor retreats toward one);
  backpedal=M   everything on, backing off from an enemy within M metres instead of BACKPEDAL_WITHIN_M.
Variants combine with `+` (`nostepfire+noacross`).
The eye is off (it does not steer); the pipeline is deterministic per seed, so two variants on one
seed differ only by the footwork.

Each row is one JSON line: the variant, the map, the skill, how many seeds it cleared, and per lost
seed the cause of death (or the outcome).

Run from the checkout:  .venv/bin/python benchmarks/footwork_ablation.py [--variants base,nolead] [--seeds 1 80] [--skill 3] [--maps E1M1,E1M5]
"""

from __future__ import annotations

import argparse
import io
import json
import math
import os
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from vdsg.bench.table import death_from_summary

VARIANTS = ("base", "nolead", "nobp", "nolead_nobp_nododgewall", "nomeleekeep", "nostepfire", "noacross", "nohalfturn", "nocover")


def _switch_off(variant: str) -> None:
    import vdsg.actuator as actuator

    if "nolead" in variant:
        actuator.Actuator._lead = lambda self, f, e: e.bearing_deg
    if "nobp" in variant:
        actuator.BACKPEDAL_WITHIN_M = 0.0
    if "nododgewall" in variant:
        actuator.Actuator._dodge_heading = lambda self, f, away: away
    if "nomeleekeep" in variant:
        actuator.Actuator._keep_away = lambda self, e: 0.0
    if "nostepfire" in variant:
        actuator.Actuator._can_shoot = lambda self, f, e: False
    if "noacross" in variant:
        actuator.ALONG_LINE_DEG = 0.0  # no step is ever within 0° of a line: none is set apart
    if "nohalfturn" in variant:
        actuator.Actuator._step = lambda self, heading, turn: actuator.Motion(
            actuator._full(math.cos(math.radians(heading))), actuator._full(math.sin(math.radians(heading))), turn)
    if "nocover" in variant:
        import vdsg.cover as cover

        cover.CoverMemory.cover_from = lambda self, pose, shooters: None
    for part in variant.split("+"):
        if part.startswith("backpedal="):
            actuator.BACKPEDAL_WITHIN_M = float(part.split("=", 1)[1])


def _episode(job: tuple[str, str, int, int]) -> tuple[int, str, float | None, str]:
    variant, map_name, seed, skill = job
    _switch_off(variant)
    from vdsg.console import Console
    from vdsg.session import RunConfig, build_run

    with tempfile.TemporaryDirectory() as d:
        config = RunConfig(seed=seed, skill=skill, eye=False, map=map_name)
        summary = build_run(config, record_path=Path(d) / "record.jsonl",
                            console=Console("quiet", io.StringIO())).play()
    death = death_from_summary(summary)
    return seed, str(summary.get("outcome")), summary.get("game_time_s"), death.cause() if death else ""


def _known(variant: str) -> bool:
    if "nocover" in variant:
        import vdsg.cover as cover

        cover.CoverMemory.cover_from = lambda self, pose, shooters: None
    for part in variant.split("+"):
        if part.startswith("backpedal="):
            try:
                if float(part.split("=", 1)[1]) < 0.0:
                    return False
            except ValueError:
                return False
        elif part not in VARIANTS:
            return False
    return True


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", default=",".join(VARIANTS))
    parser.add_argument("--seeds", nargs=2, type=int, default=(1, 80), metavar=("FIRST", "LAST"))
    parser.add_argument("--skill", type=int, default=3)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--maps", default="E1M1", help="comma-separated map names (default E1M1)")
    args = parser.parse_args()
    first, last = args.seeds
    variants = args.variants.split(",")
    for variant in variants:
        if not _known(variant):
            parser.error(f"unknown variant `{variant}` (one of {', '.join(VARIANTS)}, or backpedal=METRES, joined by +)")
    for map_name in args.maps.split(","):
        for variant in variants:
            # one process per episode: a variant's switches never leak into another's episodes
            with ProcessPoolExecutor(args.workers, max_tasks_per_child=1) as pool:
                rows = list(pool.map(_episode, [(variant, map_name, s, args.skill) for s in range(first, last + 1)]))
            lost = {seed: cause or outcome for seed, outcome, _, cause in rows if outcome != "exit reached"}
            print(json.dumps({"variant": variant, "map": map_name, "skill": args.skill, "seeds": [first, last],
                              "cleared": len(rows) - len(lost), "episodes": len(rows), "not_cleared": lost,
                              "load": [round(x, 1) for x in os.getloadavg()]}), flush=True)


if __name__ == "__main__":
    main()
