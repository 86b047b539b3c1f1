"""vdsg: commanded admission control for autonomous agents (read README.md, then docs/design.md).

The public surface, all importable from here:

    from vdsg import RunConfig, build_run, Console, audit

    run = build_run(RunConfig(engine="fake", orders=("hold fire",)), record_path=None, console=Console("quiet"))
    summary = run.play()

Every name below is a re-export of the module that defines it; nothing is defined here. The
import of `vdsg` itself stays light: each name is imported the first time it is asked for (module
`__getattr__`), so `import vdsg` starts neither ViZDoom nor Z3.
"""

from __future__ import annotations

import importlib
import sys
import types
from typing import TYPE_CHECKING, Any

__version__ = "0.1.0"

# name -> the module that defines it
_EXPORTS: dict[str, str] = {
    # building and playing a run
    "RunConfig": "vdsg.session",
    "Run": "vdsg.session",
    "build_run": "vdsg.session",
    "build_engine": "vdsg.session",
    "Referee": "vdsg.referee",
    "Hooks": "vdsg.referee",
    "StageTimer": "vdsg.referee",
    "Console": "vdsg.console",
    # actors
    "Actor": "vdsg.actors.base",
    "Proposal": "vdsg.actors.base",
    "RuleActor": "vdsg.actors.rules",
    "RandomActor": "vdsg.actors.baseline",
    # what an actor and a situation report see
    "Facts": "vdsg.facts",
    "Goal": "vdsg.spec",
    "GOALS": "vdsg.spec",
    "Weapon": "vdsg.spec",
    "Button": "vdsg.spec",
    "Order": "vdsg.spec",
    # engines
    "Engine": "vdsg.engines.base",
    "Units": "vdsg.engines.base",
    "Observation": "vdsg.engines.base",
    "Outcome": "vdsg.engines.base",
    "Pose": "vdsg.engines.base",
    "check_engine": "vdsg.engines.conformance",
    "ConformanceError": "vdsg.engines.conformance",
    "FakeEngine": "vdsg.engines.fake",
    "FakeDetail": "vdsg.engines.fake",
    "Thing": "vdsg.engines.fake",
    "FAKE_UNITS": "vdsg.engines.fake",
    # a Gymnasium learner at the button level, under the orders (ViZDoom's own environments)
    "UnderOrders": "vdsg.doom.gymnasium_wrapper",
    "make_under_orders": "vdsg.doom.gymnasium_wrapper",
    # the record and its audit
    "RecordWriter": "vdsg.record",
    "default_path": "vdsg.record",
    "audit": "vdsg.audit",
    "AuditReport": "vdsg.audit",
    "DecisionLine": "vdsg.record_lines",
    "ActionLine": "vdsg.record_lines",
    "HeaderLine": "vdsg.record_lines",
    "IntakeLine": "vdsg.record_lines",
    "NoteLine": "vdsg.record_lines",
    "SummaryLine": "vdsg.record_lines",
    "SignatureLine": "vdsg.record_lines",
    "LineError": "vdsg.record_lines",
    "parse_line": "vdsg.record_lines",
    # the evidence memory (an actor that learns, bounded by the same contract)
    "EvidenceMemory": "vdsg.actors.memory",
    "MemoryActor": "vdsg.actors.memory",
    # errors
    "VdsgError": "vdsg.errors",
    "EngineError": "vdsg.errors",
    "IntakeError": "vdsg.errors",
    "RecordError": "vdsg.errors",
    "ActorError": "vdsg.errors",
    "WadError": "vdsg.errors",
    "MapFormatError": "vdsg.errors",
}

__all__ = ["__version__", *_EXPORTS]


def __getattr__(name: str) -> Any:
    module = _EXPORTS.get(name)
    if module is None:
        raise AttributeError(f"module `vdsg` has no attribute `{name}`")
    value = getattr(importlib.import_module(module), name)
    globals()[name] = value  # the next look-up is an ordinary attribute
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(_EXPORTS))


class _Package(types.ModuleType):
    """`vdsg.audit` is the public function, though a submodule of that name exists: importing the
    submodule (which sets the package's attribute to it) leaves the function in place."""

    def __setattr__(self, name: str, value: Any) -> None:
        if isinstance(value, types.ModuleType) and _EXPORTS.get(name) == f"vdsg.{name}":
            self.__dict__.pop(name, None)  # the next look-up goes through __getattr__: the function
            return
        super().__setattr__(name, value)


sys.modules[__name__].__class__ = _Package


if TYPE_CHECKING:  # for type checkers and editors: the same names, imported eagerly
    from vdsg.actors.base import Actor, Proposal
    from vdsg.actors.baseline import RandomActor
    from vdsg.actors.rules import RuleActor
    from vdsg.audit import AuditReport, audit
    from vdsg.console import Console
    from vdsg.engines.base import Engine, Observation, Outcome, Pose, Units
    from vdsg.engines.conformance import ConformanceError, check_engine
    from vdsg.engines.fake import FAKE_UNITS, FakeDetail, FakeEngine, Thing
    from vdsg.errors import ActorError, EngineError, IntakeError, MapFormatError, RecordError, VdsgError, WadError
    from vdsg.facts import Facts
    from vdsg.actors.memory import EvidenceMemory, MemoryActor
    from vdsg.record import RecordWriter, default_path
    from vdsg.record_lines import (
        ActionLine, DecisionLine, HeaderLine, IntakeLine, LineError, NoteLine, SignatureLine, SummaryLine, parse_line,
    )
    from vdsg.referee import Hooks, Referee, StageTimer
    from vdsg.session import Run, RunConfig, build_engine, build_run
    from vdsg.spec import GOALS, Button, Goal, Order, Weapon
