"""Order intake latency (parse + compile + contradiction check + decision) and phrases parsed per second.

    .venv/bin/python benchmarks/intake_latency.py [--phrases N] [--seed S]

Goal (issue 2): median intake under 1 ms. Intake decides contradictions with the conflict table
(every minimal conflicting clause set, enumerated by Z3 and shipped; conflicts.py), so no solver
runs per phrase. For comparison the script also times what asking Z3 per phrase would cost: with
one solver over the whole clause algebra (built once), and with a fresh formula per phrase.
Prints the machine it ran on; nothing here is asserted, it is measured.
"""

from __future__ import annotations

import argparse
import platform
import random
import statistics
import subprocess
import time
from typing import Callable

from vdsg.intake import UNIVERSE, StandingOrders, compile_phrase, parse_phrase
from vdsg.intake.conflicts import Z3Judge
from vdsg.spec import can_be_met, describe, z3_logic

SYNONYMS = [
    "hold your fire", "cease fire", "don't shoot", "stop shooting", "stand still", "stay put", "don't move",
    "the ssg only", "use only the double-barrelled shotgun", "no rockets", "never use the plasma gun",
    "stop falling back", "never look around", "only pick up ammo", "don't engage", "no exploring",
    "cancel all", "cancel everything",
]  # fmt: skip
UNKNOWN = ["don't fire unless fired upon", "holdfire", "donotattack", "only use the shotgn", "never dance", "hold"]
SEPARATORS = [", ", "; ", " and ", ", and "]


def machine() -> str:
    try:
        lines = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout.splitlines()[:20]
        model = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("Model name")), "unknown CPU")
        cpus = next((ln.split(":", 1)[1].strip() for ln in lines if ln.startswith("CPU(s)")), "?")
    except (OSError, subprocess.CalledProcessError):
        model, cpus = platform.processor() or "unknown CPU", "?"
    return f"{model}, {cpus} CPU(s), Python {platform.python_version()}, {platform.system()}"


def corpus(count: int, rng: random.Random) -> list[str]:
    """Phrases of 1-4 clauses from every clause of the algebra and some synonyms; 1 in 10 unknown."""
    clauses = [describe(o) for o in UNIVERSE] + SYNONYMS
    out = []
    for _ in range(count):
        if rng.random() < 0.1:
            out.append(rng.choice(UNKNOWN))
            continue
        picked = rng.sample(clauses, rng.randint(1, 4))
        text = picked[0]
        for clause in picked[1:]:
            text += rng.choice(SEPARATORS) + clause
        out.append(text)
    return out


def timed_ms(action: Callable[[], object]) -> float:
    start = time.perf_counter_ns()
    action()
    return (time.perf_counter_ns() - start) / 1e6


def summary(name: str, samples: list[float]) -> str:
    ordered = sorted(samples)
    p90 = ordered[int(0.9 * (len(ordered) - 1))]
    p99 = ordered[int(0.99 * (len(ordered) - 1))]
    return (
        f"{name:<44} n={len(ordered):>5}  median {statistics.median(ordered):8.3f} ms  "
        f"p90 {p90:8.3f}  p99 {p99:8.3f}  max {ordered[-1]:8.3f}"
    )


def fresh_formula_check(orders: list) -> bool:
    """What a per-phrase Z3 check costs without the table: spec.can_be_met on spec's own Z3 logic."""
    import z3

    from vdsg.intake.symbolic import symbolic_atoms

    atoms, domain = symbolic_atoms("bench")
    solver = z3.Solver()
    solver.add(domain, can_be_met(z3_logic(), atoms, orders))
    return solver.check() == z3.sat


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--phrases", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=2)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    texts = corpus(args.phrases, rng)

    print(f"machine: {machine()}")
    standing = StandingOrders()
    first = timed_ms(lambda: standing.intake("hold fire"))
    print(f"first intake in a process (builds the parser, loads the table): {first:.1f} ms")

    accepted, refused = [], []
    for text in texts:
        fresh = StandingOrders()
        start = time.perf_counter_ns()
        result = fresh.intake(text)
        elapsed = (time.perf_counter_ns() - start) / 1e6
        (accepted if result.ok else refused).append(elapsed)
    print(summary("intake, every phrase", accepted + refused))
    print(summary("intake, accepted phrases", accepted))
    print(summary("intake, refused phrases (any cause)", refused))

    session = StandingOrders()
    rolling = [timed_ms(lambda t=t: session.intake(t)) for t in texts]
    print(summary("intake into one growing standing set", rolling))

    parseable = [t for t in texts if t not in UNKNOWN]
    start = time.perf_counter()
    for text in parseable:
        parse_phrase(text)
    rate = len(parseable) / (time.perf_counter() - start)
    print(f"parse only: {rate:,.0f} phrases/s ({len(parseable)} phrases of 1-4 clauses)")

    print("for comparison, asking Z3 per phrase instead of the table:")
    judge = Z3Judge()
    print(f"  one solver over all 38 clauses, built once: {timed_ms(lambda: judge.can_be_met([])):.0f} ms to build")
    sets = [compile_phrase(parse_phrase(t)) for t in parseable[:500]]
    print(summary("  check with assumption literals", [timed_ms(lambda s=s: judge.can_be_met(s)) for s in sets]))
    fresh = [timed_ms(lambda s=s: fresh_formula_check(s)) for s in sets[:20]]
    print(summary("  fresh formula per phrase (spec Z3Logic)", fresh))
    print(f"  enumerating the whole table (MARCO): {timed_ms(judge.minimal_conflicts) / 1e3:.1f} s")


if __name__ == "__main__":
    main()
