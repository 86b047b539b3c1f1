"""`vdsg play`: one episode at the wheel of DOOM or Wolfenstein 3D, with orders, a console and a record."""

from __future__ import annotations

import argparse
import math
import signal
import sys
import threading
from pathlib import Path

from vdsg.console import Console
from vdsg.engines.base import Outcome
from vdsg.errors import RecordError, VdsgError
from vdsg.intake import preflight_orders
from vdsg.display import require_display
from vdsg.runs import check_new_file, new_run_folder
from vdsg.session import ACTORS, ENGINES, RunConfig, arsenal_of, build_run, timeout_bounds
from vdsg.signing import load_signer

DEFAULT_TIMEOUT_S = 180.0

NAME = "play"
HELP = "play one episode with standing orders; speak in sentences; write an auditable record"

EXIT_CODES = {
    Outcome.EXIT_REACHED.value: 0,
    Outcome.DIED.value: 0,
    Outcome.TIMED_OUT.value: 0,
    Outcome.SCENARIO_ENDED.value: 0,
    Outcome.INTERRUPTED.value: 130,
    Outcome.ENGINE_FAILED.value: 3,
}


def add_engine_arguments(parser: argparse.ArgumentParser) -> None:
    """The engine options `play` and `bench` share."""
    parser.add_argument("--engine", choices=ENGINES, default="doom")
    parser.add_argument("--scenario", metavar="NAME|PATH", help="DOOM: a ViZDoom scenario, by name (`deathmatch`, `basic`, ...: the .cfg files the vizdoom package ships) or a path to a .cfg; its buttons, time-out, rewards, WAD and map are its own")
    parser.add_argument("--iwad", metavar="PATH", help="your own DOOM1.WAD / DOOM.WAD / DOOM2.WAD (default: Freedoom's freedoom1.wad shipped with vizdoom)")
    parser.add_argument("--wad", metavar="PATH", action="append", default=[], help="a PWAD to add (repeatable)")
    parser.add_argument("--map", help="DOOM: E1M1 (default) or MAP01; Wolfenstein: 1 (default), 2, ...")
    parser.add_argument("--skill", type=int, help="DOOM 1..5 (default 3); Wolfenstein 0..3 (default 2)")
    parser.add_argument("--resolution", help="DOOM: 320x240 (default) or 640x480")
    parser.add_argument("--data", metavar="DIR", help="Wolfenstein: a folder with your own MAPHEAD/GAMEMAPS/VSWAP")
    parser.add_argument("--actor", choices=ACTORS, default="rules", help="who proposes goals (default: the rule policy; memory: the rules with the evidence memory of --memory)")
    parser.add_argument("--memory", metavar="PATH", help="the evidence memory file the memory actor consults and learns into after the run (created when missing)")
    parser.add_argument("--order", action="append", default=[], metavar="TEXT", help="a standing order, e.g. 'hold fire' (repeatable)")
    parser.add_argument("--timeout", metavar="SECONDS|fit",
                        help="game-time limit, from one decision to a day, or `fit`: the limit that fits the "
                             "map's level plan (DOOM maps' default; Wolfenstein's is "
                             f"{DEFAULT_TIMEOUT_S:g}; with --scenario, the scenario's own)")
    parser.add_argument("--no-eye", action="store_true", help="do not run the eye (the engine's own state still decides)")
    parser.add_argument("--sign", metavar="KEY", help="sign the record's end with this private key (vdsg keygen); "
                        "check it with `vdsg audit --key PUBLIC`")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_engine_arguments(parser)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--interactive", action="store_true", help="read orders from standard input while playing")
    parser.add_argument("--record", metavar="PATH", help="where to write the record, a new file (default runs/<timestamp>-<pid>-<random>/record.jsonl)")
    parser.add_argument("--rerun", metavar="PATH", help="also save a Rerun recording (.rrd) of frames, map, route and receipts")
    parser.add_argument("--visible", action="store_true", help="show the engine's window (needs a display)")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--quiet", action="store_true", help="print only the summary")
    mode.add_argument("--json", action="store_true", help="print events as JSON lines")


def config_from(args: argparse.Namespace, seed: int | None = None) -> RunConfig:
    """The RunConfig of the command line; a time limit that is not a positive number of seconds,
    or a negative seed, is refused here (one line, exit 2) before any engine starts."""
    seconds, fit = timeout_from(args)
    if args.map is not None and not args.map.strip():
        raise VdsgError("--map must name a map, not an empty string")
    if args.data is not None:
        data = Path(args.data)
        if data.exists() and not data.is_dir():
            raise VdsgError(f"--data `{args.data}` is a file, not a folder (give the folder holding MAPHEAD and GAMEMAPS)")
        if not data.exists():
            raise VdsgError(f"data directory `{args.data}` does not exist")
    if args.actor == "memory" and not args.memory:
        raise VdsgError("--actor memory needs --memory PATH (the file is created when it does not exist)")
    if args.memory and args.actor != "memory":
        raise VdsgError(f"--memory is for --actor memory, not `{args.actor}`")
    if args.scenario is not None and args.engine != "doom":
        raise VdsgError("--scenario is a DOOM option: ViZDoom's scenarios run on the DOOM engine")
    if fit and (args.scenario is not None or args.engine != "doom"):
        raise VdsgError("--timeout fit needs a DOOM map's level plan: give a scenario or a Wolfenstein run "
                        "its limit in seconds")
    timeout = seconds if seconds is not None else (None if args.scenario else DEFAULT_TIMEOUT_S)
    chosen = args.seed if seed is None else seed
    if chosen < 0:
        raise VdsgError(f"--seed must not be negative, not `{chosen}`")
    if args.resolution is not None and args.engine == "wolf":
        raise VdsgError("--resolution is a DOOM option; the Wolfenstein engine renders Wolf3D's 320x200 view")
    return RunConfig(
        engine=args.engine, iwad=args.iwad, pwads=tuple(args.wad), map=args.map, skill=args.skill,
        resolution=args.resolution or RunConfig.resolution, seed=chosen, timeout_s=timeout, fit_timeout=fit,
        actor=args.actor, scenario=args.scenario, memory=args.memory, orders=tuple(args.order), data_dir=args.data, visible=getattr(args, "visible", False),
        eye=not args.no_eye,
    )


