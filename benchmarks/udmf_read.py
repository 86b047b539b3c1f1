"""How long reading a UDMF map takes: every map the vizdoom package ships, parsed through the
TEXTMAP grammar into DoomMap records, beside the classic reader on Freedoom's E1M1.

    .venv/bin/python benchmarks/udmf_read.py            # best of 3 per map
    .venv/bin/python benchmarks/udmf_read.py --repeat 5

Each map is read `--repeat` times with the reader's cache cleared, and the best time is printed
with the TEXTMAP's size and token count. The machine's load average is printed too: on a shared
machine the figures scale with it.
"""

from __future__ import annotations

import argparse
import glob
import os
import time

import omg
import vizdoom

from vdsg.doom import udmf
from vdsg.doom.wad import load_map


def textmap_of(path: str) -> str:
    wad = omg.WadIO(path)
    try:
        names = [e.name for e in wad.entries]
        return wad.read(names.index("TEXTMAP")).decode("latin-1")
    finally:
        wad.close()


def best(fn, repeat: int) -> float:
    times = []
    for _ in range(repeat):
        udmf.build_udmf_map.cache_clear()
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return min(times)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    args = parser.parse_args()
    folder = os.path.dirname(vizdoom.__file__)
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores; best of {args.repeat}")
    udmf.parse_textmap('namespace = "zdoom";')  # build the parser once, outside the timings
    print(f"{'map':<32} {'bytes':>8} {'tokens':>7} {'lines':>6} {'ms':>8}")
    for path in sorted(glob.glob(os.path.join(folder, "scenarios", "*.wad"))):
        text = textmap_of(path)
        tokens = sum(1 for _ in udmf._parser().lex(text))
        doom_map = load_map(path, "MAP01")
        ms = 1000 * best(lambda: load_map(path, "MAP01"), args.repeat)
        print(f"{os.path.basename(path):<32} {len(text):>8} {tokens:>7} {len(doom_map.linedefs):>6} {ms:>8.1f}")
    iwad = os.path.join(folder, "freedoom1.wad")
    ms = 1000 * best(lambda: load_map(iwad, "E1M1"), args.repeat)
    print(f"{'freedoom1.wad E1M1 (classic)':<32} {'':>8} {'':>7} {len(load_map(iwad, 'E1M1').linedefs):>6} {ms:>8.1f}")


if __name__ == "__main__":
    main()
