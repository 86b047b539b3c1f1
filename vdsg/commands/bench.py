"""`vdsg bench`: many seeds (on one map or several) in parallel worker processes, or as Ray tasks
with `--ray [ADDRESS]`, every record audited on this machine, a table of outcomes.

Exit 0 when every episode ran to an outcome of its own (exit reached, died or timed out) and every
record passed the audit; 1 when a record failed the audit or an episode was interrupted by its
actor; 3 when an engine failed; 130 on Ctrl-C (after printing the rows finished so far).
"""

from __future__ import annotations

import argparse
import io
import json
import os
import sys
import time
from dataclasses import replace
from pathlib import Path

from vdsg.bench.ray_runner import connect, run_bench_on_ray
from vdsg.bench.runner import episodes_for, run_bench
from vdsg.bench.table import ENGINE_FAILED, format_summary, format_table, progress_line, report_json, summarise
from vdsg.commands.play import add_engine_arguments, config_from, learn_into
from vdsg.console import Console
from vdsg.engines.base import Outcome
from vdsg.errors import VdsgError, printable
from vdsg.intake import preflight_orders
from vdsg.runs import new_run_folder
from vdsg.session import RunConfig, arsenal_of, build_run
from vdsg.signing import load_signer

NAME = "bench"
HELP = "play many seeds (and maps) in parallel; audit every record; a table of outcomes, deaths and a summary"

LOCAL_RAY = ""  # `--ray` given without an address
RAN = {Outcome.EXIT_REACHED.value, Outcome.DIED.value, Outcome.TIMED_OUT.value, Outcome.SCENARIO_ENDED.value}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_engine_arguments(parser)
    parser.add_argument("--maps", nargs="+", metavar="MAP",
                        help="several maps, every seed on each (instead of --map), e.g. --maps E1M1 E1M2")
    parser.add_argument("--seeds", type=int, default=10, metavar="N", help="how many episodes (default 10)")
    parser.add_argument("--seed-base", type=int, default=1, metavar="S", help="the first seed; seeds are S..S+N-1 (default 1)")
    parser.add_argument("--workers", type=int, metavar="N", help="worker processes (default: one per core)")
    parser.add_argument("--out", metavar="DIR", help="where the records go (default a new folder runs/bench-<timestamp>-<pid>-<random>/)")
    parser.add_argument("--json", action="store_true", help="print one JSON object with a row per episode and the summary")
    parser.add_argument("--rerun", metavar="DIR", help="also save a Rerun recording per episode, DIR/<record name>.rrd")
    parser.add_argument("--ray", nargs="?", const=LOCAL_RAY, metavar="ADDRESS",
                        help="run the episodes as Ray tasks on the cluster at ADDRESS (without one: a local Ray "
                             "instance with --workers CPUs); needs pip install 'vdsg[cluster]'")