def timeout_from(args: argparse.Namespace) -> tuple[float | None, bool]:
    """(seconds, fit) of --timeout: a number of seconds within the engine's bounds, `fit`, or, when
    not given, `fit` on a DOOM map and nothing elsewhere (the engine's or the scenario's own)."""
    text = getattr(args, "timeout", None)
    if text is None:
        return None, args.engine == "doom" and args.scenario is None
    if isinstance(text, str) and text.strip().lower() == "fit":
        return None, True
    try:
        seconds = float(text)
    except (TypeError, ValueError):
        raise VdsgError(f"--timeout must be a number of seconds or `fit`, not `{text}`") from None
    low, high = timeout_bounds(args.engine)
    if not (math.isfinite(seconds) and low <= seconds <= high):
        raise VdsgError(f"--timeout must be from {low:g} s (one decision) to {high:g} s of game time, "
                        f"not `{seconds:g}`")
    return seconds, False


def run(args: argparse.Namespace) -> int:
    """Every check a user's input can fail is made here, before an engine starts: the options,
    the orders, the display, the record's path; then the run, with SIGTERM handled from the start
    (an engine starting when it arrives is closed, not orphaned)."""
    console = Console("json" if args.json else "quiet" if args.quiet else "text")
    config = config_from(args)
    preflight_orders(args.order, arsenal_of(args.engine))
    signer = load_signer(args.sign) if args.sign else None
    if args.visible:
        require_display()
    if args.record:
        record_path = Path(args.record)
        check_new_file(record_path)
    else:
        record_path = new_run_folder() / "record.jsonl"
    if args.rerun:
        check_writable(Path(args.rerun))
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        try:
            built = build_run(config, record_path=record_path, console=console, signer=signer)
        except BaseException:
            _drop_empty_folder(record_path, made=not args.record)
            raise
        if args.rerun:
            from vdsg.viewer import attach_rerun

            try:
                attach_rerun(built, Path(args.rerun))
            except BaseException:
                built.close()
                raise
        if args.interactive:
            _read_orders_from_stdin(built.referee, console)
        summary = built.play()
    finally:
        signal.signal(signal.SIGTERM, previous)
    if args.memory and summary.get("outcome") != Outcome.ENGINE_FAILED.value:
        learn_into(args.memory, [record_path])
    return EXIT_CODES.get(summary["outcome"], 1)


def _drop_empty_folder(record_path: Path, made: bool) -> None:
    """The run folder made for a run that never started is removed again, and the runs folder
    above it when that is left empty too (only folders that are empty go: nothing is lost)."""
    if made:
        for folder in (record_path.parent, record_path.parent.parent):
            try:
                folder.rmdir()
            except OSError:
                return


def learn_into(memory_path: str, records) -> None:
    """Learn the records into the memory file (created when missing) and save it; one line said."""
    from vdsg.session import load_memory

    memory = load_memory(memory_path)
    episodes = decisions = encounters = 0
    for record in records:
        learned = memory.learn_from_record(record)
        episodes += learned.episodes
        decisions += learned.decisions
        encounters += learned.encounters
    memory.save(memory_path)
    line = (f"memory: learned {encounters} encounters ({decisions} decisions, {episodes} episodes) "
            f"into `{memory_path}`")
    print(line, file=sys.stderr, flush=True)


def _terminate(signum, frame) -> None:
    """SIGTERM ends the run like Ctrl-C: the summary is written and the engine closed.

    ViZDoom's own engine process ignores SIGTERM, so without this it would outlive us.
    """
    raise KeyboardInterrupt


def check_writable(path: Path) -> None:
    """A file we are about to create: its folder must exist or be creatable, and it must not be a folder."""
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RecordError(f"cannot write `{path}`: {exc.strerror or exc}") from None
    if path.is_dir():
        raise RecordError(f"`{path}` is a folder, not a file")


def _read_orders_from_stdin(referee, console: Console, stream=None) -> threading.Thread:
    """A daemon thread: each line typed is submitted; it takes effect at the next decision.

    Lines are read as bytes and decoded here: a line that is not UTF-8 is submitted with its bad
    bytes as surrogate escapes, so intake refuses it as a phrase, with the column. Whatever else
    goes wrong is said on the console and reading goes on; the end of the input is said too.
    """
    source = stream if stream is not None else sys.stdin.buffer

    def pump() -> None:
        while True:
            try:
                raw = source.readline()
            except Exception as exc:  # noqa: BLE001 - the reader must never die silently
                console.say(None, f"orders: cannot read standard input ({exc}); no more orders are read",
                            event="stdin")
                return
            if not raw:
                console.say(None, "orders: end of standard input; no more orders are read", event="stdin")
                return
            text = raw.decode("utf-8", "surrogateescape").strip(" \r\n")
            if not text.strip():
                continue
            try:
                referee.submit(text)
            except Exception as exc:  # noqa: BLE001
                console.say(None, f"orders: could not take `{text}`: {exc}", event="stdin")

    reader = threading.Thread(target=pump, name="orders-from-stdin", daemon=True)
    reader.start()
    return reader
