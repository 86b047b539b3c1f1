"""The record's schema: shipped, in step with the line classes, met by real records; loadable by duckdb and pandas."""

from __future__ import annotations

import io
import json
import math

import jsonschema
import pytest
from hypothesis import given, settings

from vdsg.actors.base import Proposal
from vdsg.audit import audit
from vdsg.decision import admit, choose
from vdsg.record_lines import (
    LINE_TYPES,
    LineError,
    OrderEntry,
    load_schema,
    parse_line,
    record_schema,
    scores_from_json,
    scores_to_json,
)
from vdsg.spec import GOALS, Atoms

from tests import strategies
from .fixtures import fake_run


class NonFiniteActor:
    """Scores with NaN and both infinities, rotating, so every encoding reaches the record and the audit."""

    name = "nonfinite"

    def reset(self, seed: int) -> None:
        self._n = seed

    def propose(self, facts, domain) -> Proposal:
        self._n += 1
        pool = (math.nan, math.inf, -math.inf, 0.5, -2.0, 3.0, math.nan)
        return Proposal(tuple(pool[(self._n + i) % len(pool)] for i in range(len(GOALS))), {}, "rotating scores")


def validate_record(path) -> list[dict]:
    validator = jsonschema.Draft202012Validator(load_schema())
    lines = [json.loads(t) for t in path.read_text().splitlines()]
    for number, line in enumerate(lines, start=1):
        errors = sorted(validator.iter_errors(line), key=lambda e: e.path)
        assert not errors, f"line {number} ({line.get('type')}): {errors[0].message}"
    return lines


def test_the_shipped_schema_is_the_one_the_line_classes_generate():
    """Regenerate with `python -m vdsg.record_lines > vdsg/record.schema.json`."""
    assert load_schema() == record_schema()
    jsonschema.Draft202012Validator.check_schema(load_schema())
    assert {one["$ref"].rsplit("/", 1)[1] for one in load_schema()["oneOf"]} == {c.__name__ for c in LINE_TYPES.values()}


def test_a_fake_engine_record_with_orders_and_non_finite_scores_validates_and_audits(tmp_path):
    summary, path = fake_run(tmp_path, ["hold fire", "never explore"], actor=NonFiniteActor(), max_decisions=40)
    lines = validate_record(path)
    kinds = {l["type"] for l in lines}
    assert {"header", "intake", "decision", "summary"} <= kinds
    written = [l["scores_nonfinite"] for l in lines if "scores_nonfinite" in l]
    assert {e["value"] for entries in written for e in entries} == {"nan", "inf", "-inf"}
    report = audit(path)
    assert report.passed and report.decisions == summary["decisions"] == 40


def test_non_finite_scores_come_back_exactly_and_select_the_same_goal():
    scores = (math.nan, -math.inf, math.inf, 1.0, -0.0, math.nan, 2.5, -math.inf)[: len(GOALS)]
    slots, nonfinite = scores_to_json(scores)
    back = scores_from_json(json.loads(json.dumps(slots)), json.loads(json.dumps(nonfinite)))
    assert [repr(a) for a in back] == [repr(float(b)) for b in scores]
    atoms = Atoms.from_json({"enemy_in_view": True, "health_in_view": True, "resupply_on_radar": True,
                             "ground_behind": True, "carried": ["pistol", "shotgun"], "in_hand": "pistol"})
    admission = admit(atoms, [])
    assert choose(admission, back) == choose(admission, scores)


def test_a_null_score_needs_its_value_and_a_value_needs_a_null():
    with pytest.raises(LineError, match=r"`scores\[1\]` is null"):
        scores_from_json([1.0, None], [])
    with pytest.raises(LineError, match=r"`scores_nonfinite\[0\].index` names score 0, which is written as a number"):
        scores_from_json([1.0, None], [{"index": 0, "value": "nan"}, {"index": 1, "value": "inf"}])
    with pytest.raises(LineError, match=r"`scores_nonfinite\[0\].value` is not one of"):
        scores_from_json([None], [{"index": 0, "value": "Infinity"}])


def test_every_line_reads_back_to_what_was_written(tmp_path):
    _, path = fake_run(tmp_path, ["hold fire"], actor=NonFiniteActor(), max_decisions=15)
    for text in path.read_text().splitlines():
        body = json.loads(text)
        line = parse_line(body)
        body.pop("prev")
        assert line.to_json() == body
        assert type(line).from_json(line.to_json()).to_json() == body


