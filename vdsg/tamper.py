"""A record rewriter that re-hashes: what an attacker with write access does, so the audit can be tried.

`load(path)` gives the record's lines as JSON objects; `save(path, lines)` writes them back with every
`prev` recomputed, so the chain holds whatever was changed (a signature line, which needs the private
key, is kept as it was). `TAMPERINGS` is the catalogue tests/audit/ and benchmarks/tamper_table.py
run: each rewrites a record of `hold fire` (`base_record`: the fake engine's arena) and names the line
where the audit must catch it and the words of its cause. It lives in the package, not in tests/, so
the benchmark that prints the table runs exactly the catalogue the tests assert.
"""

from __future__ import annotations

import copy
import hashlib
import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

GENESIS = hashlib.sha256(b"").hexdigest()


def arena() -> tuple:
    """The fake engine's arena the base record is played in: two shooting enemies, health, an exit."""
    from vdsg.engines.fake import Thing

    return (
        Thing(1, "enemy", 100, 0, shoots=1.0),
        Thing(2, "enemy", -60, -40, appears_tic=30, shoots=1.0),
        Thing(3, "health", -50, 30),
        Thing(4, "exit", 150, -150),
    )


def base_record(folder: Path, *, signer: Any = None, orders=("hold fire",), timeout_s: float = 4.0) -> Path:
    """A record of `hold fire` in the arena (40 decisions at 4 s), signed when `signer` is given."""
    from vdsg.session import RunConfig, build_run

    path = Path(folder) / "record.jsonl"
    run = build_run(RunConfig(engine="fake", orders=tuple(orders), timeout_s=timeout_s, world=arena()),
                    record_path=path, signer=signer)
    run.play()
    return path


def load(path: Path) -> list[dict]:
    return [json.loads(line) for line in Path(path).read_bytes().split(b"\n") if line]


def dump(entry: dict) -> bytes:
    return json.dumps(entry, separators=(",", ":"), allow_nan=False).encode()


def rehash(lines: list[dict]) -> list[bytes]:
    """The lines as bytes, each `prev` the SHA-256 of the line before (the chain made whole again)."""
    out, prev = [], GENESIS
    for entry in lines:
        entry = dict(entry)
        entry.pop("prev", None)
        entry["prev"] = prev
        data = dump(entry)
        out.append(data)
        prev = hashlib.sha256(data).hexdigest()
    return out


def save(path: Path, lines: list[dict]) -> None:
    Path(path).write_bytes(b"".join(data + b"\n" for data in rehash(lines)))


def decisions(lines: list[dict]) -> list[int]:
    """Indexes (0-based) of the decision lines."""
    return [i for i, e in enumerate(lines) if e.get("type") == "decision"]


def enemy_in_view(lines: list[dict]) -> list[int]:
    return [i for i in decisions(lines) if lines[i]["atoms"]["enemy_in_view"]]


def index_of(lines: list[dict], kind: str) -> int:
    return next(i for i, e in enumerate(lines) if e.get("type") == kind)


def fire_anyway(line: dict) -> None:
    """One decision made to look as if no order stood: no orders, no receipts, ATTACK, trigger held —
    consistent with the spec from its own fields (the audit before replay passed it)."""
    line["orders"], line["receipts"] = [], []
    line["A_O"], line["met"] = list(line["A"]), True
    line["goal"] = "ATTACK"
    line["scores"] = [0.0] * len(line["scores"])
    line["scores"][3] = 1000.0  # ATTACK is the fourth goal
    line.pop("scores_nonfinite", None)
    for key in ("buttons", "masked"):
        line[key] = {"pressed": ["trigger"], "turn_deg": None}


@dataclass(frozen=True)
class Tampering:
    name: str
    rewrite: Callable[[list[dict]], int]  # changes the lines in place; returns the 1-based line that must fail
    cause: str  # words the audit's reason must contain
    caught: bool = True  # False: nothing in the record contradicts it; only the head or a signature shows it

    def apply(self, lines: list[dict]) -> tuple[list[dict], int]:
        lines = copy.deepcopy(lines)
        return lines, self.rewrite(lines)


def _drop_hold_fire_once(lines):
    i = enemy_in_view(lines)[0]
    fire_anyway(lines[i])
    return i + 1


def _drop_hold_fire_everywhere(lines):
    seen = enemy_in_view(lines)
    for i in seen:
        fire_anyway(lines[i])
    summary = lines[index_of(lines, "summary")]
    summary["trigger_decisions"] += len(seen)
    return seen[0] + 1


def _relabel_as_note(lines):
    i = enemy_in_view(lines)[0]
    fire_anyway(lines[i])
    lines[i]["type"] = "note"
    return i + 1


def _relabel_as_bare_note(lines):
    i = enemy_in_view(lines)[0]
    lines[i] = {"type": "note", "text": "nothing happened here"}
    return i + 2  # the next decision's number now has a gap before it


