"""A record read back whole (`read_record`), and a Rerun recording built from it alone (`vdsg view`).

No engine is replayed: everything drawn comes from the record's own lines, read through the typed
line classes (vdsg/record_lines.py). What a record holds and what it does not:
  - the pose, vitals, ammunition, goals, reasons, receipts, the operator's phrases and the hits
    taken are in every decision line, so they are all drawn;
  - enemies in view are recorded by distance and bearing, so they are placed from the pose;
  - the map's walls are not in a record: the header's navigator account gives the exits (where
    they carry a position) and the grid's size, and the map's frame is the extent of the trail;
  - the rendered frames and the route's points are not in a record (a route is kept as its
    sentence, shown with the goal), so a recording from a record has neither; `vdsg play --rerun`
    writes both while playing;
  - a Gymnasium wrapper's record (vdsg/doom/gymnasium_wrapper.py) has button-level steps (action
    lines) instead of decisions: each step's atoms, A(s), orders and receipts, the buttons the
    policy asked for, what the mask left and what was sent, and the episodes' starts and returns.
    It has no pose, goal, vitals or ammunition, so no map, trail, goal or vitals are drawn for it,
    and `Viewed` says so.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

from vdsg.engines.base import Units
from vdsg.errors import RecordError
from vdsg.spec.atoms import BOOLEAN_ATOMS
from vdsg.record_lines import (FORMAT, READABLE_FORMATS, ActionLine, DecisionLine, HeaderLine, IntakeLine, LineError, NoteLine, SummaryLine,
                               parse_line)
import numpy as np

from vdsg.viewer import ENEMY, PILOT, RerunLog, _flip, decision_page

EXIT = (255, 140, 0)
EXTENT = (120, 120, 120)


@dataclass
class RecordedRun:
    """Every line of one record, typed; `raw` holds each decision's JSON object as written (same order)."""

    path: Path
    header: HeaderLine
    decisions: list[DecisionLine] = field(default_factory=list)
    raw: list[dict] = field(default_factory=list)
    intakes: list[IntakeLine] = field(default_factory=list)
    notes: list[NoteLine] = field(default_factory=list)
    summary: SummaryLine | None = None
    actions: list[ActionLine] = field(default_factory=list)  # a Gymnasium wrapper's button-level steps

    @property
    def engine(self) -> str:
        engine = self.header.engine
        name = str(engine.get("engine", engine.get("name", "unknown")))
        return f"{name} (via {engine['via']})" if engine.get("via") else name

    @property
    def button_level(self) -> bool:
        """A Gymnasium wrapper's record: steps of buttons, no decisions."""
        return bool(self.actions) and not self.decisions

    def episodes(self) -> list[tuple[int, int | None, float | None]]:
        """A wrapper's episodes as (step the episode started at, its seed, its return or None)."""
        out: list[list] = []
        for note in self.notes:
            if note.event == "episode start":
                out.append([note.n or 0, note.seed, None])
            elif note.event == "episode end" and out:
                out[-1][2] = note.episode_return
        return [tuple(x) for x in out]

    @property
    def units(self) -> Units:
        return units_from_header(self.header, self.path)

    def game_time(self, tic: int) -> float:
        return tic / self.units.tics_per_second


def units_from_header(header: HeaderLine, path: Path) -> Units:
    known = {f.name for f in fields(Units)}
    given = {k: v for k, v in header.units.items() if k in known}
    try:
        units = Units(**given)
    except TypeError:
        missing = sorted(f.name for f in fields(Units) if f.name not in given and f.default is f.default_factory)
        raise RecordError(f"the header of `{path}` declares no `{missing[0] if missing else 'units'}` in its units") from None
    if not (isinstance(units.tics_per_second, (int, float)) and units.tics_per_second > 0):
        raise RecordError(f"the header of `{path}` declares `tics_per_second` = `{units.tics_per_second}`")
    return units


