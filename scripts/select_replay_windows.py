#!/usr/bin/env python3
"""Chooses the replay scenarios' windows (experiments/scenarios/replay/).

Applies the rule of experiments/scenarios/replay/README.md to the test
recording of each ETH/UCY data set and writes one scenario YAML per chosen
window.  Python 3 standard library only.

    scripts/select_replay_windows.py [--data data/eth_ucy]
        [--out experiments/scenarios/replay] [--dry-run]

Prints, per data set, the robot's line and every chosen window with its
figures (people crossing the line, people present).
"""

import argparse
import math
import os
import statistics
import sys

# The data sets and their test recordings (the scenario keys
# people.replay.dataset and .recording; the first is the default).
RECORDINGS = {
    "eth": ["biwi_eth"],
    "hotel": ["biwi_hotel"],
    "univ": ["students001", "students003"],
    "zara1": ["crowds_zara01"],
    "zara2": ["crowds_zara02"],
}

ANNOTATION_PERIOD = 0.4  # s between annotated frames (data/eth_ucy/README.md)
MOVING_SPEED = 0.2       # m/s: slower annotation steps are standing
LINE_LENGTH = 8.0        # m, the robot's start-goal line
EDGE_MARGIN = 0.5        # m the line keeps inside the recording's extent
WINDOW = 40.0            # s, a window's duration
WINDOW_STEP = 10.0       # s between candidate windows' starts
WINDOWS_PER_SET = 4
CLEARANCE = 1.0          # m from everyone: start at the window's start,
                         # goal at its end
EPS = 1e-6               # s, as the simulator's presence tolerance


def load(path):
    """{person id: [(t, x, y), ...]} in time order, and the recording's length."""
    rows = []
    with open(path) as f:
        for line in f:
            parts = line.split()
            if not parts:
                continue
            rows.append((int(float(parts[0])), int(float(parts[1])),
                         float(parts[2]), float(parts[3])))
    frames = sorted({r[0] for r in rows})
    step = min(b - a for a, b in zip(frames, frames[1:]))
    first = frames[0]
    people = {}
    for frame, pid, x, y in rows:
        t = (frame - first) // step * ANNOTATION_PERIOD
        people.setdefault(pid, []).append((t, x, y))
    for track in people.values():
        track.sort()
    length = (frames[-1] - first) // step * ANNOTATION_PERIOD
    return people, length


def moving_segments(people):
    """(x0, y0, x1, y1) of every annotation step faster than MOVING_SPEED."""
    segments = []
    for track in people.values():
        for (t0, x0, y0), (t1, x1, y1) in zip(track, track[1:]):
            if math.hypot(x1 - x0, y1 - y0) / (t1 - t0) >= MOVING_SPEED:
                segments.append((x0, y0, x1, y1))
    return segments


def robot_line(people):
    """Start and goal of the robot's line, and the figures behind them."""
    segments = moving_segments(people)
    # Dominant walking axis: the length-weighted mean of the doubled
    # heading angles (an axis: walking either way along it counts the same).
    c = s = 0.0
    for x0, y0, x1, y1 in segments:
        length = math.hypot(x1 - x0, y1 - y0)
        heading = math.atan2(y1 - y0, x1 - x0)
        c += length * math.cos(2.0 * heading)
        s += length * math.sin(2.0 * heading)
    walk_axis = 0.5 * math.atan2(s, c)
    # The robot crosses it at right angles, through the median of the
    # moving people's positions (segment midpoints).
    cross = walk_axis + math.pi / 2.0
    if math.cos(cross) < -1e-12 or (abs(math.cos(cross)) <= 1e-12 and
                                    math.sin(cross) < 0.0):
        cross -= math.pi  # the robot drives toward +x (or +y)
    cross = math.atan2(math.sin(cross), math.cos(cross))
    cx = statistics.median((a + b) / 2.0 for a, _, b, _ in segments)
    cy = statistics.median((a + b) / 2.0 for _, a, _, b in segments)
    xs = [x for track in people.values() for _, x, _ in track]
    ys = [y for track in people.values() for _, _, y in track]
    box = (min(xs) + EDGE_MARGIN, min(ys) + EDGE_MARGIN,
           max(xs) - EDGE_MARGIN, max(ys) - EDGE_MARGIN)
    ux, uy = math.cos(cross), math.sin(cross)
    # The chord of the shrunk extent along the line through the centre.
    lo, hi = -math.inf, math.inf
    for centre, u, a, b in ((cx, ux, box[0], box[2]), (cy, uy, box[1], box[3])):
        if abs(u) < 1e-12:
            continue
        t0, t1 = sorted(((a - centre) / u, (b - centre) / u))
        lo, hi = max(lo, t0), min(hi, t1)
    length = min(LINE_LENGTH, hi - lo)
    # Centred on the median, shifted along the line just enough to fit.
    mid = min(max(0.0, lo + length / 2.0), hi - length / 2.0)
    start = (round(cx + ux * (mid - length / 2.0), 2),
             round(cy + uy * (mid - length / 2.0), 2))
    goal = (round(cx + ux * (mid + length / 2.0), 2),
            round(cy + uy * (mid + length / 2.0), 2))
    return {
        "walk_axis_deg": math.degrees(walk_axis),
        "centre": (cx, cy),
        "extent": (min(xs), min(ys), max(xs), max(ys)),
        "start": start,
        "goal": goal,
    }