def test_an_unknown_line_type_is_named():
    with pytest.raises(LineError, match="`type` `vote` is not a known line type"):
        parse_line({"type": "vote"})


def test_duckdb_types_the_scores_as_doubles_and_compares_them_as_numbers(tmp_path):
    import duckdb  # here, not at the top: every xdist worker imports each test module to collect it

    _, path = fake_run(tmp_path, ["hold fire"], actor=NonFiniteActor(), max_decisions=30)
    con = duckdb.connect()
    described = {row[0]: row[1] for row in con.execute(f"DESCRIBE SELECT * FROM read_json_auto('{path}')").fetchall()}
    assert described["scores"] == "DOUBLE[]"
    assert described["n"] == "BIGINT" and described["met"] == "BOOLEAN"
    # Numbers, not text: 10 > 9 holds (as text "10" < "9").
    nulls, big = con.execute(
        f"SELECT count(*) FILTER (WHERE list_count(scores) < len(scores)), "
        f"count(*) FILTER (WHERE list_max(scores) > 2.9) FROM read_json_auto('{path}') WHERE type = 'decision'"
    ).fetchone()
    assert nulls > 0 and big > 0
    by_hand = sum(1 for t in path.read_text().splitlines() if '"decision"' in t
                  and max((s for s in json.loads(t)["scores"] if s is not None), default=-1) > 2.9)
    assert big == by_hand


def test_pandas_loads_the_record_with_numeric_scores(tmp_path):
    import pandas as pd  # here, not at the top: every xdist worker imports each test module to collect it

    _, path = fake_run(tmp_path, actor=NonFiniteActor(), max_decisions=20)
    frame = pd.read_json(io.StringIO(path.read_text()), lines=True)
    decisions = frame[frame["type"] == "decision"]
    assert len(decisions) == 20
    scores = pd.DataFrame(decisions["scores"].tolist())
    assert scores.shape[1] == len(GOALS)
    assert all(str(t) == "float64" for t in scores.dtypes)
    assert scores.isna().to_numpy().any() and math.isfinite(scores.max().max())


@pytest.mark.engine
def test_a_short_vizdoom_record_validates(tmp_path):
    from vdsg.console import Console
    from vdsg.session import RunConfig, build_run

    path = tmp_path / "doom.jsonl"
    run = build_run(RunConfig(engine="doom", orders=("hold fire",), timeout_s=2.0, seed=1, eye=False),
                    record_path=path, console=Console("quiet", io.StringIO()))
    summary = run.play()
    lines = validate_record(path)
    assert lines[0]["engine"]["engine"] == "doom" and summary["decisions"] > 0
    assert audit(path).passed


@pytest.mark.engine
def test_a_short_wolf_record_validates(tmp_path):
    from vdsg.console import Console
    from vdsg.session import RunConfig, build_run

    path = tmp_path / "wolf.jsonl"
    run = build_run(RunConfig(engine="wolf", map="1", orders=("hold fire",), timeout_s=3.0, seed=1),
                    record_path=path, console=Console("quiet", io.StringIO()))
    summary = run.play()
    lines = validate_record(path)
    assert lines[0]["engine"]["engine"].startswith("wolf") and summary["decisions"] > 0
    assert audit(path).passed


@settings(max_examples=300, deadline=None)
@given(atoms=strategies.atoms(), standing=strategies.order_sets(), scores=strategies.scores())
def test_any_scores_and_orders_come_back_from_the_json_text_and_decide_the_same(atoms, standing, scores):
    """Through the JSON text and back, every score is the same double (NaN, ±inf and -0.0 included)
    and every order the same order, so the audit re-derives exactly the goal spec.select executed."""
    slots, nonfinite = scores_to_json(scores)
    text = json.dumps({"scores": slots, "scores_nonfinite": nonfinite}, allow_nan=False)
    data = json.loads(text)
    back = scores_from_json(data["scores"], data["scores_nonfinite"])
    assert [repr(a) for a in back] == [repr(float(b)) for b in scores]
    entries = [OrderEntry.from_json(json.loads(json.dumps(OrderEntry.of(o, i).to_json()))) for i, o in enumerate(standing)]
    orders = [e.order() for e in entries]
    assert orders == list(standing)
    assert choose(admit(atoms, orders), back) == choose(admit(atoms, list(standing)), scores)