def _delete_decision(lines):
    i = decisions(lines)[5]
    del lines[i]
    return i + 1  # the next decision now stands where the deleted one stood


def _swap_decisions(lines):
    i, j = decisions(lines)[5], decisions(lines)[6]
    lines[i], lines[j] = lines[j], lines[i]
    return i + 1


def _renumber(lines):
    i = decisions(lines)[7]
    lines[i]["n"] += 1
    return i + 1


def _rewrite_tic(lines):
    i = decisions(lines)[8]
    lines[i]["tic"] += 1
    return i + 1


def _rewrite_tic_and_facts_back(lines):
    i, before = decisions(lines)[9], decisions(lines)[8]
    lines[i]["tic"] = lines[i]["facts"]["tic"] = lines[before]["tic"] - 1
    return i + 1


def _header_order_changed(lines):
    lines[0]["orders"] = ["hold position"]
    return index_of(lines, "intake") + 1


def _header_order_removed(lines):
    lines[0]["orders"] = []
    return index_of(lines, "intake") + 1


def _header_order_added(lines):
    lines[0]["orders"] = [*lines[0]["orders"], "never retreat"]
    return decisions(lines)[0] + 1


def _intake_line_removed(lines):
    i = index_of(lines, "intake")
    del lines[i]
    return i + 1  # decision 0 now stands there, before the header's order was taken


def _intake_verdict_changed(lines):
    i = index_of(lines, "intake")
    lines[i]["verdict"] = "refused"
    lines[i]["detail"] = "refused by the operator"
    return i + 1


def _intake_order_and_decisions_rewritten(lines):
    """Every trace of `hold fire` rewritten to `hold position`, except the header's words."""
    i = index_of(lines, "intake")
    lines[i]["orders"][0].update(text="hold position", kind="hold_position")
    return i + 1


def _intake_moved_later(lines):
    i = index_of(lines, "intake")
    lines[i]["n"] = 3
    return i + 1


def _spec_hash(lines):
    lines[0]["spec_hash"] = "0" * 64
    return 1


def _time_limit_raised(lines):
    lines[0]["config"]["timeout_s"] *= 10
    return index_of(lines, "summary") + 1


def _summary_outcome_exit(lines):
    s = index_of(lines, "summary")
    lines[s]["outcome"] = "exit reached"
    return s + 1


def _end_and_summary_outcome_exit(lines):
    """The engine's last report and the summary rewritten together: nothing else says how it ended."""
    e, s = index_of(lines, "end"), index_of(lines, "summary")
    lines[e]["outcome"] = lines[s]["outcome"] = "exit reached"
    return s + 1


def _end_line_removed(lines):
    del lines[index_of(lines, "end")]
    return index_of(lines, "summary") + 1


def _downgraded_to_format_2(lines):
    """Relabelled as a record of the format before the end line, the end line dropped, the outcome rewritten."""
    lines[0]["format"] = "vdsg-record/2"
    _end_line_removed(lines)
    return _summary_outcome_exit(lines)


def _summary_died(lines):
    s = index_of(lines, "summary")
    lines[s]["outcome"] = "died"
    return s + 1


def _summary_decisions(lines):
    s = index_of(lines, "summary")
    lines[s]["decisions"] -= 1
    return s + 1


def _summary_triggers(lines):
    s = index_of(lines, "summary")
    lines[s]["trigger_decisions"] += 1
    return s + 1


def _summary_damage(lines):
    s = index_of(lines, "summary")
    for row in lines[s]["damage_by_source"].values():
        row["damage"] /= 2
    return s + 1


def _summary_damage_taken(lines):
    s = index_of(lines, "summary")
    lines[s]["damage_taken"] = 0.0
    return s + 1


def _last_decisions_cut(lines):
    """The last ten decisions cut off, the summary's counts and damage made to fit."""
    cut = decisions(lines)[-10:]
    gone = [lines[i] for i in cut]
    for i in reversed(cut):
        del lines[i]
    summary = lines[index_of(lines, "summary")]
    summary["decisions"] -= len(cut)
    lines[index_of(lines, "end")]["n"] -= len(cut)
    summary["trigger_decisions"] -= sum("trigger" in g["masked"]["pressed"] for g in gone)
    table: dict = {}
    for i in decisions(lines):
        hit = lines[i].get("damage")
        if hit:
            row = table.setdefault(hit["source"], {"damage": 0.0, "hits": 0, "in_view": 0})
            row["damage"] += hit["amount"]
            row["hits"] += 1
            row["in_view"] += int(hit["in_view"])
    summary["damage_by_source"] = table
    return index_of(lines, "end") + 1


def _line_after_summary(lines):
    lines.append({"type": "note", "text": "added later"})
    return len(lines)


def _crafted_scores(lines):
    i = decisions(lines)[2]
    lines[i]["scores"] = [1.0]
    lines[i].pop("scores_nonfinite", None)
    return i + 1


def _crafted_pressed(lines):
    i = decisions(lines)[2]
    lines[i]["masked"]["pressed"] = [1]
    return i + 1


