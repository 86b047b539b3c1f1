"""The runtime's cost per decision on DOOM E1M1, against the engine's own calls, in one run.

    .venv/bin/python benchmarks/runtime_cost.py [--decisions N] [--block B] [--configs no-eye,eye | --no-eye]
                                                [--resolution 320x240] [--skill 3] [--json]

Three things are timed side by side, for each configuration (with the eye, without it), in blocks
that alternate in one process so drift on a shared machine falls on all three alike:

  (a) the engine's own calls: ViZDoom alone, nothing of ours — `make_action(action, tics)`,
      `is_episode_finished()`, `get_state()` and the reads of every buffer the state carries
      (screen, depth, labels buffer and list, objects, sectors, notifications, game variables),
      replaying the decisions' own commands on the same seeds on a second engine, so the scenes
      are the ones the decisions saw (the action lists are built before the clock starts);
  (b) the adapter's step: `VizDoomEngine.step` replaying the same commands on a third engine —
      (a) plus the adapter's Python building the Observation;
  (c) the full decision: the interval between two consecutive `engine.step` returns inside
      `Referee.run` (built by `vdsg.build_run`, record written to disk, rule actor).
The stage table comes from the same decisions, through the referee's StageTimer (vdsg/referee.py:
`build_run(..., timer=...)`), which costs one perf_counter per stage; "adapter" is (b) − (a)
and "ViZDoom" is (a), from the replays. The first decision of each episode (actor and actuator
reset) is left out everywhere. Prints the machine, the load and the sample sizes; asserts nothing.

Goals (issue 10): median (c)/(a) ≤ 1.5 without the eye, ≤ 2.0 with it; p95(c) ≤ 2 × median(c).
"""

from __future__ import annotations

import argparse
import io
import json
import os
import platform
import statistics
import subprocess
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from vdsg import Console, RunConfig, build_engine, build_run

clock = time.perf_counter
GOALS = {"no-eye": 1.5, "eye": 2.0}


def machine() -> str:
    try:
        lines = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout.splitlines()
        model = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("Model name")), "unknown CPU")
        cpus = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("CPU(s)")), "?")
    except (OSError, subprocess.CalledProcessError):
        model, cpus = platform.processor() or "unknown CPU", "?"
    return f"{model}, {cpus} CPU(s), Python {platform.python_version()}, {platform.system()} {platform.release()}"


# --- the stage timer the referee reports to --------------------------------------------------------


@dataclass
class LapTimer:
    """A StageTimer: the time from one lap to the next, summed per stage within each decision."""

    decisions: list[dict[str, float]] = field(default_factory=list)
    current: dict[str, float] = field(default_factory=dict)
    last: float = 0.0
    first_of_episode: bool = True

    def lap(self, stage: str) -> None:
        now = clock()
        if stage == "reset":
            self.current, self.first_of_episode = {}, True
        else:
            self.current[stage] = self.current.get(stage, 0.0) + now - self.last
            if stage == "engine":  # the decision's last stage: its step
                if not self.first_of_episode:
                    self.decisions.append(self.current)
                self.current, self.first_of_episode = {}, False
        self.last = clock()


# --- (a) and (b): replays of the decisions' own commands ------------------------------------------


@dataclass
class Pending:
    seed: int
    n: int  # 1-based decision number within its episode
    command: Any
    pose: tuple[float, float]  # where the decision's own engine put the player after the step


