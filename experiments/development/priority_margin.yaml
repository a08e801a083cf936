# Development runs for the lateral offset MP-TEB's priority-side term asks
# for (mpteb.priority_side.margin, default 0.8 m; the 2026-12-17 grid varied
# only the weight and range).  In multi_persons MP-TEB passes the oncoming
# person at y = -0.2 with the person 0.85 m to its left, so the term is
# already satisfied and pushes no further (paper/README.md, "Why" point 5);
# in the corridor the robot stops at y = -0.27 with the person 0.55 m to its
# left, short of the margin.  The hypothesis under test: a larger margin
# moves the robot further to its side in both.  Table 1's setting on
# development seeds 101-110, which no table or ablation uses; crossing_90
# and overtaking as in the priority grid, to see what it does elsewhere.
# Run: mpteb experiment experiments/development/priority_side.margin.yaml --out out/dev_priority_margin --jobs 2
name: priority_margin
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, overtaking]
planners: [mpteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: m0.8, params: {mpteb: {priority_side: {margin: 0.8}}}}
  - {name: m1.0, params: {mpteb: {priority_side: {margin: 1.0}}}}
  - {name: m1.2, params: {mpteb: {priority_side: {margin: 1.2}}}}
