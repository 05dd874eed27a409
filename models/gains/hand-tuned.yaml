# Hand-tuned potential-field gains (issue 2): a baseline that covers the boundary of every
# shipped scenario with 15 UAVs under kinematics: coverage_final 0.998, 1.000, 0.999 on
# train-1..3 and 0.990, 1.000, 0.997 on test-1..3 (test-1: 0.9898; see docs/model.md).
# Only three of the five term pairs are used:
#   PF_nd  c2 = 2e4, e2 = -1: neighbour repulsion 2e4 / d [m/s], saturated, so UAVs within
#          the 300 m air-to-air range spread apart (about 67 m/s of push at 300 m);
#   PF_fb  c5 = 0.5, e5 = 1: each of the m = 5 nearest associated boundary points pulls with
#          0.5 d [m/s], so a UAV settles over its own stretch of the boundary;
#   PF_alt c9 = 1e4, e9 = 1: a climb to the 150 m ceiling at the 2 m/s climb limit (25 steps)
#          for the widest coverage circle, then no altitude change (no altitude energy).
name: hand-tuned
description: neighbour repulsion, linear boundary attraction, climb to the ceiling
potential_fields:
  #    c1   c2     c3   c4   c5    c6   c7   c8   c9     c10
  c: [0.0, 2.0e4, 0.0, 0.0, 0.5,  0.0, 0.0, 0.0, 1.0e4, 0.0]
  #    e1   e2     e3   e4   e5    e6   e7   e8   e9     e10
  e: [0.0, -1.0,  0.0, 0.0, 1.0,  0.0, 0.0, 0.0, 1.0,   0.0]
