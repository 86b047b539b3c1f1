"""Which hits in DOOM records came from the floor: re-reads each record's poses, tics and damage.

A hit counts as the floor's when the decision that reports it stands in a sector whose floor hurts
(the WAD's sector type, vdsg/doom/floors.py) and its tics hold the floor's 32-tic beat. This reads
records written before the report knew floors (their ledger blamed the nearest monster facing the
pilot) as well as after. Per record: the hits and damage that were the floor's, and whether the
last hit before a death was. Needs the map the record names (the embedded IWAD, or the header's).

    .venv/bin/python benchmarks/floor_hits.py RECORDS_DIR_OR_FILES...
"""

from __future__ import annotations

import argparse
import glob
import json
import os
import sys
from collections import Counter

import numpy as np

from vdsg.doom.floors import floor_beat_between, floor_damage
from vdsg.doom.grid import sectors_on_row
from vdsg.doom.wad import DoomMap, load_map
from vdsg.errors import VdsgError


def sector_at(doom_map: DoomMap, segments: np.ndarray, x: float, y: float) -> int | None:
    found = int(sectors_on_row(doom_map, segments, np.array([float(x)]), float(y))[0])
    return None if found < 0 else found


def episode(path: str, maps: dict) -> dict | None:
    lines = [json.loads(raw) for raw in open(path) if raw.strip()]
    header = lines[0]
    engine = header.get("engine", {})
    if header.get("type") != "header" or engine.get("engine") != "doom":
        return None
    key = (engine["iwad"], engine["map"], tuple(engine.get("pwads", ())))
    if key not in maps:
        doom_map = load_map(engine["iwad"], engine["map"], list(engine.get("pwads", ())))
        maps[key] = (doom_map, doom_map.segments())
    doom_map, segments = maps[key]
    hits = floor_hits = 0
    damage = floor_damage_taken = 0.0
    last_was_floor = None
    previous = None
    for line in lines:
        if line.get("type") != "decision":
            continue
        taken = line["facts"]["damage_taken"]
        if taken > 0 and previous is not None:
            sector = sector_at(doom_map, segments, line["pose"]["x"], line["pose"]["y"])
            on_floor = sector is not None and floor_damage(doom_map.sectors[sector].special) > 0
            floor = on_floor and floor_beat_between(previous["tic"], line["tic"])
            hits += 1
            damage += taken
            floor_hits += floor
            floor_damage_taken += taken * floor
            last_was_floor = floor
        previous = line
    summary = lines[-1] if lines[-1].get("type") == "summary" else {}
    return {"record": os.path.basename(path), "map": engine["map"], "outcome": summary.get("outcome", "?"),
            "hits": hits, "floor_hits": floor_hits, "damage": damage, "floor_damage": floor_damage_taken,
            "last_hit_floor": last_was_floor, "ledger_said": ((summary.get("death") or {}).get("last_hit") or {}).get("source")}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("paths", nargs="+")
    args = parser.parse_args(argv)
    files = []
    for p in args.paths:
        files += sorted(glob.glob(os.path.join(p, "*.jsonl"))) if os.path.isdir(p) else [p]
    if not files:
        print("error: no records found", file=sys.stderr)
        return 2
    maps: dict = {}
    deaths, by_floor = Counter(), Counter()
    print(f"{'record':<22}{'map':<6}{'outcome':<13}{'hits':>5}{'floor':>6}{'damage':>8}{'floor dmg':>10}  last hit before death")
    for path in files:
        try:
            e = episode(path, maps)
        except (VdsgError, OSError, ValueError, KeyError) as exc:
            print(f"error: `{path}`: {exc}", file=sys.stderr)
            return 2
        if e is None:
            continue
        last = ""
        if e["outcome"] == "died":
            deaths[e["map"]] += 1
            by_floor[e["map"]] += bool(e["last_hit_floor"])
            last = f"{'the floor' if e['last_hit_floor'] else 'not the floor'} (the ledger said {e['ledger_said']})"
        print(f"{e['record']:<22}{e['map']:<6}{e['outcome']:<13}{e['hits']:>5}{e['floor_hits']:>6}"
              f"{e['damage']:>8.0f}{e['floor_damage']:>10.0f}  {last}")
    for name in sorted(deaths):
        print(f"{name}: {by_floor[name]} of {deaths[name]} deaths last hit by the floor")
    return 0


if __name__ == "__main__":
    sys.exit(main())
