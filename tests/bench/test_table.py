"""The bench's table and summary on synthetic rows: clear rate, medians, causes of death, failures."""

from __future__ import annotations

import json

from vdsg.bench.table import (
    NO_HIT,
    Death,
    Row,
    failed_row,
    format_summary,
    format_table,
    progress_line,
    report_json,
    row_from_summary,
    summarise,
)

IMP = Death("DoomImp", 5.06, True, "ATTACK", "14 damage attributed to a DoomImp 5.1 m away (in view), while ATTACK")
UNSEEN = Death("unattributed", None, False, "EXPLORE")


def rows() -> list[Row]:
    return [
        Row(5, "timed out", 180.0, 1575, 3, 120, 40, 12, 60, audit_passed=True),
        Row(1, "exit reached", 100.0, 875, 5, 300, 20, 30, 80, {"Zombieman": 20.0}, audit_passed=True),
        Row(2, "exit reached", 140.0, 1225, 7, 410, 35, 41, 65, {"DoomImp": 35.0}, audit_passed=True),
        Row(3, "died", 60.0, 525, 2, 90, 104, 9, 0, {"DoomImp": 80.0, "Zombieman": 24.0}, IMP, audit_passed=True),
        Row(4, "died", 75.5, 660, 1, 40, 100, 4, 0, {"unattributed": 100.0}, UNSEEN, audit_passed=False,
            audit="FAILED at line 7: A_O(s) is not inside A(s)"),
        failed_row(6, "vizdoom stopped: ViZDoomUnexpectedExitException"),
    ]


def test_summary_counts_clears_over_every_row_and_medians_over_those_that_ran():
    s = summarise(rows(), requested=6)
    assert (s["episodes"], s["cleared"]) == (6, 2)
    assert s["clear_rate"] == 2 / 6
    assert s["median_game_time_cleared_s"] == 120.0  # 100 and 140
    assert s["median_game_time_all_s"] == 100.0  # 60, 75.5, 100, 140, 180: the failed run has no time
    assert s["outcomes"] == {"exit reached": 2, "died": 2, "timed out": 1, "engine failed": 1}


def test_summary_counts_deaths_by_their_attributed_source():
    s = summarise(rows())
    assert s["deaths_by_source"] == {"DoomImp": 1, "unattributed": 1}
    assert s["damage_taken_by_source"] == {"DoomImp": 115.0, "unattributed": 100.0, "Zombieman": 44.0}


def test_summary_names_failed_audits_and_failed_engines():
    s = summarise(rows())
    assert s["audited"] == 5  # the engine-failed row wrote no record
    assert s["audit_failed_seeds"] == [4]
    assert s["engine_failed_seeds"] == [6]
    text = format_summary(s)
    assert "cleared 2/6 (33%)" in text
    assert "median game time: 120.0 s over the cleared runs, 100.0 s over all that ran" in text
    assert "deaths by attributed source: DoomImp 1, unattributed 1" in text
    assert "audit: 4/5 records passed; FAILED: seeds 4" in text
    assert "engine failed: seeds 6" in text


def test_table_has_one_line_per_episode_in_seed_order_with_its_cause():
    lines = format_table(rows()).splitlines()
    assert lines[0].split()[:2] == ["seed", "outcome"] and set(lines[1]) <= {"-", " "}
    body = lines[2:]
    assert [int(line.split()[0]) for line in body] == [1, 2, 3, 4, 5, 6]
    assert "DoomImp, 5.1 m, in view, during ATTACK" in body[2]
    assert body[3].rstrip().endswith("unattributed, during EXPLORE")  # "in view" means nothing without a source
    assert "FAILED" in body[3]
    assert "engine failed" in body[5] and "ViZDoomUnexpectedExitException" in body[5]
    assert "—" in body[5]  # no counters for an episode that never produced a summary


def test_an_empty_bench_and_a_partial_one_say_so():
    assert "cleared 0/0" in format_summary(summarise([]))
    partial = format_summary(summarise(rows()[:2], requested=10))
    assert "only 2 of the 10 episodes asked for reported" in partial


def test_rows_from_a_referee_summary_keep_its_death_block():
    summary = {
        "type": "summary", "outcome": "died", "decisions": 525, "game_time_s": 60.03, "kills_map": 2.0,
        "damage_dealt": 90.0, "shots_on_target": 9.0, "trigger_decisions": 40, "damage_taken": 104.0,
        "health_end": -4.0, "error": None, "record": "runs/x/seed-3.jsonl",
        "damage_by_source": {"DoomImp": {"damage": 80.0, "hits": 4, "in_view": 3}},
        "death": {"sentence": "…", "goal_at_death": "RETREAT", "by_source": {},
                  "last_hit": {"tic": 2100, "amount": 20.0, "source": "DoomImpBall", "shooter_id": 7,
                               "distance_m": 3.2, "in_view": True, "goal": "ATTACK"}},
    }
    row = row_from_summary(3, summary)
    assert row.death == Death("DoomImpBall", 3.2, True, "RETREAT", "…")
    assert row.damage_by_source == {"DoomImp": 80.0}
    assert row.record == "runs/x/seed-3.jsonl" and not row.cleared
    bare = row_from_summary(4, {"outcome": "died", "game_time_s": 3.0, "death": {"last_hit": None, "goal_at_death": "DODGE"}})
    assert bare.death.source == NO_HIT and bare.death.cause() == f"{NO_HIT}, during DODGE"
    assert row_from_summary(5, {"outcome": "exit reached", "game_time_s": 99.0}).death is None


