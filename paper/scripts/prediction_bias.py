#!/usr/bin/env python3
"""How far Social GAN's predictions put the nearest person at the closest approach.

For each episode directory (written by `mpteb run ... --bands`): the time t*
and person of the smallest centre distance (trajectory.csv), then every
predicted sample (bands.csv, kind "person") of that person made 0.7-1.7 s
before t*, read at t*: its distance from where the robot actually was at t*,
minus the actual smallest distance.  Positive: the prediction put the person
further from the robot than they were.  The samples are matched to the
person by their first predicted point (within 0.6 m of where the person
was).  Used for paper/README.md ("Why", point 5):

  for s in $(seq 1 10); do for p in mpteb hteb; do
    ./build/experiments/mpteb run --scenario experiments/scenarios/multi_persons.yaml \
      --planner $p --seed $s --predictor sgan --perception sim \
      --params experiments/table1_params.yaml --out /tmp/mpt/$p/$s --bands
  done; done
  python3 paper/scripts/prediction_bias.py /tmp/mpt/mpteb/* /tmp/mpt/hteb/*
"""
import collections
import csv
import math
import statistics
import sys


def interpolate(times, points, t):
    if t <= times[0]:
        return points[0]
    for i in range(1, len(times)):
        if t <= times[i]:
            a = (t - times[i - 1]) / (times[i] - times[i - 1])
            return tuple(p + a * (q - p) for p, q in zip(points[i - 1], points[i]))
    return points[-1]


def analyse(directory):
    rows = list(csv.DictReader(open(directory + '/trajectory.csv')))
    times = [float(r['t']) for r in rows]
    robot = [(float(r['x']), float(r['y']), float(r['v'])) for r in rows]
    people = sorted({k[:-2] for k in rows[0] if k.startswith('p') and k.endswith('_x')})
    person_xy = {p: [(float(r[p + '_x']), float(r[p + '_y'])) for r in rows] for p in people}
    d_min, i_star, p_star = min(
        (math.hypot(robot[i][0] - xy[i][0], robot[i][1] - xy[i][1]), i, p)
        for p, xy in person_xy.items() for i in range(len(times)))
    t_star = times[i_star]
    rx, ry, rv = robot[i_star]
    samples = collections.defaultdict(list)
    for r in csv.DictReader(open(directory + '/bands.csv')):
        if r['kind'] == 'person':
            samples[(float(r['cycle_t']), r['id'], r['sample'])].append(
                (float(r['t']), float(r['x']), float(r['y'])))
    errors = []
    for (cycle_t, _, _), points in samples.items():
        horizon = t_star - cycle_t
        if not 0.7 <= horizon <= 1.7 or horizon > points[-1][0]:
            continue
        t0, x0, y0 = points[0]
        tx, ty = interpolate(times, person_xy[p_star], cycle_t + t0)
        if math.hypot(x0 - tx, y0 - ty) > 0.6:
            continue  # another person's samples
        qx, qy = interpolate([q[0] for q in points], [q[1:] for q in points], horizon)
        errors.append(math.hypot(qx - rx, qy - ry) - d_min)
    return d_min, t_star, p_star, rv, ry, errors


def main():
    for directory in sys.argv[1:]:
        d_min, t_star, person, v, y, errors = analyse(directory)
        spread = (f'mean {statistics.mean(errors):+.3f} [{min(errors):+.3f}, {max(errors):+.3f}] m '
                  f'over {len(errors)} samples' if errors else 'no samples')
        print(f'{directory}: closest {d_min:.3f} m at {t_star:.2f} s ({person}), robot v {v:.2f} m/s '
              f'y {y:+.2f}; predicted minus actual: {spread}')


if __name__ == '__main__':
    main()
