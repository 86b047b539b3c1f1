"""Orders at the wheel: `hold fire` stands from the start; halfway through, `cancel hold fire`.

What it shows
  * an order given before the game starts is in force from the first decision, and its receipt is
    on the console;
  * while `hold fire` stands the trigger never reaches the engine, whatever the pilot meets;
  * an order given while the game runs — here by a scripted operator calling `Referee.submit`,
    the same call `vdsg play --interactive` makes for each line typed — takes effect at the next
    decision, and `cancel ...` withdraws a standing order;
  * once it is withdrawn the rule policy may ATTACK again.

Run it
  python examples/orders.py                  DOOM: embedded Freedoom E1M1, skill 3
  python examples/orders.py --engine fake    the scripted test engine (no game needed)
"""

from __future__ import annotations

import argparse

from vdsg import Console, Referee, RunConfig, Thing, build_run

STANDING = "hold fire"
CANCEL = "cancel hold fire"

# The fake world: with no map to route on, the fake pilot explores toward the deepest open space,
# the north-east corner; a target stands in that corner, in view all the way, and a health pickup
# lies off the path.
FAKE_WORLD = (
    Thing(1, "enemy", 199, 199, health=30.0),
    Thing(2, "health", -50, 40),
)


def build_referee(engine_name: str, timeout_s: float, console: Console):
    """The referee and the function that plays its one episode (and closes the engine after it)."""
    world = FAKE_WORLD if engine_name == "fake" else ()
    run = build_run(RunConfig(engine=engine_name, orders=(STANDING,), timeout_s=timeout_s, world=world),
                    console=console)
    return run.referee, run.play


class ScriptedOperator:
    """Types `CANCEL` once the game clock passes `at_s`; counts trigger presses on each side of it.

    It is a per-decision hook: it reads the line the referee has just recorded and never touches
    the decision. What it submits is queued exactly like typed text, for the next decision.
    """

    def __init__(self, referee: Referee, at_s: float) -> None:
        self.referee = referee
        self.at_s = at_s
        self.sent = False
        self.tally = {"standing": [0, 0, 0], "cancelled": [0, 0, 0]}  # decisions, enemy in view, trigger

    def __call__(self, obs, facts, line) -> None:
        phase = "standing" if any(o["text"] == STANDING for o in line["orders"]) else "cancelled"
        self.tally[phase][0] += 1
        self.tally[phase][1] += line["atoms"]["enemy_in_view"]
        self.tally[phase][2] += "trigger" in line["masked"]["pressed"]
        if not self.sent and obs.tic / self.referee.engine.units.tics_per_second >= self.at_s:
            self.sent = True
            self.referee.submit(CANCEL)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--engine", choices=("doom", "fake"), default="doom")
    parser.add_argument("--timeout", type=float, default=24.0, metavar="SECONDS", help="game time (default 24)")
    args = parser.parse_args(argv)

    console = Console("text")
    referee, play = build_referee(args.engine, args.timeout, console)
    operator = ScriptedOperator(referee, at_s=args.timeout / 2)
    referee.hooks.on_decision.append(operator)
    play()

    for phase, words in (("standing", f"while `{STANDING}` stood"), ("cancelled", f"after `{CANCEL}`")):
        decisions, in_view, fired = operator.tally[phase]
        print(f"{words}: {decisions} decisions, an enemy in view in {in_view}, trigger pressed in {fired}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
