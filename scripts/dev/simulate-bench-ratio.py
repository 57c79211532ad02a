#!/usr/bin/env python3
"""The whole `ecowalker simulate --no-recording` against its own `ecowalker bench` closed loop, on one
core, for one or more binaries (e.g. this build and a build of an older commit), interleaved.

    python3 scripts/dev/simulate-bench-ratio.py target/release/ecowalker [OTHER_BINARY ...] [--rounds N]

Each round runs, for each binary in turn, the command three times (timed from spawn to exit) and
`bench --repeat 3`; the best of each is reported, with their ratio. A benchmark, not a test: the
figures depend on the machine and the hour.
"""
import argparse
import re
import subprocess
import time

parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
parser.add_argument("binaries", nargs="+")
parser.add_argument("--rounds", type=int, default=6)
parser.add_argument("--core", default="1", help="the CPU to pin to (taskset -c)")
args = parser.parse_args()

best = {b: [float("inf"), float("inf")] for b in args.binaries}
for _ in range(args.rounds):
    for b in args.binaries:
        for _ in range(3):
            t = time.perf_counter()
            subprocess.run(["taskset", "-c", args.core, b, "simulate", "--no-recording"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
            best[b][0] = min(best[b][0], time.perf_counter() - t)
        out = subprocess.run(["taskset", "-c", args.core, b, "bench", "--repeat", "3"],
                             capture_output=True, text=True, check=True).stdout
        wall = re.search(r"closed loop: .*\(([0-9.]+) s wall\)", out)
        if wall is None:
            raise SystemExit(f"{b}: no closed-loop line in the bench's output:\n{out}")
        best[b][1] = min(best[b][1], float(wall.group(1)))
for b, (simulate, bench) in best.items():
    print(f"{b}: simulate --no-recording {simulate:.3f} s, bench closed loop {bench:.3f} s, ratio {simulate / bench:.2f}")
