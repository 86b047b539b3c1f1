"""The eye on E1M1: agreement with its DOOM teacher, ranging error ε per class, and the cost of a look.

Each seed is one 120 s game-time run (episodes restart after a death) of the scripted walker in
tests/senses/doom_walk.py: it runs, turns every 3 s, steers off walls, uses doors, fires at a
centred enemy, and the stuck escape takes the wheel when the stuck rule fires. A fresh eye looks
at every decision *before* it is taught that frame's lesson, so every agreement figure is a
prediction. A look is timed during play (the engine shares the machine's two cores) and again
alone, on every tenth frame of the run with the engine stopped. Also printed: stuck events per
1 000 decisions of that walker, and the machine.

Run from the checkout:  .venv/bin/python benchmarks/senses_eye.py [--seeds 1 2 3] [--seconds 120]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vdsg.doom.walk import DOOM_UNITS, walk  # noqa: E402
from benchmarks.eye_report import class_line, eps_medians, looks_alone, machine, pct  # noqa: E402
from vdsg.senses.eye.classes import THINGS, Seen  # noqa: E402


def report_seed(seed: int, decisions: int, resolution: str) -> dict:
    result, eye, _ = walk(seed, decisions, resolution=resolution, keep_every=10)
    alone = looks_alone(eye, result.frames)
    s = eye.score
    confusion = s.confusion
    row = {"seed": seed, "agreement": s.agreement, "look_ms": result.look_ms, "alone_ms": alone, "confusion": confusion,
           "stuck": result.stuck_events, "decisions": result.decisions, "deaths": result.deaths,
           "eps": {c: (s.epsilon(c), s.epsilon(c, law=True), s.ranged(c), eye.ranger.k(c)) for c in THINGS}}
    print(f"seed {seed}: agreement {pct(s.agreement)} over {s.labelled} columns of {s.frames} looks; "
          f"look median {np.median(result.look_ms):.2f} ms (p90 {np.percentile(result.look_ms, 90):.2f}) during play, "
          f"{np.median(alone):.2f} ms alone; "
          f"teach median {np.median(result.teach_ms):.2f} ms; {result.deaths} deaths; "
          f"{1000 * result.stuck_events / result.decisions:.0f} stuck events per 1000 decisions")
    for c in THINGS:
        print("   " + class_line(c, confusion, *row["eps"][c]))
    return row


def pooled(rows: list[dict]) -> None:
    confusion = sum(r["confusion"] for r in rows)
    named = confusion.sum()
    agreed = sum(confusion[c, c] for c in THINGS)
    looks = np.concatenate([r["look_ms"] for r in rows])
    alone = np.concatenate([r["alone_ms"] for r in rows])
    print(f"pooled over seeds {[r['seed'] for r in rows]}: agreement {pct(agreed / named)} "
          f"(per seed {', '.join(pct(r['agreement']).strip() for r in rows)}); "
          f"look median {np.median(looks):.2f} ms, p90 {np.percentile(looks, 90):.2f} ms over {looks.size} looks during play "
          f"({np.median(alone):.2f} ms median alone, {alone.size} looks); "
          f"stuck events per 1000 decisions {1000 * sum(r['stuck'] for r in rows) / sum(r['decisions'] for r in rows):.0f}")
    print(f"   a labeller that always said \"wall\" would agree on {pct(confusion[Seen.WALL].sum() / named)} of the same columns")
    eps_medians(rows, "   ")


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--seconds", type=float, default=120.0)
    parser.add_argument("--resolution", default="320X240")
    args = parser.parse_args()
    decisions = math.ceil(args.seconds / DOOM_UNITS.seconds_per_decision)
    print(f"machine: {machine()}; E1M1 skill 3 at {args.resolution}, {args.seconds:.0f} s = {decisions} decisions per seed")
    rows = [report_seed(seed, decisions, args.resolution) for seed in args.seeds]
    pooled(rows)
    return 0


if __name__ == "__main__":
    sys.exit(main())
