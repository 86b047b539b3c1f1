"""One lane per engine: how that engine's situation report, navigator and senses are wired together.

A lane is the only place that knows which engine-specific parts go with which engine; everything it
returns is used through engine-neutral protocols (Situation, Steering, EscapeControl, Sense).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from vdsg.referee import Hooks


@dataclass
class Lane:
    situation: Any
    router: Any = None
    escape: Any = None
    senses: tuple = ()
    header: dict = field(default_factory=dict)
    hooks: Hooks = field(default_factory=Hooks)
    extras: dict = field(default_factory=dict)
