"""The console sentence of a plan: where it is going and what it is doing on the way.

Written once for every engine; the words for a door or lift on the way are the map source's
(`MapSource.way`), so each engine says what its own doors and lifts make the pilot do.
"""

from __future__ import annotations

from vdsg.navigator.geometry import compass
from vdsg.navigator.mapsource import Ahead
from vdsg.navigator.route import Target


def describe(target: Target, ahead: Ahead, way: tuple[str, str] | None, distance_m: float, x: float,
             y: float, lap: int, exit_known: bool) -> tuple[str, str]:
    """(target_kind, sentence) for a plan heading for `target`, `distance_m` metres away; `way` is
    the source's (kind, words) for the door or lift the look-ahead deals with, if any."""
    where = compass(target.point[0] - x, target.point[1] - y)
    goal = f"{target.label} the exit needs" if target.kind == "key" and exit_known else target.label
    if way is not None:
        kind, words = way
        return kind, f"{words} on the way to {goal}"
    if target.kind == "unvisited":
        return "unvisited", f"exploring: nearest unvisited area {distance_m:.0f} m {where}"
    if target.kind == "coverage":
        return "coverage", f"coverage lap {lap}: nearest unvisited area {distance_m:.0f} m {where}"
    if ahead.mode == "arrive" and target.kind in ("exit", "step"):
        return "exit", f"at {goal}: using it"
    return target.kind, f"to {goal}, {distance_m:.0f} m {where}"
