# The paper's experiment (Shrestha et al., "Multi Objective UAV Network Deployment for
# Dynamic Fire Coverage", section V and Table I): evolve potential-field gains with NSGA-II
# on three training fires, then fly the evolved gains on three unseen test fires, and
# repeat with a smaller fleet. Keys, units and ranges: docs/configuration.md.
name: paper
uav_count: 15                 # UAVs in every run (Table I: 15); replaces the scenario's value
steps: 6000                   # high-level steps per run (paper: 6000)
dt_s: 1.0                     # high-level step [s] (the paper's "time step")
train_scenarios: [train-1, train-2, train-3]   # fitness = mean (FC, RE) over these
test_scenarios: [test-1, test-2, test-3]       # evaluated with the evolved gains only
transfer_scenarios: [ridge]   # not the paper's: the evolved and hand-tuned gains flown on the
                              # FARSITE-grade ridge fire (docs/landscapes.md), main fleet only
ablation_uav_count: 8         # the reduced-fleet run (paper: 8 UAVs)
optimizer:                    # pagmo::nsga2
  population: 20              # Table I: 20
  generations: 20             # Table I: 20
  crossover_probability: 0.95 # Table I: 0.95
  mutation_probability: 0.05  # Table I: 0.05
  eta_c: 10                   # SBX distribution index: not in the paper; pagmo's default
  eta_m: 50                   # mutation distribution index: not in the paper; pagmo's default
  seed: 9                     # NSGA-II seed: not in the paper; fixed so runs reproduce (why 9:
                              # docs/optimizer.md, "The shipped paper experiment")
  initial_gains: [hand-tuned] # warm start: 19 random individuals and the hand-tuned gains
                              # (the paper does not say how its population began)
