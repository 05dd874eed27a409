#pragma once
// The parameter table of study files (core/param_table.hpp): the keys config::ReadStudy reads
// and docs/configuration.md ("Study files") shows.

#include <cstddef>
#include <string>

#include "core/param_table_fwd.hpp"
#include "config/study_config.hpp"

namespace firetrack::config {

/// The study schema: the top-level keys, the sections morris, sobol, oat and bootstrap, and
/// the checks between keys (an even Morris level count, no second-order Sobol indices,
/// physical energy and its metrics only with rigid-body dynamics, integer keys only in OAT,
/// the Ishigami model's factors x1..x3 and output y).
const core::ParamTable<StudyConfig>& StudySchema();

/// Why `path` with `bounds` cannot be a parameter of a study ("" if it can): it must name
/// a gene ("gains.c5"), or a real or integer scenario or airframe key ("scenario.fire.wind_speed_mps",
/// "airframe.body.mass_kg"), or one element of a list of numbers ("airframe.controller.rate_p[0]",
/// index in [0, size - 1]), whose range holds both bounds; `integer` is set for an integer key.
std::string StudyParameterProblem(const sensitivity::Factor& factor, bool& integer);

/// The largest study accepted: design points, and runs (points x scenarios x replicates x
/// dynamics models); docs/sensitivity.md, "Limits". Every table a study allocates (the
/// design, results.csv's rows, the checkpoint) grows with these.
inline constexpr std::size_t kMaxStudyPoints = 2'000'000;
inline constexpr std::size_t kMaxStudyRuns = 10'000'000;

/// The study's design points and runs, and, when either passes its limit, why (else "").
struct StudySize {
  double points = 0.0;  // double: the product of in-range keys can pass 2^64
  double runs = 0.0;
  std::string problem;
  std::string key;      // the key that sets the point count (morris.trajectories, ...)
};
StudySize StudySizeOf(const StudyConfig& s);

}  // namespace firetrack::config
