# Where should MP-TEB's classes go around a walking person: where they
# are now (the default), or where the robot, following the global plan,
# would meet their mean prediction (class_search.meeting_points)?  The
# development suite for MP-TEB with meeting points; the suite's rows and
# `walking_people_classes` (walking people left out of the classes) are the
# comparison, paired by scenario, variant and seed.
# Run: mpteb experiment experiments/development/meeting_points_suite.yaml --out out/dev_meeting_points_suite --jobs 2 --no-episode-files
name: meeting_points_suite
scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
            multi_persons, overtaking, reverse_direction, turn_right,
            replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
planners: [mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml], mpteb: {class_search: {meeting_points: {enabled: true}}}}
variants:
  - name: social_force
    scenario: {people_model: social_force}
    scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
                multi_persons, overtaking, reverse_direction, turn_right]
  - name: orca
    scenario: {people_model: orca}
    scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
                multi_persons, overtaking, reverse_direction, turn_right]
  - name: replay
    scenarios: [replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
