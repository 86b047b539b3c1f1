"""Phrases generated from orders.lark itself always parse and always narrow (docs/design.md §2, Proposition 1)."""

from __future__ import annotations

import logging

import lark
from hypothesis import given, settings

from vdsg.grammar import grammar_text
from vdsg.intake import Action, Cause, StandingOrders, compile_clause, compile_phrase, parse_phrase
from vdsg.intake.fuzz import valid_phrases
from vdsg.spec import BOOL, applicable, members, narrow

from tests.strategies import atoms

MODEST = settings(max_examples=150, deadline=None)


@MODEST
@given(valid_phrases(), atoms())
def test_generated_phrases_parse_and_narrow(text, situation):
    phrase = parse_phrase(text)
    assert phrase.clauses, text
    orders = compile_phrase(phrase)
    assert members(narrow(BOOL, situation, orders)) <= members(applicable(BOOL, situation))


@MODEST
@given(valid_phrases())
def test_generated_phrases_are_never_refused_as_unparseable(text):
    result = StandingOrders().intake(text)
    # A fresh standing set can still refuse a generated phrase, but only for what it says.
    # (a cancel joined by `and` to an order is refused as ambiguous: what it says is unclear)
    assert result.ok or result.refusal.cause in (Cause.CONTRADICTORY, Cause.NOT_STANDING, Cause.AMBIGUOUS), str(result.refusal)


@MODEST
@given(valid_phrases())
def test_each_clause_span_reads_back_as_that_clause(text):
    for clause in parse_phrase(text).clauses:
        alone = parse_phrase(clause.text).clauses
        assert len(alone) == 1 and alone[0].action == clause.action
        if clause.action != Action.CANCEL_ALL:
            assert compile_clause(alone[0]) == compile_clause(clause)
        assert text[clause.start : clause.end] == clause.text


def lalr_conflicts(grammar: str, caplog) -> list[str]:
    """Lark resolves a shift/reduce conflict silently as a shift, which makes some phrases
    unreachable; built with debug=True it logs each one as a warning."""
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="lark"):
        lark.Lark(grammar, parser="lalr", lexer="contextual", debug=True)
    return [r.getMessage() for r in caplog.records if "conflict" in r.getMessage().lower()]


def test_grammar_has_no_lalr_conflicts(caplog):
    assert lalr_conflicts(grammar_text(), caplog) == []


def test_conflict_check_catches_a_conflicting_grammar(caplog):
    # A helper rule for `stop`/`no` makes the parser choose between reducing it and shifting the
    # space of `stop using`: the shift wins and `stop exploring` would become unparseable.
    shared = "forbid_goal: (DONT | NEVER) _WS goal\n           | (STOP | NO) _WS goal_ing"
    assert shared in grammar_text()
    broken = grammar_text().replace(shared, shared.replace("(STOP | NO)", "_stop") + "\n_stop: STOP | NO")
    assert lalr_conflicts(broken, caplog)


def test_grammar_has_no_catch_all_word_terminal():
    parser = lark.Lark(grammar_text(), parser="lalr", lexer="contextual")
    for terminal in parser.terminals:
        pattern = terminal.pattern.to_regexp()
        assert "\\w+" not in pattern and "[a-z]+" not in pattern.lower(), terminal.name