def read_record(path: Path) -> RecordedRun:
    """Read and type every line of a record; one-line RecordError for a file that is not one this
    version reads (another format, a malformed line, not JSON, empty, unreadable)."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as exc:
        raise RecordError(f"cannot read `{path}`: {exc.strerror or exc}") from None
    lines = data.split(b"\n")
    if lines and lines[-1] == b"":
        lines.pop()
    if not lines:
        raise RecordError(f"`{path}` is empty, not a record")
    run: RecordedRun | None = None
    for number, raw_line in enumerate(lines, start=1):
        try:
            obj = json.loads(raw_line)
        except (ValueError, UnicodeDecodeError):
            raise RecordError(f"line {number} of `{path}` is not JSON; not a `{FORMAT}` record") from None
        if number == 1:
            _check_first(obj, path)
        try:
            line = parse_line(obj)
        except LineError as exc:
            raise RecordError(f"line {number} of `{path}` is malformed: {exc}") from None
        if run is None:
            run = RecordedRun(path, line)  # _check_first saw a header
            continue
        if isinstance(line, DecisionLine):
            run.decisions.append(line)
            run.raw.append(obj)
        elif isinstance(line, IntakeLine):
            run.intakes.append(line)
        elif isinstance(line, NoteLine):
            run.notes.append(line)
        elif isinstance(line, SummaryLine):
            run.summary = line
        elif isinstance(line, ActionLine):
            run.actions.append(line)
        elif isinstance(line, HeaderLine):
            raise RecordError(f"line {number} of `{path}` is a second header")
        # a signature line seals the record; nothing in it is drawn
    assert run is not None
    run.units  # noqa: B018 - the units are checked here, once, so every reader can rely on them
    return run


def _check_first(obj: Any, path: Path) -> None:
    if not isinstance(obj, dict) or obj.get("type") != "header":
        raise RecordError(f"the first line of `{path}` is not a record header; not a `{FORMAT}` record")
    found = obj.get("format")
    if found not in READABLE_FORMATS:
        raise RecordError(f"`{path}` is a `{found}` record; this vdsg reads "
                          f"{' and '.join(f'`{f}`' for f in READABLE_FORMATS)} only")


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool) and math.isfinite(value)


def _number(value: Any) -> str:
    return f"{value:.0f}" if _is_number(value) else "?"


# --- the recording ---------------------------------------------------------------------------------


@dataclass(frozen=True)
class Viewed:
    """What `record_to_rrd` wrote, in words a user can check."""

    path: Path
    decisions: int
    frames: str  # where frames came from, or why there are none
    map: str  # what the map shows
    steps: int = 0  # a Gymnasium wrapper's record: the button-level steps drawn
    lacks: str = ""  # what the record does not hold, so is not drawn


class RecordLog(RerunLog):
    """The RerunLog of a run, fed from a record's lines instead of live observations."""

    def _stop(self, where: str, exc: Exception) -> None:
        """Keep why the recording stopped; `record_to_rrd` raises it as the command's one line."""
        if self.failed is None:
            first = (str(exc).strip().splitlines() or [""])[0]
            self.failed = f"{where}: {first}" if first else f"{where}: {type(exc).__name__}"

    def log_columns(self, run: RecordedRun) -> int:
        """Every decision at once, one column per entity (`send_columns`): the record is whole, so
        there is nothing to stream, and one call per entity is what keeps a long record fast."""
        rr, rec = self._rr, self._rec
        lines = run.decisions
        n = len(lines)
        if n == 0:
            return 0
        steps = np.array([d.n for d in lines], dtype=np.int64)
        seconds = np.array([run.game_time(d.tic) for d in lines], dtype=np.float64)

        def index(rows=slice(None)):
            return [rr.TimeColumn("decision", sequence=steps[rows]), rr.TimeColumn("game_time", duration=seconds[rows])]

        xs = np.array([d.pose.x for d in lines], dtype=np.float64)
        ys = np.array([d.pose.y for d in lines], dtype=np.float64)
        angles = np.radians([d.pose.angle_deg for d in lines])
        here = np.column_stack([xs, -ys])
        metre = self.units.units_per_metre
        arrows = np.column_stack([metre * np.cos(angles), -metre * np.sin(angles)])
        rec.send_columns("map/pilot/position", indexes=index(), columns=rr.Points2D.columns(
            positions=here, colors=[PILOT] * n, radii=np.full(n, self.units.player_radius)))
        rec.send_columns("map/pilot/heading", indexes=index(), columns=rr.Arrows2D.columns(
            origins=here, vectors=arrows, colors=[PILOT] * n))

        changed, strips = [], []
        for i, d in enumerate(lines):
            if self._trail.add(d.pose.x, d.pose.y):
                changed.append(i)
                strips.append(np.array(self._trail.points(), dtype=np.float64))
        rec.send_columns("map/trail", indexes=index(np.array(changed)), columns=rr.LineStrips2D.columns(
            strips=strips, colors=[PILOT] * len(strips)))

        spots, kinds, counts = [], [], []
        for d, x, y in zip(lines, xs, ys):
            seen = d.facts.get("enemies_in_view") or []
            for e in seen:
                bearing = math.radians(d.pose.angle_deg + float(e.get("bearing_deg", 0.0)))
                dist = float(e.get("distance", 0.0))
                spots.append((x + dist * math.cos(bearing), -(y + dist * math.sin(bearing))))
                kinds.append(str(e.get("kind", "?")))
            counts.append(len(seen))
        rec.send_columns("map/enemies", indexes=index(), columns=rr.Points2D.columns(
            positions=np.array(spots, dtype=np.float64).reshape(-1, 2), labels=kinds, colors=[ENEMY] * len(spots),
            radii=np.full(len(spots), self.units.player_radius)).partition(counts))

        self._send_words(run, index)
        self._send_numbers(run, index)
        return n

    def _send_words(self, run: RecordedRun, index) -> None:
        rr, rec = self._rr, self._rec
        goal_text, goal_level, pages = [], [], []
        hit_rows, hit_text = [], []
        last_goal = None
        order_rows, order_text, order_level = _receipt_changes(d.receipts for d in run.decisions)
        for i, (d, raw) in enumerate(zip(run.decisions, run.raw)):
            target = " ".join(x for x in (d.target, d.route) if x)
            goal_text.append(f"{d.goal}: {d.reason}" + (f"; {target}" if target else ""))
            goal_level.append("INFO" if d.goal != last_goal else "DEBUG")
            last_goal = d.goal
            if d.damage:
                hit_rows.append(i)
                hit_text.append(f"{_number(d.damage.get('amount'))} damage from {d.damage.get('source', 'unattributed')}"
                                f" while {d.damage.get('goal', d.goal)}")
            pages.append(decision_page(raw))
        rec.send_columns("log/goal", indexes=index(), columns=rr.TextLog.columns(text=goal_text, level=goal_level))
        rec.send_columns("decision", indexes=index(), columns=rr.TextDocument.columns(
            text=pages, media_type=[rr.MediaType.MARKDOWN] * len(pages)))
        if order_rows:
            rec.send_columns("log/orders", indexes=index(np.array(order_rows)),
                             columns=rr.TextLog.columns(text=order_text, level=order_level))
        if hit_rows:
            rec.send_columns("log/damage", indexes=index(np.array(hit_rows)),
                             columns=rr.TextLog.columns(text=hit_text, level=["WARN"] * len(hit_rows)))
        by_decision = {d.n: i for i, d in enumerate(run.decisions)}
        heard = [(by_decision[k.n], k) for k in run.intakes if k.n in by_decision]
        if heard:
            rec.send_columns("log/operator", indexes=index(np.array([i for i, _ in heard])), columns=rr.TextLog.columns(
                text=[f"`{k.text}` {k.verdict}: {k.detail}" for _, k in heard],
                level=["INFO" if k.verdict == "accepted" else "WARN" for _, k in heard]))

    def _send_numbers(self, run: RecordedRun, index) -> None:
        rr, rec = self._rr, self._rec
        lines = run.decisions
        series: dict[str, list[tuple[int, float]]] = {"vitals/health": [(i, d.vitals.health) for i, d in enumerate(lines)]}
        series["vitals/armour"] = [(i, d.vitals.armour) for i, d in enumerate(lines) if d.vitals.armour is not None]
        for i, d in enumerate(lines):
            for weapon, ammo in (d.facts.get("ammo") or {}).items():
                if _is_number(ammo):
                    series.setdefault(f"vitals/ammo/{weapon}", []).append((i, ammo))
            if _is_number(d.facts.get("damage_taken")):
                series.setdefault("damage/taken", []).append((i, d.facts["damage_taken"]))
        for entity, points in series.items():
            if points:
                rows = np.array([i for i, _ in points])
                rec.send_columns(entity, indexes=index(rows),
                                 columns=rr.Scalars.columns(scalars=np.array([v for _, v in points], dtype=np.float64)))

    def log_steps(self, run: RecordedRun) -> int:
        """A wrapper's button-level steps, on a `step` timeline (the step's number over the record):
        the buttons asked, left by the mask and sent, the atoms, the receipts, the operator's phrases
        and the episodes' starts and returns."""
        rr, rec = self._rr, self._rec
        lines = run.actions
        n = len(lines)
        if n == 0:
            return 0
        steps = np.array([a.n for a in lines], dtype=np.int64)

        def index(rows=slice(None), at=None):
            return [rr.TimeColumn("step", sequence=steps[rows] if at is None else np.array(at, dtype=np.int64))]

        text, level, asked, removed, sent = [], [], [], [], []
        for a in lines:
            cut = [b for b in a.buttons.pressed if b not in a.masked.pressed]
            text.append(f"asked {' '.join(a.buttons.pressed) or 'nothing'}; sent {' '.join(a.sent) or 'nothing'}"
                        + (f"; the orders removed {' '.join(cut)}" if cut else ""))
            level.append("WARN" if cut else "DEBUG")
            asked.append(len(a.buttons.pressed))
            removed.append(len(cut))
            sent.append(len(a.sent))
        rec.send_columns("log/buttons", indexes=index(), columns=rr.TextLog.columns(text=text, level=level))
        for entity, values in (("buttons/asked", asked), ("buttons/removed", removed), ("buttons/sent", sent)):
            rec.send_columns(entity, indexes=index(), columns=rr.Scalars.columns(scalars=np.array(values, dtype=np.float64)))
        for name in BOOLEAN_ATOMS:
            rec.send_columns(f"atoms/{name}", indexes=index(), columns=rr.Scalars.columns(
                scalars=np.array([float(bool(getattr(a.atoms, name))) for a in lines], dtype=np.float64)))
        order_rows, order_text, order_level = _receipt_changes(a.receipts for a in lines)
        if order_rows:
            rec.send_columns("log/orders", indexes=index(np.array(order_rows)),
                             columns=rr.TextLog.columns(text=order_text, level=order_level))
        if run.intakes:
            rec.send_columns("log/operator", indexes=index(at=[k.n for k in run.intakes]), columns=rr.TextLog.columns(
                text=[f"`{k.text}` {k.verdict}: {k.detail}" for k in run.intakes],
                level=["INFO" if k.verdict == "accepted" else "WARN" for k in run.intakes]))
        events = [note for note in run.notes if note.event is not None]
        if events:
            rec.send_columns("log/episodes", indexes=index(at=[note.n or 0 for note in events]),
                             columns=rr.TextLog.columns(text=[note.text for note in events],
                                                        level=["INFO"] * len(events)))
        return n

    def log_extent(self, run: RecordedRun) -> str:
        """The map's frame: the trail's extent (padded by a metre), and the exits the header places."""
        rr, rec = self._rr, self._rec
        xs = [d.pose.x for d in run.decisions]
        ys = [d.pose.y for d in run.decisions]
        said = "no walls (a record holds none)"
        if xs:
            pad = self.units.units_per_metre
            x0, x1, y0, y1 = min(xs) - pad, max(xs) + pad, min(ys) - pad, max(ys) + pad
            box = [_flip(x0, y0), _flip(x1, y0), _flip(x1, y1), _flip(x0, y1), _flip(x0, y0)]
            rec.log("map/extent", rr.LineStrips2D([box], colors=[EXTENT]), static=True)
            said += "; framed by the trail's extent"
        exits = [e for e in (run.header.navigator or {}).get("exits", []) if isinstance(e, dict)
                 and isinstance(e.get("x"), (int, float)) and isinstance(e.get("y"), (int, float))]
        if exits:
            rec.log("map/exits", rr.Points2D([_flip(e["x"], e["y"]) for e in exits], colors=[EXIT] * len(exits),
                                             labels=[str(e.get("what", "exit")) for e in exits],
                                             radii=self.units.player_radius), static=True)
            said += f"; {len(exits)} exit(s) from the header's navigator account"
        elif run.header.navigator:
            said += "; the header's navigator account places no exit"
        return said


