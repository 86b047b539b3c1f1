"""The bench's rows, its summary and how both are printed: pure functions, rows in, text out.

A row is one episode, made from the summary line the referee wrote (or from the error that kept the
episode from finishing). Nothing here runs an engine, so the table and the summary are tested on
synthetic rows.
"""

from __future__ import annotations

import statistics
from collections import Counter
from dataclasses import asdict, dataclass, field
from typing import Any, Mapping, Sequence

from vdsg.damage import FLOOR, UNSEEN
from vdsg.engines.base import Outcome

CLEARED = Outcome.EXIT_REACHED.value
ENGINE_FAILED = Outcome.ENGINE_FAILED.value
NO_HIT = "no damage recorded"  # died, yet the ledger holds no hit (a crusher, telefrag, or a bug)


@dataclass(frozen=True)
class Death:
    """Why an episode died, from the summary's death block: its last hit and the goal at the time."""

    source: str  # attributed source type, "unattributed", or NO_HIT
    distance_m: float | None
    in_view: bool | None
    goal: str | None
    sentence: str = ""

    def cause(self) -> str:
        parts = [self.source]
        if self.distance_m is not None:
            parts.append(f"{self.distance_m:.1f} m")
        if self.in_view is not None and self.source not in (UNSEEN, FLOOR, NO_HIT):
            parts.append("in view" if self.in_view else "not in view")
        text = ", ".join(parts)
        return f"{text}, during {self.goal}" if self.goal else text


@dataclass(frozen=True)
class Row:
    """One episode of a bench. Counters are None when the episode never produced a summary."""

    seed: int
    outcome: str
    game_time_s: float | None = None
    decisions: int | None = None
    kills_map: float | None = None
    damage_dealt: float | None = None
    damage_taken: float | None = None
    shots_on_target: float | None = None
    health_end: float | None = None
    damage_by_source: dict[str, float] = field(default_factory=dict)
    death: Death | None = None
    error: str | None = None
    record: str | None = None
    record_head: str | None = None  # SHA-256 of the record's last line, as the referee wrote it
    audit_passed: bool | None = None  # None: there was no record to audit
    audit: str | None = None
    wall_s: float | None = None
    map: str | None = None  # set when the bench plays several maps
    episode_return: float | None = None  # the scenario's own reward over the episode, where it counts one
    longest_idle: int | None = None  # decisions in a row with no button pressed (vdsg/bench/survey.py)
    explored: float | None = None  # the explored share of the reachable area, 0..1, where the engine tells

    @property
    def cleared(self) -> bool:
        return self.outcome == CLEARED

    def to_json(self) -> dict[str, Any]:
        body = asdict(self)
        body["cleared"] = self.cleared
        return body


def death_from_summary(summary: Mapping[str, Any]) -> Death | None:
    """The death block of a referee summary as a Death; None when the episode did not die."""
    if summary.get("outcome") != Outcome.DIED.value:
        return None
    block = summary.get("death") or {}
    last = block.get("last_hit") or {}
    return Death(
        source=last.get("source", NO_HIT),
        distance_m=last.get("distance_m"),
        in_view=last.get("in_view"),
        goal=block.get("goal_at_death", last.get("goal")),
        sentence=block.get("sentence", ""),
    )


def row_from_summary(seed: int, summary: Mapping[str, Any], **extra: Any) -> Row:
    """A row from the summary line the referee returned (and wrote as the record's last line)."""
    record = extra.pop("record", None) or summary.get("record")
    by_source = {name: float(entry.get("damage", 0.0)) for name, entry in (summary.get("damage_by_source") or {}).items()}
    return Row(
        seed=seed,
        outcome=str(summary.get("outcome")),
        game_time_s=summary.get("game_time_s"),
        decisions=summary.get("decisions"),
        kills_map=summary.get("kills_map"),
        damage_dealt=summary.get("damage_dealt"),
        damage_taken=summary.get("damage_taken"),
        shots_on_target=summary.get("shots_on_target"),
        health_end=summary.get("health_end"),
        episode_return=summary.get("return"),
        damage_by_source=by_source,
        death=death_from_summary(summary),
        error=summary.get("error"),
        record=record,
        record_head=summary.get("record_head"),
        **extra,
    )


def failed_row(seed: int, error: str, **extra: Any) -> Row:
    """An episode whose worker could not finish it: never a lost row."""
    return Row(seed=seed, outcome=ENGINE_FAILED, error=error, **extra)


# --- the summary ---------------------------------------------------------------------------------


def summarise(rows: Sequence[Row], requested: int | None = None) -> dict[str, Any]:
    """Clear rate, median game times, outcomes, deaths by attributed source, audit results; with
    several maps, the same for each map under `by_map` (seeds in the lists are then the map's)."""
    maps = _maps(rows)
    out = _summary(rows, requested, name_maps=bool(maps))
    if maps:
        out["by_map"] = {m: _summary([r for r in rows if r.map == m]) for m in maps}
    return out


