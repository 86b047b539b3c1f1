"""Fuzzing with meaning: the in-process fuzzer checks that canonical texts read back, and phrases
generated from the grammar are checked against an oracle of what each clause removes, written
here from the words alone, apart from the compiler."""

from __future__ import annotations

import json
import re

import pytest
from hypothesis import given, settings

from vdsg.cli import main
from vdsg.intake import Action, compile_clause, parse_phrase
from vdsg.intake import fuzz
from vdsg.intake.fuzz import FuzzViolation, check_phrase, run_phrases, valid_clauses
from vdsg.intake.standing import StandingOrders
from vdsg.spec import BOOL, GOALS, Atoms, Button, Goal, Weapon, permits, removes

# --- the oracle: words -> what the clause does, with no use of the grammar or the compiler ------

NEGATION = re.compile(r"^(don['’]?t|dont|do +not|never|stop|no)\b", re.I)
ONLY = re.compile(r"\bonly\b", re.I)
FIRE = re.compile(r"\b(fire|shoot|firing|shooting|cease-?fire)\b", re.I)
STAY = re.compile(r"\b(position|ground|still|put|move|moving)\b", re.I)
# Longest names first, so `super shotgun` is not read as `shotgun` nor `chain gun` as `chainsaw`.
WEAPON_WORDS: list[tuple[str, Weapon]] = [
    (r"double(-| +)barrel(l?ed)? +shotgun", Weapon.SUPER_SHOTGUN), (r"super +shotgun", Weapon.SUPER_SHOTGUN),
    (r"ssg", Weapon.SUPER_SHOTGUN), (r"rocket +launcher", Weapon.ROCKET_LAUNCHER), (r"rockets", Weapon.ROCKET_LAUNCHER),
    (r"launcher", Weapon.ROCKET_LAUNCHER), (r"plasma( +(rifle|gun))?", Weapon.PLASMA_RIFLE),
    (r"bfg((( +)|-)?9000)?", Weapon.BFG), (r"machine(-| +)gun", Weapon.MACHINE_GUN), (r"mp-?40", Weapon.MACHINE_GUN),
    (r"chain *saw", Weapon.CHAINSAW), (r"chain *gun|minigun|gatling( +gun)?", Weapon.CHAINGUN),
    (r"shotgun", Weapon.SHOTGUN), (r"pistol|handgun", Weapon.PISTOL), (r"fists?|punch", Weapon.FIST),
    (r"knife", Weapon.KNIFE),
]
GOAL_WORDS: list[tuple[str, Goal]] = [
    (r"heal(ing)?|(pick(ing)?|get(ting)?) +up +health|get(ting)? +health", Goal.HEAL),
    (r"dodg(e|ing)|evad(e|ing)", Goal.DODGE),
    (r"retreat(ing)?|fall(ing)? +back|back(ing)? +off", Goal.RETREAT),
    (r"attack(ing)?|engag(e|ing)|fight(ing)?", Goal.ATTACK),
    (r"search(ing)?|look(ing)? +around", Goal.SEARCH),
    (r"resupply(ing)?|(pick(ing)?|get(ting)?) +up +ammo|get(ting)? +ammo", Goal.RESUPPLY),
    (r"explor(e|ing)", Goal.EXPLORE),
]
SLOT = {Weapon.FIST: 1, Weapon.CHAINSAW: 1, Weapon.KNIFE: 1, Weapon.PISTOL: 2, Weapon.SHOTGUN: 3,
        Weapon.SUPER_SHOTGUN: 3, Weapon.MACHINE_GUN: 3, Weapon.CHAINGUN: 4, Weapon.ROCKET_LAUNCHER: 5,
        Weapon.PLASMA_RIFLE: 6, Weapon.BFG: 7}
SELECT = {slot: Button(Button.SELECT_1 + slot - 1) for slot in range(1, 8)}
MOVES = {Button.FORWARD, Button.BACK, Button.STRAFE_LEFT, Button.STRAFE_RIGHT}
STAY_GOALS = {Goal.ATTACK, Goal.SEARCH}  # the goals that need no walking


