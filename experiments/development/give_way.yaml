# 2026-12-18: giving way in narrow passages (mpteb.give_way,
# planners/give_way.h) on 40 development seeds (101-140) in Table 1's
# setting, all four paper scenarios.  Traced before (corridor, seeds 3,
# 104, 105): the band brakes in the corridor's middle when the person comes
# into range and keeps putting off the move to the side; with the robot
# already on its side the corridor is passed in 34 of 40
# (corridor_right_start.yaml).  Giving way drives the robot to a spot on
# its side and waits there.  Variants:
#   a1, a2, a3, a4  mpteb.give_way with the spot 1, 2, 3 or 4 m along the
#                   plan (give_way.advance; 1 was the first guess)
#   a3_w100         a3 and predicted_human.weight 100 (the 2026-12-17
#                   weight that closed the multi_persons gap but
#                   cost the corridor its successes, human_weight.yaml)
# The default MP-TEB and hteb on these seeds are in seeds40.yaml.
# Run: mpteb experiment experiments/development/give_way.yaml --out out/dev_give_way --jobs 2
name: give_way
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: a1, params: {mpteb: {give_way: {enabled: true, advance: 1.0}}}}
  - {name: a2, params: {mpteb: {give_way: {enabled: true, advance: 2.0}}}}
  - {name: a3, params: {mpteb: {give_way: {enabled: true, advance: 3.0}}}}
  - {name: a4, params: {mpteb: {give_way: {enabled: true, advance: 4.0}}}}
  - {name: a3_w100, params: {mpteb: {give_way: {enabled: true, advance: 3.0}, predicted_human: {weight: 100}}}}
