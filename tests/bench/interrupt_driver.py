"""`python -m tests.bench.interrupt_driver OUT_DIR SEEDS`: a bench of slow fake episodes, to be stopped with SIGINT.

Prints one JSON line with the rows and whether the bench was interrupted; exit 130 when it was.
"""

from __future__ import annotations

import json
import signal
import sys
from pathlib import Path

from vdsg.bench.runner import episodes_for, run_bench
from vdsg.session import RunConfig

from .players import play_slow


def main() -> int:
    # A process started in the background may inherit SIGINT ignored; Ctrl-C must reach this one.
    signal.signal(signal.SIGINT, signal.default_int_handler)
    out, seeds = Path(sys.argv[1]), int(sys.argv[2])
    episodes = episodes_for(RunConfig(engine="fake"), range(1, seeds + 1), out)
    result = run_bench(episodes, workers=2, play=play_slow)
    print(json.dumps({"interrupted": result.interrupted, "rows": [r.to_json() for r in result.rows]}), flush=True)
    return 130 if result.interrupted else 0


if __name__ == "__main__":
    sys.exit(main())
