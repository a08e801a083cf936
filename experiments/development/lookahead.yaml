# A receding goal (teb's max_global_plan_lookahead_dist): the band ends this
# far along the global plan instead of at the goal, for every TEB planner.
# Development scenes and seeds only.
# Run: mpteb experiment experiments/development/lookahead.yaml --out out/dev_lookahead --jobs 2 --no-episode-files
name: lookahead
scenarios: [crowd_10, crowd_20, replay/zara1_210, replay/univ_130, replay/zara2_200]
planners: [teb, hteb, mpteb]
seeds: {first: 101, count: 4}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
variants:
  - {name: goal}
  - {name: ahead_2m, params: {max_global_plan_lookahead_dist: 2}}
  - {name: ahead_3m, params: {max_global_plan_lookahead_dist: 3}}
  - {name: ahead_5m, params: {max_global_plan_lookahead_dist: 5}}
