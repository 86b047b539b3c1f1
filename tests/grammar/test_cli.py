"""`vdsg orders` and `vdsg fuzz-orders` from the command line: output, JSON, exit codes."""

from __future__ import annotations

import json

from vdsg.cli import main

SITUATION = json.dumps(
    {
        "enemy_in_view": True,
        "health_in_view": False,
        "resupply_on_radar": False,
        "ground_behind": True,
        "carried": ["pistol"],
        "in_hand": "pistol",
    }
)


def test_orders_json_carries_each_clause_and_the_result(capsys):
    assert main(["orders", "--json", "the ssg only, never retreat"]) == 0
    document = json.loads(capsys.readouterr().out)
    (phrase,) = document["phrases"]
    first, second = phrase["clauses"]
    assert first["order"] == "only use the super shotgun" and first["column"] == 1
    assert first["weapon"] == "super shotgun" and first["precondition"] == "the super shotgun carried"
    assert {"goal": "ATTACK", "when": "only with the super shotgun in hand"} in first["goals_permitted"]
    assert second["goals_removed"] == ["RETREAT"]
    assert [s["id"] for s in document["standing"]] == [1, 2]


def test_orders_refusal_is_one_stderr_line_and_exit_2_with_json_too(capsys):
    assert main(["orders", "--json", "hold fire", "only attack"]) == 2
    captured = capsys.readouterr()
    assert captured.err.count("\n") == 1 and "standing order #1 `hold fire`" in captured.err
    refusal = json.loads(captured.out)["phrases"][1]["result"]["refusal"]
    assert refusal["cause"] == "excluded" and refusal["exclusions"][0]["standing"][0]["id"] == 1
    assert "Traceback" not in captured.err


def test_orders_stops_at_the_first_refusal(capsys):
    assert main(["orders", "holdfire", "never retreat"]) == 2
    assert "never retreat" not in capsys.readouterr().out


def test_orders_in_a_situation_tells_not_applicable_apart_from_refused(capsys):
    assert main(["orders", "only use the shotgun, never retreat", "--atoms", SITUATION]) == 0
    out = capsys.readouterr().out
    assert "#1 `only use the shotgun` refused: no shotgun carried" in out
    assert "#2 `never retreat` in force" in out
    assert "A_O(s): DODGE, ATTACK, SEARCH, EXPLORE" in out


def test_orders_rejects_bad_atoms_in_one_line(capsys):
    assert main(["orders", "hold fire", "--atoms", "{bad"]) == 2
    assert capsys.readouterr().err.startswith("vdsg: bad --atoms")


def test_fuzz_orders_prints_counts_and_no_crashes(capsys):
    assert main(["fuzz-orders", "--examples", "30", "--seed", "7", "--json"]) == 0
    counts = json.loads(capsys.readouterr().out)
    assert counts["crashes"] == 0 and counts["sessions"] == 30
    assert counts["accepted"] + counts["refused"] == counts["phrases"]