def _maps(rows: Sequence[Row]) -> list[str]:
    """The maps of a several-map bench, in the order first seen; empty for a one-map bench."""
    return list(dict.fromkeys(r.map for r in rows if r.map is not None))


def _order(r: Row) -> tuple:
    return (r.map or "", r.seed)


def _failed(r: Row, name_maps: bool) -> int | dict[str, Any]:
    """A failed episode as the summary lists it: its seed, or its map and seed when several maps ran."""
    return {"map": r.map, "seed": r.seed} if name_maps else r.seed


def _summary(rows: Sequence[Row], requested: int | None = None, name_maps: bool = False) -> dict[str, Any]:
    ran = [r for r in rows if r.game_time_s is not None]
    cleared = [r for r in rows if r.cleared]
    deaths = Counter(r.death.source for r in rows if r.death is not None)
    damage: Counter[str] = Counter()
    for r in rows:
        damage.update(r.damage_by_source)
    audited = [r for r in rows if r.audit_passed is not None]
    return {
        "episodes": len(rows),
        "requested": len(rows) if requested is None else requested,
        "cleared": len(cleared),
        "clear_rate": len(cleared) / len(rows) if rows else None,
        "median_game_time_cleared_s": _median(r.game_time_s for r in cleared),
        "median_game_time_all_s": _median(r.game_time_s for r in ran),
        "outcomes": dict(Counter(r.outcome for r in rows).most_common()),
        "deaths_by_source": dict(deaths.most_common()),
        "damage_taken_by_source": {k: round(v, 1) for k, v in damage.most_common()},
        "return": return_statistics([r.episode_return for r in rows]),
        "longest_idle": max((r.longest_idle for r in rows if r.longest_idle is not None), default=None),
        "median_explored": _median(r.explored for r in rows if r.explored is not None),
        "audited": len(audited),
        "audit_failed_seeds": [_failed(r, name_maps) for r in sorted(audited, key=_order) if not r.audit_passed],
        "engine_failed_seeds": [_failed(r, name_maps) for r in sorted(rows, key=_order) if r.outcome == ENGINE_FAILED],
    }


def return_statistics(values: Sequence[float | None]) -> dict[str, Any] | None:
    """Mean and spread of the episodes' returns (the scenario's own reward); None when no episode
    counted one. `sd` is the sample standard deviation (n − 1), `sem` the standard error of the mean."""
    values = [float(v) for v in values if v is not None]
    if not values:
        return None
    sd = statistics.stdev(values) if len(values) > 1 else 0.0
    return {"n": len(values), "mean": round(statistics.fmean(values), 3), "sd": round(sd, 3),
            "sem": round(sd / len(values) ** 0.5, 3), "min": min(values), "max": max(values)}


def _median(values) -> float | None:
    values = [v for v in values if v is not None]
    return round(statistics.median(values), 2) if values else None


# --- text ----------------------------------------------------------------------------------------

COLUMNS = ("seed", "outcome", "game s", "kills (map)", "dealt", "taken", "on target", "audit", "cause of death / error")
RETURN_COLUMN = "return"
SURVEY_COLUMNS = ("idle", "explored")  # shown when any row has them: the longest idle run, the explored share
RIGHT = {"seed", "game s", "kills (map)", "dealt", "taken", "on target", RETURN_COLUMN, *SURVEY_COLUMNS}


def format_table(rows: Sequence[Row]) -> str:
    """One line per episode, in seed order (map by map, with a map column, when there are several),
    under a header; columns sized to their contents."""
    several = bool(_maps(rows))
    returns = any(r.episode_return is not None for r in rows)
    surveyed = any(r.longest_idle is not None for r in rows)
    columns = ((("map",) if several else ()) + COLUMNS[:3] + ((RETURN_COLUMN,) if returns else ()) + COLUMNS[3:7]
               + (SURVEY_COLUMNS if surveyed else ()) + COLUMNS[7:])

    def line(r: Row) -> tuple[str, ...]:
        cells = _cells(r)
        survey = (_number(r.longest_idle), _share(r.explored)) if surveyed else ()
        return (((r.map or "",) if several else ()) + cells[:3] + ((_number(r.episode_return, 2),) if returns else ())
                + cells[3:7] + survey + cells[7:])

    cells = [columns] + [line(r) for r in sorted(rows, key=_order)]
    widths = [max(len(line[i]) for line in cells) for i in range(len(columns))]
    out = []
    for line in cells:
        parts = [c.rjust(w) if name in RIGHT else c.ljust(w) for c, w, name in zip(line, widths, columns)]
        out.append("  ".join(parts).rstrip())
    out.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(out)


def _cells(r: Row) -> tuple[str, ...]:
    return (
        str(r.seed), r.outcome, _number(r.game_time_s, 1), _number(r.kills_map), _number(r.damage_dealt),
        _number(r.damage_taken), _number(r.shots_on_target), _audit_cell(r), _why(r),
    )


