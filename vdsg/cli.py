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
from vdsg.errors import VdsgError, printable

# The order here is the order `vdsg --help` lists them in.
COMMAND_MODULES: tuple[str, ...] = (
    "check_spec",
    "orders",
    "fuzz_orders",
    "play",
    "audit",
    "keygen",
    "bench",
    "compare",
    "calibrate",
    "view",
    "report",
)


class _Parser(argparse.ArgumentParser):
    """argparse, but a usage error is one line and exit code 2 (argparse's own code, kept)."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"vdsg: {printable(message)}\n")


def _load_commands(names: Sequence[str] = COMMAND_MODULES) -> list:
    modules = []
    for name in names:
        try:
            modules.append(importlib.import_module(f"vdsg.commands.{name}"))
        except ModuleNotFoundError as exc:
            if exc.name != f"vdsg.commands.{name}":
                raise
    return modules


def _named_command(argv: Sequence[str]) -> tuple[str, ...]:
    """The one command module argv names first, when it names one: only it need be imported (each
    imports what its command runs, the engines and Ray among them). Anything else — no command,
    `--help`, `--version`, a name that is no command — loads them all, so help and errors list every
    command as before."""
    if argv and "_" not in argv[0] and argv[0].replace("-", "_") in COMMAND_MODULES:
        return (argv[0].replace("-", "_"),)  # a module's NAME is its file name with - for _
    return COMMAND_MODULES


def build_parser(argv: Sequence[str] | None = None) -> argparse.ArgumentParser:
    parser = _Parser(prog="vdsg", description="Commanded admission control for autonomous agents.")
    parser.add_argument("--version", action="version", version=f"vdsg {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)
    names = COMMAND_MODULES if argv is None else _named_command(argv)
    for module in _load_commands(names):
        command = sub.add_parser(module.NAME, help=module.HELP, description=module.HELP)
        module.add_arguments(command)
        command.set_defaults(_run=module.run)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    parser = build_parser(argv)
    args = parser.parse_args(argv)
    if not getattr(args, "_run", None):
        parser.print_help()
        return 2
    try:
        return int(args._run(args) or 0)
    except VdsgError as exc:
        print(f"vdsg: {printable(exc)}", file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("vdsg: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:
        return 1


if __name__ == "__main__":
    sys.exit(main())
