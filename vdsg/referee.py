"""The Referee: the decision loop, G_Ticker-shaped — one explicit pipeline, no hidden layer.

    observe → facts F(s) → atoms → spec: A(s), receipts, A_O(s) → actor proposes → spec.select
            → actuator → record the line → parse the buttons back → spec mask → engine.step

Orders typed while the game runs are parsed at once (a refusal is answered at once) and queued;
the queue is applied only at the start of the next decision, where receipts are computed.
Any actor sits above the same contract: it only proposes; spec.select chooses inside the domain.
"""

from __future__ import annotations

import json
import queue
import signal
import threading
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol, Sequence

from vdsg.actors.base import Actor, checked
from vdsg.actuator import Actuator
from vdsg.atoms_from_facts import atoms_from_facts
from vdsg.console import Console
from vdsg.damage import DamageLedger
from vdsg.decision import admit, choose, goal_names, replay_command
from vdsg.engines.base import Engine, Observation, Outcome
from vdsg.errors import ActorError, EngineError, RecordError
from vdsg.facts import Facts
from vdsg.intake import Heard, StandingOrders, hear
from vdsg.record import RecordWriter, header_identity
from vdsg.record_lines import (
    CommandEntry,
    DecisionLine,
    EndLine,
    HeaderLine,
    IntakeLine,
    Line,
    OrderEntry,
    PoseEntry,
    ReceiptEntry,
    SummaryLine,
    VitalsEntry,
)
from vdsg.senses.base import Sense
from vdsg.spec import Order, Status, mask_command
from vdsg.spec.buttons import Button


class Situation(Protocol):
    def report(self, obs: Observation) -> Facts: ...


class StageTimer(Protocol):
    """Told, by name, the end of each stage of the loop (benchmarks/runtime_cost.py keeps the clock).

    Stages in order: reset (once), then per decision orders, situation, admission, actor, actuator,
    damage ledger, sense:<name> for each sense, record, console and hooks, engine. With no timer
    (the default) the referee only tests for one, so timing costs nothing when it is off.
    """

    def lap(self, stage: str) -> None: ...


@dataclass
class Hooks:
    """Optional per-decision observers (Rerun logging, benchmarks). They never change a decision."""

    on_decision: list[Callable[[Observation, Facts, dict], None]] = field(default_factory=list)
    on_finish: list[Callable[[dict], None]] = field(default_factory=list)


# The signals by which an operator or a host stops a run (the bench stops its workers with SIGUSR1).
STOPPING_SIGNALS = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP, signal.SIGUSR1, signal.SIGUSR2)