def position_at(track, t):
    """Interpolated position at t, or None outside the track's annotations."""
    if t < track[0][0] - EPS or t > track[-1][0] + EPS:
        return None
    for (t0, x0, y0), (t1, x1, y1) in zip(track, track[1:]):
        if t <= t1:
            a = min(max((t - t0) / (t1 - t0), 0.0), 1.0)
            return (x0 + a * (x1 - x0), y0 + a * (y1 - y0))
    return track[-1][1], track[-1][2]


def cross2(ax, ay, bx, by):
    return ax * by - ay * bx


def segments_intersect(p, q, a, b):
    """Closed segments [p, q] and [a, b] share a point."""
    d1 = cross2(b[0] - a[0], b[1] - a[1], p[0] - a[0], p[1] - a[1])
    d2 = cross2(b[0] - a[0], b[1] - a[1], q[0] - a[0], q[1] - a[1])
    d3 = cross2(q[0] - p[0], q[1] - p[1], a[0] - p[0], a[1] - p[1])
    d4 = cross2(q[0] - p[0], q[1] - p[1], b[0] - p[0], b[1] - p[1])
    return d1 * d2 <= 0.0 and d3 * d4 <= 0.0 and not (
        d1 == d2 == d3 == d4 == 0.0 and
        (max(p[0], q[0]) < min(a[0], b[0]) or max(a[0], b[0]) < min(p[0], q[0]) or
         max(p[1], q[1]) < min(a[1], b[1]) or max(a[1], b[1]) < min(p[1], q[1])))


def crosses(track, begin, end, a, b):
    """The track's path within [begin, end] crosses segment [a, b]."""
    for (t0, x0, y0), (t1, x1, y1) in zip(track, track[1:]):
        if t1 < begin or t0 > end:
            continue
        lo, hi = max(t0, begin), min(t1, end)
        if hi <= lo:
            continue
        p = position_at([(t0, x0, y0), (t1, x1, y1)], lo)
        q = position_at([(t0, x0, y0), (t1, x1, y1)], hi)
        if segments_intersect(p, q, a, b):
            return True
    return False


def window_figures(people, begin, end, line):
    start, goal = line["start"], line["goal"]
    present = [pid for pid, tr in people.items()
               if tr[0][0] <= end + EPS and tr[-1][0] >= begin - EPS]
    crossing = [pid for pid in present
                if crosses(people[pid], begin, end, start, goal)]
    at_start = [position_at(people[pid], begin) for pid in present]
    at_end = [position_at(people[pid], end) for pid in present]
    at_start = [p for p in at_start if p is not None]
    at_end = [p for p in at_end if p is not None]
    start_clear = min((math.dist(p, start) for p in at_start), default=math.inf)
    goal_clear = min((math.dist(p, goal) for p in at_end), default=math.inf)
    return {
        "begin": begin,
        "crossing": len(crossing),
        "present": len(present),
        "present_at_start": len(at_start),
        "start_clearance": start_clear,
        "goal_clearance": goal_clear,
    }


def candidates_of(people, length, line):
    """Every window of a recording: starts 0, WINDOW_STEP, ... while the
    window ends within the recording."""
    windows = []
    k = 0
    while k * WINDOW_STEP + WINDOW <= length + EPS:
        begin = k * WINDOW_STEP
        windows.append(window_figures(people, begin, begin + WINDOW, line))
        k += 1
    return windows


def choose(candidates):
    """The WINDOWS_PER_SET best by crossing count (then recording order, then
    start) that are clear at start and goal and overlap no chosen window of
    the same recording."""
    ranked = sorted(candidates,
                    key=lambda w: (-w["crossing"], w["order"], w["begin"]))
    chosen = []
    skipped = []
    for w in ranked:
        if len(chosen) == WINDOWS_PER_SET:
            break
        if any(c["recording"] == w["recording"] and
               abs(w["begin"] - c["begin"]) < WINDOW - EPS for c in chosen):
            continue
        if w["start_clearance"] < CLEARANCE or w["goal_clearance"] < CLEARANCE:
            skipped.append(w)
            continue
        chosen.append(w)
    return chosen, skipped