class Replay:
    """An engine of the same configuration that replays the decisions' commands on the same seeds."""

    def __init__(self, cfg: RunConfig, raw: bool) -> None:
        self.engine = build_engine(cfg)
        self.raw = raw
        self.tics = self.engine.units.tics_per_decision
        self.seed: int | None = None
        self.ended = False
        self.step_s: list[float] = []
        self.diverged = 0

    def replay(self, todo: list[Pending]) -> None:
        game = self.engine._game  # the adapter keeps its DoomGame here (vdsg/doom/adapter.py)
        for p in todo:
            if p.seed != self.seed:
                self.seed, self.ended = p.seed, False
                self.engine.reset(p.seed)
            if self.ended:  # it ended earlier than the referee's game: a divergence
                self.diverged += 1
                continue
            if self.raw:
                action = self.engine._action(p.command, self.tics)
                t0 = clock()
                game.make_action(action, self.tics)
                self.ended = game.is_episode_finished()
                if not self.ended:
                    state = game.get_state()
                    (state.screen_buffer, state.depth_buffer, state.labels_buffer, state.labels, state.objects,
                     state.sectors, state.notifications_buffer, state.game_variables)
                elapsed = clock() - t0
                x, y = game.get_game_variable(self._x), game.get_game_variable(self._y)
            else:
                t0 = clock()
                obs = self.engine.step(p.command, self.tics)
                elapsed = clock() - t0
                self.ended, x, y = obs.terminal, obs.pose.x, obs.pose.y
            if p.n > 1:
                self.step_s.append(elapsed)
            if abs(x - p.pose[0]) > 1e-6 or abs(y - p.pose[1]) > 1e-6:
                self.diverged += 1

    @property
    def _x(self):
        return self.engine._vd.GameVariable.POSITION_X

    @property
    def _y(self):
        return self.engine._vd.GameVariable.POSITION_Y

    def close(self) -> None:
        self.engine.close()


class Witness:
    """Between the referee and its engine: times (c) and queues each command for the replays."""

    def __init__(self, inner: Any, block: int, replays: list[Replay], timer: LapTimer) -> None:
        self._inner = inner
        self._timer = timer
        self._block = block
        self._replays = replays
        self.pending: list[Pending] = []
        self.decision_s: list[float] = []
        self._seed = 0
        self._n = 0
        self._last_end = clock()

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)

    def reset(self, seed: int):
        obs = self._inner.reset(seed)
        self._seed, self._n = seed, 0
        self._last_end = clock()
        return obs

    def step(self, command, tics):
        obs = self._inner.step(command, tics)
        end = clock()
        self._n += 1
        if self._n > 1:
            self.decision_s.append(end - self._last_end)
        self.pending.append(Pending(self._seed, self._n, command, (obs.pose.x, obs.pose.y)))
        if len(self.pending) >= self._block:
            started = clock()
            self.catch_up()
            self._timer.last += clock() - started  # the replays are no stage of this decision
        self._last_end = clock()
        return obs

    def catch_up(self) -> None:
        for replay in self._replays:
            replay.replay(self.pending)
        self.pending = []


def measure(cfg: RunConfig, decisions: int, block: int, records: Path) -> dict:
    """One configuration: decisions through build_run until `decisions` are timed, replays alternating."""
    raw, adapter = Replay(cfg, raw=True), Replay(cfg, raw=False)
    timer = LapTimer()
    witnesses, senses, seed = [], [], 0
    try:
        while sum(len(w.decision_s) for w in witnesses) < decisions:
            seed += 1
            run = build_run(replace(cfg, seed=seed), record_path=records / f"seed-{seed}-{time.time_ns()}.jsonl",
                            console=Console("quiet", io.StringIO()), timer=timer)
            witness = Witness(run.engine, block, [raw, adapter], timer)
            run.referee.engine = witness
            run.referee.max_decisions = decisions - sum(len(w.decision_s) for w in witnesses) + 1
            senses = [s.name for s in run.referee.senses]
            run.play()
            witness.catch_up()
            witnesses.append(witness)
    finally:
        raw.close()
        adapter.close()
    decision = [x for w in witnesses for x in w.decision_s]
    return {"config": "eye" if cfg.eye else "no-eye", "senses": senses, "episodes": seed,
            "engine_calls": stats(raw.step_s), "adapter_step": stats(adapter.step_s), "decision": stats(decision),
            "diverged": {"engine_calls": raw.diverged, "adapter_step": adapter.diverged},
            "stages": stage_rows(timer.decisions, raw.step_s, adapter.step_s, senses)}


def stats(values: list[float]) -> dict:
    ordered = sorted(values)
    return {"n": len(values), "median_ms": 1e3 * statistics.median(values),
            "p95_ms": 1e3 * ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))],
            "mean_ms": 1e3 * statistics.fmean(values)}


STAGES = (("orders", "orders"), ("situation", "situation (facts, navigator heights)"),
          ("admission", "admission (atoms, spec)"), ("actor", "actor and select"),
          ("actuator", "navigator / actuator"), ("damage ledger", "damage ledger"))


