#!/usr/bin/env python3
"""The bindings' overhead on one planning call.

Times Planner.plan(request) from Python against the same planner planning
the same request in C++ (Planner.time_plans: a loop around Plan() with the
GIL released, no conversion), warm as in the closed loop: the benchmarks'
standard scene (experiments/bench, BM_TebCycle / BM_MptebCycle) with five
walking people of three sampled futures each.  Both are timed in
alternating blocks, so that a machine busy with other work slows both
alike; the medians and their ratio are printed.

  PYTHONPATH=build/python /usr/bin/python3 python/bench/plan_overhead.py
"""
import argparse
import math
import random
import statistics
import time

import mpteb


def people(count, seed=11):
    """Walkers around the standard scene's corridor, 3 futures of 12 points
    0.4 s apart fanning out by +-10 degrees."""
    rng = random.Random(seed)
    out = []
    for i in range(count):
        x, y = rng.uniform(2.0, 9.0), rng.uniform(-2.5, 2.5)
        heading, speed = rng.uniform(-math.pi, math.pi), rng.uniform(0.6, 1.2)
        times = [0.4 * j for j in range(1, 13)]
        samples = []
        for k in range(3):
            h = heading + math.radians(10.0 * (k - 1))
            samples.append([(x + t * speed * math.cos(h), y + t * speed * math.sin(h))
                            for t in times])
        out.append(mpteb.PredictedPerson(
            i, (x, y), (speed * math.cos(heading), speed * math.sin(heading)),
            times=times, samples=samples))
    return out


def measure(name, calls, blocks):
    request = mpteb.PlanRequest.standard_scene()
    request.people = people(5)
    planner = mpteb.Planner(name)
    planner.plan(request)  # the previous cycle: warm from here on
    in_cpp, in_python = [], []
    per_block = max(1, calls // blocks)
    for _ in range(blocks):
        in_cpp += planner.time_plans(request, per_block)
        for _ in range(per_block):
            start = time.perf_counter()
            planner.plan(request)
            in_python.append((time.perf_counter() - start) * 1e3)
    return statistics.median(in_cpp), statistics.median(in_python), len(in_cpp)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--calls", type=int, default=400,
                        help="calls per planner and side (default 400)")
    parser.add_argument("--blocks", type=int, default=20,
                        help="alternations of the two sides (default 20)")
    parser.add_argument("--planners", nargs="+", default=["teb", "mpteb"])
    args = parser.parse_args()
    if args.calls < 1 or args.blocks < 1:
        parser.error("--calls and --blocks must be >= 1")
    print("| planner | calls | C++ median (ms) | Python median (ms) | overhead |")
    print("|---|---|---|---|---|")
    for name in args.planners:
        cpp, py, n = measure(name, args.calls, args.blocks)
        print(f"| {name} | {n} | {cpp:.3f} | {py:.3f} | {100.0 * (py / cpp - 1.0):+.1f}% "
              f"({1e3 * (py - cpp):+.0f} us) |")


if __name__ == "__main__":
    main()
