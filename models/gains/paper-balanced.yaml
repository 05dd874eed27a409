# The balanced solution of the project's own `firetrack reproduce` run on the embedded
# paper experiment (models/experiments/paper.yaml: NSGA-II seed 9, population 20, 20
# generations, warm start with the hand-tuned gains, 15 UAVs, 6000 steps). Regenerate with
#   build/app/firetrack reproduce --out out/reproduce && cp out/reproduce/balanced.yaml ...
# Training mean FC 0.9988, RE 0.3420. coverage_final with 15 UAVs (kinematic, Table I):
#   train-1 1.000, train-2 1.000, train-3 0.996, test-1 0.995, test-2 1.000, test-3 1.000.
# Why seed 9 and the warm start: docs/optimizer.md, "The shipped paper experiment".
name: "paper-balanced"
description: "balanced solution of firetrack reproduce, experiment paper, seed 9"
potential_fields:
  c: [0, 28169.692744151333, 0, 0, 0.5, 0, 0, 0, 10000, 0]
  e: [0, -1.0712093265781149, 0, 0, 1, 0, 0, -0.0005324729995600311, 1, 0]
