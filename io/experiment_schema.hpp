#pragma once
// The parameter tables of experiment files (core/param_table.hpp): the optimizer section's
// keys and the experiment schema, which io::ReadExperiment reads and
// docs/configuration.md ("Experiment files") shows.

#include "core/param_table_fwd.hpp"
#include "io/experiment_config.hpp"

namespace firetrack::io {

/// The experiment file's optimizer keys; its check: population a multiple of 4, and at most
/// population - 1 initial gains.
const core::ParamTable<OptimizerConfig>& OptimizerParamTable();

/// The experiment schema: the top-level keys and the optimizer section.
const core::ParamTable<ExperimentConfig>& ExperimentSchema();

}  // namespace firetrack::io
