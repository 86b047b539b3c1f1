"""Speed of the bundled Wolfenstein engine: one decision (8 tics of world) plus one rendered frame.

Usage: .venv/bin/python benchmarks/wolf_speed.py [--map N] [--decisions N] [--seed S]

A fixed scripted pattern (walk, turn, strafe, fire, use) is replayed on the chosen shipped map;
each `step(command, 8)` is timed with perf_counter, and so are the world tics and the render on
their own. Prints the median and the 90th percentile in milliseconds and the CPU model. The
issue's goal is a median under 3 ms.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import subprocess
import time

from vdsg.wolf.engine.controls import tic_inputs
from vdsg.wolf.engine.engine import WolfEngine
from vdsg.wolf.engine.render import render
from vdsg.wolf.engine.tic import run_tic
from vdsg.spec import Button, ButtonVector, concrete_atoms, mask_command

PATTERN = (
    (Button.FORWARD,), (Button.FORWARD,), (Button.FORWARD, Button.TURN_LEFT), (Button.TURN_LEFT,),
    (Button.FORWARD, Button.SPEED), (Button.STRAFE_RIGHT,), (Button.TRIGGER,), (), (Button.USE,),
    (Button.TURN_RIGHT, Button.FORWARD), (Button.BACK,), (Button.TURN_RIGHT,),
)


def command(buttons: tuple[Button, ...]):
    pressed = tuple(b in buttons for b in Button)
    return mask_command(ButtonVector(pressed), concrete_atoms(), [])


def cpu_model() -> str:
    try:
        out = subprocess.run(["lscpu"], capture_output=True, text=True, check=True).stdout
        for line in out.splitlines():
            if line.startswith("Model name:"):
                return line.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    return platform.processor() or "unknown"


def percentile(values: list[float], q: float) -> float:
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(q * len(ordered)))]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--map", type=int, default=1)
    parser.add_argument("--decisions", type=int, default=600)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    commands = [command(b) for b in PATTERN]
    steps, tics_only, renders = [], [], []
    with WolfEngine(map_number=args.map) as engine:
        engine.reset(args.seed)
        for i in range(args.decisions):
            cmd = commands[i % len(commands)]
            start = time.perf_counter()
            obs = engine.step(cmd, engine.units.tics_per_decision)
            steps.append(time.perf_counter() - start)
            if obs.terminal:
                engine.reset(args.seed + i)
            world = engine.world
            start = time.perf_counter()
            for tic_input in tic_inputs(cmd, engine.units.tics_per_decision):
                run_tic(world, tic_input)
                if world.game.playstate:
                    break
            tics_only.append(time.perf_counter() - start)
            if world.game.playstate:
                engine.reset(args.seed + i)
                world = engine.world
            start = time.perf_counter()
            render(world, engine._textures, engine._atlas)
            renders.append(time.perf_counter() - start)
    ms = 1000.0
    print(f"machine: {cpu_model()} ({platform.machine()}), python {platform.python_version()}")
    print(f"map {args.map}, {args.decisions} decisions of {engine.units.tics_per_decision} tics")
    print(f"step (8 tics + frame + detail): median {statistics.median(steps) * ms:.3f} ms, "
          f"p90 {percentile(steps, 0.9) * ms:.3f} ms")
    print(f"  8 world tics alone:          median {statistics.median(tics_only) * ms:.3f} ms")
    print(f"  one frame alone:             median {statistics.median(renders) * ms:.3f} ms")


if __name__ == "__main__":
    main()
