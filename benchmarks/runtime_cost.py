"""The runtime's own cost per decision on DOOM E1M1, and a full decision against a bare engine step.

    .venv/bin/python benchmarks/runtime_cost.py [--decisions N] [--block B] [--stage-decisions M]
                                                [--resolution 320x240] [--skill 3] [--no-eye] [--records DIR]

Goals (issue 3): (c) the runtime's cost per decision, excluding the engine's own step, median under
1 ms; median(b)/median(a), a full decision over a bare engine step, under 1.3x.

  (a) bare engine step: `engine.step` with one fixed masked command (forward + turn left: the pilot
      circles, so the view keeps changing) on a second engine with the same configuration —
      resolution, buffers (depth, labels, objects, sectors, notifications), 4 tics;
  (b) full decision: the interval between two consecutive `engine.step` returns inside
      `Referee.run` (built by `vdsg.session.build_run`, record written to disk, rule actor);
  (c) the runtime's own cost: (b) minus the engine step inside that same decision, timed by a
      proxy around the engine that forwards everything; never a difference of medians.
Blocks alternate in one process — B decisions, then B bare steps on the other engine — so drift on
a shared machine falls on both alike. The first decision of each episode (actor and actuator reset)
is left out. A second pass times the referee's stages by wrapping them in this process only
(vdsg/referee.py is not edited). Prints the machine and the sample sizes; nothing is asserted.
"""

from __future__ import annotations

import argparse
import gc
import io
import json
import os
import platform
import statistics
import subprocess
import tempfile
import time
import types
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Callable

import vdsg.referee as referee_module
from vdsg.console import Console
from vdsg.session import RunConfig, build_engine, build_run
from vdsg.spec import Atoms, Button, ButtonVector, mask_command
from vdsg.spec.buttons import BUTTONS
from vdsg.spec.weapons import WEAPONS, Weapon

clock = time.perf_counter


def machine() -> str:
    try:
        lines = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout.splitlines()
        model = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("Model name")), "unknown CPU")
        cpus = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("CPU(s)")), "?")
    except (OSError, subprocess.CalledProcessError):
        model, cpus = platform.processor() or "unknown CPU", "?"
    return f"{model}, {cpus} CPU(s), Python {platform.python_version()}, {platform.system()} {platform.release()}"


# --- (a) the bare engine -------------------------------------------------------------------------


def fixed_command():
    """Forward and turn left, through the spec's own mask with no orders (the engine takes nothing else)."""
    atoms = Atoms(False, False, False, True, tuple(w in (Weapon.FIST, Weapon.PISTOL) for w in WEAPONS), Weapon.PISTOL)
    pressed = tuple(b in (Button.FORWARD, Button.TURN_LEFT) for b in BUTTONS)
    return mask_command(ButtonVector(pressed), atoms, [])


class BareEngine:
    """A second engine stepped with the fixed command; a finished episode is reset untimed."""

    def __init__(self, cfg: RunConfig) -> None:
        self.engine = build_engine(cfg)
        self.command = fixed_command()
        self.tics = self.engine.units.tics_per_decision
        self.seed = 1000
        self.obs = self.engine.reset(self.seed)
        self.step_s: list[float] = []

    def block(self, n: int) -> None:
        for _ in range(n):
            if self.obs.terminal:
                self.seed += 1
                self.obs = self.engine.reset(self.seed)
            t0 = clock()
            self.obs = self.engine.step(self.command, self.tics)
            self.step_s.append(clock() - t0)

    def close(self) -> None:
        self.engine.close()


class TimedGame:
    """Forwards to ViZDoom's DoomGame and sums the time spent in its calls, to split the adapter's
    step into ViZDoom's own work and the adapter's Python (observation building)."""

    def __init__(self, game: Any) -> None:
        self._game = game
        self.spent_s = 0.0

    def __getattr__(self, name: str) -> Any:
        attr = getattr(self._game, name)
        if not callable(attr):
            return attr

        def call(*args, **kwargs):
            t0 = clock()
            try:
                return attr(*args, **kwargs)
            finally:
                self.spent_s += clock() - t0

        return call


