"""Orders on the command line are checked by one preflight: `play`, `play --interactive` and `bench`
refuse the same phrase with the same one line and exit 2, before any engine starts."""

from __future__ import annotations

import pytest

from vdsg.cli import main
from vdsg.errors import IntakeError
from vdsg.intake import preflight_orders


def refusal(capsys, argv) -> str:
    code = main(argv)
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1, err
    return err


@pytest.mark.parametrize("orders, expected", [
    (["dance wildly"], "vdsg: --order `dance wildly` refused: "),
    (["hold fire", "only attack"], "vdsg: --order `only attack` refused: "),
])
def test_play_interactive_play_and_bench_refuse_with_the_same_line(capsys, tmp_path, orders, expected):
    flags = [x for text in orders for x in ("--order", text)]
    lines = [
        refusal(capsys, ["play", *flags, "--record", str(tmp_path / "play.jsonl")]),
        refusal(capsys, ["play", "--interactive", *flags, "--record", str(tmp_path / "live.jsonl")]),
        refusal(capsys, ["bench", *flags, "--out", str(tmp_path / "bench")]),
    ]
    assert lines[0].startswith(expected)
    assert lines[0] == lines[1] == lines[2]
    assert not any(tmp_path.iterdir())  # refused before any record or folder was made


def test_a_conflict_with_an_earlier_order_names_it():
    with pytest.raises(IntakeError) as caught:
        preflight_orders(["hold fire", "only attack"])
    assert "#1 `hold fire`" in str(caught.value)


def test_accepted_orders_are_standing_in_the_order_given():
    standing = preflight_orders(["hold fire", "only use the shotgun"])
    assert [(e.id, e.text) for e in standing.entries] == [(1, "hold fire"), (2, "only use the shotgun")]
