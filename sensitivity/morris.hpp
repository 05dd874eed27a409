#pragma once
// The Morris method (Morris 1991, with SALib's conventions; docs/design.md section 17).
//
// Sampling: r trajectories of k + 1 rows in unit coordinates on a grid of p levels
// {0, 1/(p-1), ..., 1}; step Delta = p / (2 (p - 1)). Each trajectory starts at a base
// point whose every coordinate is drawn uniformly from the levels that leave room for a
// step of +Delta, then moves the factors one at a time, in a random order, each by +Delta
// or -Delta (a random direction per factor), as in Morris' B* = (J x* + Delta/2 ((2B - J)
// D* + J)) P*. Consecutive rows of a trajectory differ in exactly one factor, by Delta.
// A factor with direction -1 starts at x*_i + Delta and steps down to x*_i, so every
// coordinate stays in [0, 1]. Delta is p/2 grid steps: coordinates are held as integer
// levels j and written as j / (p - 1), so they lie exactly on the grid, and a step differs
// from Delta only by the rounding of the two levels (an ulp or so).
//
// Draws: one core::Rng, trajectory after trajectory, each taking in this order k base
// levels (ResampleIndex(u, p/2) each: the levels j/(p-1) <= 1 - Delta), k - 1 Fisher-Yates
// swaps of the factor order (for i = k-1 down to 1: swap i with ResampleIndex(u, i + 1)),
// and k directions (u < 0.5 gives -1, else +1).
//
// Analysis: for each trajectory and factor i the elementary effect
// EE = (y(b) - y(a)) / (u_i(b) - u_i(a)) between the two consecutive rows a, b that differ
// in factor i; mu = mean EE, mu_star = mean |EE|, sigma = standard deviation of EE (ddof
// 1), mu_star_conf = the bootstrap half-width of mu_star (bootstrap.hpp): factor after
// factor, `resamples` resamples of the factor's r effects with replacement, r ResampleIndex
// draws each (as SALib's _compute_mu_star_confidence). With u_i(b) - u_i(a) = -Delta the
// effect is (y(a) - y(b)) / Delta, SALib's (y_up - y_down) / Delta.

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sensitivity/bootstrap.hpp"
#include "core/param_table_fwd.hpp"

namespace firetrack::sensitivity {

struct MorrisSettings {
  int trajectories = 10;  // r [-], [2, 100000]
  int levels = 4;         // p [-], even, [2, 1000]
};

/// Its keys in a study file's `morris:` section, with their ranges and meanings (the readers
/// and docs/configuration.md take them from here).
const core::ParamTable<MorrisSettings>& MorrisParamTable();

/// Throws std::invalid_argument unless the ranges above hold.
void ValidateMorris(const MorrisSettings& settings);

/// Delta = p / (2 (p - 1)), one correctly rounded division. Throws std::invalid_argument for
/// levels ValidateMorris refuses.
double MorrisDelta(int levels);

/// The design: r (k + 1) rows x k columns in unit coordinates, trajectory after trajectory.
/// All draws come from one core::Rng seeded with `seed`. Throws std::invalid_argument for
/// factors < 1 or settings ValidateMorris refuses.
Eigen::MatrixXd MorrisSample(int factors, const MorrisSettings& settings, std::uint64_t seed);

/// Elementary effects, [factor][trajectory], of `y` (one value per row of `u`, the design
/// MorrisSample laid out). Throws std::invalid_argument for a row count that is no multiple
/// of k + 1, a design whose consecutive rows within a trajectory do not differ in exactly
/// one factor or in which a factor moves twice in one trajectory, or a `y` of another
/// length.
std::vector<std::vector<double>> MorrisElementaryEffects(const Eigen::MatrixXd& u, std::span<const double> y);

struct MorrisIndices {
  std::vector<double> mu, mu_star, sigma, mu_star_conf;  // one per factor
};

/// The indices of `y` on the design `u`; the bootstrap draws from core::Rng(seed). Throws
/// std::invalid_argument as MorrisElementaryEffects does, for fewer than 2 trajectories, or
/// for settings ValidateBootstrap refuses.
MorrisIndices AnalyzeMorris(const Eigen::MatrixXd& u, std::span<const double> y, const BootstrapSettings& bootstrap,
                            std::uint64_t seed);

}  // namespace firetrack::sensitivity
