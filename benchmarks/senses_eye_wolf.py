"""The eye on the bundled Wolfenstein engine: agreement with its teacher, ε per class, k̂ against the law, look cost.

Each seed is one run of `--seconds` of game time (120 s = 1050 decisions of 8 tics by default) of
the wandering walker in tests/senses/test_eye_wolf.py on each map asked for: it routes to random
reachable tiles over the tile grid, opens doors, fires at enemies it sees, never takes the exit,
and a new episode starts after a death. A fresh eye looks at every decision *before* it is taught
that frame's lesson, so every agreement figure is a prediction. Printed per map and seed:
agreement, per-class recall/precision and ε (with the "law" ε of the teacher's own heights), the
walls' k̂ against the k the projection law predicts (scale_px · 40 / 200 = 43.6 rows·tiles) and the
same product counted on the rendered frames, the teacher's share of sprite columns it could place,
and the look's median cost during play and alone (every tenth frame again, engine stopped).

Run from the checkout:  .venv/bin/python benchmarks/senses_eye_wolf.py [--maps 1 2 3] [--seeds 1 2 3] [--seconds 120]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.eye_report import class_line, eps_medians, looks_alone, machine, pct  # noqa: E402
from vdsg.wolf.walk import walk  # noqa: E402
from vdsg.wolf.engine.engine import UNITS  # noqa: E402
from vdsg.senses.eye.classes import THINGS, Seen  # noqa: E402
from vdsg.senses.eye.quantiser import WORKING_ROWS  # noqa: E402
from vdsg.wolf.teacher import predicted_k_rows  # noqa: E402

PREDICTED_K = predicted_k_rows(218, 200)


def k_rows(eye, cls: Seen) -> float | None:
    k = eye.ranger.k(cls)
    return None if k is None else k * WORKING_ROWS


def report_seed(map_number: int, seed: int, decisions: int) -> dict:
    result, eye, _ = walk(map_number, seed, decisions, keep_every=10, measure_law=True)
    alone = looks_alone(eye, result.frames)
    s = eye.score
    placed = result.sprite_placed
    k_wall = k_rows(eye, Seen.WALL)
    on_frames = float(np.median(result.wall_px_tiles)) * WORKING_ROWS / 200 if result.wall_px_tiles else None
    row = {"seed": seed, "agreement": s.agreement, "confusion": s.confusion.copy(), "look_ms": result.look_ms,
           "alone_ms": alone, "teach_ms": result.teach_ms, "k_wall": k_wall, "k_frames": on_frames,
           "eps": {c: (s.epsilon(c), s.epsilon(c, law=True), s.ranged(c), k_rows(eye, c)) for c in THINGS}}
    print(f"  seed {seed}: agreement {pct(s.agreement)} over {s.labelled} columns of {s.frames} looks "
          f"({result.episodes} episodes, {result.deaths} deaths); walls k̂ {k_wall:.2f} rows·tiles "
          f"({100 * (k_wall / PREDICTED_K - 1):+.1f}% of {PREDICTED_K:.1f}), on the frames {on_frames:.2f}; "
          f"look median {np.median(result.look_ms):.2f} ms during play, {np.median(alone):.2f} ms alone; "
          f"teach median {np.median(result.teach_ms):.2f} ms; the teacher placed {placed} of the "
          f"{result.sprite_columns} sprite columns, {result.sprite_rangeable} with their whole height")
    for c in THINGS:
        print("     " + class_line(c, s.confusion, *row["eps"][c], k_unit="rows·tiles"))
    return row


def pooled(map_number: int, rows: list[dict]) -> dict:
    confusion = sum(r["confusion"] for r in rows)
    agreed = sum(confusion[c, c] for c in THINGS)
    looks = np.concatenate([r["look_ms"] for r in rows])
    alone = np.concatenate([r["alone_ms"] for r in rows])
    k = [r["k_wall"] for r in rows]
    print(f"  map {map_number} pooled over seeds {[r['seed'] for r in rows]}: agreement {pct(agreed / confusion.sum())} "
          f"(per seed {', '.join(pct(r['agreement']).strip() for r in rows)}); walls k̂ {min(k):.2f}–{max(k):.2f} "
          f"rows·tiles vs predicted {PREDICTED_K:.1f}; look median {np.median(looks):.2f} ms "
          f"(p90 {np.percentile(looks, 90):.2f}) over {looks.size} looks during play, {np.median(alone):.2f} ms alone")
    eps_medians(rows, "     ")
    return {"map": map_number, "agreement": agreed / confusion.sum(), "looks": looks}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--maps", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--seconds", type=float, default=120.0)
    args = parser.parse_args()
    decisions = math.ceil(args.seconds / UNITS.seconds_per_decision)
    print(f"machine: {machine()}; bundled Wolf engine, shipped maps {args.maps}, {args.seconds:.0f} s = "
          f"{decisions} decisions per seed; predicted k = 218 · {WORKING_ROWS} / 200 = {PREDICTED_K:.1f} rows·tiles")
    totals = []
    for map_number in args.maps:
        print(f"map {map_number}:")
        rows = [report_seed(map_number, seed, decisions) for seed in args.seeds]
        totals.append(pooled(map_number, rows))
    looks = np.concatenate([t["looks"] for t in totals])
    per_map = ", ".join(f"map {t['map']} {pct(t['agreement']).strip()}" for t in totals)
    print(f"all maps: agreement {per_map}; look median {np.median(looks):.2f} ms over {looks.size} looks")
    return 0


if __name__ == "__main__":
    sys.exit(main())
