include: [../table1_params.yaml, ../presets/paper_eq8.yaml]
mpteb: {give_way: {enabled: true}, priority_side: {margin: 0.6}}
