"""The Rerun recording of a run (`vdsg play --rerun PATH`): frames, the 2-D map, goals, receipts, vitals.

It watches the Referee through `Hooks.on_decision` and never changes a decision: it reads the
observation, the facts and the record line, and writes to an .rrd file. Nothing is spawned and no
connection is opened. Each decision's rows are kept per entity and sent to the file sink as
columns every FLUSH_EVERY decisions (and at the end), so memory stays bounded however long the run
and the SDK is called once per entity per batch, not a dozen times a decision. Open the file later
with `rerun PATH` on a machine with a display.

What is logged, on two timelines (`decision`, the decision number; `game_time`, the engine's clock):
  frame               the rendered view, JPEG-compressed (when the engine renders one)
  map/walls           the map's lines, once (DOOM: from the navigator's WAD geometry)
  map/pilot, map/trail, map/route
                      the pose and heading, the path walked so far, the route ahead (when planned)
  map/enemies, map/pickups
                      what the situation report saw this decision
  decision            A(s), the orders with their receipts, A_O(s), goal, reason, buttons: a text page
  log/goal, log/orders, log/damage
                      text log entries: the goal and reason every decision, receipt changes, hits
  vitals/*, damage/*  scalar plots: health, armour, damage dealt and taken

Rerun's 2-D views put y downwards; map points are logged as (x, -y) so north is up. The file ends
with Rerun's footer (a manifest of its chunks), written when the recording is closed, so
`rerun rrd verify FILE` passes and the viewer can seek in it. Rerun's own log lines (its Rust
logger) are switched off before the SDK is first imported (`RUST_LOG=off`, unless RUST_LOG is
already set), so nothing of Rerun's prints into the console during play; whether the file was
finalised is checked instead (`check_for_rrd_footer`) and said in one line if it was not.
"""

from __future__ import annotations

import io
import os
import sys
import uuid
from pathlib import Path
from typing import Any, Mapping, Sequence

import numpy as np

from vdsg.engines.base import Observation, Units
from vdsg.errors import RecordError
from vdsg.facts import Facts

APP_ID = "vdsg"
JPEG_QUALITY = 75
# Decisions are kept in memory and sent as columns (`send_columns`) this many at a time: building
# an archetype costs the SDK about as much per call whatever its size, so one call per entity per
# FLUSH_EVERY decisions, instead of a dozen calls every decision, is what keeps the recording cheap.
# At most this many decisions are lost if the process is killed outright; `finish` sends the rest.
FLUSH_EVERY = 32
TRAIL_POINTS = 2048  # at most this many trail points are kept; past it, every other one is dropped

Segment = tuple[tuple[float, float], tuple[float, float], bool]  # (v1, v2, blocks): one map line

WALL = (200, 200, 200)
STEP = (90, 90, 90)
PILOT = (80, 160, 255)
ROUTE = (255, 210, 0)
ENEMY = (235, 60, 50)
PICKUP = (70, 210, 90)


def import_rerun():
    """The rerun module, with its Rust logger silenced unless the user set RUST_LOG themselves.

    The SDK reads RUST_LOG once, when its native module is first imported; set later, it is ignored.
    """
    os.environ.setdefault("RUST_LOG", "off")
    import rerun

    return rerun


