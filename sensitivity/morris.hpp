#pragma once
// The Morris method (Morris 1991, with SALib's conventions; DESIGN section 17).
//
// Sampling: r trajectories of k + 1 rows in unit coordinates on a grid of p levels
// {0, 1/(p-1), ..., 1}; step Delta = p / (2 (p - 1)). Each trajectory starts at a base
// point whose every coordinate is drawn uniformly from the levels that leave room for a
// step of +Delta, then moves the factors one at a time, in a random order, each by +Delta
// or -Delta (a random direction per factor), as in Morris' B* = (J x* + Delta/2 ((2B - J)
// D* + J)) P*. Consecutive rows of a trajectory differ in exactly one factor, by Delta.
//
// Analysis: for each trajectory and factor i the elementary effect
// EE = (y(b) - y(a)) / (u_i(b) - u_i(a)) between the two consecutive rows a, b that differ
// in factor i; mu = mean EE, mu_star = mean |EE|, sigma = standard deviation of EE (ddof
// 1), mu_star_conf = the bootstrap half-width of mu_star (bootstrap.hpp).

#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "sensitivity/bootstrap.hpp"

namespace firetrack::sensitivity {

struct MorrisSettings {
  int trajectories = 10;  // r [-], [2, 100000]
  int levels = 4;         // p [-], even, [2, 1000]
};

/// Throws std::invalid_argument unless the ranges above hold.
void ValidateMorris(const MorrisSettings& settings);

/// Delta = p / (2 (p - 1)).
double MorrisDelta(int levels);

/// The design: r (k + 1) rows x k columns in unit coordinates, trajectory after trajectory.
/// All draws come from one core::Rng seeded with `seed`.
Eigen::MatrixXd MorrisSample(int factors, const MorrisSettings& settings, std::uint64_t seed);

/// Elementary effects, [factor][trajectory], of `y` (one value per row of `u`, the design
/// MorrisSample laid out). Throws std::invalid_argument for a design whose consecutive
/// rows do not differ in exactly one factor, or a `y` of another length.
std::vector<std::vector<double>> MorrisElementaryEffects(const Eigen::MatrixXd& u, std::span<const double> y);

struct MorrisIndices {
  std::vector<double> mu, mu_star, sigma, mu_star_conf;  // one per factor
};

/// The indices of `y` on the design `u`; the bootstrap draws from core::Rng(seed).
MorrisIndices AnalyzeMorris(const Eigen::MatrixXd& u, std::span<const double> y, const BootstrapSettings& bootstrap,
                            std::uint64_t seed);

}  // namespace firetrack::sensitivity
