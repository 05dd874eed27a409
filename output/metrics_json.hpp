#pragma once
// metrics.json (docs/outputs.md): the one codec that simulate writes with and that replay and
// the run-directory reader read back with.

#include <string>

#include "core/gains.hpp"
#include "sim/simulation.hpp"

namespace firetrack::output {

/// Provenance written beside the metrics.
struct RunProvenance {
  std::string gains_file;       // as given on the command line
  double fire_history_s = 0.0;  // wall time spent building the fire history [s]
  std::string fire_digest;      // fire::FireDigest of the run's fire; empty: not known (no key written)
};

/// metrics.json text: the docs/design.md section 14 keys, per-UAV summaries and the gains used.
std::string MetricsJson(const sim::RunMetrics& m, const core::Gains& gains,
                        const RunProvenance& provenance);

/// The keys a replay needs from a metrics.json text (the scenario, fleet, steps, dt_s,
/// dynamics, energy model, airframe, FC, RE, collisions, crashes, and per UAV its initial
/// energy and crash step), each checked for its type and range. Throws
/// core::InputError(file, line, key, ...) for text that is not such a JSON object.
sim::RunMetrics ReadMetricsJson(const std::string& text, const std::string& file);

/// The same, and into `provenance` its optional keys: `gains_file` and `fire_digest` (empty
/// when absent, as in a run directory of an older version) and `fire_history_s` (0 when
/// absent). Throws core::InputError naming the key for one of the wrong type, a
/// fire_digest not of fire::FireDigest's form ("fnv1a64:" and 16 lower-case hex digits) or a
/// negative fire_history_s.
sim::RunMetrics ReadMetricsJson(const std::string& text, const std::string& file, RunProvenance& provenance);

}  // namespace firetrack::output