def run(args: argparse.Namespace) -> int:
    _check_arguments(args)
    config = config_from(args, seed=args.seed_base)
    preflight_orders(config.orders, arsenal_of(config.engine))
    if args.sign:
        load_signer(args.sign)  # a key that cannot be read is one line and exit 2, before any episode
    seeds = list(range(args.seed_base, args.seed_base + args.seeds))
    maps = list(dict.fromkeys(args.maps)) if args.maps else None

    def planned(out_dir: Path) -> list:
        episodes = [replace(e, sign_key=args.sign) for e in episodes_for(config, seeds, out_dir, maps)]
        if args.rerun:
            episodes = [replace(e, rerun_path=str(Path(args.rerun) / f"{e.key}.rrd")) for e in episodes]
        return episodes

    if args.out is not None:
        out_dir = Path(args.out)
        _refuse_existing(planned(out_dir), out_dir)
    for m in maps or [config.map]:
        _preflight(replace(config, map=m))
    count = len(seeds) * len(maps or [config.map])
    workers = min(args.workers or os.cpu_count() or 1, count)
    address = None if args.ray in (None, LOCAL_RAY) else args.ray
    if args.ray is not None:
        connect(address, workers)  # a bad address is one line, before any record or folder is made
    if args.out is not None:
        _make_dir(out_dir)
    else:
        out_dir = new_run_folder(prefix="bench-")  # made exclusively: never shared with another bench
    episodes = planned(out_dir)
    if args.rerun:
        _make_dir(Path(args.rerun))
    if args.ray is not None:
        where = f"the Ray cluster at {address}" if address else f"a local Ray instance ({workers} CPUs)"
        print(printable(f"bench: {len(episodes)} episodes as Ray tasks on {where}, records in {out_dir}/"),
              file=sys.stderr, flush=True)
    else:
        print(printable(f"bench: {len(episodes)} episodes on {workers} worker(s), records in {out_dir}/"),
              file=sys.stderr, flush=True)

    done = 0
    from vdsg.progress import Progress

    bar = Progress(len(episodes), "bench", quiet=args.json, unit="episode")

    def progress(row) -> None:
        nonlocal done
        done += 1
        bar.say(printable(progress_line(done, len(episodes), row)))
        bar.update()

    started = time.perf_counter()
    with bar:
        if args.ray is None:
            result = run_bench(episodes, workers=workers, on_row=progress)
        else:
            result = run_bench_on_ray(episodes, address=address, workers=workers, on_row=progress)
    summary = summarise(result.rows, requested=result.requested)
    meta = {
        "config": {k: v for k, v in config.to_json().items() if k != "seed"},
        "seeds": seeds, "maps": maps or [config.map], "workers": workers, "ray": args.ray, "out": str(out_dir), "interrupted": result.interrupted,
        "wall_s": round(time.perf_counter() - started, 1),
    }
    if args.memory:
        # Learned here in the driver, from the records the workers wrote: one writer of the file.
        learn_into(args.memory, sorted(r.record for r in result.rows if r.record and r.outcome in RAN))
    report = report_json(result.rows, summary, meta)
    _save(out_dir / "bench.json", report)
    if args.json:
        print(json.dumps(report))
    else:
        for line in format_table(result.rows).splitlines() + [""] + format_summary(summary).splitlines():
            print(printable(line))
        print(printable(f"records: {out_dir}/ (table and summary as JSON: {out_dir / 'bench.json'})"))
    return _exit_code(result.rows, result.interrupted, result.requested)


def _check_arguments(args: argparse.Namespace) -> None:
    if args.seeds < 1:
        raise VdsgError(f"--seeds must be at least 1, not `{args.seeds}`")
    if args.seed_base < 0:
        raise VdsgError(f"--seed-base must not be negative, not `{args.seed_base}`")
    if args.workers is not None and args.workers < 1:
        raise VdsgError(f"--workers must be at least 1, not `{args.workers}`")
    if args.maps and args.map is not None:
        raise VdsgError("give either --map or --maps, not both")
    if args.maps and not all(m.strip() for m in args.maps):
        raise VdsgError("--maps must name maps, not an empty string")


def _preflight(config: RunConfig) -> None:
    """Build the run once here, so a bad WAD, map, skill or resolution is one line and exit 2,
    not the same failure in every worker."""
    built = build_run(config, record_path=None, console=Console("quiet", io.StringIO()))
    built.close()


def _refuse_existing(episodes, out_dir: Path) -> None:
    for path in [Path(e.record_path) for e in episodes] + [Path(e.rerun_path) for e in episodes if e.rerun_path] \
            + [out_dir / "bench.json"]:
        if path.exists():
            raise VdsgError(f"`{path}` already exists; choose another --out")


def _make_dir(out_dir: Path) -> None:
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise VdsgError(f"cannot write records in `{out_dir}`: {exc.strerror or exc}") from None


def _save(path: Path, report: dict) -> None:
    try:
        path.write_text(json.dumps(report, indent=1) + "\n")
    except OSError as exc:
        print(printable(f"vdsg: could not save `{path}`: {exc.strerror or exc}"), file=sys.stderr)


def _exit_code(rows, interrupted: bool, requested: int) -> int:
    if interrupted:
        return 130
    if any(r.outcome == ENGINE_FAILED for r in rows):
        return 3
    if len(rows) < requested or any(r.outcome not in RAN or r.audit_passed is not True for r in rows):
        return 1
    return 0
