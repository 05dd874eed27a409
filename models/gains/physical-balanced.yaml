# Potential-field gains (c1..c10, e1..e10 in the paper's chromosome order), written by firetrack.
# The balanced member of `firetrack evolve --experiment physical` (rigid bodies, physical
# energy, field_mode smooth, a crashed UAV's unspent energy counted as spent; 12 x 10, seed 9,
# warm starts hand-tuned and paper-balanced, each also softened x 0.3 and x 0.1; 4159 s on the
# 2-core VM, loaded). It is paper-balanced's field softened: c2 and c5 in paper-balanced's ratio
# (56,320 against 56,339), scaled by 0.0875, a child of the softened warm starts. Flown on the
# six fires it holds FC and leaves 0.0002 more of the packs than paper-balanced: less
# manoeuvring (unsteady power 0.36 W against 0.50 W), no crash (docs/optimizer.md, "The
# physical rerun, softened warm starts"). e1 and e3 multiply zero coefficients: they do nothing.
name: "physical-balanced"
description: "balanced solution of NSGA-II on physical, seed 9, generation 10: mean FC 0.999397, RE 0.665639"
potential_fields:
  c: [0, 2465.022238371286, 0, 0, 0.043768641998981214, 0, 0, 0, 10000, 0]
  e: [0.052013661181804505, -1.071166218066824, 0.05069760828587144, 0, 1, 0, 0, -0.0005324729995600311, 1, 0]
