"""Your own actor under the Referee: a scripted actor that asks for every goal in turn, allowed or not.

What it shows
  * an actor is any object with a `name`, `reset(seed)` and `propose(facts, domain) -> Proposal`
    (the `vdsg.actors.base.Actor` protocol) — no base class, no registration;
  * the actor only *proposes* scores and reasons; the contract's `select` picks the executed goal
    inside A_O(s), the goals the situation and the standing orders permit (Proposition 2);
  * so however it is written — a script, a learner, a model — what runs stays in the domain: this
    one wishes for forbidden goals on purpose, and every one of those wishes is overruled.

It plays under `hold fire` (so ATTACK is never permitted) and tallies, from each recorded decision,
what the actor asked for and what was executed.

Run it
  python examples/own_actor.py                  DOOM: embedded Freedoom E1M1, skill 3
  python examples/own_actor.py --engine fake    the scripted test engine (no game needed)
"""

from __future__ import annotations

import argparse
from collections import Counter

from vdsg import GOALS, Actor, Console, Facts, Goal, Proposal, RunConfig, Thing, build_run

ORDER = "hold fire"
FAKE_WORLD = (
    Thing(1, "enemy", 120, 0, shoots=0.2),
    Thing(2, "enemy", -60, -40, appears_tic=30),
    Thing(3, "health", -50, 30),
)


class WishList:
    """A scripted actor: decision k wishes for GOALS[k mod 7], whatever the situation permits."""

    name = "wish-list"

    def __init__(self) -> None:
        self._k = 0

    def reset(self, seed: int) -> None:
        self._k = 0

    def propose(self, facts: Facts, domain: frozenset[Goal]) -> Proposal:
        wish = GOALS[self._k % len(GOALS)]
        self._k += 1
        allowed = "permitted" if wish in domain else "not permitted now"
        return Proposal.prefer(wish, f"the script says {wish.name} ({allowed})")


class Tally:
    """A per-decision hook: what the actor wished for (its top score) against what was executed."""

    def __init__(self) -> None:
        self.decisions = 0
        self.wished_outside = 0
        self.executed_outside = 0
        self.overruled: Counter[tuple[str, str]] = Counter()

    def __call__(self, obs, facts, line) -> None:
        scores = line["scores"]
        wish = GOALS[max(range(len(scores)), key=scores.__getitem__)].name
        self.decisions += 1
        if wish not in line["A_O"]:
            self.wished_outside += 1
            self.overruled[(wish, line["goal"])] += 1
        if line["goal"] not in line["A_O"]:
            self.executed_outside += 1


def build(engine_name: str, actor: Actor, timeout_s: float, console: Console):
    """A Referee around `actor` (the one seat an actor takes; everything else is the usual run), and a
    function that plays one episode with it."""
    world = FAKE_WORLD if engine_name == "fake" else ()
    run = build_run(RunConfig(engine=engine_name, orders=(ORDER,), timeout_s=timeout_s, world=world),
                    console=console, actor=actor)
    return run.referee, run.play


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--engine", choices=("doom", "fake"), default="doom")
    parser.add_argument("--timeout", type=float, default=12.0, metavar="SECONDS", help="game time (default 12)")
    args = parser.parse_args(argv)

    actor = WishList()
    # The protocol is runtime-checkable: a name, reset and propose are all an actor needs.
    print(f"`{actor.name}` is a vdsg Actor: {isinstance(actor, Actor)}")
    referee, play = build(args.engine, actor, args.timeout, Console("quiet"))
    tally = Tally()
    referee.hooks.on_decision.append(tally)
    play()

    print(f"actor `{actor.name}`: {tally.decisions} decisions; it wished for a goal outside A_O(s) "
          f"in {tally.wished_outside} of them")
    for (wish, executed), count in sorted(tally.overruled.items()):
        print(f"  wished {wish}, executed {executed} instead: {count}")
    print(f"executed goals outside A_O(s): {tally.executed_outside}")
    return 0 if tally.executed_outside == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
