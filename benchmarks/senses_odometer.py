"""The odometer on DOOM: pace at full run (map units per 4-tic decision), how many samples it took to
settle, the turn gain, and the ramp from standstill it has to see through.

A runner on E1M1 (skill 3, 320×240): full run straight ahead while the teacher's depth says the way
is clear for 3 m, else stop and pivot toward the deepest open space, then run again — so the samples
hold many ramps from rest as well as steady running. The odometer sees only commands and poses.

Run from the checkout:  .venv/bin/python benchmarks/senses_odometer.py [--seeds 1 2 3] [--decisions 600]
"""

from __future__ import annotations

import argparse
import math
import subprocess
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from vdsg.doom.walk import DOOM_UNITS, RUN_COMMAND, make_game, pose_of  # noqa: E402
from vdsg.senses.odometer import Odometer, planar_displacement  # noqa: E402
from vdsg.doom.teacher import DoomTeacher  # noqa: E402

CLEAR_M = 3.0
TURN_DEG = 20.0  # per decision while pivoting


def machine() -> str:
    out = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    return next((line.split(":", 1)[1].strip() for line in out.splitlines() if line.startswith("Model name")), "unknown")


def run(seed: int, decisions: int) -> tuple[Odometer, dict[int, list[float]]]:
    """One runner episode; returns the odometer and the displacements by decision of each run from rest.

    A run from rest starts when the runner, standing (it moved under 1 map unit last decision),
    starts to run; it ends at the first decision that moves less than half the one before (a wall).
    After a pivot the runner waits until it stands still, so every run really starts from rest.
    """
    units = DOOM_UNITS
    game = make_game(seed)
    teacher = DoomTeacher(units)
    odometer = Odometer(units)
    by_step: dict[int, list[float]] = {}
    step, last, turn_left = 0, 0.0, 0.0
    try:
        game.new_episode()
        for _ in range(decisions):
            state = game.get_state()
            before = pose_of(state)
            profile = teacher.teach_state(state).profile
            if turn_left == 0.0 and step and float(np.min(profile.distances[28:36])) < CLEAR_M * units.units_per_metre:
                best = int(np.argmax(profile.distances))
                turn_left = float(np.sign(profile.bearings_deg[best]) or 1.0) * 90.0
            turn = float(np.clip(turn_left, -TURN_DEG, TURN_DEG))
            turn_left -= turn
            forward = 1.0 if turn_left == 0.0 and turn == 0.0 and (step or last < 1.0) else 0.0
            game.make_action([RUN_COMMAND * forward, 0.0, -turn / units.tics_per_decision, 0.0, 0.0],
                             units.tics_per_decision)
            if game.is_episode_finished():  # died: a new episode, and the next run starts from rest
                game.new_episode()
                step, last, turn_left = 0, 0.0, 0.0
                continue
            after = pose_of(game.get_state())
            odometer.observe(forward, 0.0, turn, before, after)
            moved = planar_displacement(before, after)
            if forward == 1.0 and (step or last < 1.0) and not (step and moved < 0.5 * last):
                step += 1
                by_step.setdefault(step, []).append(moved)
            else:
                step = 0
            last = moved
    finally:
        game.close()
    return odometer, by_step


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    parser.add_argument("--decisions", type=int, default=600)
    args = parser.parse_args()
    u = DOOM_UNITS
    print(f"machine: {machine()}; E1M1 skill 3, 320×240, {u.tics_per_decision} tics per decision")
    merged: dict[int, list[float]] = {}
    for seed in args.seeds:
        odo, by_step = run(seed, args.decisions)
        for k, v in by_step.items():
            merged.setdefault(k, []).extend(v)
        speed = u.metres(odo.pace) / u.seconds_per_decision
        print(f"seed {seed}: pace p̂ = {odo.pace:.1f} map units per decision ({speed:.1f} m/s), spread "
              f"{odo.reading().error:.1f}, {odo.samples} clean samples, settled after {odo.settled_after} samples "
              f"at {odo.settled_pace:.1f} "
              f"(within 2% over {math.ceil(1.0 / u.seconds_per_decision)} samples); turn gain {odo.turn_gain:.3f} "
              f"(settled after {odo.turn_settled_after})")
    ramp = [(k, float(np.median(merged[k])), len(merged[k])) for k in sorted(merged) if k <= 16 and len(merged[k]) >= 3]
    print("run from rest, median displacement by decision (map units): "
          + ", ".join(f"{k}: {m:.1f}" for k, m, _ in ramp))
    steady = [d for k, v in merged.items() if k >= 14 for d in v]
    if steady:
        print(f"steady running (decision ≥ 14 of a run): median {np.median(steady):.1f} map units per decision "
              f"over {len(steady)} decisions")
    near_47 = min(ramp, key=lambda r: abs(r[1] - 47.0)) if ramp else None
    if near_47:
        print(f"the paper's 47 map units per decision is closest to decision {near_47[0]} of a run from rest "
              f"({near_47[1]:.1f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
