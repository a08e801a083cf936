# MP-TEB as it is by default: every key of the `mpteb:` section at the
# value the code gives it (`mpteb params --list --section mpteb` lists
# them with units and ranges; planners/mpteb_config.cc, terms/term_*.h).
# Cite it from an experiment so that a file says which MP-TEB it ablates:
#   params: {include: [../table1_params.yaml, ../presets/defaults.yaml]}
# tests/experiments check that it is the code's defaults.
mpteb:
  base_planner: hteb
  weight_optimaltime: 2
  terms: [human_like, predicted_human, priority_side]
  delta_mp: 1
  traffic_side: right
  people: {range: 6, horizon: 6, samples_per_person: 3}
  human_like: {enabled: true, weight: 0.5, tolerance: 0.3, min_path: 1}
  predicted_human:
    enabled: true
    weight: 100
    weight_inflation: 0.5
    min_distance: 0.5
    inflation_distance: 1
    constant_velocity_sample: {enabled: true, share: 0.5}
  priority_side:
    enabled: true
    weight: 10
    margin: 0.8
    range: 6
    oncoming_angle_deg: 60
    while_reversing: false
    frame: robot
    margin_within_walls: true
  class_search:
    meeting_points: {enabled: false, horizon: 6}
    person_inflation: {enabled: false, distance: 0.7}
  give_way:
    enabled: true
    range: 8
    advance: 3
    oncoming_angle_deg: 60
    passing_distance: 0.5
    fixed_width: {enabled: false, width: 2.5}
    band_ignores_people: false
  evasion: {enabled: true, horizon: 1.5, margin: 0.1}
  selection: {clear_of_predictions: true}