class RerunLog:
    """One .rrd file for one run. Call `on_decision` per decision (it is a Referee hook), then `close`."""

    def __init__(self, path: Path, units: Units, *, walls: Sequence[Segment] = (), route=None,
                 recording_id: str | None = None) -> None:
        """`walls`: (v1, v2, blocks) per map line; `route`: an object whose `last_plan.path` is the route ahead."""
        rr = import_rerun()

        self._rr = rr
        self.path = Path(path)
        self.units = units
        self._route_source = route
        self._last_plan: Any = None
        self._route_shown = False
        self._trail = Trail(units.player_radius)
        self._goal: str | None = None
        self._receipts: dict[str, tuple[str, str | None]] = {}
        self.decisions = 0
        self._columns = Columns()
        self.failed: str | None = None  # why logging stopped, if it did; the run itself goes on
        self._rec = rr.RecordingStream(APP_ID, recording_id=recording_id or str(uuid.uuid4()))
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            # With the footer (the SDK's default): it keeps a few hundred bytes of metadata per chunk
            # in memory until the end, and the batcher packs many decisions into one chunk.
            self._rec.save(self.path, default_blueprint=_blueprint(), write_footer=True)
        except OSError as exc:
            raise RecordError(f"cannot write a Rerun recording at `{self.path}`: {exc.strerror or exc}") from None
        except RuntimeError as exc:  # the SDK's own file sink reports failures this way
            reason = str(exc).split(", path:")[0].strip().lower() or type(exc).__name__
            raise RecordError(f"cannot write a Rerun recording at `{self.path}`: {reason}") from None
        if walls:
            self._log_walls(walls)

    # --- the hook ------------------------------------------------------------------------------

    def on_decision(self, obs: Observation, facts: Facts, line: Mapping[str, Any]) -> None:
        """Log one decision. A failure stops the recording (said once on stderr), never the run."""
        if self.failed is not None:
            return
        try:
            self._log_decision(obs, facts, line)
            self.decisions += 1
        except Exception as exc:  # a viewer must not end a run: anything it raises stops only the viewer
            self._stop(f"at decision {line.get('n')}", exc)

    def finish(self, summary: Mapping[str, Any] | None = None) -> None:
        """Log the run's summary (if given), flush and close the file. Calling it again does nothing."""
        if self._rec is None:
            return
        rr = self._rr
        rec, self._rec = self._rec, None
        try:
            if self.failed is None:
                self._columns.send(rr, rec)
            if summary is not None and self.failed is None:
                text = (f"{summary.get('outcome')} after {summary.get('decisions')} decisions; damage dealt "
                        f"{_points(summary.get('damage_dealt'))}, taken {_points(summary.get('damage_taken'))}")
                rec.log("log/summary", rr.TextLog(text, level=rr.TextLogLevel.INFO))
            rec.flush()
            rec.disconnect()  # closes the file sink, which writes the footer
        except Exception as exc:  # closing the viewer must not replace the run's own result
            self._stop("while closing", exc)
            return
        if self.failed is None and not self.finalised():
            self._stop("while closing", RuntimeError("the file has no Rerun footer (it was not finished)"))

    def finalised(self) -> bool:
        """The file on disk ends with Rerun's footer (the SDK's own check)."""
        from rerun_bindings import check_for_rrd_footer

        try:
            return bool(check_for_rrd_footer(str(self.path)))
        except Exception:
            return False

    def _stop(self, where: str, exc: Exception) -> None:
        """Give up on the recording, saying so once on stderr; the run goes on."""
        if self.failed is None:
            first = (str(exc).strip().splitlines() or [""])[0]
            self.failed = f"{type(exc).__name__}: {first}" if first else type(exc).__name__
            print(f"vdsg: the Rerun recording `{self.path}` stopped {where}: {self.failed}", file=sys.stderr)

    close = finish

    def __enter__(self) -> "RerunLog":
        return self

    def __exit__(self, *exc: object) -> None:
        self.finish()

    # --- what one decision logs ----------------------------------------------------------------

    def _log_decision(self, obs: Observation, facts: Facts, line: Mapping[str, Any]) -> None:
        cols = self._columns
        cols.at(int(line["n"]), obs.tic / self.units.tics_per_second)
        if obs.frame is not None:
            cols.add("frame", "jpeg", jpeg(obs.frame))
        self._log_map(obs, facts)
        self._log_words(line)
        self._log_numbers(obs)
        if cols.pending >= FLUSH_EVERY:
            cols.send(self._rr, self._rec)

    def _log_map(self, obs: Observation, facts: Facts) -> None:
        cols, radius = self._columns, self.units.player_radius
        here = _flip(obs.pose.x, obs.pose.y)
        heading = np.radians(obs.pose.angle_deg)
        arrow = self.units.units_per_metre * np.array([np.cos(heading), -np.sin(heading)])
        cols.add("map/pilot/position", "points", ([here], None, PILOT, radius))
        cols.add("map/pilot/heading", "arrows", (here, (float(arrow[0]), float(arrow[1])), PILOT))
        if self._trail.add(obs.pose.x, obs.pose.y):
            cols.add("map/trail", "strips", ([self._trail.points()], PILOT))
        self._log_route()
        seen = [e for e in facts.enemies if e.in_view]
        cols.add("map/enemies", "points", ([_flip(e.x, e.y) for e in seen], [e.kind for e in seen], ENEMY, radius))
        shown = [p for p in facts.pickups if p.in_view]
        cols.add("map/pickups", "points", ([_flip(p.x, p.y) for p in shown], [p.name for p in shown], PICKUP, radius / 2))

    def _log_route(self) -> None:
        """The route ahead, when the lane planned one this decision; an empty route when it did not."""
        plan = getattr(self._route_source, "last_plan", None)
        path = getattr(plan, "path", None) if plan is not self._last_plan else None
        self._last_plan = plan
        if path:
            self._columns.add("map/route", "strips", ([[_flip(x, y) for x, y in path]], ROUTE))
            self._route_shown = True
        elif self._route_shown:
            self._columns.add("map/route", "strips", ([], ROUTE))
            self._route_shown = False

    def _log_words(self, line: Mapping[str, Any]) -> None:
        cols = self._columns
        goal, reason = line["goal"], line["reason"]
        target = " ".join(x for x in (line.get("target"), line.get("route")) if x)
        level = "INFO" if goal != self._goal else "DEBUG"
        cols.add("log/goal", "text", (f"{goal}: {reason}" + (f"; {target}" if target else ""), level))
        self._goal = goal
        for r in line["receipts"]:
            state = (r["status"], r.get("reason"))
            if self._receipts.get(r["order"]) != state:
                self._receipts[r["order"]] = state
                tail = f": {state[1]}" if state[1] else ""
                cols.add("log/orders", "text", (f"`{r['order']}` {state[0]}{tail}", "INFO" if state[0] == "in force" else "WARN"))
        hit = line.get("damage")
        if hit:
            cols.add("log/damage", "text", (f"{hit['amount']:.0f} damage from {hit['source']} while {hit['goal']}", "WARN"))
        cols.add("decision", "markdown", decision_page(line))

    def _log_numbers(self, obs: Observation) -> None:
        cols = self._columns
        cols.add("vitals/health", "scalar", float(obs.health))
        if obs.armour is not None:
            cols.add("vitals/armour", "scalar", float(obs.armour))
        for name in ("damage_dealt", "damage_taken"):
            if name in obs.counters:
                cols.add(f"damage/{name.removeprefix('damage_')}", "scalar", float(obs.counters[name]))

    def _log_walls(self, walls: Sequence[Segment]) -> None:
        rr = self._rr
        for name, blocks, colour in (("map/walls", True, WALL), ("map/steps", False, STEP)):
            strips = [[_flip(*v1), _flip(*v2)] for v1, v2, b in walls if b == blocks]
            if strips:
                self._rec.log(name, rr.LineStrips2D(strips, colors=[colour]), static=True)


