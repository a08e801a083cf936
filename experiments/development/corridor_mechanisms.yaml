# 2026-12-18: mechanisms tried against MP-TEB's corridor
# collisions, each on 40 development seeds (101-140) in Table 1's setting,
# with multi_persons beside it (the scenario where a change that gives the
# band more room near people shows its cost).  Traced first (corridor, seeds
# 3, 104, 105): the band meets the person in time, not in space: when the
# person comes into people.range (6 m) the band brakes and backs up in the
# corridor's middle, plans to move right only after the wait, and the
# person walks into the stopped robot.  Variants:
#   default         the table's MP-TEB
#   reversing_too   priority side also on reversing band poses
#                   (mpteb.priority_side.while_reversing)
#   person_frame    the priority side's lateral offset across the person's
#                   walking direction instead of the pose's heading
#                   (mpteb.priority_side.frame: person)
#   w20, margin1.2  a stronger or wider priority side
#   d0.25           teb's wall clearance min_obstacle_dist 0.25 (inflation
#                   0.35) instead of 0.5 (0.6), for MP-TEB only
#   d0.25_pi0.7     the same, with people kept at the table's 0.7 m in the
#                   class search (mpteb.class_search.person_inflation), which
#                   otherwise follows min_obstacle_dist
#   d0.25_pi0.7_rev, d0.25_pi0.7_w20_rev  with the priority side changes
# Run: mpteb experiment experiments/development/corridor_mechanisms.yaml --out out/dev_corridor_mechanisms --jobs 2
name: corridor_mechanisms
scenarios: [corridor, multi_persons]
planners: [mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
variants:
  - {name: default, params: {}}
  - {name: reversing_too, params: {mpteb: {priority_side: {while_reversing: true}}}}
  - {name: person_frame, params: {mpteb: {priority_side: {frame: person}}}}
  - {name: w20, params: {mpteb: {priority_side: {weight: 20}}}}
  - {name: margin1.2, params: {mpteb: {priority_side: {margin: 1.2}}}}
  - {name: d0.25, params: {min_obstacle_dist: 0.25, inflation_dist: 0.35}}
  - {name: d0.25_pi0.7, params: {min_obstacle_dist: 0.25, inflation_dist: 0.35, mpteb: {class_search: {person_inflation: {enabled: true, distance: 0.7}}}}}
  - {name: d0.25_pi0.7_rev, params: {min_obstacle_dist: 0.25, inflation_dist: 0.35, mpteb: {class_search: {person_inflation: {enabled: true, distance: 0.7}}, priority_side: {while_reversing: true}}}}
  - {name: d0.25_pi0.7_w20_rev, params: {min_obstacle_dist: 0.25, inflation_dist: 0.35, mpteb: {class_search: {person_inflation: {enabled: true, distance: 0.7}}, priority_side: {weight: 20, while_reversing: true}}}}
