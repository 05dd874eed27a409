#pragma once
// Reading a finished study's indices the way its report and figures tell them (docs/design.md
// section 17): the method, each parameter's importance (Morris mu_star, Sobol ST, OAT
// range), the parameters ranked by it, which effects are below the replicate noise floor,
// and numbers printed with a few significant digits.

#include <cstddef>
#include <string>
#include <vector>

#include "config/study_config.hpp"
#include "output/study_output.hpp"

namespace firetrack::output {

/// The outcome's method: its config's, or (no config) the one whose indices are filled.
config::StudyMethod OutcomeMethod(const StudyOutcome& outcome);

/// Replicates per point: the config's, 1 without a config.
int OutcomeReplicates(const StudyOutcome& outcome);

/// OAT values per parameter: the config's, else the design's rows / parameters.
int OatPoints(const StudyOutcome& outcome);

/// The indices of output `output`. Throws std::out_of_range for an output not in both
/// `outputs` and `indices`.
const StudyOutputIndices& OutputIndices(const StudyOutcome& outcome, std::size_t output);

/// The importance of parameter `factor` for output `output`: Morris mu_star, Sobol ST,
/// OAT range; NaN when the indices lack it.
double Importance(const StudyOutcome& outcome, std::size_t output, std::size_t factor);

/// The parameters most important first (ties and NaN: in the file's order, NaN last).
std::vector<std::size_t> ImportanceOrder(const StudyOutcome& outcome, std::size_t output);

/// Whether the noise floor of `output` is known (finite).
bool NoiseFloorKnown(const StudyOutcome& outcome, std::size_t output);

/// Whether `factor` has no effect on `output` at all: its importance is exactly 0 (every
/// Morris elementary effect 0, a Sobol ST of 0, an OAT sweep of one value), so the output
/// never changed when the factor moved. That is no noise: it holds with or without a floor.
bool NoEffect(const StudyOutcome& outcome, std::size_t output, std::size_t factor);

/// Whether the effect of `factor` on `output` is below the noise floor: the indices'
/// below_noise flag (set where the floor was computed, workflow/study_design.cpp). False
/// when the floor is unknown, the indices carry no flag for `factor`, or it has no effect
/// (NoEffect).
bool BelowNoise(const StudyOutcome& outcome, std::size_t output, std::size_t factor);


/// How a Morris effect's sign reads: |mu| >= kMorrisMonotoneShare x mu_star means the
/// elementary effects have one sign nearly everywhere (the output rises with the parameter
/// for mu > 0, falls for mu < 0); below that the sign changes across the space (mixed).
inline constexpr double kMorrisMonotoneShare = 0.8;
enum class EffectDirection { kRises, kFalls, kMixed, kNone };  // kNone: no effect or not finite
EffectDirection MorrisDirection(double mu, double mu_star);

/// `value` with `digits` significant digits, trailing zeros dropped, a short exponent for
/// very small or large values ("0.3139", "1235", "1.2e-05" -> "1.2e-5"), "0" for zero and
/// "n/a" when not finite.
std::string FormatSignificant(double value, int digits = 4);

/// A name safe in a file name: characters other than letters, digits, '_', '-' and '.'
/// become '_'.
std::string FileSafeName(const std::string& name);

/// The name a figure labels parameter i with: the last part of its path
/// ("airframe.body.dry_mass_kg" -> "dry_mass_kg", "gains.c5" -> "c5") when no other
/// parameter's path ends the same way, else the whole path.
std::string FigureName(const StudyOutcome& outcome, std::size_t i);

}  // namespace firetrack::output
