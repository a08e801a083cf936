# 2026-12-18: teb's selection_alternative_time_cost (off by
# default, as in teb; README "Planners").  Bands are compared (hteb's
# selection, the detour rival of teb and hteb) on their total cost with the
# time-optimal terms' cost (sum of dT^2, which with auto-resize grows only as
# duration * dt_ref) replaced by the band's duration.  Traced before it: in
# turn_right MP-TEB kept warm bands of 14-18 s for 5 m to the goal.  The 40
# development seeds in Table 1's setting, every TEB planner, with the key off
# (Table 1) and on, in one experiment.
# Run: mpteb experiment experiments/development/selection_time_cost.yaml --out out/dev_selection_time_cost --jobs 2
name: selection_time_cost
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [teb, hteb, mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: "off", params: {}}
  - {name: "on", params: {selection_alternative_time_cost: true}}