def fmt(v):
    return ("%.2f" % v).rstrip("0").rstrip(".") if v != int(v) else "%d" % v


def scenario_yaml(dataset, recording, default, line, w):
    sx, sy = line["start"]
    gx, gy = line["goal"]
    theta = round(math.atan2(gy - sy, gx - sx), 4)
    length = math.hypot(gx - sx, gy - sy)
    ext = line["extent"]
    begin = w["begin"]
    return f"""\
# Replay of {dataset} ({recording}), recording time {fmt(begin)}-{fmt(begin + WINDOW)} s:
# the recorded people walk as they were annotated, without reacting to the
# robot.  Written by scripts/select_replay_windows.py with the rule of
# experiments/scenarios/replay/README.md; do not edit by hand.
#
# Robot's line: {fmt(length)} m from ({fmt(sx)}, {fmt(sy)}) to ({fmt(gx)}, {fmt(gy)}), at right angles to
# the recording's dominant walking axis ({line["walk_axis_deg"]:.1f} deg), through the median
# ({line["centre"][0]:.2f}, {line["centre"][1]:.2f}) of the moving people's positions, inside the
# recording's extent x [{ext[0]:.2f}, {ext[2]:.2f}], y [{ext[1]:.2f}, {ext[3]:.2f}] less {fmt(EDGE_MARGIN)} m (recording frame,
# offset 0).
# Window figures: {w["crossing"]} people cross the robot's line within the window,
# {w["present"]} people present in it ({w["present_at_start"]} at its start); nearest person
# {w["start_clearance"]:.2f} m from the start at the window's start, {w["goal_clearance"]:.2f} m from the
# goal at its end.
#
# Robot, sensors and goal tolerance as the other experiment scenarios
# (experiments/scenarios/README.md); simulation.duration is the window's
# {fmt(WINDOW)} s (the default for a replay).
people:
  replay: {{dataset: {dataset}, {"" if default else "recording: " + recording + ", "}start_s: {fmt(begin)}, duration_s: {fmt(WINDOW)}}}
robot:
  start: [{fmt(sx)}, {fmt(sy)}, {theta}]
  goal: [{fmt(gx)}, {fmt(gy)}]
  radius: 0.2
  max_v: 1.0
  max_omega: 0.5
  min_v: -0.2  # reverses at up to 0.2 m/s, as teb's max_vel_x_backwards
  max_acc: 0.5
  max_acc_omega: 0.5
lidar:
  range_max: 8.0
camera:
  hfov_deg: 87
"""


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--data", default=os.path.join(root, "data", "eth_ucy"))
    parser.add_argument("--out", default=os.path.join(
        root, "experiments", "scenarios", "replay"))
    parser.add_argument("--dry-run", action="store_true",
                        help="print the choice, write nothing")
    args = parser.parse_args()
    if not args.dry_run:
        os.makedirs(args.out, exist_ok=True)
    for dataset, recordings in RECORDINGS.items():
        candidates = []
        lines = {}
        for order, recording in enumerate(recordings):
            path = os.path.join(args.data, dataset, "test", recording + ".txt")
            people, length = load(path)
            line = robot_line(people)
            lines[recording] = line
            windows = candidates_of(people, length, line)
            for w in windows:
                w["recording"] = recording
                w["order"] = order
            candidates += windows
            print(f"{dataset} ({recording}, {length:.1f} s, {len(windows)} "
                  f"windows): walking axis {line['walk_axis_deg']:.1f} deg, "
                  f"robot {line['start']} -> {line['goal']}")
        chosen, skipped = choose(candidates)
        for w in skipped:
            print(f"  skipped {w['recording']} {fmt(w['begin'])} s: "
                  f"{w['crossing']} crossing, start clearance "
                  f"{w['start_clearance']:.2f} m, goal clearance "
                  f"{w['goal_clearance']:.2f} m")
        if len(chosen) < WINDOWS_PER_SET:
            print(f"{dataset}: only {len(chosen)} windows satisfy the rule",
                  file=sys.stderr)
            return 1
        for w in sorted(chosen, key=lambda w: (w["order"], w["begin"])):
            default = w["order"] == 0
            name = (f"{dataset}_{fmt(w['begin'])}" if default else
                    f"{dataset}_{w['recording']}_{fmt(w['begin'])}")
            print(f"  {name}: {w['crossing']} crossing, {w['present']} "
                  f"present ({w['present_at_start']} at the start), start "
                  f"clearance {w['start_clearance']:.2f} m, goal clearance "
                  f"{w['goal_clearance']:.2f} m")
            if not args.dry_run:
                with open(os.path.join(args.out, name + ".yaml"), "w") as f:
                    f.write(scenario_yaml(dataset, w["recording"], default,
                                          lines[w["recording"]], w))
    return 0


if __name__ == "__main__":
    sys.exit(main())
