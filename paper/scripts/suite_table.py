#!/usr/bin/env python3
"""The development suite's table: scenario x planner.

Usage: suite_table.py RUNS.csv [--full]

Reads the runs.csv of `mpteb experiment experiments/development/suite.yaml`
and prints one markdown table, a row per scenario and people model, a column
per planner.  Each cell: success in % of the runs, robot-at-fault contacts
(collisions_robot_on_person, summed), mean time to the goal of the
successful runs (s), mean minimum centre distance to a person (m) and mean
time stopped (time_not_moving_s, s).  With --full every mean carries its 95%
interval (Student t) and the success its 95% Wilson interval.  A cell whose
runs are all one episode (no randomness in the planner or the people: every
seed the same) is marked with a dagger after its contacts, which are then
the one episode's, and has no intervals.
"""

import argparse
import csv
import math
import statistics
import sys
from collections import OrderedDict, defaultdict

# Student t quantiles (two-sided 95%) by degrees of freedom; 1.96 beyond.
_T95 = {1: 12.706, 2: 4.303, 3: 3.182, 4: 2.776, 5: 2.571, 6: 2.447,
        7: 2.365, 8: 2.306, 9: 2.262, 10: 2.228, 11: 2.201, 12: 2.179,
        13: 2.160, 14: 2.145, 15: 2.131, 16: 2.120, 17: 2.110, 18: 2.101,
        19: 2.093, 20: 2.086, 25: 2.060, 30: 2.042, 40: 2.021, 60: 2.000,
        120: 1.980}


def t95(dof):
    if dof in _T95:
        return _T95[dof]
    for d in sorted(_T95):
        if d > dof:
            return _T95[d]
    return 1.96


def mean_interval(values):
    """Mean and half-width of its 95% interval (0 for fewer than 2)."""
    if not values:
        return None, None
    m = statistics.fmean(values)
    if len(values) < 2:
        return m, 0.0
    return m, t95(len(values) - 1) * statistics.stdev(values) / math.sqrt(
        len(values))


def wilson(successes, n):
    """95% Wilson score interval of a proportion."""
    if n == 0:
        return 0.0, 0.0
    z = 1.96
    p = successes / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    return max(0.0, centre - half), min(1.0, centre + half)


# What tells two episodes apart.
_EPISODE = ("success", "total_time_s", "path_length_m", "min_hr_center_m",
            "time_not_moving_s", "collisions")


def row_label(run):
    model = {"social_force": "sf people", "orca": "orca people",
             "replay": "replay"}.get(run["variant"], run["variant"])
    return f"`{run['scenario']}` ({model})"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs")
    parser.add_argument("--full", action="store_true",
                        help="95%% intervals in every cell")
    args = parser.parse_args()
    try:
        with open(args.runs, newline="") as f:
            runs = list(csv.DictReader(f))
    except OSError as e:
        sys.exit(f"suite_table.py: {args.runs}: {e.strerror}")
    needed = {"scenario", "planner", "variant", "success",
              "collisions_robot_on_person", "total_time_s", "min_hr_center_m",
              "time_not_moving_s"}
    if not runs or not needed <= set(runs[0]):
        sys.exit(f"suite_table.py: {args.runs}: expected a runs.csv with the "
                 f"columns {', '.join(sorted(needed))}")
    rows = OrderedDict()
    planners = []
    cells = defaultdict(list)
    for run in runs:
        rows.setdefault(row_label(run), None)
        if run["planner"] not in planners:
            planners.append(run["planner"])
        cells[(row_label(run), run["planner"])].append(run)

    def one_episode(group):
        return len(group) > 1 and len(
            {tuple(r[c] for c in _EPISODE) for r in group}) == 1

    def contacts(group):
        return sum(int(r["collisions_robot_on_person"]) for r in group)

    def cell(group, faults=None):
        if not group:
            return "-"
        n = len(group)
        ok = [r for r in group if r["success"] == "1"]
        if faults is None:
            faults = contacts(group)
        time, time_h = mean_interval([float(r["total_time_s"]) for r in ok])
        dist, dist_h = mean_interval([float(r["min_hr_center_m"])
                                      for r in group
                                      if r["min_hr_center_m"] not in ("", "inf")])
        stop, stop_h = mean_interval([float(r["time_not_moving_s"])
                                      for r in group])
        success = 100.0 * len(ok) / n
        time_text = "-" if time is None else f"{time:.1f}"
        dist_text = "-" if dist is None else f"{dist:.2f}"
        # A planner without randomness among people without it (ORCA people
        # on a scripted route, a recording) runs one episode for every seed.
        if one_episode(group):
            return (f"{success:.0f} · {faults // n}† · {time_text} · "
                    f"{dist_text} · {stop:.1f}")
        if not args.full:
            return (f"{success:.0f} · {faults} · {time_text} · {dist_text} · "
                    f"{stop:.1f}")
        lo, hi = wilson(len(ok), n)
        if time is not None:
            time_text += f" ±{time_h:.1f}"
        if dist is not None:
            dist_text += f" ±{dist_h:.2f}"
        return (f"{success:.0f} [{100 * lo:.0f}, {100 * hi:.0f}] · {faults} · "
                f"{time_text} · {dist_text} · {stop:.1f} ±{stop_h:.1f}")

    print("| scenario (people) | " + " | ".join(planners) + " |")
    print("|---|" + "---|" * len(planners))
    for label in rows:
        print(f"| {label} | " +
              " | ".join(cell(cells[(label, p)]) for p in planners) + " |")
    # All scenarios of a kind together.
    kinds = OrderedDict()
    for run in runs:
        kinds.setdefault(row_label(run).split(" (", 1)[1].rstrip(")"), [])
    for run in runs:
        kinds[row_label(run).split(" (", 1)[1].rstrip(")")].append(run)
    # A one-episode cell's contacts count once.
    for kind, group in kinds.items():
        texts = []
        for p in planners:
            mine = [r for r in group if r["planner"] == p]
            faults = 0
            for label in rows:
                c = [r for r in mine if row_label(r) == label]
                faults += contacts(c) // len(c) if one_episode(c) else contacts(c)
            texts.append(cell(mine, faults))
        print(f"| **all, {kind}** | " + " | ".join(texts) + " |")


if __name__ == "__main__":
    main()