class ReplayEngine:
    """(a') a third engine that replays the decisions' own commands on the same seeds, untouched by
    the runtime: the same scenes as (b), so the engine's cost for what the pilot actually saw."""

    def __init__(self, cfg: RunConfig) -> None:
        self.engine = build_engine(cfg)
        self.game = TimedGame(self.engine._game)
        self.engine._game = self.game  # the adapter keeps its DoomGame here (vdsg/doom/adapter.py)
        self.vizdoom_s: list[float] = []  # per replayed step: time inside ViZDoom's own calls
        self.tics = self.engine.units.tics_per_decision
        self.pending: list[tuple[int, int, Any, tuple[float, float]]] = []  # (seed, n, command, pose after)
        self.seed: int | None = None
        self.obs = None
        self.step_s: list[float] = []
        self.diverged = 0

    def catch_up(self) -> None:
        for seed, n, command, pose in self.pending:
            if seed != self.seed:
                self.seed, self.obs = seed, self.engine.reset(seed)
            if self.obs.terminal:  # it ended earlier than the referee's game: a divergence
                self.diverged += 1
                continue
            t0, in_game = clock(), self.game.spent_s
            self.obs = self.engine.step(command, self.tics)
            if n > 1:
                self.step_s.append(clock() - t0)
                self.vizdoom_s.append(self.game.spent_s - in_game)
            if abs(self.obs.pose.x - pose[0]) > 1e-6 or abs(self.obs.pose.y - pose[1]) > 1e-6:
                self.diverged += 1
        self.pending.clear()

    def close(self) -> None:
        self.engine.close()


# --- (b), (c): the engine seen from inside the referee -------------------------------------------


class TimedEngine:
    """Forwards everything to the engine; times each step and the runtime's work between steps.

    `between(n)` is called after the n-th step of an episode and its time is excluded from both.
    """

    def __init__(self, inner: Any, between: Callable[[int], None] | None = None, replay: ReplayEngine | None = None) -> None:
        self._inner = inner
        self._between = between
        self._replay = replay
        self._seed: int | None = None
        self._last_end: float | None = None
        self._n = 0
        self.decision_s: list[float] = []  # (b): runtime work + engine step
        self.runtime_s: list[float] = []  # (c): runtime work alone
        self.inner_step_s: list[float] = []

    def __getattr__(self, name: str) -> Any:
        return getattr(self._inner, name)

    def reset(self, seed: int):
        obs = self._inner.reset(seed)
        self._n, self._seed = 0, seed
        self._last_end = clock()
        return obs

    def step(self, command, tics):
        t0 = clock()
        obs = self._inner.step(command, tics)
        t1 = clock()
        self._n += 1
        if self._n > 1:  # the first decision of an episode includes the actor's and actuator's reset
            self.runtime_s.append(t0 - self._last_end)
            self.inner_step_s.append(t1 - t0)
            self.decision_s.append(t1 - self._last_end)
        if self._replay is not None:
            self._replay.pending.append((self._seed, self._n, command, (obs.pose.x, obs.pose.y)))
        if self._between is not None:
            self._between(self._n)
        self._last_end = clock()
        return obs


def play_decisions(cfg: RunConfig, records: Path, count: int, wrap: Callable[[Any], TimedEngine],
                   instrument: Callable[[Any], None] | None = None) -> tuple[list[TimedEngine], list[str]]:
    """Full episodes (seeds 1, 2, ...) through build_run until `count` decisions have been timed."""
    proxies, senses, seed = [], [], 0
    while sum(len(p.decision_s) for p in proxies) < count:
        seed += 1
        run = build_run(replace(cfg, seed=seed), record_path=records / f"seed-{seed}-{time.time_ns()}.jsonl",
                        console=Console("quiet", io.StringIO()))
        proxy = wrap(run.engine)
        run.referee.engine = proxy
        run.referee.max_decisions = count - sum(len(p.decision_s) for p in proxies) + 1
        senses = [s.name for s in run.referee.senses]
        if instrument is not None:
            instrument(run)
        run.play()
        proxies.append(proxy)
    return proxies, senses


# --- the stage breakdown -------------------------------------------------------------------------


@dataclass
class StageClock:
    """Per-decision time in each wrapped stage; a stage nested in another names its parent."""

    parents: dict[str, str | None] = field(default_factory=dict)
    current: dict[str, float] = field(default_factory=dict)
    per_decision: list[dict[str, float]] = field(default_factory=list)

    def timed(self, stage: str, fn: Callable, parent: str | None = None) -> Callable:
        self.parents[stage] = parent

        def wrapper(*args, **kwargs):
            t0 = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                self.current[stage] = self.current.get(stage, 0.0) + clock() - t0

        return wrapper

    def watch_gc(self) -> None:
        """The garbage collector's pauses as a stage of their own (they fall inside other stages)."""
        started: list[float] = []

        def callback(phase: str, info: dict) -> None:
            if phase == "start":
                started.append(clock())
            elif started:
                self.current["garbage collector"] = self.current.get("garbage collector", 0.0) + clock() - started.pop()

        self.parents["garbage collector"] = "any stage"
        gc.callbacks.append(callback)

    def close_decision(self, keep: bool) -> None:
        if keep:
            self.per_decision.append(dict(self.current))
        self.current = {}


