#!/usr/bin/env python3
"""What moved between two runs of the same grid: per cell, success rate,
robot-at-fault and people-at-fault contacts, minimum centre distance and
time to the goal, before -> after, from two summary.csv files of
`mpteb experiment` (or `mpteb table`).

Usage: compare_summaries.py BEFORE/summary.csv AFTER/summary.csv [--all]
Without --all only the cells where success, contacts, distance (by more
than 0.01 m) or time (by more than 0.1 s) moved are printed.
"""
import csv
import sys

KEY = ('scenario', 'planner', 'variant', 'predictor', 'perception')


def load(path):
    with open(path, newline='') as f:
        return {tuple(r[k] for k in KEY): r for r in csv.DictReader(f)}


def num(row, field):
    try:
        return float(row[field])
    except (KeyError, ValueError):
        return float('nan')


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    before, after = load(argv[1]), load(argv[2])
    show_all = '--all' in argv[3:]
    print('| scenario | planner | variant | predictor | perception '
          '| success | robot-at-fault | person-at-fault | min H-R centre m | time s |')
    print('|---|---|---|---|---|---|---|---|---|---|')
    for key, b in before.items():
        a = after.get(key)
        if a is None:
            continue
        runs = num(b, 'runs')
        cols = []
        moved = False
        for field, scale, tol, fmt in (
                ('success_mean', 100, 0.5, '{:.0f}%'),
                ('collisions_robot_on_person_mean', runs, 0.5, '{:.0f}'),
                ('collisions_person_on_robot_mean', runs, 0.5, '{:.0f}'),
                ('min_hr_center_m_mean', 1, 0.01, '{:.3f}'),
                ('total_time_s_mean', 1, 0.1, '{:.1f}')):
            x, y = num(b, field) * scale, num(a, field) * scale
            if abs(x - y) > tol:
                moved = True
            cols.append(fmt.format(x) + ' -> ' + fmt.format(y))
        if moved or show_all:
            print('| ' + ' | '.join(key) + ' | ' + ' | '.join(cols) + ' |')


if __name__ == '__main__':
    main(sys.argv)
