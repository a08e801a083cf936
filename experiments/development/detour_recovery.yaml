# What the detour recovery (2026-12-18, TebConfig::detour_recovery,
# on by default; README "Planners") changes and costs.  A warm band that
# drives backwards over more than detour_recovery_length (0.25 m) meets a
# band started cold, and the cheaper one stays.  Development seeds 101-120
# in Table 1's setting, every TEB planner, with the recovery on (the
# default) and off (every result before it), run in one
# experiment so that the planning times share the machine's load.
# Run: mpteb experiment experiments/development/detour_recovery.yaml --out out/dev_detour_recovery --jobs 2
name: detour_recovery
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [teb, hteb, mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: "on", params: {}}
  - {name: "off", params: {detour_recovery: false}}
