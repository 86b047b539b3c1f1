"""What a record says about how an episode went, beyond its summary: the longest run of decisions
with no button pressed, and the explored share of the reachable area (engines whose lane can tell).

A decision is idle when what the engine executed (the masked buttons) pressed nothing and turned
nothing. Runs under a standing order to hold position are counted apart: holding still is then
what was asked.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

HOLD_POSITION_WORDS = "hold position"


@dataclass(frozen=True)
class Survey:
    decisions: int
    longest_idle: int  # decisions in a row with no button pressed, outside a hold-position order
    longest_idle_holding: int  # the same under a hold-position order
    explored: float | None  # 0..1 of the reachable area; None where the engine cannot tell


def survey(record_path: str | Path) -> Survey:
    """Read a record line by line (a torn last line is left out) and survey its decisions."""
    header: dict = {}
    decisions = longest = run = held_longest = held_run = 0
    poses: list[tuple[float, float]] = []
    with open(record_path, encoding="utf-8") as lines:
        for raw in lines:
            try:
                line = json.loads(raw)
            except ValueError:
                continue
            kind = line.get("type")
            if kind == "header":
                header = line
            if kind != "decision":
                continue
            decisions += 1
            pose = line.get("pose") or {}
            if "x" in pose and "y" in pose:
                poses.append((float(pose["x"]), float(pose["y"])))
            masked = line.get("masked") or {}
            idle = not masked.get("pressed") and not masked.get("turn_deg")
            holding = any(HOLD_POSITION_WORDS in str(o.get("text", o)).lower() for o in line.get("orders") or ())
            if idle and holding:
                held_run, run = held_run + 1, 0
                held_longest = max(held_longest, held_run)
            elif idle:
                run, held_run = run + 1, 0
                longest = max(longest, run)
            else:
                run = held_run = 0
    return Survey(decisions, longest, held_longest, _explored(header, poses))


def _explored(header: dict, poses: list[tuple[float, float]]) -> float | None:
    from vdsg.session import explored_share

    return explored_share(header, poses)
