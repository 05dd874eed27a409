#pragma once
// The parameter tables of experiment files (core/param_table.hpp): the optimizer section's
// keys and the experiment schema, which config::ReadExperiment reads and
// docs/configuration.md ("Experiment files") shows.

#include <cstddef>

#include "core/gains.hpp"
#include "core/param_table_fwd.hpp"
#include "config/experiment_config.hpp"

namespace firetrack::config {

/// The experiment file's optimizer keys; its check: population a multiple of 4, and at most
/// population - 1 warm-start individuals (InitialCount).
const core::ParamTable<OptimizerSection>& OptimizerParamTable();

/// The warm-start individuals an optimizer section asks for: each initial gains set, then
/// each of them once per initial_field_scales entry.
std::size_t InitialCount(const OptimizerSection& o);

/// The horizontal field coefficients that initial_field_scales multiplies: c1..c8 (PF_nd,
/// PF_nI, PF_fb, PF_fI); PF_alt's c9, c10 and every exponent are kept.
inline constexpr int kScaledFieldCoefficients = 8;

/// `gains` with c1..c8 times `scale`: the horizontal resultant times `scale` everywhere, so
/// the same horizontal equilibria with a stiffness times `scale`.
core::Gains ScaleField(const core::Gains& gains, double scale);

/// The experiment schema: the top-level keys and the optimizer section.
const core::ParamTable<ExperimentConfig>& ExperimentSchema();

}  // namespace firetrack::config