# Pipeline order (vdsg/referee.py: Referee._decide); a nested stage follows its parent.
STAGE_ORDER = (
    "order desk", "situation report", "per-object facts (enemies, pickups)", "range profile (depth)",
    "label columns", "ground around (grid)", "navigator heights", "atoms from facts", "spec admit", "actor",
    "actuator", "navigator plan", "damage ledger", "senses", "facts to_json", "spec mask", "record write",
    "record read-back", "console", "garbage collector",
)


def _patch_module(module: Any, name: str, stage: str, stages: StageClock, parent: str | None = None) -> None:
    """Replace a module-level name by a timed wrapper of the original (patched once per process)."""
    key = f"_runtime_cost_original_{name}"
    original = module.__dict__.get(key) or getattr(module, name)
    setattr(module, key, original)
    setattr(module, name, stages.timed(stage, original, parent))


def instrument_stages(stages: StageClock) -> Callable[[Any], None]:
    """Wrap the referee's stages, in this process only: the names vdsg/referee.py calls, and the
    methods of the parts one run is built from. vdsg/referee.py itself is not edited."""
    import vdsg.facts as facts_module
    import vdsg.doom.situation as doom_situation

    for name, stage in (("atoms_from_facts", "atoms from facts"), ("admit", "spec admit"), ("checked", "actor"),
                        ("choose", "actor"), ("mask_command", "spec mask"), ("replay_command", "record read-back")):
        _patch_module(referee_module, name, stage, stages)
    for name in ("_enemy", "_pickup", "_threat"):
        _patch_module(doom_situation, name, "per-object facts (enemies, pickups)", stages, "situation report")
    _patch_module(doom_situation, "range_profile", "range profile (depth)", stages, "situation report")
    _patch_module(doom_situation, "_label_columns", "label columns", stages, "situation report")
    real_json = referee_module.__dict__.get("_runtime_cost_json") or referee_module.json
    referee_module._runtime_cost_json = real_json
    referee_module.json = types.SimpleNamespace(loads=stages.timed("record read-back", real_json.loads),
                                                dumps=real_json.dumps)
    original_to_json = facts_module.__dict__.get("_runtime_cost_to_json") or facts_module.Facts.to_json
    facts_module._runtime_cost_to_json = original_to_json
    facts_module.Facts.to_json = stages.timed("facts to_json", original_to_json)

    def instrument(run) -> None:
        ref = run.referee
        ref.situation.report = stages.timed("situation report", ref.situation.report)
        inner = getattr(ref.situation, "inner", None)
        nav = run.extras.get("navigator")
        if nav is not None:
            nav.source.update_heights = stages.timed("navigator heights", nav.source.update_heights,
                                                     "situation report")
            nav.plan = stages.timed("navigator plan", nav.plan, "actuator")
        if inner is not None and getattr(inner, "ground", None) is not None:
            inner.ground.rooms = stages.timed("ground around (grid)", inner.ground.rooms, "situation report")
        ref.actor.propose = stages.timed("actor", ref.actor.propose)
        ref.actuator.act = stages.timed("actuator", ref.actuator.act)
        ref.ledger.observe = stages.timed("damage ledger", ref.ledger.observe)
        ref._write = stages.timed("record write", ref._write)
        ref.console.decision = stages.timed("console", ref.console.decision)
        ref.desk.standing = stages.timed("order desk", ref.desk.standing)
        ref._apply_inbox = stages.timed("order desk", ref._apply_inbox)
        for sense in ref.senses:
            sense.observe = stages.timed(f"sense: {sense.name}", sense.observe)

    return instrument


# --- report --------------------------------------------------------------------------------------


def ms(values: list[float], q: float | None = None) -> float:
    if q is None:
        return 1e3 * statistics.median(values)
    return 1e3 * statistics.quantiles(values, n=100, method="inclusive")[int(q) - 1]


