"""grammar/VOCABULARY.md is the grammar: every phrase it lists means what its row says, every word of
the grammar is listed, and `vdsg orders` explains or refuses every phrase the issue names."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from vdsg.cli import main
from vdsg.intake import UNIVERSE, Action, StandingOrders, compile_clause, explain, parse_phrase
from vdsg.intake.parse import parser
from vdsg.spec import Goal, Weapon, describe, forbid_goal, forbid_weapon, hold_fire, hold_position, only_goal, use_only

VOCABULARY = Path(__file__).resolve().parents[2] / "grammar" / "VOCABULARY.md"
CONSTRUCTORS = {
    "hold_fire": hold_fire,
    "hold_position": hold_position,
    "use_only": use_only,
    "forbid_weapon": forbid_weapon,
    "only_goal": only_goal,
    "forbid_goal": forbid_goal,
}


def table(heading: str) -> list[list[str]]:
    """The body rows of the Markdown table under `## heading`, as lists of cells."""
    section = VOCABULARY.read_text(encoding="utf-8").split(f"## {heading}\n", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in section.splitlines() if line.startswith("|")]
    return [[cell.strip() for cell in row.strip("|").split("|")] for row in rows[2:]]


def phrases(cell: str) -> list[str]:
    return re.findall(r"`([^`]+)`", cell)


WEAPON_WORDS = [(Weapon[phrases(row[1])[0]], word) for row in table("Weapons") for word in phrases(row[2])]
GOAL_BASE = [(Goal[phrases(row[1])[0]], w) for row in table("Goals") for w in phrases(row[2])]
GOAL_ING = [(Goal[phrases(row[1])[0]], w) for row in table("Goals") for w in phrases(row[3])]


def expansions(template: str) -> list[tuple[str, object]]:
    """Each phrase a template row stands for, with the weapon or goal it names."""
    if "WEAPON" in template:
        determiners = [""] if template.startswith("no ") else ["", "the ", "your "]
        return [(template.replace("WEAPON", d + w), weapon) for weapon, w in WEAPON_WORDS for d in determiners]
    if "GOALING" in template:
        return [(template.replace("GOALING", w), goal) for goal, w in GOAL_ING]
    if "GOAL" in template:
        return [(template.replace("GOAL", w), goal) for goal, w in GOAL_BASE]
    return [(template, None)]


def clause_rows() -> list[tuple[str, str, object]]:
    out = []
    for row in table("Clauses"):
        order_cell = row[1]
        for template in phrases(row[0]):
            for text, parameter in expansions(template):
                out.append((text, order_cell, parameter))
    return out


@pytest.mark.parametrize(("text", "order_cell", "parameter"), clause_rows())
def test_every_listed_phrase_means_its_row(text, order_cell, parameter):
    if "CLAUSE" in text:
        for order in UNIVERSE:
            (clause,) = parse_phrase(text.replace("CLAUSE", describe(order))).clauses
            assert clause.action == Action.CANCEL and compile_clause(clause) == order
        return
    (clause,) = parse_phrase(text).clauses
    if order_cell.startswith("withdraws every"):
        assert clause.action == Action.CANCEL_ALL
        return
    constructor = CONSTRUCTORS[phrases(order_cell)[0].split("(")[0]]
    expected = constructor() if parameter is None else constructor(parameter)
    assert clause.action == Action.ORDER and compile_clause(clause) == expected


def grammar_terminals(rule: str) -> dict[str, set[str]]:
    """alias (weapon or goal name) -> the terminals the grammar spells it with."""
    found: dict[str, set[str]] = {}
    for r in parser().rules:
        if r.origin.name == rule:
            found.setdefault(r.alias, set()).add(r.expansion[0].name)
    return found


def token_types(text: str) -> set[str]:
    return {t.type for t in parser().parse(text).scan_values(lambda v: hasattr(v, "type"))}


def test_every_weapon_word_of_the_grammar_is_listed():
    listed: dict[str, set[str]] = {}
    for weapon, word in WEAPON_WORDS:
        listed.setdefault(weapon.name.lower(), set()).update(
            t for t in token_types(f"only use {word}") if t.startswith("W_")
        )
    assert listed == grammar_terminals("weapon")


def test_every_goal_word_of_the_grammar_is_listed():
    base: dict[str, set[str]] = {}
    for goal, word in GOAL_BASE:
        base.setdefault(goal.name.lower(), set()).update(t for t in token_types(f"never {word}") if t.startswith("G_"))
    ing: dict[str, set[str]] = {}
    for goal, word in GOAL_ING:
        ing.setdefault(goal.name.lower(), set()).update(t for t in token_types(f"stop {word}") if t.startswith("GI_"))
    assert base == grammar_terminals("goal")
    assert ing == grammar_terminals("goal_ing")


def test_the_spec_s_own_phrase_for_every_order_reads_back_as_that_order():
    # Receipts and refusals quote describe(order); the operator can type it back.
    for order in UNIVERSE:
        assert [compile_clause(c) for c in parse_phrase(describe(order)).clauses] == [order]


# --- every phrase the issue lists --------------------------------------------------------------

ISSUE_ACCEPTED = [
    "hold fire", "don't fire", "never shoot", "stop shooting", "cease fire",
    "only use the shotgun", "use only the shotgun", "shotgun only", "the shotgun only",
    "don't use the shotgun", "never use the shotgun", "no shotgun",
    "hold position", "don't move", "stand still", "stay put",
    "don't retreat", "never fall back", "only back off", "stop retreating",
    "don't explore", "only explore", "stop exploring",
    "never search", "only look around", "stop searching",
    "don't attack", "never engage", "only fight", "stop attacking",
    "don't heal", "only pick up health", "never get health", "stop healing",
    "don't resupply", "only pick up ammo", "never get ammo", "stop resupplying",
    "don't dodge", "never evade", "only dodge", "stop dodging",
    "no fist", "no fists", "no punch", "no chainsaw", "no pistol", "no handgun", "no super shotgun",
    "no double-barrelled shotgun", "no ssg", "no chaingun", "no minigun", "no rocket launcher", "no rockets",
    "no launcher", "no plasma rifle", "no plasma gun", "no plasma", "no BFG", "no bfg9000",
    "only use the knife", "only use the pistol", "only use the machine gun", "only use the mp40",
    "only use the chaingun", "only use the gatling",
    "Hold   FIRE;  only use THE shotgun and never retreat",
    "cancel all", "cancel all orders", "cancel everything",
]  # fmt: skip
ISSUE_REFUSED = [
    ("only use the shotgun, don't use the shotgun", "contradictory"),
    ("only attack, never attack", "contradictory"),
    ("donotattack", "unparseable at column 1"),
    ("holdfire", "unparseable at column 1"),
    ("don't fire unless fired upon", "unparseable at column 12"),
    ("don't dance", "unparseable at column 7"),
    ("cancel hold fire", "nothing to cancel"),
]


@pytest.mark.parametrize("text", ISSUE_ACCEPTED)
def test_vdsg_orders_explains_every_phrase_of_the_issue(text, capsys):
    assert main(["orders", text]) == 0
    out = capsys.readouterr().out
    for clause in parse_phrase(text).clauses:
        if clause.action == Action.ORDER:
            meaning = explain(compile_clause(clause))
            assert f"means `{meaning.canonical}`" in out
            assert all(line in out for line in meaning.lines())


@pytest.mark.parametrize(("text", "cause"), ISSUE_REFUSED)
def test_vdsg_orders_refuses_every_refused_phrase_of_the_issue(text, cause, capsys):
    assert main(["orders", text]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith(f"vdsg: {cause}")


def test_cancel_of_a_standing_order_is_explained(capsys):
    assert main(["orders", "hold fire", "cancel hold fire"]) == 0
    assert "cancelled #1 `hold fire`" in capsys.readouterr().out
    assert StandingOrders().intake("cancel all").ok
