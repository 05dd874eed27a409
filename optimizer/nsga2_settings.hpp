#pragma once
// NSGA-II's settings (pagmo::nsga2's, docs/optimizer.md) and their table, which an experiment
// file's `optimizer:` section reads through: the one owner of their ranges and defaults.
// No pagmo here: config/ includes it.

#include "core/param_table_fwd.hpp"

namespace firetrack::optimizer {

struct Nsga2Settings {
  int population = 20;                   // a multiple of 4, [8, 100000] (pagmo's nsga2)
  double crossover_probability = 0.95;   // [0, 1)
  double eta_c = 10.0;                   // SBX distribution index, [1, 100]
  double mutation_probability = 0.05;    // [0, 1]
  double eta_m = 50.0;                   // polynomial mutation distribution index, [1, 100]
  unsigned seed = 1;                     // seeds both the population and the algorithm
};

/// Its keys in an experiment file's `optimizer:` section, with their ranges and meanings
/// (config/experiment_schema.cpp embeds them; docs/configuration.md shows them).
const core::ParamTable<Nsga2Settings>& Nsga2ParamTable();

}  // namespace firetrack::optimizer
