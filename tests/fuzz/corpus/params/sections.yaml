max_vel_x: 0.4
footprint_model: {type: two_circles, front_offset: 0.2, front_radius: 0.2, rear_offset: 0.2, rear_radius: 0.2}
edges: {velocity: {weight_scale: 2}, priority_side: {enabled: false}}
dwa: {sim_period: 0.2}
mpteb: {base_planner: teb, give_way: {enabled: false}, traffic_side: left, terms: [predicted_human, personal_space], personal_space: {weight: 2}}
