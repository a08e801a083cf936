# MP-TEB as the paper's eq. 8 writes it: V~(B) = V(B) + delta_mp *
# (e_hum-like + e_dyn-obs - e_pri), its three terms over the hteb base and
# nothing of mpteb's own beyond them: teb's time weight, no giving way, the
# selection on obstacles alone, the full priority margin, the predictor's
# samples alone.  The paper gives no weights; these are the ones measured
# before the defaults of 2026-12-22 (MP-TEB as it was then; paper/README.md, "New defaults", variant `before`).
#   params: {include: [../table1_params.yaml, ../presets/paper_eq8.yaml]}
mpteb:
  base_planner: hteb
  weight_optimaltime: 1
  terms: [human_like, predicted_human, priority_side]
  delta_mp: 1
  human_like: {weight: 0.5, tolerance: 0.3}
  predicted_human:
    weight: 50
    weight_inflation: 0.5
    min_distance: 0.5
    inflation_distance: 1
    constant_velocity_sample: {enabled: false}
  priority_side: {weight: 10, margin: 0.8, range: 6, margin_within_walls: false}
  give_way: {enabled: false}
  selection: {clear_of_predictions: false}