def record_to_rrd(run: RecordedRun, out: Path) -> Viewed:
    """Write the Rerun recording of a record read by `read_record`; raises RecordError when the
    file cannot be written or is not finished."""
    log = RecordLog(Path(out), run.units, recording_id=f"{run.path.stem}-{run.header.seed}")
    steps = 0
    try:
        if run.button_level:
            map_said = "none: a button-level record holds no pose"
            steps = log.log_steps(run)
        else:
            map_said = log.log_extent(run)
            log.decisions = log.log_columns(run)
    except Exception as exc:
        log.finish()
        raise RecordError(f"could not draw `{run.path}` into `{out}`: {type(exc).__name__}: {exc}") from None
    log.finish(None if run.summary is None or run.button_level else run.summary.to_json())
    if log.failed is not None:
        raise RecordError(f"the Rerun recording `{out}` was not finished: {log.failed}")
    lacks = BUTTON_LEVEL_LACKS if run.button_level else ""
    return Viewed(Path(out), log.decisions, frames="none: a record holds no frames (`vdsg play --rerun` records them)",
                  map=map_said, steps=steps, lacks=lacks)


# What a Gymnasium wrapper's record does not hold, said by `vdsg view` and `vdsg report`.
BUTTON_LEVEL_LACKS = ("a Gymnasium wrapper's record holds button-level steps, not decisions: no pose, goal, "
                      "vitals or ammunition, so no map, trail, goal timeline or vitals are drawn")


def _receipt_changes(receipts_by_row) -> tuple[list[int], list[str], list[str]]:
    """The rows where an order's receipt changed (its status or reason), each as a log line and
    its level: `in force` is INFO, anything else WARN."""
    rows, text, level, last = [], [], [], {}
    for i, receipts in enumerate(receipts_by_row):
        for r in receipts:
            state = (r.status, r.reason)
            if last.get(r.order) != state:
                last[r.order] = state
                rows.append(i)
                text.append(f"`{r.order}` {r.status}" + (f": {r.reason}" if r.reason else ""))
                level.append("INFO" if r.status == "in force" else "WARN")
    return rows, text, level
