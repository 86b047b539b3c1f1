"""What the eye benchmarks (senses_eye.py on DOOM, senses_eye_wolf.py on Wolf) print alike: the
machine, percentages, one line per class (columns, recall, precision, ε beside the law's ε, k̂), and
the per-class ε medians over seeds; and the time of a look with the engine stopped."""

from __future__ import annotations

import math
import subprocess
import time

import numpy as np

from vdsg.senses.eye.classes import THINGS, Seen


def machine() -> str:
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    return next((line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name")), "unknown")


def pct(x: float | None) -> str:
    return "  —  " if x is None or (isinstance(x, float) and math.isnan(x)) else f"{100 * x:5.1f}%"


def class_line(c: Seen, confusion: np.ndarray, eye_eps, law_eps, n, k, k_unit: str = "") -> str:
    """One class of one run: teacher columns, the eye's recall and precision, ε (and the law's), k̂."""
    recall = confusion[c, c] / confusion[c].sum() if confusion[c].sum() else None
    precision = confusion[c, c] / confusion[:, c].sum() if confusion[:, c].sum() else None
    unit = f" {k_unit}" if k_unit else ""
    return (f"{c.word:7s} columns {confusion[c].sum():6d}  recall {pct(recall)}  precision {pct(precision)}  "
            f"ε {pct(eye_eps)} (law {pct(law_eps)}, n={n}, k̂={'—' if k is None else f'{k:.1f}'}{unit})")


def eps_medians(rows: list[dict], indent: str) -> None:
    """Per class, the median over seeds of the eye's ε and of the law's (rows carry "eps")."""
    for c in THINGS:
        eps = [r["eps"][c][0] for r in rows if r["eps"][c][0] is not None]
        law = [r["eps"][c][1] for r in rows if r["eps"][c][1] is not None]
        print(f"{indent}{c.word:7s} ε median over seeds {pct(float(np.median(eps)) if eps else None)} "
              f"(law {pct(float(np.median(law)) if law else None)})")


def looks_alone(eye, frames) -> list[float]:
    """Milliseconds per look of `eye` on frames kept from its run, with the engine stopped."""
    times = []
    for frame in frames:
        t = time.perf_counter()
        eye.look(frame)
        times.append(1e3 * (time.perf_counter() - t))
    return times
