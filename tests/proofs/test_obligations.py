"""Every registry obligation is proved, and `vdsg check-spec` reports it: table, exit code, JSON, SMT-LIB."""

from __future__ import annotations

import importlib
import json
import pkgutil

import pytest
import z3

from vdsg.cli import main
from vdsg.proofs import discharge as discharge_mod
from vdsg.proofs.discharge import COUNTEREXAMPLE, DEFAULT_TIMEOUT_S, ENCODING_ERROR, PROVED, discharge, make_solver
from vdsg.proofs.l_contradiction import unsat_core
from vdsg.proofs.registry import BY_ID, OBLIGATIONS
from vdsg.spec import Goal, Weapon, forbid_goal, forbid_weapon, hold_fire, hold_position, only_goal, use_only
from vdsg.spec.goals import without

import vdsg.proofs

OBLIGATION_PREFIXES = ("p1_", "p2_", "p3_", "o_", "l_")


@pytest.fixture(scope="module")
def results(proved):
    """Each obligation's result, proved once per session (conftest.py)."""
    return {ob_id: result for ob_id, (_, result) in proved.items()}


@pytest.mark.parametrize("obligation", [ob.id for ob in OBLIGATIONS])
def test_obligation_is_proved(results, obligation):
    assert results[obligation].status == PROVED
    assert results[obligation].counterexample is None


def test_registry_lists_every_obligation_module_once():
    modules = [m.name for m in pkgutil.iter_modules(vdsg.proofs.__path__) if m.name.startswith(OBLIGATION_PREFIXES)]
    assert sorted(modules) == sorted(ob.id for ob in OBLIGATIONS)
    for name in modules:  # one module per obligation, named by its id
        assert importlib.import_module(f"vdsg.proofs.{name}").OBLIGATION.id == name


def test_check_spec_prints_the_table_and_exits_0(capsys, reuse_proofs):
    assert main(["check-spec"]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].split() == ["obligation", "proposition", "result", "time", "vacuous"]
    for ob in OBLIGATIONS:
        row = next(line for line in out.splitlines() if line.startswith(ob.id + " "))
        assert row.split()[1:3] == [ob.proposition, "proved"]
    assert f"{len(OBLIGATIONS)} of {len(OBLIGATIONS)} obligations proved" in out


