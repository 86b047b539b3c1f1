"""How long the navigator takes per decision on Freedoom E1M1, over a realistic walk.

The walk is real: ViZDoom (monsters off) driven by the crude Plan follower of the navigator's
engine test, first from the spawn to the exit switch, then exploring with the exit hidden (every
target kind but pickups: unvisited cells, doors, both lifts, coverage). Each `plan()` is timed.
Then, over the positions of that walk, a *cold* replan is timed: the route cache dropped before
every call, so each one runs the wavefront from scratch.

    .venv/bin/python benchmarks/nav_replan.py [--explore 1500] [--cold 200]

Prints p50 / p95 / max in milliseconds and the machine. Timings from a shared machine are noisy:
read them as orders of magnitude.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import time

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

from vdsg.doom.follower import embedded_iwad, follow, make_game  # noqa: E402
from vdsg.navigator.navigator import Navigator  # noqa: E402
from vdsg.doom.mapsource import navigator_from_wad  # noqa: E402


def machine() -> str:
    model = platform.processor() or "unknown cpu"
    try:
        with open("/proc/cpuinfo") as info:
            model = next(line.split(":", 1)[1].strip() for line in info if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    load = " ".join(f"{v:.2f}" for v in os.getloadavg()) if hasattr(os, "getloadavg") else "?"
    return (f"{model}, {os.cpu_count()} cores, {platform.system()} {platform.release()}, "
            f"Python {platform.python_version()}, numpy {np.__version__}, load {load}")


def summary(label: str, ms: list[float]) -> str:
    a = np.asarray(ms)
    return (f"{label:<34} n={a.size:5d}  p50 {np.percentile(a, 50):6.2f}  p95 {np.percentile(a, 95):6.2f}"
            f"  max {a.max():6.2f} ms")


def cold_replans(nav: Navigator, positions, count: int) -> tuple[list[float], list[float]]:
    """Plan from walk positions with the route cache dropped each time (the wavefront from scratch)."""
    nav.reset()
    picks = np.linspace(0, len(positions) - 1, min(count, len(positions))).astype(int)
    wall, cpu = [], []
    for i in picks:
        x, y = positions[i]
        nav.router.forget()
        nav.forget_route()
        t0, c0 = time.perf_counter(), time.thread_time()
        nav.plan(x, y, 0.0)
        wall.append((time.perf_counter() - t0) * 1000.0)
        cpu.append((time.thread_time() - c0) * 1000.0)
    return wall, cpu


def replans_after_a_block(nav: Navigator, positions, count: int) -> tuple[list[float], list[float]]:
    """What the stuck rule costs: plan, block the two cells ahead (as the stuck rule does), plan
    again; the second plan is timed (the cached field is repaired, not searched again)."""
    picks = np.linspace(0, len(positions) - 1, min(count, len(positions))).astype(int)
    wall, cpu = [], []
    for i in picks:
        x, y = positions[i]
        nav.reset()
        nav.plan(x, y, 0.0)
        if not nav.learn_blocked_ahead(2):
            continue
        nav.forget_route()
        t0, c0 = time.perf_counter(), time.thread_time()
        nav.plan(x, y, 0.0)
        wall.append((time.perf_counter() - t0) * 1000.0)
        cpu.append((time.thread_time() - c0) * 1000.0)
    return wall, cpu


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--explore", type=int, default=1500, help="decisions of exploration")
    parser.add_argument("--cold", type=int, default=200, help="cold replans to time")
    args = parser.parse_args()
    t0 = time.perf_counter()
    nav = navigator_from_wad(embedded_iwad(), "E1M1", skill=3)
    build_ms = (time.perf_counter() - t0) * 1000.0
    grid = nav.grid
    print(f"machine: {machine()}")
    print(f"E1M1 grid {grid.nx}×{grid.ny} cells of {grid.cell:.0f} units, {int(grid.free.sum())} free; "
          f"built from the WAD in {build_ms:.0f} ms")
    game = make_game("E1M1", skill=3, seed=1)
    try:
        to_exit = follow(nav, game, 600)
        exits = nav.source.exit_targets
        nav.source.exit_targets = []  # hide the exit: explore every reachable corner instead
        exploring = follow(nav, game, args.explore)
        nav.source.exit_targets = exits
    finally:
        game.close()
    print(f"walk to the exit: {to_exit.decisions} decisions, exit reached: {to_exit.exited}")
    print(f"exploration: {exploring.decisions} decisions, {exploring.cells_visited} cells visited, "
          f"{len(exploring.stuck_points)} stuck events")
    for clock, key in (("wall", "plan_ms"), ("CPU", "plan_cpu_ms")):
        first_of = [getattr(to_exit, key), getattr(exploring, key)]
        walk = first_of[0][1:] + first_of[1][1:]  # the first plan of each walk reported apart
        print(f"-- {clock} clock" + (" (this thread only: what the machine's other load does not add)"
                                     if clock == "CPU" else ""))
        print(summary("plan() per decision, whole walk", walk))
        print(summary("plan() to the exit", first_of[0][1:]))
        print(summary("plan() exploring", first_of[1][1:]))
        print(summary("first plan() of each walk", [first_of[0][0], first_of[1][0]]))
    moved = to_exit.heights_cpu_ms + exploring.heights_cpu_ms
    print("-- the live sector heights re-derived, at the looks where some height had moved (CPU clock)")
    print(summary("heights update that moved", moved))
    walked = to_exit.positions + exploring.positions
    wall, cpu = replans_after_a_block(nav, to_exit.positions, args.cold)
    print("-- replanning to the exit after the stuck rule blocks two cells ahead (field repaired)")
    print(summary("replan after a block, wall", wall))
    print(summary("replan after a block, CPU", cpu))
    print(f"   repairs {nav.router.repairs}, full searches {nav.router.searches}")
    wall, cpu = cold_replans(nav, walked, args.cold)
    print("-- the wavefront from scratch at every call (route cache dropped)")
    print(summary("cold replan, wall", wall))
    print(summary("cold replan, CPU", cpu))
    return 0


if __name__ == "__main__":
    sys.exit(main())