def test_progress_lines():
    r = rows()
    assert progress_line(3, 10, r[1]) == "[3/10] seed 1: exit reached in 100.0 s"
    assert progress_line(4, 10, r[3]) == "[4/10] seed 3: died after 60.0 s (DoomImp, 5.1 m, in view, during ATTACK)"
    assert progress_line(5, 10, r[4]).endswith("; audit FAILED at line 7: A_O(s) is not inside A(s)")
    assert progress_line(6, 10, r[5]) == "[6/10] seed 6: engine failed: vizdoom stopped: ViZDoomUnexpectedExitException"


def test_the_json_report_is_plain_data():
    report = report_json(rows(), summarise(rows()), {"seeds": list(range(1, 7))})
    back = json.loads(json.dumps(report, allow_nan=False))
    assert [r["seed"] for r in back["rows"]] == [1, 2, 3, 4, 5, 6]
    assert back["rows"][2]["death"]["source"] == "DoomImp" and back["rows"][0]["cleared"] is True
    assert back["summary"]["cleared"] == 2


def test_several_maps_get_a_map_column_and_a_line_each_in_the_summary():
    several = [Row(1, "exit reached", 12.0, 100, audit_passed=True, map="1"),
               Row(1, "died", 30.0, 250, audit_passed=True, map="2", death=IMP),
               Row(2, "exit reached", 20.0, 180, audit_passed=True, map="2")]
    s = summarise(several)
    assert s["by_map"]["1"]["cleared"] == 1 and s["by_map"]["2"]["cleared"] == 1
    assert s["by_map"]["2"]["episodes"] == 2 and s["by_map"]["2"]["median_game_time_cleared_s"] == 20.0
    table = format_table(several).splitlines()
    assert table[0].split()[:2] == ["map", "seed"]
    assert [line.split()[:2] for line in table[2:]] == [["1", "1"], ["2", "1"], ["2", "2"]]
    text = format_summary(s)
    assert "  1: cleared 1/1" in text and "  2: cleared 1/2" in text
    assert progress_line(1, 3, several[1]).startswith("[1/3] 2 seed 1: died after 30.0 s")


def test_several_maps_name_the_map_of_each_failed_episode():
    several = [Row(4, "died", 30.0, 250, audit_passed=False, map="E1M2", death=IMP),
               Row(4, "exit reached", 20.0, 180, audit_passed=True, map="E1M1"),
               failed_row(6, "vizdoom stopped", map="E1M1")]
    s = summarise(several)
    assert s["audit_failed_seeds"] == [{"map": "E1M2", "seed": 4}]
    assert s["engine_failed_seeds"] == [{"map": "E1M1", "seed": 6}]
    assert s["by_map"]["E1M2"]["audit_failed_seeds"] == [4], "under its map, a seed is enough"
    text = format_summary(s)
    assert "audit: 1/2 records passed; FAILED: E1M2 seed 4" in text
    assert "engine failed: E1M1 seed 6" in text
    assert "  E1M2: cleared 0/1, median — cleared, audit FAILED: seeds 4" in text
    json.dumps(s, allow_nan=False)


def test_one_map_has_neither_a_map_column_nor_by_map():
    assert "by_map" not in summarise(rows()) and not format_table(rows()).startswith("map")


def test_the_survey_columns_and_line_appear_when_rows_have_them():
    from dataclasses import replace

    plain = format_table(rows())
    assert "idle" not in plain.splitlines()[0] and "longest run" not in format_summary(summarise(rows()))
    surveyed = [replace(r, longest_idle=i * 10, explored=0.05 * i) for i, r in enumerate(rows()[:5])] + rows()[5:]
    table = format_table(surveyed)
    header = table.splitlines()[0].split()
    assert header.index("idle") > header.index("target") and header.index("explored") == header.index("idle") + 1
    assert "20%" in table and "—" in table.splitlines()[-1]  # the failed row has no survey
    summary = summarise(surveyed)
    assert summary["longest_idle"] == 40 and summary["median_explored"] == 0.1
    assert ("longest run of decisions with no button pressed: 40; explored share of the reachable area: median 10%"
            in format_summary(summary))
