#!/usr/bin/env python3
# %% [markdown]
# # One episode, drawn
#
# A notebook-style script (cells marked `# %%`, for Jupyter or VS Code, or
# run as it is): one MP-TEB episode of reverse_direction, then the robot's
# path with the people's, the speed over time and the planner's status per
# cycle.
#
#     PYTHONPATH=build/python /usr/bin/python3 examples/python/episode_notebook.py

# %%
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import mpteb  # noqa: E402

scenario = os.path.join(mpteb.SCENARIO_DIR, "reverse_direction.yaml")
out_dir = os.environ.get("OUT", "out/episode_notebook")
os.makedirs(out_dir, exist_ok=True)

# %% Run it: the same numbers as `mpteb run --scenario ... --seed 1`.
result = mpteb.run_episode(scenario=scenario, planner="mpteb", seed=1)
print({k: result[k] for k in ("success", "total_time_s", "min_hr_center_m",
                               "path_length_m")}, len(result["cycles"]), "cycles")

# %% The paths: the robot's coloured by time, each person's in grey.
trajectory = result["trajectory"]
cycles = result["cycles"]
fig, (ax_map, ax_speed) = plt.subplots(1, 2, figsize=(12, 4.5))
# The walls, from a Simulator of the same scenario.
for obstacle in mpteb.Simulator(scenario, seed=1).obstacles():
    points = np.array(obstacle.points)
    if obstacle.type == "polygon":
        points = np.vstack([points, points[:1]])
    ax_map.plot(points[:, 0], points[:, 1], color="black", lw=1.5)
people = sorted({name[:-2] for name in trajectory.dtype.names
                 if name.startswith("p") and name.endswith("_x")})
for person in people:
    x, y = trajectory[person + "_x"], trajectory[person + "_y"]
    ax_map.plot(x, y, color="0.6", lw=1)
    present = np.flatnonzero(~np.isnan(x))
    if present.size:
        ax_map.annotate(person, (x[present[0]], y[present[0]]), color="0.4")
points = ax_map.scatter(trajectory["x"], trajectory["y"], c=trajectory["t"], s=4,
                        cmap="viridis")
fig.colorbar(points, ax=ax_map, label="t (s)")
ax_map.set_aspect("equal")
ax_map.set_xlabel("x (m)")
ax_map.set_ylabel("y (m)")
ax_map.set_title(f"{result['scenario']}, {result['planner']}, seed {result['seed']}")

# %% Speed and the planner's status per cycle.
ax_speed.plot(trajectory["t"], trajectory["v"], label="v (m/s)")
ax_speed.plot(cycles["t"], cycles["cmd_v"], ".", ms=3, label="command v")
for status, color in (("infeasible", "red"), ("failed", "black")):
    t = cycles["t"][cycles["status"] == status]
    if t.size:
        ax_speed.plot(t, np.zeros_like(t), "|", color=color, ms=12, label=status)
ax_speed.set_xlabel("t (s)")
ax_speed.legend()
fig.tight_layout()
figure = os.path.join(out_dir, "episode.png")
fig.savefig(figure, dpi=120)
print("wrote", figure)
