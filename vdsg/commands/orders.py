"""`vdsg orders "TEXT" ...`: what each clause of an order means, or why the phrase is refused.

Phrases are taken in a row into one set of standing orders, as during play, so a later phrase can
be excluded by an earlier one or cancel it. Exit 0 when every phrase is accepted; at the first
refusal, the refusal is one line on stderr and the exit code is 2 (nothing after it is taken).
"""

from __future__ import annotations

import argparse
import json
from typing import Any

from vdsg.errors import VdsgError
from vdsg.intake import Action, Clause, IntakeResult, StandingOrders, compile_clause, explain
from vdsg.spec import BOOL, Atoms, applicable, members, narrow, receipt

NAME = "orders"
HELP = "explain what an order phrase means (goals, buttons, weapon, precondition) or why it is refused"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("phrases", nargs="+", metavar="TEXT", help='an order phrase, e.g. "only use the shotgun"')
    parser.add_argument("--json", action="store_true", help="one JSON document on stdout")
    parser.add_argument(
        "--atoms",
        metavar="JSON",
        help='also show receipts and A_O(s) in one situation, e.g. \'{"enemy_in_view": true, '
        '"health_in_view": false, "resupply_on_radar": false, "ground_behind": true, '
        '"carried": ["pistol"], "in_hand": "pistol"}\'',
    )


def run(args: argparse.Namespace) -> int:
    atoms = _situation(args.atoms) if args.atoms else None
    standing = StandingOrders()
    reports: list[dict[str, Any]] = []
    refused = None
    for text in args.phrases:
        result = standing.intake(text)
        reports.append(_report(result))
        if not args.json:
            _print_report(result)
        if result.refusal is not None:
            refused = result.refusal
            break
    situation = _situation_report(standing, atoms) if atoms is not None else None
    if args.json:
        document = {"phrases": reports, "standing": [e.to_json() for e in standing.entries]}
        if situation is not None:
            document["situation"] = situation
        print(json.dumps(document, indent=2))
    else:
        print("standing orders: " + (", ".join(e.label() for e in standing.entries) or "none"))
        if situation is not None:
            _print_situation(situation)
    if refused is not None:
        raise refused
    return 0


# --- one phrase --------------------------------------------------------------------------------


def _clause_json(clause: Clause) -> dict[str, Any]:
    base: dict[str, Any] = {"text": clause.text, "column": clause.column, "action": clause.action.value}
    if clause.action == Action.CANCEL_ALL:
        return base
    meaning = explain(compile_clause(clause))
    if clause.action == Action.CANCEL:
        return {**base, "cancels": meaning.canonical}
    return {**base, **meaning.to_json()}


def _report(result: IntakeResult) -> dict[str, Any]:
    clauses = [] if result.phrase is None else [_clause_json(c) for c in result.phrase.clauses]
    return {"clauses": clauses, "result": result.to_json()}


def _print_report(result: IntakeResult) -> None:
    print(f"`{result.text}`")
    for clause in () if result.phrase is None else result.phrase.clauses:
        if clause.action == Action.CANCEL_ALL:
            print(f"  `{clause.text}` (column {clause.column}): withdraws every standing order")
            continue
        meaning = explain(compile_clause(clause))
        if clause.action == Action.CANCEL:
            print(f"  `{clause.text}` (column {clause.column}): withdraws `{meaning.canonical}`")
            continue
        print(f"  `{clause.text}` (column {clause.column}) means `{meaning.canonical}`")
        for line in meaning.lines():
            print(f"    {line}")
    if result.refusal is not None:
        print(f"  refused ({result.refusal.cause.value}); the reason is on stderr")
        return
    for line in result.sentences():
        print(f"  {line}")


# --- one situation -----------------------------------------------------------------------------


def _situation(text: str) -> Atoms:
    try:
        return Atoms.from_json(json.loads(text))
    except (ValueError, TypeError) as exc:
        raise VdsgError(f"bad --atoms `{text}`: {exc}") from None


def _situation_report(standing: StandingOrders, atoms: Atoms) -> dict[str, Any]:
    def names(mask: tuple) -> list[str]:
        return [g.name for g in sorted(members(mask))]

    return {
        "atoms": atoms.to_json(),
        "applicable": names(applicable(BOOL, atoms)),
        "narrowed": names(narrow(BOOL, atoms, standing.orders)),
        "receipts": [{"id": e.id, **receipt(e.order, atoms).to_json()} for e in standing.entries],
    }


def _print_situation(report: dict[str, Any]) -> None:
    print(f"in the situation {json.dumps(report['atoms'])}:")
    print(f"  A(s): {', '.join(report['applicable'])}")
    print(f"  A_O(s): {', '.join(report['narrowed'])}")
    for r in report["receipts"]:
        reason = f": {r['reason']}" if r["reason"] else ""
        print(f"  #{r['id']} `{r['order']}` {r['status']}{reason}")