class Columns:
    """The rows logged since the last send, per entity: (decision, game time, payload), and each
    entity's kind, which says how its payloads become one column list for `send_columns`."""

    def __init__(self) -> None:
        self._rows: dict[str, list[tuple[int, float, Any]]] = {}
        self._kinds: dict[str, str] = {}
        self._now = (0, 0.0)
        self.pending = 0  # decisions since the last send

    def at(self, n: int, seconds: float) -> None:
        self._now = (n, seconds)
        self.pending += 1

    def add(self, entity: str, kind: str, payload: Any) -> None:
        self._kinds[entity] = kind
        self._rows.setdefault(entity, []).append((*self._now, payload))

    def send(self, rr, rec) -> None:
        rows, self._rows, self.pending = self._rows, {}, 0
        for entity, entries in rows.items():
            if not entries:
                continue
            indexes = [rr.TimeColumn("decision", sequence=[n for n, _, _ in entries]),
                       rr.TimeColumn("game_time", duration=[t for _, t, _ in entries])]
            rec.send_columns(entity, indexes=indexes, columns=_column(rr, self._kinds[entity], [p for _, _, p in entries]))


def _column(rr, kind: str, payloads: list):
    """One entity's payloads as the archetype's columns (one row per payload)."""
    if kind == "scalar":
        return rr.Scalars.columns(scalars=np.array(payloads, dtype=np.float64))
    if kind == "text":
        return rr.TextLog.columns(text=[t for t, _ in payloads], level=[lv for _, lv in payloads])
    if kind == "markdown":
        return rr.TextDocument.columns(text=payloads, media_type=[rr.MediaType.MARKDOWN] * len(payloads))
    if kind == "jpeg":
        return rr.EncodedImage.columns(blob=payloads, media_type=["image/jpeg"] * len(payloads))
    if kind == "arrows":
        return rr.Arrows2D.columns(origins=np.array([o for o, _, _ in payloads], dtype=np.float64),
                                   vectors=np.array([v for _, v, _ in payloads], dtype=np.float64),
                                   colors=[c for _, _, c in payloads])
    if kind == "points":
        points = [p for ps, _, _, _ in payloads for p in ps]
        lengths = [len(ps) for ps, _, _, _ in payloads]
        colours = [c for ps, _, c, _ in payloads for _ in ps]
        radii = [r for ps, _, _, r in payloads for _ in ps]
        fields: dict[str, Any] = {"positions": np.array(points, dtype=np.float64).reshape(-1, 2), "colors": colours,
                                  "radii": np.array(radii, dtype=np.float32)}
        if any(labels is not None for _, labels, _, _ in payloads):
            fields["labels"] = [str(x) for _, labels, _, _ in payloads for x in (labels or [])]
        return rr.Points2D.columns(**fields).partition(lengths)
    if kind == "strips":
        strips = [np.array(s, dtype=np.float64).reshape(-1, 2) for ss, _ in payloads for s in ss]
        colours = [c for ss, c in payloads for _ in ss]
        return rr.LineStrips2D.columns(strips=strips, colors=colours).partition([len(ss) for ss, _ in payloads])
    raise ValueError(f"no column kind `{kind}`")


