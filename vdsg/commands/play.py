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
from vdsg.record import default_path
from vdsg.session import ACTORS, ENGINES, RunConfig, build_run
from vdsg.signing import load_signer

NAME = "play"
HELP = "play one episode with standing orders; speak in sentences; write an auditable record"

EXIT_CODES = {
    Outcome.EXIT_REACHED.value: 0,
    Outcome.DIED.value: 0,
    Outcome.TIMED_OUT.value: 0,
    Outcome.INTERRUPTED.value: 130,
    Outcome.ENGINE_FAILED.value: 3,
}


def add_engine_arguments(parser: argparse.ArgumentParser) -> None:
    """The engine options `play` and `bench` share."""
    parser.add_argument("--engine", choices=ENGINES, default="doom")
    parser.add_argument("--iwad", metavar="PATH", help="your own DOOM1.WAD / DOOM.WAD / DOOM2.WAD (default: Freedoom's freedoom1.wad shipped with vizdoom)")
    parser.add_argument("--wad", metavar="PATH", action="append", default=[], help="a PWAD to add (repeatable)")
    parser.add_argument("--map", help="DOOM: E1M1 (default) or MAP01; Wolfenstein: 1 (default), 2, ...")
    parser.add_argument("--skill", type=int, help="DOOM 1..5 (default 3); Wolfenstein 0..3 (default 2)")
    parser.add_argument("--resolution", help="DOOM: 320x240 (default) or 640x480")
    parser.add_argument("--data", metavar="DIR", help="Wolfenstein: a folder with your own MAPHEAD/GAMEMAPS/VSWAP")
    parser.add_argument("--actor", choices=ACTORS, default="rules", help="who proposes goals (default: the rule policy)")
    parser.add_argument("--order", action="append", default=[], metavar="TEXT", help="a standing order, e.g. 'hold fire' (repeatable)")
    parser.add_argument("--timeout", type=float, default=180.0, metavar="SECONDS", help="game-time limit (default 180)")
    parser.add_argument("--no-eye", action="store_true", help="do not run the eye (the engine's own state still decides)")
    parser.add_argument("--sign", metavar="KEY", help="sign the record's end with this private key (vdsg keygen); "
                        "check it with `vdsg audit --key PUBLIC`")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    add_engine_arguments(parser)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--interactive", action="store_true", help="read orders from standard input while playing")
    parser.add_argument("--record", metavar="PATH", help="where to write the record (default runs/<timestamp>/record.jsonl)")
    parser.add_argument("--rerun", metavar="PATH", help="also save a Rerun recording (.rrd) of frames, map, route and receipts")
    parser.add_argument("--visible", action="store_true", help="show the engine's window (needs a display)")
    mode = parser.add_mutually_exclusive_group()
    mode.add_argument("--quiet", action="store_true", help="print only the summary")
    mode.add_argument("--json", action="store_true", help="print events as JSON lines")


def config_from(args: argparse.Namespace, seed: int | None = None) -> RunConfig:
    """The RunConfig of the command line; a time limit that is not a positive number of seconds,
    or a negative seed, is refused here (one line, exit 2) before any engine starts."""
    if not (math.isfinite(args.timeout) and args.timeout > 0):
        raise VdsgError(f"--timeout must be a positive number of seconds, not `{args.timeout:g}`")
    chosen = args.seed if seed is None else seed
    if chosen < 0:
        raise VdsgError(f"--seed must not be negative, not `{chosen}`")
    if args.resolution is not None and args.engine == "wolf":
        raise VdsgError("--resolution is a DOOM option; the Wolfenstein engine renders Wolf3D's 320x200 view")
    return RunConfig(
        engine=args.engine, iwad=args.iwad, pwads=tuple(args.wad), map=args.map, skill=args.skill,
        resolution=args.resolution or RunConfig.resolution, seed=chosen, timeout_s=args.timeout,
        actor=args.actor, orders=tuple(args.order), data_dir=args.data, visible=getattr(args, "visible", False),
        eye=not args.no_eye,
    )


def run(args: argparse.Namespace) -> int:
    console = Console("json" if args.json else "quiet" if args.quiet else "text")
    preflight_orders(args.order)
    signer = load_signer(args.sign) if args.sign else None
    record_path = Path(args.record) if args.record else default_path()
    if args.rerun:
        check_writable(Path(args.rerun))
    built = build_run(config_from(args), record_path=record_path, console=console, signer=signer)
    if args.rerun:
        from vdsg.viewer import attach_rerun

        try:
            attach_rerun(built, Path(args.rerun))
        except BaseException:
            built.close()
            raise
    if args.interactive:
        _read_orders_from_stdin(built.referee)
    previous = signal.signal(signal.SIGTERM, _terminate)
    try:
        summary = built.play()
    finally:
        signal.signal(signal.SIGTERM, previous)
    return EXIT_CODES.get(summary["outcome"], 1)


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


def _read_orders_from_stdin(referee) -> None:
    """A daemon thread: each line typed is submitted; it takes effect at the next decision."""

    def pump() -> None:
        for line in sys.stdin:
            text = line.strip()
            if text:
                referee.submit(text)

    threading.Thread(target=pump, name="orders-from-stdin", daemon=True).start()
