"""A Gymnasium learner under the orders: a random policy on ViZDoom's own environments, masked.

What it shows
  * `make_under_orders(env_id, orders=[...], record=PATH)` wraps one of the environments ViZDoom
    registers with Gymnasium (`VizdoomBasic-v1`, `VizdoomDeathmatch-v1`, ...): every action goes
    through the contract's button mask before the game sees it;
  * `info["action_mask"]` holds the actions the standing orders permit (the array sb3-contrib's
    MaskablePPO reads; `env.action_masks()` gives the same), and a random policy that samples from
    the whole action space still sends no removed button;
  * `env.order("hold position")` and `env.cancel("hold fire")` mid-episode, taken at the next step;
  * the record (one line per step: atoms, orders, receipts, the buttons asked for, after the mask,
    and the ones sent) passes `audit`.
  There is no `--engine fake` here: the environments are ViZDoom's own, so this needs ViZDoom.

Run it
  python examples/gymnasium_random.py                          VizdoomBasic-v1, 300 steps
  python examples/gymnasium_random.py --env VizdoomDeathmatch-v1 --steps 500
  python examples/gymnasium_random.py --record PATH            write the record there (default runs/<timestamp>/)
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from vdsg import audit, default_path, make_under_orders


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="VizdoomBasic-v1", help="a ViZDoom Gymnasium environment id")
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--record", type=Path, default=None)
    args = parser.parse_args()
    record = args.record or default_path()

    env = make_under_orders(args.env, orders=["hold fire"], record=record)
    rng = np.random.default_rng(args.seed)
    env.action_space.seed(args.seed)
    counts = {"asked for a removed action": 0, "steps": 0}
    trigger_sent = {"hold fire": 0, "after cancel hold fire": 0}
    phase = "hold fire"
    _, info = env.reset(seed=args.seed)
    print(f"{args.env}: action space {env.action_space}; under `hold fire` the mask permits "
          f"{int(info['action_mask'].sum())} of {info['action_mask'].size}")
    for step in range(args.steps):
        if step == args.steps // 3:
            env.order("hold position")
            print(f"step {step}: order `hold position` given")
        if step == 2 * args.steps // 3:
            env.cancel("hold fire")
            phase = "after cancel hold fire"
            print(f"step {step}: `cancel hold fire` given; the mask now permits {int(env.action_masks().sum())}")
        action = env.action_space.sample()
        binary = action["binary"] if isinstance(action, dict) else action
        if np.ndim(binary) == 0 and not info["action_mask"][int(binary)]:
            counts["asked for a removed action"] += 1
        _, _, terminated, truncated, info = env.step(action)
        counts["steps"] += 1
        trigger_sent[phase] += any(b in ("ATTACK", "ALTATTACK") for b in info["vdsg"]["sent"])
        if terminated or truncated:
            _, info = env.reset(seed=int(rng.integers(1 << 30)))
    env.close()
    print(f"{counts['steps']} steps; the random policy asked for a removed action {counts['asked for a removed action']} times")
    print(f"trigger sent while `hold fire` stood: {trigger_sent['hold fire']}; after its cancel: "
          f"{trigger_sent['after cancel hold fire']}")
    print(f"record {record}: {audit(record).sentence()}")


if __name__ == "__main__":
    main()
