"""The audit: re-check a record decision by decision against the spec, from what it recorded.

It does not replay the engine (DOOM demos desync when anything changes). For every decision line it
recomputes A(s) from the recorded atoms, the receipts from the recorded orders, A_O(s) or the
fallback, the executed goal from the recorded scores through spec.select, and the mask from the
recorded actuator buttons — and checks each against what the line says. The hash chain catches an
edit anywhere: the line after an edited one no longer carries the edited line's hash. The last
line is checked by its hash, the record's head, which the report gives for comparing with the head
printed when the run ended.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from vdsg.decision import (
    admit,
    choose,
    command_from_json,
    goal_names,
    goals_from_names,
    order_from_json,
    scores_from_json,
)
from vdsg.record import FORMAT, GENESIS, line_hash, read_lines
from vdsg.spec import BOOL, Atoms, Goal, apply_mask, mask_command
from vdsg.spec.buttons import pressed_names


@dataclass
class AuditReport:
    path: str
    lines: int = 0
    decisions: int = 0
    events: int = 0
    first_bad_line: int | None = None  # 1-based
    problem: str | None = None
    has_summary: bool = False
    head: str | None = None  # SHA-256 of the last line, when the chain holds to the end
    notes: list[str] = field(default_factory=list)
    # From the header, for button-level lines: the engine's buttons → the contract buttons they act as.
    acts_as: dict[str, list[str]] | None = field(default=None, repr=False)

    @property
    def passed(self) -> bool:
        return self.first_bad_line is None

    def sentence(self) -> str:
        if not self.passed:
            return f"FAILED at line {self.first_bad_line}: {self.problem}"
        tail = "" if self.has_summary else " (incomplete: the run ended without a summary line)"
        return (f"passed: {self.decisions} decisions and {self.events} events re-checked against the spec{tail}; "
                f"head SHA-256 {self.head} (the last line's: compare it with the one printed when the run ended)")

    def to_json(self) -> dict:
        return {
            "path": self.path, "passed": self.passed, "lines": self.lines, "decisions": self.decisions,
            "events": self.events, "first_bad_line": self.first_bad_line, "problem": self.problem,
            "has_summary": self.has_summary, "head": self.head, "notes": self.notes,
        }


class _Bad(Exception):
    pass


def audit(path: str | Path) -> AuditReport:
    """Audit one record; the report names the first broken line, if any."""
    raw = read_lines(Path(path))
    report = AuditReport(str(path), lines=len(raw))
    prev = GENESIS
    for number, line in enumerate(raw, start=1):
        try:
            try:
                entry = json.loads(line)
            except (json.JSONDecodeError, UnicodeDecodeError):
                raise _Bad("not a JSON object") from None
            if not isinstance(entry, dict):
                raise _Bad("not a JSON object")
            if entry.get("prev") != prev:
                # One edit to line k leaves k's own `prev` intact and breaks the chain at k + 1.
                edited = max(1, number - 1)
                report.first_bad_line = edited
                report.problem = (f"line {edited} was changed after it was written: line {number} does not carry "
                                  f"its SHA-256 (or line {number}'s `prev` was changed, or a line is missing)")
                return report
            _check_entry(entry, number, report)
        except _Bad as bad:
            report.first_bad_line = number
            report.problem = str(bad)
            return report
        except (KeyError, TypeError, ValueError) as exc:
            report.first_bad_line = number
            report.problem = f"malformed line: {exc}"
            return report
        prev = line_hash(line)
    report.head = prev
    return report


def _check_entry(entry: dict[str, Any], number: int, report: AuditReport) -> None:
    kind = entry.get("type")
    if number == 1:
        if kind != "header" or entry.get("format") != FORMAT:
            raise _Bad(f"the first line is not a `{FORMAT}` header")
        if "acts_as" in entry:
            report.acts_as = {str(k): list(v) for k, v in dict(entry["acts_as"]).items()}
        return
    if report.has_summary:
        raise _Bad("a line after the summary")
    if kind == "decision":
        _check_decision(entry)
        report.decisions += 1
    elif kind == "action":
        _check_action(entry, report.acts_as)
        report.decisions += 1
    elif kind in ("intake", "note"):
        report.events += 1
    elif kind == "summary":
        report.has_summary = True
    else:
        raise _Bad(f"unknown line type `{kind}`")


def _check_decision(d: dict[str, Any]) -> None:
    atoms = Atoms.from_json(d["atoms"])
    orders = [order_from_json(o) for o in d["orders"]]
    admission = admit(atoms, orders)
    if goals_from_names(d["A"]) != admission.admissible:
        raise _Bad(f"A(s) recorded as {d['A']} but the atoms give {goal_names(admission.admissible)}")
    recorded = [(r["order"], r["status"], r.get("reason")) for r in d["receipts"]]
    expected = [(r.order, r.status.value, r.reason) for r in admission.receipts]
    if recorded != expected:
        raise _Bad(f"receipts recorded as {recorded} but the preconditions give {expected}")
    domain = goals_from_names(d["A_O"])
    if not domain <= admission.admissible:
        raise _Bad("A_O(s) is not inside A(s)")
    if domain != admission.domain or bool(d["met"]) != admission.met:
        raise _Bad(f"A_O(s) recorded as {d['A_O']} but the spec gives {goal_names(admission.domain)}")
    goal = Goal[d["goal"]]
    if goal not in domain:
        raise _Bad(f"the executed goal {goal.name} is outside the domain {d['A_O']}")
    if choose(admission, scores_from_json(d["scores"])) != goal:
        raise _Bad(f"the executed goal {goal.name} is not what spec.select picks from the recorded scores")
    buttons = command_from_json(d["buttons"])
    masked = mask_command(buttons, atoms, orders)
    if pressed_names(masked.pressed) != list(d["masked"]["pressed"]) or masked.turn_deg != d["masked"]["turn_deg"]:
        raise _Bad(f"buttons after the mask recorded as {d['masked']} but the mask gives {pressed_names(masked.pressed)}")
    final = apply_mask(BOOL, buttons.pressed, atoms, orders)
    leaked = [name for name, on, gone in zip(pressed_names(tuple([True] * len(final))), final, admission.removed) if on and gone]
    if leaked:  # INVARIANT: l_final_mask — cannot happen when the line above holds
        raise _Bad(f"removed buttons reached the engine: {leaked}")


def _check_action(d: dict[str, Any], acts_as: dict[str, list[str]] | None) -> None:
    """A button-level step: receipts and A(s) from the atoms, the mask from the requested buttons,
    and every engine button sent acting only as contract buttons the mask left pressed."""
    if acts_as is None:
        raise _Bad("a button-level line in a record whose header has no `acts_as` table")
    atoms = Atoms.from_json(d["atoms"])
    orders = [order_from_json(o) for o in d["orders"]]
    admission = admit(atoms, orders)
    if goals_from_names(d["A"]) != admission.admissible:
        raise _Bad(f"A(s) recorded as {d['A']} but the atoms give {goal_names(admission.admissible)}")
    recorded = [(r["order"], r["status"], r.get("reason")) for r in d["receipts"]]
    expected = [(r.order, r.status.value, r.reason) for r in admission.receipts]
    if recorded != expected:
        raise _Bad(f"receipts recorded as {recorded} but the preconditions give {expected}")
    if list(d["removed"]) != pressed_names(admission.removed):
        raise _Bad(f"removed buttons recorded as {d['removed']} but the orders give {pressed_names(admission.removed)}")
    masked = mask_command(command_from_json(d["buttons"]), atoms, orders)
    if pressed_names(masked.pressed) != list(d["masked"]["pressed"]):
        raise _Bad(f"buttons after the mask recorded as {d['masked']} but the mask gives {pressed_names(masked.pressed)}")
    unknown = [b for b in d["sent"] if b not in acts_as]
    if unknown:
        raise _Bad(f"sent button `{unknown[0]}` is not in the header's `acts_as` table")
    sent_as = sorted({c for b in d["sent"] for c in acts_as[b]})
    if sent_as != sorted(d["sent_as"]):
        raise _Bad(f"the sent buttons act as {sent_as}, not {sorted(d['sent_as'])} as recorded")
    allowed = set(pressed_names(masked.pressed))
    leaked = [c for c in sent_as if c not in allowed]
    if leaked:
        raise _Bad(f"buttons the mask did not leave reached the engine: {leaked}")
