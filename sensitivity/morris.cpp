#include "sensitivity/morris.hpp"

#include "core/param_table.hpp"

#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

#include "core/rng.hpp"

namespace firetrack::sensitivity {
namespace {

constexpr int kMinTrajectories = 2;       // [-], sigma (ddof 1) needs two effects
constexpr int kMaxTrajectories = 100000;  // [-]
constexpr int kMinLevels = 2;             // [-]
constexpr int kMaxLevels = 1000;          // [-]

// One trajectory's random choices (Morris' x*, D* and P*), as grid level indices.
struct TrajectoryDraw {
  std::vector<int> base_level;  // x*_i = base_level[i] / (p - 1), base_level[i] in [0, p/2)
  std::vector<int> order;       // the factors in the order they move (a permutation of 0..k-1)
  std::vector<int> direction;   // +1 (moves up from x*) or -1 (starts at x* + Delta, moves down)
};

// Draws, in this order: k base levels, k - 1 Fisher-Yates swaps, k directions.
TrajectoryDraw DrawTrajectory(int factors, int levels, core::Rng& rng) {
  TrajectoryDraw d;
  const auto base_choices = static_cast<std::uint64_t>(levels / 2);  // levels j/(p-1) <= 1 - Delta
  for (int i = 0; i < factors; ++i) {
    d.base_level.push_back(static_cast<int>(ResampleIndex(rng.Uniform01(), base_choices)));
  }
  for (int i = 0; i < factors; ++i) d.order.push_back(i);
  for (int i = factors - 1; i > 0; --i) {
    const auto j = static_cast<std::size_t>(ResampleIndex(rng.Uniform01(), static_cast<std::uint64_t>(i) + 1));
    std::swap(d.order[static_cast<std::size_t>(i)], d.order[j]);
  }
  for (int i = 0; i < factors; ++i) d.direction.push_back(rng.Uniform01() < 0.5 ? -1 : 1);
  return d;
}

// Writes the k + 1 rows of one trajectory from `first_row` on; a step of Delta is p/2 levels.
void WriteTrajectory(const TrajectoryDraw& d, int levels, Eigen::Index first_row, Eigen::MatrixXd& u) {
  const int factors = static_cast<int>(d.base_level.size());
  const int step = levels / 2;
  const double denominator = static_cast<double>(levels - 1);
  std::vector<int> level(d.base_level);
  for (int i = 0; i < factors; ++i) {
    if (d.direction[static_cast<std::size_t>(i)] < 0) level[static_cast<std::size_t>(i)] += step;
  }
  for (int s = 0; s <= factors; ++s) {
    if (s > 0) {
      const auto f = static_cast<std::size_t>(d.order[static_cast<std::size_t>(s - 1)]);
      level[f] += d.direction[f] * step;
    }
    for (int i = 0; i < factors; ++i) u(first_row + s, i) = level[static_cast<std::size_t>(i)] / denominator;
  }
}

// The factor in which rows a and b differ; throws unless it is exactly one.
int MovedFactor(const Eigen::MatrixXd& u, Eigen::Index a, Eigen::Index b) {
  int moved = -1;
  for (Eigen::Index i = 0; i < u.cols(); ++i) {
    if (u(a, i) == u(b, i)) continue;
    if (moved >= 0) {
      throw std::invalid_argument("Morris: rows " + std::to_string(a) + " and " + std::to_string(b) +
                                  " differ in more than one factor");
    }
    moved = static_cast<int>(i);
  }
  if (moved < 0) {
    throw std::invalid_argument("Morris: rows " + std::to_string(a) + " and " + std::to_string(b) + " are equal");
  }
  return moved;
}

double Mean(const std::vector<double>& v) {
  double sum = 0.0;
  for (const double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

double StdDdof1(const std::vector<double>& v) {
  const double mean = Mean(v);
  double sum_sq = 0.0;
  for (const double x : v) sum_sq += (x - mean) * (x - mean);
  return std::sqrt(sum_sq / static_cast<double>(v.size() - 1));
}

// The bootstrap half-width of mean |EE| over `effects` (r values); draws resample after
// resample, r indices each.
double MuStarConfidence(const std::vector<double>& effects, const BootstrapSettings& bootstrap, core::Rng& rng) {
  const std::uint64_t r = effects.size();
  std::vector<double> resampled(static_cast<std::size_t>(bootstrap.resamples));
  for (double& statistic : resampled) {
    double sum = 0.0;
    for (std::uint64_t j = 0; j < r; ++j) sum += std::abs(effects[ResampleIndex(rng.Uniform01(), r)]);
    statistic = sum / static_cast<double>(r);
  }
  return BootstrapHalfWidth(resampled, bootstrap.confidence);
}

}  // namespace

const core::ParamTable<MorrisSettings>& MorrisParamTable() {
  static const core::ParamTable<MorrisSettings> table = [] {
    core::ParamTable<MorrisSettings> t("morris");
    t.Integer("trajectories", &MorrisSettings::trajectories, core::Closed(kMinTrajectories, kMaxTrajectories),
              "Morris trajectories r, of k + 1 points each");
    t.Integer("levels", &MorrisSettings::levels, core::Closed(kMinLevels, kMaxLevels), "grid levels p, even");
    return t;
  }();
  return table;
}

void ValidateMorris(const MorrisSettings& settings) {
  if (settings.trajectories < kMinTrajectories || settings.trajectories > kMaxTrajectories) {
    throw std::invalid_argument("morris: trajectories must be in [2, 100000], got " +
                                std::to_string(settings.trajectories));
  }
  if (settings.levels < kMinLevels || settings.levels > kMaxLevels || settings.levels % 2 != 0) {
    throw std::invalid_argument("morris: levels must be even and in [2, 1000], got " + std::to_string(settings.levels));
  }
}

double MorrisDelta(int levels) {
  ValidateMorris(MorrisSettings{.trajectories = kMinTrajectories, .levels = levels});
  return levels / (2.0 * (levels - 1));
}

Eigen::MatrixXd MorrisSample(int factors, const MorrisSettings& settings, std::uint64_t seed) {
  ValidateMorris(settings);
  if (factors < 1) throw std::invalid_argument("MorrisSample: need at least one factor");
  const Eigen::Index rows_per_trajectory = factors + 1;
  Eigen::MatrixXd u(settings.trajectories * rows_per_trajectory, factors);
  core::Rng rng(seed);
  for (int t = 0; t < settings.trajectories; ++t) {
    WriteTrajectory(DrawTrajectory(factors, settings.levels, rng), settings.levels, t * rows_per_trajectory, u);
  }
  return u;
}

std::vector<std::vector<double>> MorrisElementaryEffects(const Eigen::MatrixXd& u, std::span<const double> y) {
  const Eigen::Index k = u.cols();
  if (k < 1 || u.rows() == 0 || u.rows() % (k + 1) != 0) {
    throw std::invalid_argument("Morris: a design of " + std::to_string(u.rows()) + " rows and " +
                                std::to_string(k) + " factors is no set of trajectories of k + 1 rows");
  }
  if (static_cast<Eigen::Index>(y.size()) != u.rows()) {
    throw std::invalid_argument("Morris: " + std::to_string(y.size()) + " outputs for " + std::to_string(u.rows()) +
                                " rows");
  }
  const Eigen::Index r = u.rows() / (k + 1);
  const auto factors = static_cast<std::size_t>(k);
  std::vector<std::vector<double>> effects(factors, std::vector<double>(static_cast<std::size_t>(r)));
  for (Eigen::Index t = 0; t < r; ++t) {
    std::vector<bool> moved(factors, false);
    for (Eigen::Index s = 0; s < k; ++s) {
      // Rows a and b = a + 1 differ in factor i alone; i moves once per trajectory.
      const Eigen::Index a = t * (k + 1) + s;
      const int i = MovedFactor(u, a, a + 1);
      if (moved[static_cast<std::size_t>(i)]) {
        throw std::invalid_argument("Morris: factor " + std::to_string(i) + " moves twice in trajectory " +
                                    std::to_string(t));
      }
      moved[static_cast<std::size_t>(i)] = true;
      const double dy = y[static_cast<std::size_t>(a + 1)] - y[static_cast<std::size_t>(a)];
      effects[static_cast<std::size_t>(i)][static_cast<std::size_t>(t)] = dy / (u(a + 1, i) - u(a, i));
    }
  }
  return effects;
}

MorrisIndices AnalyzeMorris(const Eigen::MatrixXd& u, std::span<const double> y, const BootstrapSettings& bootstrap,
                            std::uint64_t seed) {
  ValidateBootstrap(bootstrap);
  const std::vector<std::vector<double>> effects = MorrisElementaryEffects(u, y);
  if (effects.front().size() < static_cast<std::size_t>(kMinTrajectories)) {
    throw std::invalid_argument("AnalyzeMorris: need at least 2 trajectories");
  }
  MorrisIndices out;
  core::Rng rng(seed);
  // Factor after factor: mu, mu_star, sigma, then the bootstrap of mu_star.
  for (const std::vector<double>& ee : effects) {
    std::vector<double> abs_ee;
    for (const double e : ee) abs_ee.push_back(std::abs(e));
    out.mu.push_back(Mean(ee));
    out.mu_star.push_back(Mean(abs_ee));
    out.sigma.push_back(StdDdof1(ee));
    out.mu_star_conf.push_back(MuStarConfidence(ee, bootstrap, rng));
  }
  return out;
}

}  // namespace firetrack::sensitivity