def jpeg(frame: np.ndarray) -> bytes:
    """The rendered view, JPEG-compressed (Pillow, which the SDK itself uses for this)."""
    from PIL import Image

    out = io.BytesIO()
    Image.fromarray(np.ascontiguousarray(frame), mode="RGB").save(out, format="JPEG", quality=JPEG_QUALITY)
    return out.getvalue()


class Trail:
    """The path walked, as a polyline with points at least `spacing` apart, never more than TRAIL_POINTS."""

    def __init__(self, spacing: float) -> None:
        self.spacing = spacing
        self._points: list[tuple[float, float]] = []

    def add(self, x: float, y: float) -> bool:
        """Keep (x, y) if it is far enough from the last point kept; True when the trail changed."""
        if self._points:
            lx, ly = self._points[-1]
            if (x - lx) ** 2 + (y - ly) ** 2 < self.spacing ** 2:
                return False
        self._points.append((x, y))
        if len(self._points) > TRAIL_POINTS:
            kept = self._points[::2]
            if kept[-1] != self._points[-1]:
                kept.append(self._points[-1])
            self._points = kept
            self.spacing *= 2
        return True

    def points(self) -> list[tuple[float, float]]:
        return [_flip(x, y) for x, y in self._points]


def decision_page(line: Mapping[str, Any]) -> str:
    """One decision as a short Markdown page: the contract's sets, the orders, the choice, the buttons."""
    receipts = "\n".join(f"- `{r['order']}` {r['status']}" + (f": {r['reason']}" if r.get("reason") else "")
                         for r in line["receipts"]) or "- none"
    fallback = "" if line.get("met", True) else " (fallback: no order could be met)"
    return (
        f"**decision {line['n']}** — {line['goal']}: {line['reason']}\n\n"
        f"A(s): {', '.join(line['A'])}\n\n"
        f"A_O(s): {', '.join(line['A_O'])}{fallback}\n\n"
        f"orders:\n{receipts}\n\n"
        f"buttons: {' '.join(line['buttons']['pressed']) or 'none'} → after the mask: "
        f"{' '.join(line['masked']['pressed']) or 'none'}\n"
    )


def _points(value: Any) -> str:
    """A counter for the summary line: whole points, or `not counted` where the engine never said."""
    return "not counted" if value is None else f"{value:.0f}"


def _flip(x: float, y: float) -> tuple[float, float]:
    return (float(x), -float(y))


def _blueprint():
    import rerun.blueprint as rrb

    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(rrb.Spatial2DView(origin="/frame", name="view"),
                         rrb.TextDocumentView(origin="/decision", name="decision")),
            rrb.Vertical(rrb.Spatial2DView(origin="/map", name="map"),
                         rrb.TimeSeriesView(origin="/", contents=["/vitals/**", "/damage/**"], name="vitals"),
                         rrb.TextLogView(origin="/log", name="log")),
        ),
        collapse_panels=True,
    )


def map_walls(navigator) -> list[Segment]:
    """The DOOM navigator's map lines (its map source's WAD geometry) as (v1, v2, blocks): one-sided
    or impassable lines block."""
    return [(ln.v1, ln.v2, (not ln.two_sided) or ln.impassable) for ln in navigator.source.map.linedefs]


def attach_rerun(run, path: Path) -> RerunLog:
    """Record `run` (a vdsg.session.Run) to the .rrd file at `path`, decision by decision.

    Adds the recorder to the referee's `on_decision` hooks. The Referee has no end-of-run hook, so
    `run.play` is wrapped to log the summary and close the file when the episode ends, whatever
    way it ends. The returned RerunLog can also be closed by hand (closing twice is harmless).
    """
    navigator = run.extras.get("navigator")
    walls = map_walls(navigator) if navigator is not None and hasattr(navigator.source, "map") else ()
    router = getattr(run.referee.actuator, "router", None)
    log = RerunLog(Path(path), run.engine.units, walls=walls, route=router)
    run.referee.hooks.on_decision.append(log.on_decision)
    play = run.play

    def play_then_close() -> dict:
        summary = None
        try:
            summary = play()
            return summary
        finally:
            log.finish(summary)

    run.play = play_then_close
    return log
