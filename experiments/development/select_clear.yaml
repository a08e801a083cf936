# 2026-12-22: mpteb.selection.clear_of_predictions.  MP-TEB checks the
# first poses of its band against every predicted sample and stops the
# robot (kInfeasible) when they collide; traced on Table 1's multi_persons
# seed 7, the check stopped the robot 14 times in 2 s in the crossing
# person's way and the person walked into it.  With the key, hteb's
# selection counts such a band as colliding and takes the next best one,
# as for a band that collides with an obstacle.  MP-TEB with the key off
# and on (and with giving way, off and on), the 40 development seeds in
# Table 1's setting.
# Run: mpteb experiment experiments/development/select_clear.yaml --out out/dev_select_clear --jobs 2
name: select_clear
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: "off", params: {mpteb: {selection: {clear_of_predictions: false}}}}
  - {name: "on", params: {mpteb: {selection: {clear_of_predictions: true}}}}
  - {name: give_way_off, params: {mpteb: {give_way: {enabled: true}, selection: {clear_of_predictions: false}}}}
  - {name: give_way_on, params: {mpteb: {give_way: {enabled: true}, selection: {clear_of_predictions: true}}}}
