#!/usr/bin/env python3
"""The compact tables of paper/README.md's ablations, from a summary.csv.

Each cell is "minimum centre distance (mean ± 95% half-width), mean time to
the goal, success rate", as `mpteb experiment` wrote them in summary.csv;
one row per scenario (in the file's order) and per value of any further
--rows field, one column per value of the --cols field(s).  Example, the
social-terms ablation:

  python3 paper/scripts/cells.py paper/results/ablations/social_edges/summary.csv --cols variant

Usage: cells.py SUMMARY.csv --cols FIELD[,FIELD] [--rows FIELD[,FIELD]]
       [--no-time] [--split-variant A,B]
Fields: scenario, planner, variant, predictor, perception.  --rows always
starts with scenario.  --split-variant A,B splits each variant at its last
underscore into two more fields, A before it and B after it, for grids
whose variants name two settings (screening.yaml's `k1keep2_scripted`:
--split-variant setting,people --rows people --cols planner,setting).
"""
import csv
import sys


def main(argv):
    args = argv[1:]
    if not args or args[0].startswith('-'):
        sys.exit(__doc__)
    path = args[0]
    cols, rows, time, split = None, ['scenario'], True, None
    i = 1
    while i < len(args):
        if args[i] == '--cols' and i + 1 < len(args):
            cols = args[i + 1].split(',')
            i += 2
        elif args[i] == '--rows' and i + 1 < len(args):
            rows += [f for f in args[i + 1].split(',') if f != 'scenario']
            i += 2
        elif args[i] == '--no-time':
            time = False
            i += 1
        elif args[i] == '--split-variant' and i + 1 < len(args):
            split = args[i + 1].split(',')
            if len(split) != 2:
                sys.exit('--split-variant needs two names, A,B')
            i += 2
        else:
            sys.exit('unknown argument %r\n%s' % (args[i], __doc__))
    if cols is None:
        sys.exit('--cols is required\n' + __doc__)
    with open(path) as f:
        table = list(csv.DictReader(f))
    if not table:
        sys.exit('%s: no rows' % path)
    if split:
        for r in table:
            if '_' not in r['variant']:
                sys.exit('%s: variant %r has no underscore to split at' %
                         (path, r['variant']))
            r[split[0]], r[split[1]] = r['variant'].rsplit('_', 1)
    for field in rows + cols:
        if field not in table[0]:
            sys.exit('%s: no column %r' % (path, field))

    # Keys in nested order: by the first appearance of each field's value
    # in the file, the first field outermost (scenarios in the file's
    # order, and within one the second field's values in theirs).
    def ordered(fields):
        first = [{} for _ in fields]
        keys = []
        for r in table:
            key = tuple(r[k] for k in fields)
            for n, value in enumerate(key):
                first[n].setdefault(value, len(first[n]))
            if key not in keys:
                keys.append(key)
        return sorted(keys, key=lambda k: [first[n][v] for n, v in
                                           enumerate(k)])

    row_keys, col_keys = ordered(rows), ordered(cols)
    cells = {}
    for r in table:
        cell = '%.2f ± %.2f' % (float(r['min_hr_center_m_mean']),
                                float(r['min_hr_center_m_ci95']))
        if time:
            cell += ', %.1f s' % float(r['total_time_s_mean'])
        cell += ', %.0f%%' % (100.0 * float(r['success_mean']))
        cells[(tuple(r[k] for k in rows), tuple(r[k] for k in cols))] = cell
    print('| ' + ' | '.join(rows + [' '.join(c) for c in col_keys]) + ' |')
    print('|' + '---|' * (len(rows) + len(col_keys)))
    for rk in row_keys:
        present = [cells.get((rk, ck)) for ck in col_keys]
        if all(p is None for p in present):
            continue
        print('| ' + ' | '.join(list(rk) + [p or '' for p in present]) +
              ' |')


if __name__ == '__main__':
    main(sys.argv)
