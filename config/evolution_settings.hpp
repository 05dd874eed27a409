#pragma once
// The evolution an experiment file asks for (docs/design.md section 11): NSGA-II settings, the warm
// starts and the problem part of the fingerprint.

#include "config/experiment_config.hpp"
#include "optimizer/evolution_session.hpp"

namespace firetrack::config {

/// The session settings of `experiment`: its optimizer section, its initial gains (read
/// through ReadGains) and the problem part of the fingerprint (name, training scenarios,
/// fleet, steps, dt).
optimizer::EvolutionSettings EvolutionSettingsOf(const ExperimentConfig& experiment);

}  // namespace firetrack::config