def stage_rows(per_decision: list[dict[str, float]], raw: list[float], adapter: list[float],
               senses: list[str]) -> list[dict]:
    rows = [("ViZDoom's own calls (a)", raw), ("adapter's Python, (b) − (a), medians", None)]
    names = [*STAGES, *((f"sense:{s}", f"sense: {s}") for s in senses), ("record", "record (line, mask, write, read-back)"),
             ("console and hooks", "console and hooks"), ("engine", "engine step inside (c) (ViZDoom + adapter)")]
    out = [{"stage": rows[0][0], **stats(raw)},
           {"stage": rows[1][0], "median_ms": stats(adapter)["median_ms"] - stats(raw)["median_ms"],
            "p95_ms": None, "mean_ms": stats(adapter)["mean_ms"] - stats(raw)["mean_ms"]}]
    for key, label in names:
        values = [d.get(key, 0.0) for d in per_decision]
        if values:
            out.append({"stage": label, **stats(values)})
    return out


def print_report(results: list[dict], args) -> None:
    load = os.getloadavg()
    print(f"machine: {machine()}; load average at the end {load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f} (1/5/15 min)")
    print(f"engine: DOOM E1M1 (embedded freedoom1.wad) skill {args.skill}, {args.resolution}, depth+labels+objects+"
          f"sectors+notifications on, 4 tics a decision; actor: rules; blocks of {args.block}, alternating\n")
    for r in results:
        a, b, c = r["engine_calls"], r["adapter_step"], r["decision"]
        print(f"[{r['config']}] senses in the loop: {', '.join(r['senses'])}; {r['episodes']} episodes (seeds 1..)")
        for label, s in (("(a) engine's own calls", a), ("(b) adapter's step", b), ("(c) full decision", c)):
            print(f"  {label:<26} median {s['median_ms']:7.3f} ms   p95 {s['p95_ms']:7.3f} ms   n={s['n']}")
        ratio = c["median_ms"] / a["median_ms"]
        print(f"  median (c)/(a) = {ratio:.2f}x (goal ≤ {GOALS[r['config']]}x: "
              f"{'met' if ratio <= GOALS[r['config']] else 'missed'}); median (c)/(b) = "
              f"{c['median_ms'] / b['median_ms']:.2f}x; median (b)/(a) = {b['median_ms'] / a['median_ms']:.2f}x; "
              f"p95(c)/median(c) = {c['p95_ms'] / c['median_ms']:.2f} (goal ≤ 2: "
              f"{'met' if c['p95_ms'] <= 2 * c['median_ms'] else 'missed'})")
        print(f"  replay divergences: {r['diverged']['engine_calls']} (a), {r['diverged']['adapter_step']} (b)")
        print(f"  {'stage':<44} {'median':>8} {'p95':>8} {'mean':>8}")
        for row in r["stages"]:
            p95 = "" if row["p95_ms"] is None else f"{row['p95_ms']:8.3f}"
            print(f"  {row['stage']:<44} {row['median_ms']:8.3f} {p95:>8} {row['mean_ms']:8.3f}")
        print()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decisions", type=int, default=1500, help="decisions timed per configuration (default 1500)")
    parser.add_argument("--block", type=int, default=50, help="decisions per alternating block (default 50)")
    parser.add_argument("--configs", default="no-eye,eye", help="comma-separated: no-eye, eye (default both)")
    parser.add_argument("--no-eye", action="store_true", help="only the configuration without the eye")
    parser.add_argument("--resolution", default="320x240")
    parser.add_argument("--skill", type=int, default=3)
    parser.add_argument("--json", action="store_true", help="also print the figures as one JSON object")
    args = parser.parse_args()
    configs = ["no-eye"] if args.no_eye else [c.strip() for c in args.configs.split(",") if c.strip()]
    unknown = [c for c in configs if c not in GOALS]
    if unknown or not configs:
        parser.error(f"--configs takes no-eye and/or eye, not `{','.join(unknown) or args.configs}`")
    results = []
    with tempfile.TemporaryDirectory(prefix="vdsg-runtime-cost-") as tmp:
        for name in configs:
            cfg = RunConfig(engine="doom", map="E1M1", skill=args.skill, resolution=args.resolution, timeout_s=180.0,
                            eye=name == "eye")
            results.append(measure(cfg, args.decisions, args.block, Path(tmp)))
    print_report(results, args)
    if args.json:
        print(json.dumps({"machine": machine(), "load": os.getloadavg(), "results": results}))


if __name__ == "__main__":
    main()
