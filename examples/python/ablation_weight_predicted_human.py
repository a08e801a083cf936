#!/usr/bin/env python3
"""Ablation: MP-TEB's predicted-human weight on two scenarios.

Sweeps `mpteb.predicted_human.weight` (the former flat
`weight_predicted_human`; default 100) over five values on
reverse_direction and overtaking, as one experiment grid (one variant per
weight) run by mpteb.run_experiment, and plots the smallest centre distance
to a person and the time to the goal against the weight (mean and range
over the seeds).

  PYTHONPATH=build/python /usr/bin/python3 \\
      examples/python/ablation_weight_predicted_human.py --out out/ablation_py
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402

import mpteb  # noqa: E402

WEIGHTS = [25.0, 50.0, 100.0, 200.0, 400.0]
SCENARIOS = ["reverse_direction", "overtaking"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/ablation_weight_predicted_human",
                        help="folder for runs.csv-like rows and the figure")
    parser.add_argument("--seeds", type=int, default=3,
                        help="seeds 1..N per cell (default 3)")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--scenarios", nargs=2, default=SCENARIOS,
                        metavar="NAME", help="the two scenarios (default: %(default)s)")
    args = parser.parse_args()
    if args.seeds < 1:
        parser.error("--seeds must be >= 1")

    grid = {
        "name": "weight_predicted_human",
        "scenarios": args.scenarios,
        "planners": ["mpteb"],
        "seeds": {"first": 1, "count": args.seeds},
        "variants": [{"name": f"w{w:g}",
                      "params": {"mpteb": {"predicted_human": {"weight": w}}}}
                     for w in WEIGHTS],
    }
    rows = mpteb.run_experiment(grid, jobs=args.jobs)
    os.makedirs(args.out, exist_ok=True)
    with open(os.path.join(args.out, "runs.csv"), "w") as f:
        f.write(",".join(rows[0].keys()) + "\n")
        for row in rows:
            f.write(",".join(str(v) for v in row.values()) + "\n")

    fig, axes = plt.subplots(1, 2, figsize=(10, 4))
    for scenario in args.scenarios:
        for ax, metric, label in (
                (axes[0], "min_hr_center_m", "min. distance to a person (m)"),
                (axes[1], "total_time_s", "time to goal (s)")):
            means, lows, highs = [], [], []
            for w in WEIGHTS:
                values = [r[metric] for r in rows
                          if r["scenario"] == scenario and r["variant"] == f"w{w:g}"]
                means.append(sum(values) / len(values))
                lows.append(means[-1] - min(values))
                highs.append(max(values) - means[-1])
            ax.errorbar(WEIGHTS, means, yerr=[lows, highs], marker="o",
                        capsize=3, label=scenario)
            ax.set_xscale("log")
            ax.set_xticks(WEIGHTS, [f"{w:g}" for w in WEIGHTS])
            ax.set_xlabel("mpteb.predicted_human.weight")
            ax.set_ylabel(label)
            ax.grid(True, alpha=0.3)
    axes[0].legend()
    fig.suptitle(f"MP-TEB, {args.seeds} seed(s) per point (mean, min-max)")
    fig.tight_layout()
    figure = os.path.join(args.out, "weight_predicted_human.png")
    fig.savefig(figure, dpi=120)
    print(f"{len(rows)} episodes; wrote {figure} and runs.csv in {args.out}")


if __name__ == "__main__":
    main()
