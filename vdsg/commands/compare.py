"""`vdsg compare`: actors on the same evaluation seeds, paired.

The memory actor is trained first on seeds of its own (disjoint from the evaluation seeds): it plays
them from an empty memory (where it proposes exactly what the rules do) in `--train-rounds`
batches, learning after each batch in this process, and is then frozen for the evaluation. Every
actor then plays the same evaluation seeds; with `--decompose`, the rules also play them under
"hold fire" and under "hold position", which shows how much of the rules' return over random is
shooting and how much is moving. Printed: each variant's mean and spread, the paired t test with its
p-value and a confidence interval of the paired difference for each pair, the decomposition; written:
`compare.json` beside the records and, with `--png`, a plot of the per-seed returns.

Every record is audited as in `vdsg bench`; exit 0 when every episode ran and passed, 1 otherwise,
3 when an engine failed, 130 on Ctrl-C.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import sys
import time
from collections import Counter
from dataclasses import replace
from pathlib import Path

from vdsg.bench.paired import Decomposition, mean_and_spread, paired, plot_returns
from vdsg.bench.runner import episodes_for, run_bench
from vdsg.bench.table import ENGINE_FAILED, progress_line
from vdsg.commands.bench import RAN, _make_dir, _preflight, _save
from vdsg.commands.play import add_engine_arguments, check_writable, learn_into
from vdsg.errors import VdsgError
from vdsg.intake import preflight_orders
from vdsg.session import ACTORS, RunConfig

NAME = "compare"
HELP = "play actors on the same seeds (the memory trained on others first); paired t, p, confidence interval, plot"

HOLD_FIRE = "hold fire"
HOLD_POSITION = "hold position"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_engine_arguments(parser)
    parser.add_argument("--actors", nargs="+", choices=ACTORS, default=["random", "rules", "memory"],
                        help="the actors to compare (default: random rules memory)")
    parser.add_argument("--seeds", type=int, default=32, metavar="N", help="evaluation seeds (default 32)")
    parser.add_argument("--seed-base", type=int, default=1, metavar="S", help="the first evaluation seed (default 1)")
    parser.add_argument("--train-seeds", type=int, default=32, metavar="M", help="the memory's training seeds (default 32)")
    parser.add_argument("--train-seed-base", type=int, metavar="T",
                        help="the first training seed (default: right after the evaluation seeds)")
    parser.add_argument("--train-rounds", type=int, default=1, metavar="R",
                        help="batches the training seeds are played in, learning after each (default 1)")
    parser.add_argument("--no-decompose", action="store_true",
                        help="do not play the rules under `hold fire` and `hold position`")
    parser.add_argument("--png", metavar="FILE", help="write a plot of the per-seed returns")
    parser.add_argument("--workers", type=int, metavar="N", help="worker processes (default: one per core)")
    parser.add_argument("--out", metavar="DIR", help="where records, the memory and compare.json go (default runs/compare-<timestamp>/)")


def run(args: argparse.Namespace) -> int:
    _check(args)
    actors = list(dict.fromkeys(args.actors))
    out_dir = Path(args.out) if args.out else _compare_dir()
    if out_dir.exists() and any(out_dir.iterdir()):
        raise VdsgError(f"`{out_dir}` already holds files; choose another --out")
    memory_path = args.memory or str(out_dir / "memory.json")
    args.memory = None  # the base config plays the rules; the memory is set per variant below
    base = config_from_compare(args)
    preflight_orders(base.orders)
    if args.png:
        check_writable(Path(args.png))
    _preflight(base)
    _make_dir(out_dir)
    workers = args.workers or os.cpu_count() or 1
    seeds, train = _seeds(args)
    started = time.perf_counter()
    rows_all = []
    status = {"interrupted": False}
    records_of: dict[str, list[str]] = {}

    def play(label: str, variants: dict[str, RunConfig], on: list[int]) -> dict[str, dict[int, float]]:
        episodes, owner = [], {}
        for name, config in variants.items():
            for e in episodes_for(config, on, out_dir / label / name.replace(" ", "-")):
                episodes.append(e)
                owner[e.record_path] = name
        for e in episodes:
            Path(e.record_path).parent.mkdir(parents=True, exist_ok=True)
        print(f"compare: {label}: {len(episodes)} episodes on {min(workers, len(episodes))} worker(s)", file=sys.stderr, flush=True)
        done = 0

        def progress(row) -> None:
            nonlocal done
            done += 1
            print(f"{label} {owner.get(row.record, '?')} " + progress_line(done, len(episodes), row), file=sys.stderr, flush=True)

        result = run_bench(episodes, workers=min(workers, len(episodes)), on_row=progress)
        status["interrupted"] |= result.interrupted
        rows_all.extend(result.rows)
        out: dict[str, dict[int, float]] = {name: {} for name in variants}
        for row in result.rows:
            name = owner.get(row.record or "")
            if name is not None and row.outcome in RAN and row.audit_passed and row.episode_return is not None:
                out[name][row.seed] = row.episode_return
                records_of.setdefault(f"{label} {name}", []).append(row.record)
        return out

    trained = None
    if "memory" in actors:
        memory_config = replace(base, actor="memory", memory=memory_path)
        rounds = max(1, min(args.train_rounds, len(train)))
        for k in range(rounds):
            batch = train[k * len(train) // rounds:(k + 1) * len(train) // rounds]
            before = {r.record for r in rows_all}
            play(f"train-{k + 1}", {"memory": memory_config}, batch)
            learn_into(memory_path, sorted(r.record for r in rows_all
                                           if r.record not in before and r.record and r.outcome in RAN))
            if status["interrupted"]:
                break
        trained = memory_path
    variants: dict[str, RunConfig] = {}
    for actor in actors:
        variants[actor] = replace(base, actor=actor, memory=trained if actor == "memory" else None)
    if not args.no_decompose:
        variants[f"rules, {HOLD_FIRE}"] = replace(base, actor="rules", orders=(*base.orders, HOLD_FIRE))
        variants[f"rules, {HOLD_POSITION}"] = replace(base, actor="rules", orders=(*base.orders, HOLD_POSITION))
    returns = {} if status["interrupted"] else play("eval", variants, seeds)

    report = {
        "config": {k: v for k, v in base.to_json().items() if k not in ("seed", "actor")},
        "evaluation_seeds": seeds, "training_seeds": train if "memory" in actors else [],
        "train_rounds": args.train_rounds, "memory": trained, "workers": workers,
        "interrupted": status["interrupted"], "returns": {k: {str(s): v for s, v in r.items()} for k, r in returns.items()},
    }
    lines = []
    if returns:
        lines.append(f"return over {len(seeds)} evaluation seeds ({seeds[0]}..{seeds[-1]})"
                     + (f", the memory trained on {len(train)} seeds ({train[0]}..{train[-1]})" if trained else ""))
        means = {}
        for name, by_seed in returns.items():
            if by_seed:
                mean, sd = mean_and_spread(list(by_seed.values()))
                means[name] = {"n": len(by_seed), "mean": mean, "sd": sd}
                lines.append(f"  {name:<24} mean {mean:7.2f}  sd {sd:6.2f}  n {len(by_seed)}")
            else:
                lines.append(f"  {name:<24} no episode ran to an audited return")
        report["means"] = means
        pairs = [(a, b) for i, b in enumerate(actors) for a in actors[i + 1:]]
        report["paired"] = []
        for a, b in pairs:
            result = paired(a, returns[a], b, returns[b])
            report["paired"].append(result.to_json())
            lines.append(result.sentence())
        if "memory" in returns:
            count = overrides_in(records_of.get("eval memory", []))
            report["overrides"] = count.to_json()
            lines.append(count.sentence())
        if not args.no_decompose and {"rules", "random"} <= set(actors):
            d = Decomposition(
                paired("rules", returns["rules"], "random", returns["random"]),
                paired("rules", returns["rules"], f"rules, {HOLD_FIRE}", returns[f"rules, {HOLD_FIRE}"]),
                paired("rules", returns["rules"], f"rules, {HOLD_POSITION}", returns[f"rules, {HOLD_POSITION}"]),
            )
            report["decomposition"] = d.to_json()
            lines.extend(d.sentences())
        if args.png:
            title = f"{base.scenario or base.map or base.engine}: per-seed return, {len(seeds)} seeds"
            plot_returns(returns, args.png, title)
            report["png"] = args.png
            lines.append(f"plot: {args.png}")
    audited = [r for r in rows_all if r.audit_passed is not None]
    failed = [r for r in audited if not r.audit_passed]
    lines.append(f"audit: {len(audited) - len(failed)}/{len(audited)} records passed")
    report["wall_s"] = round(time.perf_counter() - started, 1)
    report["audit"] = {"audited": len(audited), "failed": [r.record for r in failed]}
    _save(out_dir / "compare.json", report)
    print("\n".join(lines))
    print(f"records: {out_dir}/ (as JSON: {out_dir / 'compare.json'})")
    if status["interrupted"]:
        return 130
    if any(r.outcome == ENGINE_FAILED for r in rows_all):
        return 3
    if failed or any(r.outcome not in RAN for r in rows_all):
        return 1
    return 0


OVERRIDE = re.compile(r"^memory: ([A-Z_]+) here returned .*; the rules chose ([A-Z_]+) ")


class Overrides:
    """How often the memory overrode the rules in a set of records, and which goal with which."""

    def __init__(self) -> None:
        self.decisions = 0
        self.overrides = 0
        self.swaps: Counter[str] = Counter()  # "RESUPPLY -> EXPLORE": the rules' choice, the memory's

    def to_json(self) -> dict:
        return {"decisions": self.decisions, "overrides": self.overrides, "swaps": dict(self.swaps.most_common())}

    def sentence(self) -> str:
        swaps = ", ".join(f"{k} {n}" for k, n in self.swaps.most_common())
        return (f"the memory overrode the rules in {self.overrides} of {self.decisions} evaluation decisions"
                + (f" (the rules' choice -> the memory's: {swaps})" if swaps else ""))


def overrides_in(records: list[str]) -> Overrides:
    """Count the decisions whose reason is the memory's (`memory: G here returned …; the rules chose R …`)."""
    count = Overrides()
    for record in records:
        with open(record, encoding="utf-8") as lines:
            for line in lines:
                body = json.loads(line)
                if body.get("type") != "decision":
                    continue
                count.decisions += 1
                found = OVERRIDE.match(str(body.get("reason") or ""))
                if found:
                    count.overrides += 1
                    count.swaps[f"{found.group(2)} -> {found.group(1)}"] += 1
    return count


