# The same MP-TEB with the term switched off: the ablation is one key.
include: term_on.yaml
mpteb:
  no_cut_in_front: {enabled: false}
