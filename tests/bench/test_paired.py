"""The paired comparison: the t statistic, p-value and interval on hand-checked numbers, the
decomposition's shares, the plot, and the return's mean and spread in the bench summary."""

from __future__ import annotations

import math

import pytest

from vdsg.bench.paired import Decomposition, paired, plot_returns
from vdsg.bench.table import Row, format_summary, format_table, return_statistics, summarise

T_975_DF2 = 4.302652729911275  # Student's t, 97.5% quantile, 2 degrees of freedom (tables)


def test_paired_t_on_three_seeds():
    # differences 2, 3, 2: mean 7/3, sd 1/sqrt(3), so t = (7/3) / (1/3) = 7
    result = paired("a", {1: 3.0, 2: 5.0, 3: 4.0}, "b", {1: 1.0, 2: 2.0, 3: 2.0, 9: 100.0})
    assert result.n == 3  # only the seeds both have
    assert result.mean_difference == pytest.approx(7 / 3)
    assert result.t == pytest.approx(7.0)
    assert result.p == pytest.approx(0.0198, abs=5e-4)  # two-sided, df 2
    half = T_975_DF2 * (1 / math.sqrt(3)) / math.sqrt(3)
    assert (result.ci_low, result.ci_high) == pytest.approx((7 / 3 - half, 7 / 3 + half))
    assert "paired t = 7.00" in result.sentence() and "significant at 5%" in result.sentence()


def test_no_t_test_without_spread_or_pairs():
    same = paired("a", {1: 2.0, 2: 3.0}, "b", {1: 1.0, 2: 2.0})
    assert same.t is None and same.p is None and same.mean_difference == 1.0
    one = paired("a", {1: 2.0}, "b", {1: 1.0})
    assert one.t is None and "no t test" in one.sentence()


def test_the_decomposition_says_what_each_order_takes_away():
    rules = {1: 10.0, 2: 12.0, 3: 14.0}
    d = Decomposition(
        paired("rules", rules, "random", {1: 2.0, 2: 2.0, 3: 5.0}),
        paired("rules", rules, "rules, hold fire", {1: 1.0, 2: 3.0, 3: 2.0}),
        paired("rules", rules, "rules, hold position", {1: 9.0, 2: 10.0, 3: 14.0}),
    )
    text = "\n".join(d.sentences())
    assert d.gain.mean_difference == pytest.approx(9.0)
    assert d.shooting.mean_difference == pytest.approx(10.0) and "= 111% of the gain" in text
    assert d.moving.mean_difference == pytest.approx(1.0) and "= 11% of the gain" in text


def test_the_plot_is_a_png(tmp_path):
    path = tmp_path / "returns.png"
    plot_returns({"random": {1: 0.0, 2: 1.0}, "rules": {1: 3.0, 2: 5.0}}, str(path), "test")
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_the_bench_summary_gives_the_return_mean_and_spread():
    rows = [Row(seed=s, outcome="timed out", game_time_s=120.0, episode_return=r) for s, r in ((1, 2.0), (2, 4.0), (3, 9.0))]
    stats = return_statistics([r.episode_return for r in rows])
    assert stats["n"] == 3 and stats["mean"] == pytest.approx(5.0) and stats["sd"] == pytest.approx(3.606, abs=1e-3)
    summary = summarise(rows)
    assert summary["return"] == stats
    assert "return (the scenario's reward): mean 5.00, sd 3.61" in format_summary(summary)
    assert "return" in format_table(rows).splitlines()[0]


def test_no_return_column_where_no_episode_counted_one():
    rows = [Row(seed=1, outcome="exit reached", game_time_s=50.0)]
    assert summarise(rows)["return"] is None
    assert "return" not in format_table(rows).splitlines()[0]
    assert "return" not in format_summary(summarise(rows))