def config_from_compare(args: argparse.Namespace) -> RunConfig:
    from vdsg.commands.play import config_from

    args.seed = args.seed_base
    actor, args.actor = args.actor, "rules"
    try:
        return config_from(args)
    finally:
        args.actor = actor


def _check(args: argparse.Namespace) -> None:
    for name in ("seeds", "train_seeds", "train_rounds"):
        if getattr(args, name) < 1:
            raise VdsgError(f"--{name.replace('_', '-')} must be at least 1, not `{getattr(args, name)}`")
    if args.seed_base < 0 or (args.train_seed_base is not None and args.train_seed_base < 0):
        raise VdsgError("seeds must not be negative")
    if args.workers is not None and args.workers < 1:
        raise VdsgError(f"--workers must be at least 1, not `{args.workers}`")
    if args.actor != "rules":
        raise VdsgError("compare takes its actors from --actors, not --actor")
    if args.memory and Path(args.memory).exists():
        raise VdsgError(f"`{args.memory}` already exists: compare trains a fresh memory; choose a new --memory path")
    seeds, train = _seeds(args)
    if "memory" in args.actors and set(train) & set(seeds):
        raise VdsgError("the training seeds overlap the evaluation seeds; choose another --train-seed-base")


def _seeds(args: argparse.Namespace) -> tuple[list[int], list[int]]:
    """(evaluation seeds, training seeds)."""
    seeds = list(range(args.seed_base, args.seed_base + args.seeds))
    train_base = args.train_seed_base if args.train_seed_base is not None else args.seed_base + args.seeds
    return seeds, list(range(train_base, train_base + args.train_seeds))


def _compare_dir() -> Path:
    stamp = time.strftime("%Y%m%d-%H%M%S")
    base, suffix = Path("runs") / f"compare-{stamp}", 0
    while base.exists():
        suffix += 1
        base = Path("runs") / f"compare-{stamp}-{suffix}"
    return base
