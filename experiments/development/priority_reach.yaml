# Development runs for how early and how strongly MP-TEB's priority-side
# term acts beyond the 2026-12-17 grid (weights 2, 5, 10 x ranges 4,
# 6 m; default 10 within 6 m): range 8 m (the LiDAR's) and weight 15.  The
# hypothesis under test: in the corridor the robot has not reached its side
# of the corridor when the person arrives (paper/README.md, "Why" point 2),
# and a term that acts earlier or harder gets it there.  Table 1's setting
# on development seeds 101-110, which no table or ablation uses.  w10_r8
# alone changes nothing (people.range, 6 m, leaves farther people out of
# the graph), hence w10_r8_p8 with people.range 8 m too.
# Run: mpteb experiment experiments/development/priority_reach.yaml --out out/dev_priority_reach --jobs 2
name: priority_reach
scenarios: [reverse_direction, multi_persons, corridor, turn_right, crossing_90, overtaking]
planners: [mpteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: w10_r6, params: {mpteb: {priority_side: {weight: 10.0, range: 6.0}}}}
  - {name: w10_r8, params: {mpteb: {priority_side: {weight: 10.0, range: 8.0}}}}
  - {name: w10_r8_p8, params: {mpteb: {priority_side: {weight: 10.0, range: 8.0}, people: {range: 8.0}}}}
  - {name: w15_r6, params: {mpteb: {priority_side: {weight: 15.0, range: 6.0}}}}
