# A diagnostic (2026-12-18): can the corridor be passed once the
# robot is on its side?  The corridor with the robot's start and goal 0.35
# m to its right (experiments/development/scenarios/corridor_right_start.yaml,
# a diagnostic scene in no table), teb's wall clearance as in Table 1
# (min_obstacle_dist 0.5) and at 0.25 (inflation_dist 0.35).  Table 1's
# setting otherwise, development seeds 101-140.
# Run: mpteb experiment experiments/development/corridor_right_start.yaml --out out/dev_corridor_right_start --jobs 2
name: corridor_right_start
scenarios: [scenarios/corridor_right_start]
planners: [teb, hteb, mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: d0.5, params: {}}
  - {name: d0.25, params: {min_obstacle_dist: 0.25, inflation_dist: 0.35}}