def test_check_spec_json(capsys, reuse_proofs):
    assert main(["check-spec", "--json", "--only", "p1_narrow", "--only", "p3_receipt_iff"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["proved"] is True
    assert [o["obligation"] for o in doc["obligations"]] == ["p1_narrow", "p3_receipt_iff"]
    assert all(o["result"] == "proved" and o["seconds"] >= 0 for o in doc["obligations"])


def test_smt2_files_are_rechecked_unsat_by_a_fresh_solver(tmp_path, capsys, reuse_proofs):
    assert main(["check-spec", "--smt2", str(tmp_path / "smt")]) == 0
    files = sorted((tmp_path / "smt").glob("*.smt2"))
    assert [f.stem for f in files] == sorted(ob.id for ob in OBLIGATIONS)
    for f in files:
        text = f.read_text(encoding="utf-8")
        assert "(check-sat)" in text
        # Parsed back from the text alone (no Python objects shared) into a new solver. It simplifies
        # first, as check-spec's own does: Z3's default strategy answers the same unsat in ~7x the time.
        solver = make_solver(DEFAULT_TIMEOUT_S)
        solver.from_string(text)
        assert solver.check() == z3.unsat, f.name


def test_check_spec_refuses_bad_arguments(tmp_path, capsys):
    assert main(["check-spec", "--only", "p9_nothing"]) == 2
    assert "no obligation `p9_nothing`" in capsys.readouterr().err
    assert main(["check-spec", "--timeout", "0"]) == 2
    blocker = tmp_path / "file"
    blocker.write_text("")
    assert main(["check-spec", "--only", "p1_narrow", "--smt2", str(blocker / "sub")]) == 2
    assert "cannot write smt2 files" in capsys.readouterr().err


def test_a_counterexample_is_printed_as_a_situation_and_orders(monkeypatch, capsys):
    narrow = importlib.import_module("vdsg.spec.narrow")
    monkeypatch.setattr(narrow, "fallback", lambda lg, admissible: tuple(admissible))  # keeps ATTACK
    assert main(["check-spec", "--only", "p1_narrow"]) == 1
    out = capsys.readouterr().out
    assert "COUNTEREXAMPLE to p1_narrow" in out
    assert "replayed through the concrete spec: reproduced" in out
    assert "situation: {" in out and '"enemy_in_view": true' in out
    assert "orders: [" in out and "`" in out  # orders by their canonical phrase
    assert "fails: ATTACK ∈ narrow(s, O) only if every order in force permits ATTACK" in out


def test_a_replay_that_disagrees_is_an_encoding_error(monkeypatch):
    """If the Z3 world and the Python world of a function differ, the report says so and fails."""
    narrow = importlib.import_module("vdsg.spec.narrow")

    def two_faced(lg, admissible):
        return tuple(admissible) if lg.name == "z3" else without(lg, admissible, Goal.ATTACK)

    monkeypatch.setattr(narrow, "fallback", two_faced)
    result = discharge(BY_ID["p1_narrow"])
    assert result.status == ENCODING_ERROR
    assert not result.counterexample.reproduced
    assert result.counterexample.solver_failed and not result.counterexample.failed


def test_counterexample_json_is_plain_data(monkeypatch):
    policy = importlib.import_module("vdsg.spec.policy")
    monkeypatch.setattr(policy, "select", lambda lg, domain, scores: -1)
    result = discharge(BY_ID["p2_bounded_ieee"])
    assert result.status == COUNTEREXAMPLE
    doc = json.loads(json.dumps(result.to_json()))  # NaN and ±inf are rendered, never bare floats
    assert doc["counterexample"]["reproduced"] is True
    assert doc["counterexample"]["situations"][0].keys() >= {"enemy_in_view", "carried", "in_hand"}


def test_shrinking_withdraws_orders_that_do_not_matter(monkeypatch):
    receipts = importlib.import_module("vdsg.spec.receipts")
    monkeypatch.setattr(receipts, "receipt_status", lambda lg, order, atoms: lg.true())
    example = discharge(BY_ID["p3_receipt_iff"]).counterexample
    assert len(example.standing()) == 1  # one refused clause is all it takes


@pytest.mark.parametrize(
    "clauses, core",
    [
        ([only_goal(Goal.ATTACK), hold_position(), forbid_goal(Goal.ATTACK)], (0, 2)),
        ([use_only(Weapon.SHOTGUN), hold_fire(), forbid_weapon(Weapon.SHOTGUN)], (0, 2)),
        ([hold_fire(), only_goal(Goal.ATTACK)], (0, 1)),
        ([use_only(Weapon.SHOTGUN), hold_fire(), forbid_goal(Goal.EXPLORE)], ()),
        ([], ()),
    ],
)
def test_unsat_core_names_exactly_the_clauses_that_conflict(clauses, core):
    assert unsat_core(clauses) == core


def test_discharge_uses_the_spec_as_it_is_now(monkeypatch):
    """pose() looks spec functions up at call time, so a patch made after import is what is checked."""
    assert discharge_mod.pose(BY_ID["p1_narrow"]).parts  # builds without error on the real spec
    narrow = importlib.import_module("vdsg.spec.narrow")
    monkeypatch.setattr(narrow, "fallback", lambda lg, admissible: tuple(admissible))
    assert discharge(BY_ID["p1_narrow"]).status == COUNTEREXAMPLE


def test_propositions_md_names_every_obligation_and_only_tests_that_exist():
    import re
    from importlib.resources import files
    from pathlib import Path

    text = (files("vdsg.proofs") / "PROPOSITIONS.md").read_text(encoding="utf-8")
    for ob in OBLIGATIONS:
        assert f"[`{ob.id}`]({ob.id}.py)" in text, ob.id
    tests_root = Path(__file__).resolve().parents[1]
    for filename, test in set(re.findall(r"(test_\w+\.py)::(test_\w+)", text)):
        found = list(tests_root.rglob(filename))
        assert found, filename
        assert any(f"def {test}(" in f.read_text(encoding="utf-8") for f in found), f"{filename}::{test}"


def test_an_undecided_obligation_fails(monkeypatch, capsys):
    class Undecided:
        def add(self, *terms):
            pass

        def check(self):
            return z3.unknown

    monkeypatch.setattr(discharge_mod, "make_solver", lambda timeout_s: Undecided())
    assert main(["check-spec", "--only", "p3_receipt_iff"]) == 1
    assert "UNKNOWN: z3 could not decide p3_receipt_iff" in capsys.readouterr().out


@pytest.mark.parametrize("obligation", [ob.id for ob in OBLIGATIONS])
def test_no_part_is_true_before_the_solver_runs(obligation, proved):
    """A part that folds and z3-simplifies to `true` cannot fail: it proves nothing about the spec."""
    query = proved[obligation][0]  # discharge_mod.pose(BY_ID[obligation]), posed once per session
    assert query.vacuous == ()
    assert not z3.is_true(z3.simplify(z3.And(*query.parts.values())))


def test_a_vacuous_part_is_reported(monkeypatch, capsys):
    """The old receipt obligation (receipt_status compared with spec.precondition, which it calls) is flagged."""
    from vdsg.proofs import p3_receipt_iff
    from vdsg.proofs.obligation import Obligation

    receipts = importlib.import_module("vdsg.spec.receipts")
    orders = importlib.import_module("vdsg.spec.orders")
    old = Obligation(
        id="p3_receipt_iff", proposition="P3", statement="the receipt agrees with spec.precondition",
        quantify=p3_receipt_iff.quantify,
        parts=lambda lg, sc: {"receipt ⇔ precondition": lg.and_(
            *(receipts.receipt_status(lg, o, sc.atoms) == orders.precondition(lg, o, sc.atoms) for o in sc.orders))},
    )
    monkeypatch.setitem(BY_ID, "p3_receipt_iff", old)
    monkeypatch.setattr(importlib.import_module("vdsg.proofs.registry"), "OBLIGATIONS", (old,))
    assert main(["check-spec", "--only", "p3_receipt_iff"]) == 0
    out = capsys.readouterr().out
    assert "WARNING: p3_receipt_iff: part `receipt ⇔ precondition` simplifies to true before solving" in out
    assert out.splitlines()[1].split()[-1] == "1"
