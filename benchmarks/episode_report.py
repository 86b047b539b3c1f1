"""Per DOOM record: the longest run of decisions with no button pressed, and the explored share.

A decision counts as idle when the masked buttons (what the engine executed) are empty and no turn
was asked for. Runs under a standing order to hold position are counted apart (holding is then
what was asked). The explored share is the part of the reachable area (the open cells of the
navigator's grid a route reaches from the player start with every key on the map) within the
navigator's visited radius of some decision's pose. Also prints, per episode, the watchdog's firings and the level plan's steps done
(from the route sentences), the outcome, and whether the run stayed at or under the goal.

    .venv/bin/python benchmarks/episode_report.py RECORDS_DIR_OR_FILES... [--goal 35]
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import re
import sys
from functools import lru_cache

import numpy as np

from vdsg.doom.doors import analyse
from vdsg.doom.grid import DoomGrid, doom_body
from vdsg.doom.mapsource import VISIT_RADIUS_CELLS
from vdsg.doom.wad import load_map
from vdsg.navigator.coverage import Coverage
from vdsg.navigator.grid import key_mask
from vdsg.navigator.wavefront import INF, forward_field


@lru_cache(maxsize=None)
def reachable(iwad: str, map_name: str, pwads: tuple[str, ...], skill: int):
    """The navigator's grid of the map and its cells reachable from the start with every key."""
    doom_map = load_map(iwad, map_name, list(pwads))
    features = analyse(doom_map, skill)
    dg = DoomGrid(doom_map, features, doom_body(), skill)
    grid = dg.grid
    start = doom_map.player_start(1)
    cell = grid.cell_of(start.x, start.y)
    keys = key_mask({k.colour for k in features.keys})
    edges = grid.passable_edges(keys)
    found = forward_field(edges, grid.offsets, grid.flat(cell), grid.edge_cost.reshape(8, -1))
    return grid, (found.dist < INF).reshape(grid.ny, grid.nx)


def explored_share(header: dict, poses: list[tuple[float, float]]) -> float | None:
    engine = header.get("engine", {})
    if engine.get("engine") != "doom":
        return None
    grid, reach = reachable(engine["iwad"], engine["map"], tuple(engine.get("pwads", ())),
                            int(engine.get("skill", 3)))
    coverage = Coverage(grid, VISIT_RADIUS_CELLS * grid.cell)
    for x, y in poses:
        cell = grid.cell_of(x, y)
        if cell is not None:
            coverage.visit(cell.ix, cell.iy)
    total = int(reach.sum())
    return float((coverage.visited & reach).sum()) / total if total else None


def episode(path: str) -> dict:
    longest = run = 0
    held_longest = held_run = 0
    fired = steps_done = decisions = 0
    outcome = "?"
    header: dict = {}
    poses: list[tuple[float, float]] = []
    with open(path) as f:
        for raw in f:
            line = json.loads(raw)
            if line.get("type") == "header":
                header = line
            if line.get("type") == "decision":
                decisions += 1
                poses.append((line["pose"]["x"], line["pose"]["y"]))
                masked = line["masked"]
                idle = not masked["pressed"] and not masked.get("turn_deg")
                holding = any("hold position" in str(o.get("text", o)).lower() for o in line["orders"])
                route = line.get("route", "")
                fired += "no progress toward" in route
                steps_done += len(re.findall(r"plan step \d+ done", route))
                if idle and holding:
                    held_run += 1
                    held_longest = max(held_longest, held_run)
                    run = 0
                elif idle:
                    run += 1
                    longest = max(longest, run)
                    held_run = 0
                else:
                    run = held_run = 0
            elif line.get("type") in ("end", "footer", "summary"):
                outcome = line.get("outcome", outcome)
    return {"record": os.path.basename(path), "decisions": decisions, "longest_idle": longest,
            "longest_idle_holding": held_longest, "watchdog": fired, "steps_done": steps_done,
            "outcome": outcome, "explored": explored_share(header, poses)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+")
    parser.add_argument("--goal", type=int, default=35)
    args = parser.parse_args(argv)
    files = []
    for p in args.paths:
        files += sorted(glob.glob(os.path.join(p, "*.jsonl"))) if os.path.isdir(p) else [p]
    if not files:
        print("error: no records found", file=sys.stderr)
        return 2
    worst = 0
    print(f"{'record':<24}{'decisions':>10}{'idle run':>10}{'held':>6}{'watchdog':>10}{'steps':>7}"
          f"{'explored':>10}  outcome")
    for path in files:
        e = episode(path)
        worst = max(worst, e["longest_idle"])
        explored = "-" if e["explored"] is None else f"{100 * e['explored']:.0f}%"
        print(f"{e['record']:<24}{e['decisions']:>10}{e['longest_idle']:>10}{e['longest_idle_holding']:>6}"
              f"{e['watchdog']:>10}{e['steps_done']:>7}{explored:>10}  {e['outcome']}")
    verdict = "met" if worst <= args.goal else "missed"
    print(f"longest idle run over {len(files)} episodes: {worst} decisions (goal ≤ {args.goal}: {verdict})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
