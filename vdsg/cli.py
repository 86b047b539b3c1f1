"""The `vdsg` console script: one parser, one subcommand per module in vdsg/commands/.

Every subcommand module exposes `NAME`, `HELP`, `add_arguments(parser)` and `run(args) -> int`.
A VdsgError anywhere becomes one line on stderr and exit code 2 (never a traceback); Ctrl-C is
exit code 130 after the subcommand has had its chance to close what it opened.
"""

from __future__ import annotations

import argparse
import importlib
import sys
from typing import Sequence

from vdsg import __version__
from vdsg.errors import VdsgError

# The order here is the order `vdsg --help` lists them in.
COMMAND_MODULES: tuple[str, ...] = (
    "check_spec",
    "orders",
    "fuzz_orders",
    "play",
    "audit",
    "keygen",
    "bench",
    "calibrate",
    "view",
    "report",
)


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line and exit code 2 (argparse's own code, kept)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"vdsg: {message}\n")


def _load_commands() -> list:
    modules = []
    for name in COMMAND_MODULES:
        try:
            modules.append(importlib.import_module(f"vdsg.commands.{name}"))
        except ModuleNotFoundError as exc:
            if exc.name != f"vdsg.commands.{name}":
                raise
    return modules


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="vdsg", description="Commanded admission control for autonomous agents.")
    parser.add_argument("--version", action="version", version=f"vdsg {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    for module in _load_commands():
        command = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(command)
        command.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except VdsgError as exc:
        print(f"vdsg: {exc}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("vdsg: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 1


if __name__ == "__main__":
    sys.exit(main())
