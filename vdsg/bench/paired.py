"""Paired comparison of actors on the same seeds: means, the paired t test, a confidence interval of
the paired difference, and the decomposition of a gain into moving and shooting. Pure functions:
returns by seed in, numbers and text out (the plot is `plot_returns`, matplotlib only when called).

Why scipy: the paired t statistic is a few lines, but its p-value and the interval need Student's t
distribution (its CDF and quantiles), which is where a hand-written version goes wrong;
`scipy.stats.ttest_rel` and `scipy.stats.t.ppf` are the reference implementations.
"""

from __future__ import annotations

import math
import statistics
from dataclasses import asdict, dataclass
from typing import Mapping, Sequence

CONFIDENCE = 0.95


@dataclass(frozen=True)
class Paired:
    """`a` against `b` on the seeds both have a return for: the difference is a − b, seed by seed."""

    a: str
    b: str
    n: int
    mean_a: float
    mean_b: float
    mean_difference: float
    sd_difference: float
    t: float | None  # None: fewer than 2 pairs, or every difference the same
    p: float | None  # two-sided
    ci_low: float | None
    ci_high: float | None
    confidence: float = CONFIDENCE

    def to_json(self) -> dict:
        return asdict(self)

    def sentence(self) -> str:
        head = (f"{self.a} − {self.b}: {self.mean_difference:+.2f} over {self.n} paired seeds "
                f"({self.mean_a:.2f} vs {self.mean_b:.2f})")
        if self.t is None:
            return head + "; no t test (fewer than two pairs, or no spread in the differences)"
        ci = f"{100 * self.confidence:.0f}% CI [{self.ci_low:+.2f}, {self.ci_high:+.2f}]"
        verdict = "significant at 5%" if self.p is not None and self.p < 0.05 else "not significant at 5%"
        return head + f"; paired t = {self.t:.2f}, p = {self.p:.3g}, {ci} — {verdict}"


def paired(a_name: str, a: Mapping[int, float], b_name: str, b: Mapping[int, float],
           confidence: float = CONFIDENCE) -> Paired:
    """The paired t test of a − b over the seeds in both (scipy.stats.ttest_rel, two-sided)."""
    from scipy import stats

    seeds = sorted(set(a) & set(b))
    xa = [float(a[s]) for s in seeds]
    xb = [float(b[s]) for s in seeds]
    diff = [x - y for x, y in zip(xa, xb)]
    n = len(seeds)
    mean_a = statistics.fmean(xa) if xa else math.nan
    mean_b = statistics.fmean(xb) if xb else math.nan
    mean_d = statistics.fmean(diff) if diff else math.nan
    sd = statistics.stdev(diff) if n > 1 else 0.0
    if n < 2 or sd == 0.0:
        return Paired(a_name, b_name, n, mean_a, mean_b, mean_d, sd, None, None, None, None, confidence)
    result = stats.ttest_rel(xa, xb)
    half = float(stats.t.ppf(0.5 + confidence / 2, n - 1)) * sd / math.sqrt(n)
    return Paired(a_name, b_name, n, mean_a, mean_b, mean_d, sd, float(result.statistic), float(result.pvalue),
                  mean_d - half, mean_d + half, confidence)


@dataclass(frozen=True)
class Decomposition:
    """How much of the rules' gain over random is shooting and how much is moving, on the same seeds:
    shooting = rules − rules under "hold fire"; moving = rules − rules under "hold position"."""

    gain: Paired  # rules − random
    shooting: Paired  # rules − (rules, hold fire)
    moving: Paired  # rules − (rules, hold position)

    def to_json(self) -> dict:
        return {"gain": self.gain.to_json(), "shooting": self.shooting.to_json(), "moving": self.moving.to_json()}

    def sentences(self) -> list[str]:
        gain = self.gain.mean_difference
        out = [f"the rules' gain over random: {gain:+.2f}"]
        for name, part in (("shooting (what \"hold fire\" takes away)", self.shooting),
                           ("moving (what \"hold position\" takes away)", self.moving)):
            share = f" = {100 * part.mean_difference / gain:.0f}% of the gain" if gain else ""
            out.append(f"  {name}: {part.mean_difference:+.2f}{share}; {part.sentence()}")
        return out


def mean_and_spread(values: Sequence[float]) -> tuple[float, float]:
    """Mean and sample standard deviation (0 for one value)."""
    values = [float(v) for v in values]
    return statistics.fmean(values), (statistics.stdev(values) if len(values) > 1 else 0.0)


def plot_returns(returns: Mapping[str, Mapping[int, float]], path: str, title: str) -> None:
    """A PNG of the per-seed returns: one row of points per variant, seeds along the x axis, each
    variant's mean as a horizontal line."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    seeds = sorted({s for r in returns.values() for s in r})
    fig, ax = plt.subplots(figsize=(max(6.0, 0.28 * len(seeds) + 3), 4.2), dpi=110)
    for i, (name, by_seed) in enumerate(returns.items()):
        xs = [s for s in seeds if s in by_seed]
        ys = [by_seed[s] for s in xs]
        colour = f"C{i}"
        ax.plot(xs, ys, "o-", color=colour, alpha=0.75, lw=0.8, ms=4, label=f"{name} (mean {statistics.fmean(ys):.2f})")
        ax.axhline(statistics.fmean(ys), color=colour, lw=1.2, ls="--", alpha=0.6)
    ax.set_xlabel("evaluation seed")
    ax.set_ylabel("return (the scenario's own reward)")
    ax.set_title(title)
    ax.grid(alpha=0.25)
    ax.legend(fontsize=8, loc="best")
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
