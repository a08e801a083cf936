# Why does hteb lose the crowds that teb passes?  In the development suite
# with ORCA people teb reaches the goal in crowd_10 and crowd_20 in 20 of
# 20, hteb in 19 and 9, and MP-TEB (on the hteb base) in 8 and 3.  This run
# isolates the homotopy-class machinery on crowd_10 and crowd_20 (ORCA
# people), development seeds 101-110, Social GAN, ground-truth tracks.
# Run: mpteb experiment experiments/development/crowd_hteb.yaml --out out/dev_crowd_hteb --jobs 2 --no-episode-files
name: crowd_hteb
scenarios: [crowd_10, crowd_20]
planners: [teb, hteb]
seeds: {first: 101, count: 10}
predictors: [sgan]
perceptions: [gt]
params: ../table1_params.yaml
variants:
  - {name: default, scenario: {people_model: orca}}
  - {name: one_class, planners: [hteb], scenario: {people_model: orca}, params: {max_number_classes: 1}}
  - {name: hysteresis_0.8, planners: [hteb], scenario: {people_model: orca}, params: {selection_cost_hysteresis: 0.8}}
  - {name: no_detour_recovery, planners: [hteb], scenario: {people_model: orca}, params: {detour_recovery: false}}