def report_main(bare: BareEngine, replay: ReplayEngine, proxies: list[TimedEngine]) -> dict:
    runtime = [x for p in proxies for x in p.runtime_s]
    decision = [x for p in proxies for x in p.decision_s]
    inner = [x for p in proxies for x in p.inner_step_s]
    out = {
        "bare_step_ms": {"n": len(bare.step_s), "median": ms(bare.step_s), "p95": ms(bare.step_s, 95)},
        "replayed_step_ms": {"n": len(replay.step_s), "median": ms(replay.step_s), "p95": ms(replay.step_s, 95),
                             "diverged_steps": replay.diverged},
        "replayed_step_inside_vizdoom_ms": {"median": ms(replay.vizdoom_s), "mean": 1e3 * statistics.fmean(replay.vizdoom_s)},
        "replayed_step_adapter_python_ms": {
            "median": ms([a - b for a, b in zip(replay.step_s, replay.vizdoom_s)]),
            "mean": 1e3 * statistics.fmean(a - b for a, b in zip(replay.step_s, replay.vizdoom_s))},
        "decision_ms": {"n": len(decision), "median": ms(decision), "p95": ms(decision, 95)},
        "engine_step_inside_decision_ms": {"n": len(inner), "median": ms(inner), "p95": ms(inner, 95)},
        "runtime_cost_ms": {"n": len(runtime), "median": ms(runtime), "p95": ms(runtime, 95),
                            "mean": 1e3 * statistics.fmean(runtime)},
    }
    out["ratio_decision_over_bare_step"] = out["decision_ms"]["median"] / out["bare_step_ms"]["median"]
    out["ratio_decision_over_replayed_step"] = out["decision_ms"]["median"] / out["replayed_step_ms"]["median"]
    return out


def report_stages(stages: StageClock, runtime: list[float]) -> list[dict]:
    def place(name: str) -> int:
        name = "senses" if name.startswith("sense: ") else name
        return STAGE_ORDER.index(name) if name in STAGE_ORDER else len(STAGE_ORDER)

    names = sorted(stages.parents, key=place)
    rows = []
    total_mean = statistics.fmean(runtime)
    for name in names:
        values = [d.get(name, 0.0) for d in stages.per_decision]
        rows.append({"stage": name, "parent": stages.parents[name], "median_ms": ms(values), "p95_ms": ms(values, 95),
                     "mean_ms": 1e3 * statistics.fmean(values), "share_of_mean": statistics.fmean(values) / total_mean})
    top = [r for r in rows if r["parent"] is None]
    rest = total_mean - sum(r["mean_ms"] for r in top) / 1e3
    rows.append({"stage": "everything else (building the line, to_json, the loop)", "parent": None, "median_ms": None,
                 "p95_ms": None, "mean_ms": 1e3 * rest, "share_of_mean": rest / total_mean})
    return rows