def _find(table, text):
    for pattern, value in table:
        if re.search(rf"(?<![\w-])(?:{pattern})(?![\w'’-])", text, re.I):
            return value
    return None


def oracle(text: str, atoms: Atoms) -> tuple[set[Goal], set[Button]]:
    """What one order clause permits and removes in `atoms`, from its words alone."""
    weapon, goal = _find(WEAPON_WORDS, text), _find(GOAL_WORDS, text)
    negated, only = bool(NEGATION.search(text.strip())), bool(ONLY.search(text))
    every = set(GOALS)
    if weapon is not None:
        in_hand = atoms.in_hand == int(weapon)
        if only:
            removed = {SELECT[s] for s in SELECT if s != SLOT[weapon]} | (set() if in_hand else {Button.TRIGGER})
            return (every if in_hand else every - {Goal.ATTACK}), removed
        assert negated, text
        removed = {SELECT[SLOT[weapon]]} | ({Button.TRIGGER} if in_hand else set())
        return (every - {Goal.ATTACK} if in_hand else every), removed
    if goal is not None and not FIRE.search(text):
        if only:
            return {goal}, set()
        assert negated, text
        return every - {goal}, ({Button.TRIGGER} if goal is Goal.ATTACK else set())
    if FIRE.search(text):
        return every - {Goal.ATTACK}, {Button.TRIGGER}
    assert STAY.search(text), text
    return set(STAY_GOALS), set(MOVES)


SITUATIONS = [
    Atoms(enemy_in_view=True, health_in_view=True, resupply_on_radar=True, ground_behind=True,
          carried=tuple(True for _ in Weapon), in_hand=hand)
    for hand in (-1, *(int(w) for w in Weapon))
]


@settings(max_examples=150, deadline=None)
@given(valid_clauses())
def test_every_generated_clause_does_what_its_words_say(text):
    clause = parse_phrase(text).clauses[0]
    if clause.action != Action.ORDER:
        return
    order = compile_clause(clause)
    for atoms in SITUATIONS:
        goals, buttons = oracle(clause.text, atoms)
        got_goals = {g for g, ok in zip(GOALS, permits(BOOL, order, atoms)) if ok}
        got_buttons = {b for b, ok in zip(Button, removes(BOOL, order, atoms)) if ok}
        assert got_goals == goals, (text, atoms.in_hand)
        assert got_buttons == buttons, (text, atoms.in_hand)


@pytest.mark.parametrize("text", ["hold fire", "stand your ground", "ssg only", "don't use the chain gun",
                                  "stop using the chainsaw", "no rockets", "attack only", "stop looking around"])
def test_the_oracle_agrees_on_hand_picked_clauses(text):
    order = compile_clause(parse_phrase(text).clauses[0])
    for atoms in SITUATIONS:
        goals, buttons = oracle(text, atoms)
        assert {g for g, ok in zip(GOALS, permits(BOOL, order, atoms)) if ok} == goals
        assert {b for b, ok in zip(Button, removes(BOOL, order, atoms)) if ok} == buttons


def test_the_in_process_fuzzer_finds_no_crash():
    counts = run_phrases(3_000, seed_value=11)
    assert counts.phrases == 3_000 and counts.crashes == 0, counts.first_crash
    assert counts.accepted > 0 and sum(counts.refused.values()) > 0


def test_the_fuzzer_checks_that_canonical_text_reads_back(monkeypatch):
    """A describe() that names the wrong weapon is caught as a violation, not passed as no crash."""
    fuzz._round_trip_problem.cache_clear()
    real = fuzz.describe
    monkeypatch.setattr(fuzz, "describe", lambda o: real(o).replace("shotgun", "pistol"))
    try:
        with pytest.raises(FuzzViolation, match="means another order"):
            check_phrase(StandingOrders(), "only use the shotgun")
    finally:
        fuzz._round_trip_problem.cache_clear()


def test_fuzz_orders_runs_in_process_by_default(capsys):
    assert main(["fuzz-orders", "--phrases", "500", "--seed", "2", "--json"]) == 0
    report = json.loads(capsys.readouterr().out)
    assert report["phrases"] == 500 and report["crashes"] == 0 and report["phrases_per_s"] > 0
