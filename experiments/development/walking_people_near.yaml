# Leaving walking people out of hteb's class search won crowds and
# replays but passed people closer in the open scenes, where the classes
# around a person started the bands at a distance (walking_people_classes,
# at a5a24e2; paper/notes/crowds.md).  Here walking people within 2 m of
# the robot still shape the classes: the side of a person about to be met
# is chosen now, a person farther away will have moved.  The development
# suite for hteb and MP-TEB, paired with the suite's runs.
# Run: mpteb experiment experiments/development/walking_people_near.yaml --out out/dev_walking_people_near --jobs 2 --no-episode-files
name: walking_people_near
scenarios: [corridor, crossing_90, crowd_5, crowd_10, crowd_20, doorway, group_of_three,
            multi_persons, overtaking, reverse_direction, turn_right,
            replay/eth_140, replay/eth_300, replay/eth_350, replay/eth_420, replay/hotel_380, replay/hotel_420, replay/hotel_500, replay/hotel_630, replay/univ_0, replay/univ_130, replay/univ_students003_10, replay/univ_students003_80, replay/zara1_0, replay/zara1_120, replay/zara1_210, replay/zara1_250, replay/zara2_20, replay/zara2_200, replay/zara2_280, replay/zara2_370]
planners: [hteb, mpteb]
seeds: {first: 101, count: 20}
predictors: [sgan]
perceptions: [gt]
params: {include: [../table1_params.yaml], classes_around_walking_people: false, walking_people_class_range: 2.0}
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