@contextmanager
def signals_held():
    """Hold the stopping signals off for a few statements: a Ctrl-C (or a host's stop request, such
    as the bench's SIGUSR1) arriving inside is raised at the end, so a decision line written is
    always a decision counted (and one not counted is never written). Only signals with a Python
    handler are held; only the main thread can swap handlers, elsewhere this holds nothing."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    caught: list[int] = []
    held = {}
    for sig in STOPPING_SIGNALS:
        handler = signal.getsignal(sig)
        if callable(handler):
            held[sig] = handler
            signal.signal(sig, lambda signum, frame: caught.append(signum))
    try:
        yield
    finally:
        for sig, handler in held.items():
            signal.signal(sig, handler)
        for signum in caught[:1]:
            held[signum](signum, None)


class Referee:
    def __init__(
        self,
        engine: Engine,
        situation: Situation,
        actor: Actor,
        actuator: Actuator,
        orders: StandingOrders,
        *,
        record: RecordWriter | None = None,
        console: Console | None = None,
        senses: Sequence[Sense] = (),
        max_decisions: int | None = None,
        header: dict | None = None,
        hooks: Hooks | None = None,
        timer: StageTimer | None = None,
    ) -> None:
        self.engine = engine
        self.situation = situation
        self.actor = actor
        self.actuator = actuator
        self.orders = orders
        self.record = record
        self.console = console or Console("quiet")
        self.senses = tuple(senses)
        self.max_decisions = max_decisions
        self.header = header or {}
        self.hooks = hooks or Hooks()
        self.timer = timer
        self.ledger = DamageLedger(engine.units)
        self._inbox: "queue.Queue[tuple[Heard, str]]" = queue.Queue()  # (phrase, its intake line's `source`)
        self._last_goal: str | None = None
        self._triggers = 0
        self._decisions = 0
        self._return_so_far = 0.0  # the engine's reward counter at the previous decision

    # --- orders --------------------------------------------------------------------------------

    def submit(self, text: str, *, source: str = "operator") -> Heard:
        """Thread-safe: parse now (an unparseable phrase is answered at once), apply at the next decision.

        Every phrase is queued, refused ones too, so the record keeps each one at the decision
        boundary where it was taken. `source` is the intake line's: `header` for the orders the
        header lists (run() submits those), `operator` for a phrase submitted while the run goes on.
        """
        heard = hear(text)
        if heard.refusal is not None:
            self.console.intake(None, "refused", heard.text, str(heard.refusal))
        self._inbox.put((heard, source))
        return heard

    def _apply_inbox(self, n: int, time_s: float) -> None:
        while True:
            try:
                heard, source = self._inbox.get_nowait()
            except queue.Empty:
                return
            result = self.orders.take(heard)
            for verdict, detail, concerned in result.verdicts():
                if heard.refusal is None:
                    self.console.intake(time_s, verdict, result.text, detail)
                for order in concerned:
                    if verdict == "cancelled":
                        self.console.say(time_s, f"order {cancelled_sentence(order.text)}")
                        self.console.forget_receipt(order.text)
                self._write(IntakeLine(
                    n=n, verdict=verdict, text=result.text, detail=detail,
                    orders=tuple(OrderEntry.of(o.order, o.id, o.text) for o in concerned), source=source,
                ))

    # --- the loop ------------------------------------------------------------------------------

    def run(self, seed: int, initial_orders: Sequence[str] = ()) -> dict:
        """Play one episode; the summary is always written (unless the disk is full) and returned."""
        units = self.engine.units
        self._write_header(seed, initial_orders)
        for text in initial_orders:
            self.submit(text, source="header")
        outcome, error, obs = None, None, None
        try:
            obs = self.engine.reset(seed)
            self.actor.reset(seed)
            self.actuator.reset()
            timer = self.timer
            if timer is not None:
                timer.lap("reset")
            while True:
                if obs.terminal:
                    outcome = obs.outcome
                    break
                if self.max_decisions is not None and self._decisions >= self.max_decisions:
                    outcome = Outcome.TIMED_OUT
                    break
                self._apply_inbox(self._decisions, obs.tic / units.tics_per_second)
                if timer is not None:
                    timer.lap("orders")
                # Counted where its line is written (in _decide, with Ctrl-C held off across the
                # write and the count): a step the engine fails or Ctrl-C cuts short still leaves its
                # decision line, and the summary's count is always the record's.
                command = self._decide(obs)
                obs = self.engine.step(command, units.tics_per_decision)
                if timer is not None:
                    timer.lap("engine")
        except KeyboardInterrupt:
            outcome, error = Outcome.INTERRUPTED, "interrupted by the operator"
        except EngineError as exc:
            outcome, error = Outcome.ENGINE_FAILED, str(exc)
        except ActorError as exc:
            outcome, error = Outcome.INTERRUPTED, f"actor error: {exc}"
        return self._finish(outcome or Outcome.INTERRUPTED, obs, error)

    def _decide(self, obs: Observation):
        timer = self.timer
        facts = self.situation.report(obs)
        if timer is not None:
            timer.lap("situation")
        atoms = atoms_from_facts(facts)
        standing = self.orders.entries
        orders = list(self.orders.orders)
        admission = admit(atoms, orders)
        if timer is not None:
            timer.lap("admission")
        proposal = checked(self.actor.propose(facts, admission.domain), self.actor.name)
        goal = choose(admission, proposal.scores)
        reason = proposal.reason_for(goal)
        if timer is not None:
            timer.lap("actor")
        act = self.actuator.act(goal, facts, admission)
        if timer is not None:
            timer.lap("actuator")
        hit = self.ledger.observe(facts, self._last_goal)
        if timer is not None:
            timer.lap("damage ledger")
        readings = {}
        for sense in self.senses:
            reading = sense.observe(obs, facts, act.motion)
            if timer is not None:
                timer.lap(f"sense:{sense.name}")
            if reading is not None:
                if reading.say:
                    self.console.say(obs.tic / self.engine.units.tics_per_second, reading.say, event="sense",
                                     sense=sense.name)
                readings[sense.name] = reading.record()
        line = DecisionLine(
            n=self._decisions,
            tic=obs.tic,
            atoms=atoms,
            admissible=tuple(goal_names(admission.admissible)),
            orders=tuple(OrderEntry.of(s.order, s.id, s.text) for s in standing),
            receipts=tuple(ReceiptEntry(r.order, r.status.value, r.reason) for r in admission.receipts),
            met=admission.met,
            domain=tuple(goal_names(admission.domain)),
            actor=self.actor.name,
            scores=tuple(float(x) for x in proposal.scores),
            goal=goal.name,
            reason=reason,
            target=act.target,
            route=act.detail,
            buttons=CommandEntry.of(act.command),
            pose=PoseEntry(round(obs.pose.x, 2), round(obs.pose.y, 2), round(obs.pose.angle_deg, 2)),
            vitals=VitalsEntry(obs.health, obs.armour),
            facts=facts.to_json(),
            damage=None if hit is None else hit.to_json(),
            reward=self._reward_since_last(obs),
            senses=readings or None,
            masked=CommandEntry.of(mask_command(act.command, atoms, orders)),
        )
        # The line and the count go together: a signal between them would leave a decision the
        # summary does not count.
        with signals_held():
            written = self._write(line)
            self._decisions += 1
        # What the record says ran is what ran: the command is parsed back from the bytes written.
        body = json.loads(written)
        command = replay_command(DecisionLine.from_json(body), atoms, orders)
        if timer is not None:
            timer.lap("record")
        if command.pressed[Button.TRIGGER]:
            self._triggers += 1
        self._last_goal = goal.name
        time_s = obs.tic / self.engine.units.tics_per_second
        self.console.decision(time_s, goal.name, reason, " ".join(x for x in (act.target, act.detail) if x),
                              admission.receipts, key=act.key)
        for hook in self.hooks.on_decision:
            hook(obs, facts, body)  # the line as written (scores as in the record: null where not finite)
        if timer is not None:
            timer.lap("console and hooks")
        return command

    def _reward_since_last(self, obs: Observation) -> float | None:
        """The engine's own reward since the previous decision, where it counts one (a scenario)."""
        total = obs.counters.get("return")
        if total is None:
            return None
        reward, self._return_so_far = float(total) - self._return_so_far, float(total)
        return reward

    # --- record --------------------------------------------------------------------------------

    def _write(self, line: Line) -> bytes:
        if self.record is not None:
            return self.record.write(line)
        return json.dumps(line.to_json(), separators=(",", ":"), allow_nan=False).encode()

    def _write_header(self, seed: int, initial_orders: Sequence[str]) -> None:
        if self.record is None:
            return
        fields = {
            "type": "header",
            **header_identity(),
            "engine": self.engine.describe(),
            "units": vars(self.engine.units),
            "seed": seed,
            # As intake keeps them: a phrase with a character orders never use is kept escaped, so
            # no record holds a control character or a lone surrogate (duckdb and pandas read it).
            "orders": [hear(text).text for text in initial_orders],
            "actor": self.actor.name,
            "stages": ["engine", type(self.situation).__name__, "atoms_from_facts", "spec.admit",
                       f"actor:{self.actor.name}", "spec.select", type(self.actuator).__name__,
                       "record", "spec.mask_command"] + [f"sense:{s.name}" for s in self.senses],
            "max_decisions": self.max_decisions,
        }
        fields.update(self.header)
        # Through from_json, so a lane's header entry that is not a field of the format is named.
        self.record.write(HeaderLine.from_json(fields))

    def _finish(self, outcome: Outcome, obs: Observation | None, error: str | None) -> dict:
        units = self.engine.units
        counters = obs.counters if obs is not None else {}
        summary: dict[str, Any] = {
            "type": "summary",
            "outcome": outcome.value,
            "decisions": self._decisions,
            "game_time_s": round((obs.tic if obs else 0) / units.tics_per_second, 2),
            # None, not 0, where the engine never said (docs/design.md: no invented data at the edges).
            "kills_map": counters.get("kills_map"),
            "kills_by_pilot": counters.get("kills_by_pilot"),  # only where the engine can tell
            "damage_dealt": counters.get("damage_dealt"),
            "shots_on_target": counters.get("shots_on_target"),
            "trigger_decisions": self._triggers,
            "damage_taken": counters.get("damage_taken"),
            **({"return": counters["return"]} if counters.get("return") is not None else {}),
            "health_end": obs.health if obs is not None else None,
            "damage_by_source": self.ledger.by_source(),
            "error": error,
        }
        if outcome is Outcome.DIED:
            summary["death"] = self.ledger.death(self._last_goal)
        if self.record is not None:
            summary["record"] = str(self.record.path)
            try:
                if obs is not None:  # the engine's last report: the audit derives the outcome from it
                    self.record.write(EndLine(n=self._decisions, tic=obs.tic, terminal=obs.terminal,
                                              outcome=obs.outcome.value if obs.outcome is not None else None,
                                              health=obs.health))
                self.record.write(SummaryLine.from_json(summary))
                # No line follows the summary to carry its hash: the head is said instead, so a
                # copy kept elsewhere (the console, a bench's JSON) covers the last line too.
                summary["record_head"] = self.record.head
            except RecordError as exc:
                summary["error"] = str(exc)
        self.console.summary(summary)
        for hook in self.hooks.on_finish:
            hook(summary)
        return summary


def cancelled_sentence(clause: str) -> str:
    return f"`{clause}` {Status.CANCELLED.value}"