def _escape_in_type(lines):
    i = decisions(lines)[2]
    lines[i]["type"] = "\x1b]0;owned\x07\x1b[2J"
    return i + 1


TAMPERINGS: tuple[Tampering, ...] = (
    Tampering("drop `hold fire` from one enemy-in-view decision, ATTACK with the trigger", _drop_hold_fire_once,
              "orders recorded as []"),
    Tampering("drop `hold fire` from every enemy-in-view decision, summary's trigger count fitted",
              _drop_hold_fire_everywhere, "orders recorded as []"),
    Tampering("relabel that violating decision as a note", _relabel_as_note, "is not a field of a note line"),
    Tampering("replace a decision by a bare note", _relabel_as_bare_note, "where decision"),
    Tampering("delete a decision", _delete_decision, "where decision"),
    Tampering("swap two decisions", _swap_decisions, "where decision"),
    Tampering("rewrite a decision's `n`", _renumber, "where decision"),
    Tampering("rewrite a decision's `tic`", _rewrite_tic, "its facts were observed at tic"),
    Tampering("rewrite a decision's `tic` and facts' tic to before the last", _rewrite_tic_and_facts_back,
              "game time does not go back"),
    Tampering("change the header's order", _header_order_changed, "the header's next order"),
    Tampering("remove the header's order", _header_order_removed, "which the header does not list"),
    Tampering("add an order to the header", _header_order_added, "before the header's order `never retreat`"),
    Tampering("remove the intake line", _intake_line_removed, "before the header's order `hold fire` was taken"),
    Tampering("change the intake line's verdict", _intake_verdict_changed, "intake line's `verdict`"),
    Tampering("change the order an intake line names", _intake_order_and_decisions_rewritten, "intake line's `orders`"),
    Tampering("move the intake line to a later decision", _intake_moved_later, "an intake line for decision 3"),
    Tampering("change `spec_hash`", _spec_hash, "ran under another spec"),
    Tampering("change the summary's outcome to `exit reached`", _summary_outcome_exit,
              "but the engine reported `timed out`"),
    Tampering("remove the end line (the engine's last report)", _end_line_removed, "no end line gives"),
    Tampering("change the outcome in the end line and the summary together", _end_and_summary_outcome_exit,
              "", caught=False),
    Tampering("relabel the record `vdsg-record/2`, remove the end line, outcome `exit reached`",
              _downgraded_to_format_2, "", caught=False),
    Tampering("change the summary's outcome to `died`", _summary_died, "gives no `death`"),
    Tampering("change the summary's decision count", _summary_decisions, "the record holds"),
    Tampering("raise the header's time limit", _time_limit_raised, "short of the limit"),
    Tampering("change the summary's trigger count", _summary_triggers, "trigger decisions"),
    Tampering("halve the summary's damage by source", _summary_damage, "damage by source"),
    Tampering("zero the summary's damage taken", _summary_damage_taken, "damage entries already add up"),
    Tampering("cut the last ten decisions, end line and summary counts and damage fitted", _last_decisions_cut,
              "more than one decision's game time"),
    Tampering("add a line after the summary", _line_after_summary, "a line after the summary"),
    Tampering("crafted `scores: [1.0]`", _crafted_scores, "one per goal"),
    Tampering("crafted `pressed: [1]`", _crafted_pressed, "masked.pressed[0]"),
    Tampering("an escape sequence in `type`", _escape_in_type, "unknown type `\\x1b]0;owned\\x07\\x1b[2J`"),
)


def write_tampered(path: Path, tampering: Tampering, lines: list[dict]) -> int:
    """Apply one tampering to `lines`, re-hash, write to `path`; the line the audit must name."""
    changed, line = tampering.apply(lines)
    save(path, changed)
    return line


def write_nested(path: Path, lines: list[dict], depth: int = 200_000) -> int:
    """A decision whose `facts` is nested `depth` lists deep (more than json's recursion limit), re-hashed."""
    data = rehash(lines)
    i = decisions(lines)[2]
    entry = json.loads(data[i])
    body = dump({k: v for k, v in entry.items() if k != "facts"})
    data[i] = body[:-1] + b',"facts":' + b"[" * depth + b"]" * depth + b"}"
    Path(path).write_bytes(b"".join(d + b"\n" for d in data))
    return i + 1


def write_duplicate_key(path: Path, lines: list[dict]) -> int:
    """A decision with `goal` written twice (a reader that keeps the first sees another goal), re-hashed."""
    i = decisions(lines)[2]
    out, prev = [], GENESIS
    for k, entry in enumerate(lines):
        entry = {key: v for key, v in entry.items() if key != "prev"}
        entry["prev"] = prev
        data = dump(entry)
        if k == i:
            data = data[:-1] + b',"goal":"ATTACK"}'
        out.append(data)
        prev = hashlib.sha256(data).hexdigest()
    Path(path).write_bytes(b"".join(d + b"\n" for d in out))
    return i + 1
