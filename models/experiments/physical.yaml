# NSGA-II under physics (docs/design.md section 11, docs/optimizer.md "NSGA-II under physics"): the
# paper's experiment, but every fitness run is a Bullet rigid-body flight of 15 quadrotors
# under the PX4-style cascade, paid for by the CVODE batteries (rotor power), so the energy
# objective measures what the gains make the airframes spend. Sized so that one 2-core
# machine finishes it in about an hour: 12 individuals x 11 generations (0..10) x 3 training
# fires = 396 flights of 3000 s at 400 Hz, about 4 s of one core per 1000 steps of 15 UAVs.
# Run it with `firetrack evolve --experiment physical --out DIR` (add `mpirun -np N` on a
# cluster, docs/cluster.md); --steps, --population and --generations shorten it.
name: physical
uav_count: 15                 # Table I's fleet
steps: 3000                   # half the paper's 6000: the fire has grown most of its perimeter by then
dt_s: 1.0
train_scenarios: [train-1, train-2, train-3]
test_scenarios: [test-1, test-2, test-3]
ablation_uav_count: 8
dynamics: rigid-body          # Bullet, each scenario's rigid_body.airframe (paper-quad)
energy: physical              # rotor power into the batteries: RE is the energy left in the packs
                              # (a crashed UAV's unspent energy counts as spent: docs/optimizer.md)
field_mode: smooth            # the field without the paper's relay (docs/model.md "Field modes"): the
                              # energy objective then measures flight, not the dither (docs/optimizer.md)
optimizer:
  population: 12              # Table I: 20; 12 keeps the run near an hour on 2 cores
  generations: 10             # Table I: 20
  crossover_probability: 0.95 # Table I
  mutation_probability: 0.05  # Table I
  eta_c: 10
  eta_m: 50
  seed: 9                     # as paper.yaml
  initial_gains: [hand-tuned, paper-balanced]  # the hand set and the paper experiment's balanced one
  initial_field_scales: [0.3, 0.1]  # each also softened: c1..c8 x 0.3 and x 0.1, the same equilibria with
                                    # less stiffness, which a softer-flying fleet pays for in unsteady power
                                    # (docs/optimizer.md); 6 warm starts, the other 6 random