def print_report(main: dict, stage_rows: list[dict], stage_total: dict, args, senses: list[str], records: Path) -> None:
    load = os.getloadavg()
    print(f"machine: {machine()}; load average at the end {load[0]:.2f} / {load[1]:.2f} / {load[2]:.2f} (1/5/15 min)")
    print(f"engine: DOOM E1M1 (embedded freedoom1.wad) skill {args.skill}, {args.resolution}, depth+labels+objects+"
          f"sectors+notifications on, 4 tics a decision; actor: rules; senses in the loop: {', '.join(senses) or 'none'}")
    print(f"records written to {records} (filesystem: {_filesystem(records)})")
    print(f"blocks of {args.block}, alternating: decisions on one engine, bare steps on another, in one process\n")
    a, b, c, s = main["bare_step_ms"], main["decision_ms"], main["runtime_cost_ms"], main["engine_step_inside_decision_ms"]
    r = main["replayed_step_ms"]
    print(f"(a) bare engine step          median {a['median']:7.3f} ms   p95 {a['p95']:7.3f} ms   n={a['n']}"
          f"   (fixed command: forward + turn left)")
    print(f"(a') replayed engine step     median {r['median']:7.3f} ms   p95 {r['p95']:7.3f} ms   n={r['n']}"
          f"   (the decisions' own commands, same seeds; {r['diverged_steps']} steps diverged)")
    vz, py = main["replayed_step_inside_vizdoom_ms"], main["replayed_step_adapter_python_ms"]
    print(f"     of which inside ViZDoom's calls median {vz['median']:.3f} ms (mean {vz['mean']:.3f}); the adapter's own "
          f"Python (vdsg/doom/adapter.py building the Observation) median {py['median']:.3f} ms (mean {py['mean']:.3f})")
    print(f"(b) full decision             median {b['median']:7.3f} ms   p95 {b['p95']:7.3f} ms   n={b['n']}")
    print(f"    engine step inside (b)    median {s['median']:7.3f} ms   p95 {s['p95']:7.3f} ms   n={s['n']}")
    print(f"(c) runtime cost = (b) − its own step, per decision:")
    print(f"                              median {c['median']:7.3f} ms   p95 {c['p95']:7.3f} ms   mean {c['mean']:.3f} ms"
          f"   goal: median < 1 ms")
    print(f"median(b) / median(a) = {main['ratio_decision_over_bare_step']:.3f}x   (goal < 1.3x); "
          f"median(b) / median(a') = {main['ratio_decision_over_replayed_step']:.3f}x (same scenes)\n")
    print(f"stages (second pass, every stage wrapped; n={stage_total['n']} decisions; runtime cost in this pass: "
          f"median {stage_total['median']:.3f} ms, mean {stage_total['mean']:.3f} ms):")
    print(f"  {'stage':<58} {'median':>8} {'p95':>8} {'mean':>8} {'share':>6}")
    for r in stage_rows:
        label = r["stage"] if r["parent"] is None else f"  of which {r['stage']}" if r["parent"] != "any stage" \
            else f"  {r['stage']} (inside whichever stage it interrupts)"
        med = "" if r["median_ms"] is None else f"{r['median_ms']:8.3f}"
        p95 = "" if r["p95_ms"] is None else f"{r['p95_ms']:8.3f}"
        print(f"  {label:<58} {med:>8} {p95:>8} {r['mean_ms']:8.3f} {100 * r['share_of_mean']:5.1f}%")
    print("  (ms per decision; share = of the mean runtime cost; nested rows are inside their parent's time)")


def _filesystem(path: Path) -> str:
    try:
        return subprocess.run(["stat", "-f", "-c", "%T", str(path)], capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--decisions", type=int, default=3000, help="decisions timed in the main pass (default 3000)")
    parser.add_argument("--block", type=int, default=50, help="decisions (and bare steps) per alternating block")
    parser.add_argument("--stage-decisions", type=int, default=1500, help="decisions in the stage pass (default 1500)")
    parser.add_argument("--resolution", default="320x240")
    parser.add_argument("--skill", type=int, default=3)
    parser.add_argument("--no-eye", action="store_true", help="build the runs without the eye (as `vdsg play --no-eye`)")
    parser.add_argument("--records", metavar="DIR", help="where the runs' records go (default: a temporary folder)")
    parser.add_argument("--json", action="store_true", help="also print the figures as one JSON object")
    args = parser.parse_args()
    cfg = RunConfig(engine="doom", map="E1M1", skill=args.skill, resolution=args.resolution, timeout_s=180.0,
                    eye=not args.no_eye)
    with tempfile.TemporaryDirectory(prefix="vdsg-runtime-cost-") as tmp:
        records = Path(args.records) if args.records else Path(tmp)
        records.mkdir(parents=True, exist_ok=True)
        bare, replay = BareEngine(cfg), ReplayEngine(cfg)
        try:
            bare.block(args.block)  # warm-up, discarded
            bare.step_s.clear()

            def alternate(n: int) -> None:
                if n > 1 and (n - 1) % args.block == 0:
                    bare.block(args.block)
                    replay.catch_up()

            proxies, senses = play_decisions(cfg, records, args.decisions, lambda e: TimedEngine(e, alternate, replay))
            replay.catch_up()
            bare.block(len(replay.step_s) - len(bare.step_s))  # the last block of decisions has its bare block too
        finally:
            bare.close()
            replay.close()
        figures = report_main(bare, replay, proxies)

        stages = StageClock()
        stages.watch_gc()
        instrument = instrument_stages(stages)
        staged = play_decisions(cfg, records, args.stage_decisions,
                                lambda e: TimedEngine(e, lambda n: stages.close_decision(keep=n > 1)), instrument)[0]
        runtime = [x for p in staged for x in p.runtime_s]
        stage_total = {"n": len(runtime), "median": ms(runtime), "mean": 1e3 * statistics.fmean(runtime)}
        stage_rows = report_stages(stages, runtime)
        print_report(figures, stage_rows, stage_total, args, senses, records)
        if args.json:
            print(json.dumps({"machine": machine(), **figures, "stages": stage_rows, "stage_pass": stage_total}))


if __name__ == "__main__":
    main()
