# Table 1's setting (the four paper scenarios x dwa, teb, hteb, mpteb,
# Social GAN, simulated perception, experiments/table1_params.yaml) on 40
# development seeds, 101-140, which no table or ablation uses: how far the
# table's 10 seeds can be trusted.  First run 2026-12-18; paper/README.md,
# "Findings".
# Run: mpteb experiment experiments/development/seeds40.yaml --out out/dev_seeds40 --jobs 2
name: seeds40
scenarios: [reverse_direction, multi_persons, corridor, turn_right]
planners: [dwa, teb, hteb, mpteb]
seeds: {first: 101, count: 40}
predictors: [sgan]
perceptions: [sim]
params: ../table1_params.yaml