def _number(value: float | None, digits: int = 0) -> str:
    return "—" if value is None else f"{value:.{digits}f}"


def _share(value: float | None) -> str:
    return "—" if value is None else f"{100 * value:.0f}%"


def _audit_cell(r: Row) -> str:
    if r.audit_passed is None:
        return "—"
    return "passed" if r.audit_passed else "FAILED"


def _why(r: Row) -> str:
    if r.death is not None:
        return r.death.cause()
    if r.outcome == CLEARED:
        return ""
    return r.error or ""


def format_summary(summary: Mapping[str, Any]) -> str:
    """The summary under the table, in sentences."""
    n, k = summary["episodes"], summary["cleared"]
    rate = "" if not n else f" ({100 * k / n:.0f}%)"
    lines = [f"cleared {k}/{n}{rate}"]
    if summary["requested"] != n:
        lines[0] += f" — only {n} of the {summary['requested']} episodes asked for reported"
    lines.append(
        f"median game time: {_seconds(summary['median_game_time_cleared_s'])} over the cleared runs, "
        f"{_seconds(summary['median_game_time_all_s'])} over all that ran"
    )
    lines.append("outcomes: " + (", ".join(f"{c} {o}" for o, c in summary["outcomes"].items()) or "none"))
    ret = summary.get("return")
    if ret:
        lines.append(f"return (the scenario's reward): mean {ret['mean']:.2f}, sd {ret['sd']:.2f} "
                     f"(± {ret['sem']:.2f} s.e.) over {ret['n']} episodes, range {ret['min']:g} to {ret['max']:g}")
    if summary.get("longest_idle") is not None:
        explored = summary.get("median_explored")
        lines.append(f"longest run of decisions with no button pressed: {summary['longest_idle']}"
                     + ("" if explored is None else f"; explored share of the reachable area: median {100 * explored:.0f}%"))
    deaths = summary["deaths_by_source"]
    lines.append("deaths by attributed source: " + (", ".join(f"{s} {c}" for s, c in deaths.items()) or "none"))
    taken = summary["damage_taken_by_source"]
    if taken:
        lines.append("damage taken by attributed source: " + ", ".join(f"{s} {v:.0f}" for s, v in taken.items()))
    failed = summary["audit_failed_seeds"]
    verdict = f"{summary['audited'] - len(failed)}/{summary['audited']} records passed"
    lines.append(f"audit: {verdict}" + (f"; FAILED: {_seeds(failed)}" if failed else ""))
    if summary["engine_failed_seeds"]:
        lines.append(f"engine failed: {_seeds(summary['engine_failed_seeds'])}")
    for name, part in (summary.get("by_map") or {}).items():
        rate = f"{part['cleared']}/{part['episodes']}"
        extra = [f"median {_seconds(part['median_game_time_cleared_s'])} cleared"]
        if part["audit_failed_seeds"]:
            extra.append(f"audit FAILED: {_seeds(part['audit_failed_seeds'])}")
        if part["engine_failed_seeds"]:
            extra.append(f"engine failed: {_seeds(part['engine_failed_seeds'])}")
        lines.append(f"  {name}: cleared {rate}, " + ", ".join(extra))
    return "\n".join(lines)


def _seconds(value: float | None) -> str:
    return "—" if value is None else f"{value:.1f} s"


def _seeds(seeds: Sequence[int | Mapping[str, Any]]) -> str:
    """`seeds 4, 6`, or with maps `E1M1 seed 4, E1M2 seed 6`."""
    if all(isinstance(s, Mapping) for s in seeds):
        return ", ".join(f"{s['map']} seed {s['seed']}" for s in seeds)
    return "seeds " + ", ".join(str(s) for s in seeds)


def progress_line(done: int, total: int, row: Row) -> str:
    """`[3/10] seed 3: exit reached in 142.1 s` — one line per finished episode."""
    if row.game_time_s is None:
        text = f"{row.outcome}: {row.error}" if row.error else row.outcome
    else:
        text = f"{row.outcome} {'in' if row.cleared else 'after'} {row.game_time_s:.1f} s"
        if row.death is not None:
            text += f" ({row.death.cause()})"
        elif row.error and not row.cleared:
            text += f" ({row.error})"
    if row.audit_passed is False:
        text += f"; audit {row.audit}"
    where = f"{row.map} seed {row.seed}" if row.map is not None else f"seed {row.seed}"
    return f"[{done}/{total}] {where}: {text}"


def report_json(rows: Sequence[Row], summary: Mapping[str, Any], meta: Mapping[str, Any]) -> dict[str, Any]:
    """The one JSON object `--json` prints: what ran, a row per episode, the summary."""
    return {**meta, "rows": [r.to_json() for r in sorted(rows, key=_order)], "summary": dict(summary)}
