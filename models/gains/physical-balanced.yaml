# Potential-field gains (c1..c10, e1..e10 in the paper's chromosome order), written by firetrack.
# The balanced member of `firetrack evolve --experiment physical` (rigid bodies, physical
# energy, field_mode smooth, a crashed UAV's unspent energy counted as spent; 12 x 10, seed 9;
# 2297 s on 2 cores). It is the warm start `hand-tuned` itself: no other member of the front
# reached FC 0.99, and under the smooth field the gains barely move the energy (the front spans
# 0.0053 of RE; docs/optimizer.md, "Crashes in the energy objective, and the physical rerun").
name: "physical-balanced"
description: "balanced solution of NSGA-II on physical, seed 9, generation 10: mean FC 1.000000, RE 0.664269"
potential_fields:
  c: [0, 20000, 0, 0, 0.5, 0, 0, 0, 10000, 0]
  e: [0, -1, 0, 0, 1, 0, 0, 0, 1, 0]
