# Should hteb's classes go around walking people?  In crowd_10 and
# crowd_20 with ORCA people (development seeds 101-110) teb reached the goal
# in 20 of 20 and hteb in 13 (`crowd_hteb`); hteb with one class in 5: the
# band started on a class path around the crowd where it stood drifted
# sideways (crowd_20, seed 104: teb straight through in 22.4 s, hteb 1.4-2.7
# m to the side until the timeout).  This run is the development suite for
# hteb and MP-TEB with classes_around_walking_people false (the classes go
# around obstacles and standing people only); the suite's rows are the
# comparison (paired by scenario, variant and seed).
# Run: mpteb experiment experiments/development/walking_people_classes.yaml --out out/dev_walking_people_classes --jobs 2 --no-episode-files
name: walking_people_classes
scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
            multi_persons, overtaking, reverse_direction, turn_right,
            replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
planners: [hteb, mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml], classes_around_walking_people: false}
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
