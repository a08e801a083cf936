#!/usr/bin/env python3
"""Paired differences between two planners of one experiment, per scenario.

Reads a runs.csv written by `mpteb experiment` (or `mpteb table`) and, for
each scenario and variant where both planners ran, pairs their episodes by
seed (same scene, same people, same sensor noise) and prints, per metric,
the mean of (A - B) with its 95% interval (Student t), and in how many
seeds A was larger.  Pairing removes the seed-to-seed spread that the two
planners share, so the interval is much narrower than the one between two
separate means.  Success is also given as counts.  Used for paper/README.md
("What we found, plainly"):

  ./build/experiments/mpteb experiment experiments/development/seeds40.yaml \
    --out out/dev_seeds40 --jobs 2
  python3 paper/scripts/paired_differences.py out/dev_seeds40/runs.csv mpteb hteb

Usage: paired_differences.py RUNS.csv PLANNER_A PLANNER_B [METRIC...]
(default metrics: min_hr_center_m total_time_s).
"""
import collections
import csv
import math
import statistics
import sys

# Two-sided 95% quantiles of Student's t for 1..30 degrees of freedom; 1.96
# beyond.
T95 = [12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
       2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
       2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042]


def t95(dof):
    return T95[dof - 1] if dof <= len(T95) else 1.96


def main(argv):
    if len(argv) < 4:
        sys.exit(__doc__)
    path, a, b = argv[1], argv[2], argv[3]
    metrics = argv[4:] or ['min_hr_center_m', 'total_time_s']
    runs = collections.defaultdict(dict)
    try:
        with open(path, newline='') as f:
            for row in csv.DictReader(f):
                key = (row['scenario'], row['variant'], row['planner'])
                runs[key][row['seed']] = row
    except (OSError, KeyError) as e:
        sys.exit(f'{path}: cannot read runs ({e})')
    cells = sorted({(s, v) for (s, v, _) in runs})
    printed = 0
    for scenario, variant in cells:
        ra = runs.get((scenario, variant, a), {})
        rb = runs.get((scenario, variant, b), {})
        seeds = sorted(set(ra) & set(rb), key=int)
        if not seeds:
            continue
        printed += 1
        sa = sum(int(ra[s]['success']) for s in seeds)
        sb = sum(int(rb[s]['success']) for s in seeds)
        print(f'{scenario} [{variant}], {len(seeds)} seeds: success '
              f'{a} {sa}, {b} {sb}')
        for m in metrics:
            try:
                d = [float(ra[s][m]) - float(rb[s][m]) for s in seeds]
            except KeyError:
                sys.exit(f'{path}: no column {m}')
            d = [x for x in d if math.isfinite(x)]
            if len(d) < 2:
                print(f'  {m}: fewer than 2 finite pairs')
                continue
            mean = statistics.mean(d)
            half = t95(len(d) - 1) * statistics.stdev(d) / math.sqrt(len(d))
            larger = sum(x > 0 for x in d)
            print(f'  {m}: {a} - {b} = {mean:+.3f} [{mean - half:+.3f}, '
                  f'{mean + half:+.3f}], {a} larger in {larger} of {len(d)}')
    if printed == 0:
        sys.exit(f'{path}: no scenario where both {a} and {b} ran')


if __name__ == '__main__':
    main(sys.argv)
