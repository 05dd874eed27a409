#include "report/study_report.hpp"

#include "sensitivity/morris.hpp"
#include "sensitivity/sobol.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "output/atomic_file.hpp"
#include "plot/study_figures.hpp"
#include "output/study_indices.hpp"

namespace firetrack::report {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kSimilarRatio = 1.5;        // a top effect this many times the next or more: "N times as much"
constexpr double kCloseRatio = 1.15;         // below this: "about as much as"; between: "a little more than"
constexpr double kLinearRatio = 0.5;         // Morris sigma / mu_star below: nearly linear and additive
constexpr double kNonlinearRatio = 1.0;      // at or above: strongly nonlinear or interacting
constexpr double kAdditiveSum = 0.9;         // Sobol sum of S1 at or above: nearly additive
constexpr double kInteractingSum = 0.6;      // below: interactions dominate
constexpr double kOverfullSum = 1.1;         // above: estimation error shows
constexpr double kInteractionGap = 0.05;     // ST - S1 above this (and kInteractionShare x ST): interacts
constexpr double kInteractionShare = 0.2;
constexpr double kOnlyInteraction = 0.2;     // S1 below this share of ST: acts mostly through interactions
constexpr double kWideInterval = 0.1;        // Sobol half-widths above this are "wide": the estimate is unreliable
constexpr double kSecondsPerMinute = 60.0;
constexpr std::size_t kMaxListedRows = 10;   // failed points listed by row, at most
constexpr std::size_t kMaxListedNames = 6;   // parameters named in a sentence, at most

std::string FourDigits(double v) { return output::FormatSignificant(v, 4); }
std::string ThreeDigits(double v) { return output::FormatSignificant(v, 3); }
std::string Backticked(const std::string& s) { return "`" + s + "`"; }
double At(const std::vector<double>& v, std::size_t i) { return i < v.size() ? v[i] : kNaN; }

// "`a`", "`a` and `b`", "`a`, `b` and `c`"; beyond kMaxListedNames, "`a`, ... and 7 more".
std::string NameList(const output::StudyOutcome& outcome, const std::vector<std::size_t>& factors) {
  const std::size_t shown = factors.size() > kMaxListedNames ? kMaxListedNames - 1 : factors.size();
  std::string out;
  for (std::size_t j = 0; j < shown; ++j) {
    if (j > 0) out += j + 1 == factors.size() ? " and " : ", ";
    out += Backticked(outcome.factors[factors[j]].name);
  }
  if (shown < factors.size()) {
    out += " and ";
    out += std::to_string(factors.size() - shown);
    out += " more";
  }
  return out;
}
// "the effect of `a` is" / "the effects of `a` and `b` are".
std::string EffectsOf(const output::StudyOutcome& outcome, const std::vector<std::size_t>& factors) {
  std::string out = factors.size() == 1 ? "the effect of " : "the effects of ";
  out += NameList(outcome, factors);
  out += factors.size() == 1 ? " is" : " are";
  return out;
}
// EffectsOf, or "every effect (above the noise floor) is" when `group` holds all `all`.
std::string GroupIs(const output::StudyOutcome& outcome, const std::vector<std::size_t>& group, std::size_t all,
                    bool floor_known) {
  if (group.size() < 2 || group.size() < all) return EffectsOf(outcome, group);
  return floor_known ? "every effect above the noise floor is" : "every effect is";
}
std::string Capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

const char* MethodTitle(config::StudyMethod m) {
  switch (m) {
    case config::StudyMethod::kMorris: return "Morris elementary effects";
    case config::StudyMethod::kSobol: return "Sobol variance-based indices";
    case config::StudyMethod::kOat: return "one-at-a-time sweeps";
  }
  return "";
}
const char* ImportanceName(config::StudyMethod m) {
  return m == config::StudyMethod::kMorris ? "μ*" : m == config::StudyMethod::kSobol ? "ST" : "range";
}

struct Report {
  const output::StudyOutcome& outcome;
  config::StudyMethod method;
  std::ostringstream md;
};

// ---- what was run ------------------------------------------------------------------------

std::string MethodSettings(const Report& r) {
  const output::StudyOutcome& o = r.outcome;
  const config::StudyConfig* c = o.config;
  const std::size_t k = o.factors.size();
  std::ostringstream s;
  const auto rows = static_cast<long long>(o.samples.rows());
  switch (r.method) {
    case config::StudyMethod::kMorris:
      s << "Morris elementary effects (Morris 1991, SALib's conventions)";
      if (c != nullptr) {
        s << ": r = " << c->morris.trajectories << " trajectories of k + 1 = " << k + 1 << " points, p = "
          << c->morris.levels << " levels, step Δ = " << FourDigits(sensitivity::MorrisDelta(c->morris.levels)) << " in unit coordinates";
      }
      break;
    case config::StudyMethod::kSobol:
      s << "Sobol indices (Saltelli 2010 sampling, Jansen's total-effect estimator, SALib's layout)";
      if (c != nullptr) {
        s << ": N = " << c->sobol.base_samples << " base samples, the first "
          << sensitivity::SobolSkip(c->sobol.base_samples) << " points of the Sobol sequence skipped, N (k + 2) rows"
          << "; no second-order indices";
      }
      break;
    case config::StudyMethod::kOat:
      s << "one-at-a-time sweeps";
      s << ": " << output::OatPoints(o) << " evenly spaced values per parameter over its bounds (on its scale), the "
        << "others at the base point";
      break;
  }
  s << "; " << rows << " points in all.";
  return s.str();
}

std::string WallTime(double wall_s) {
  std::string out = output::FormatSignificant(wall_s, 3) + " s";
  if (wall_s >= kSecondsPerMinute) {
    out += " (";
    out += output::FormatSignificant(wall_s / kSecondsPerMinute, 3);
    out += " min)";
  }
  return out;
}

void FailedRuns(Report& r, long long total_runs) {
  const output::StudyOutcome& o = r.outcome;
  long long failed = 0;
  std::vector<std::size_t> rows;
  for (std::size_t i = 0; i < o.failed_runs.size(); ++i) {
    if (o.failed_runs[i] <= 0) continue;
    failed += o.failed_runs[i];
    rows.push_back(i);
  }
  if (failed == 0) {
    r.md << "- **Failed runs:** none.\n";
    return;
  }
  r.md << "- **Failed runs: " << failed << " of " << total_runs << "**, in " << rows.size()
       << (rows.size() == 1 ? " point" : " points") << " (row";
  for (std::size_t j = 0; j < rows.size() && j < kMaxListedRows; ++j) r.md << (j == 0 ? " " : ", ") << rows[j];
  if (rows.size() > kMaxListedRows) r.md << ", ...";
  r.md << " of results.csv). A failed run leaves its point's outputs NaN; indices computed from such points are NaN "
          "or rest on fewer points.\n";
}

void WhatWasRun(Report& r) {
  const output::StudyOutcome& o = r.outcome;
  const config::StudyConfig* c = o.config;
  r.md << "## What was run\n\n- **Method:** " << MethodSettings(r) << "\n";
  if (c != nullptr) {
    r.md << "- **Model:** "
         << (c->model == config::StudyModel::kIshigami ? "the Ishigami function (a = 7, b = 0.1), an analytic check"
                                               : "the simulation")
         << ".\n";
  }
  r.md << "- **Base point:**";
  if (o.base_description.empty()) r.md << " as in the study file.\n";
  else r.md << "\n";
  for (const std::string& line : o.base_description) r.md << "  - " << line << "\n";
  r.md << "- **Parameters:** " << o.factors.size() << " (table below). **Outputs:** ";
  for (std::size_t i = 0; i < o.outputs.size(); ++i) r.md << (i == 0 ? "" : ", ") << Backticked(o.outputs[i]);
  r.md << ".\n";
  const int replicates = output::OutcomeReplicates(o);
  r.md << "- **Replicates:** " << replicates
       << (replicates > 1 ? " runs per scenario and point; replicate r > 0 jitters the launch positions by a seeded "
                            "1 m normal draw, so the spread between replicates measures the run-to-run noise.\n"
                          : " run per scenario and point (no replicates, so no noise floor).\n");
  if (c != nullptr && r.method != config::StudyMethod::kOat) {
    r.md << "- **Bootstrap:** " << c->bootstrap.resamples << " resamples; ± gives the "
         << output::FormatSignificant(100.0 * c->bootstrap.confidence, 3) << " % half-width.\n";
  }
  if (c != nullptr) r.md << "- **Seed:** " << c->seed << ".\n";
  const long long rows = static_cast<long long>(o.samples.rows());
  const long long total = rows * o.jobs_per_point;
  r.md << "- **Runs:** " << rows << " points × " << o.jobs_per_point << (o.jobs_per_point == 1 ? " run" : " runs")
       << " per point = " << total
       << " runs; wall time " << WallTime(o.wall_s) << " on " << o.threads << (o.threads == 1 ? " thread" : " threads")
       << " (this invocation; a resumed study counts only what it ran).\n";
  FailedRuns(r, total);
  r.md << "\n";
}

void ParameterTable(Report& r) {
  const output::StudyOutcome& o = r.outcome;
  const bool oat = r.method == config::StudyMethod::kOat;
  r.md << "## Parameters\n\n| parameter | lower bound | upper bound | scale |" << (oat ? " base value |" : "")
       << "\n|---|---|---|---|" << (oat ? "---|" : "") << "\n";
  for (std::size_t i = 0; i < o.factors.size(); ++i) {
    const sensitivity::Factor& f = o.factors[i];
    r.md << "| " << Backticked(f.name) << " | " << FourDigits(f.lo) << " | " << FourDigits(f.hi) << " | "
         << (f.scale == sensitivity::Scale::kLog ? "log" : "linear") << " |";
    if (oat) r.md << " " << FourDigits(At(o.oat_base, i)) << " |";
    r.md << "\n";
  }
  r.md << "\n";
}

// ---- the noise floor -----------------------------------------------------------------

// An analytic model: its outputs carry no run-to-run noise.
bool Deterministic(const output::StudyOutcome& o) { return o.config != nullptr && o.config->model == config::StudyModel::kIshigami; }

// The table cell of the below-noise column, empty when the floor is unknown.
std::string NoiseCell(const Report& r, std::size_t output, std::size_t factor) {
  if (!output::NoiseFloorKnown(r.outcome, output)) return "";
  if (output::NoEffect(r.outcome, output, factor)) return " no effect ‡ |";
  return output::BelowNoise(r.outcome, output, factor) ? " yes † |" : " no |";
}
std::string NoiseHeader(const Report& r, std::size_t output) {
  return output::NoiseFloorKnown(r.outcome, output) ? " below noise |" : "";
}
std::string NoiseRule(const Report& r, std::size_t output) { return output::NoiseFloorKnown(r.outcome, output) ? "---|" : ""; }

// The parameters above the noise floor with a finite, positive importance, ranked; all
// of them with a positive importance when the floor is unknown.
std::vector<std::size_t> Considered(const Report& r, std::size_t output) {
  std::vector<std::size_t> out;
  for (const std::size_t i : output::ImportanceOrder(r.outcome, output)) {
    const double v = output::Importance(r.outcome, output, i);
    if (std::isfinite(v) && v > 0.0 && !output::BelowNoise(r.outcome, output, i)) out.push_back(i);
  }
  return out;
}
std::vector<std::size_t> BelowList(const Report& r, std::size_t output) {
  std::vector<std::size_t> out;
  for (const std::size_t i : output::ImportanceOrder(r.outcome, output)) {
    if (output::BelowNoise(r.outcome, output, i)) out.push_back(i);
  }
  return out;
}

// What an exactly zero importance means, by method.
const char* NeverChanged(config::StudyMethod m) {
  switch (m) {
    case config::StudyMethod::kMorris: return "every elementary effect is exactly 0";
    case config::StudyMethod::kSobol: return "ST is exactly 0: the output was the same with and without the parameter's resample";
    case config::StudyMethod::kOat: return "the sweep gave one value";
  }
  return "";
}

// The parameters whose importance is exactly zero, in the file's order.
std::vector<std::size_t> NoEffectList(const Report& r, std::size_t output) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < r.outcome.factors.size(); ++i) {
    if (output::NoEffect(r.outcome, output, i)) out.push_back(i);
  }
  return out;
}

// "`a` has no effect: the output never changed ...", apart from noise (‡ in the table).
void NoEffectSentence(Report& r, std::size_t output) {
  const std::vector<std::size_t> none = NoEffectList(r, output);
  if (none.empty()) return;
  r.md << NameList(r.outcome, none) << (none.size() == 1 ? " has" : " have") << " no effect: "
       << Backticked(r.outcome.outputs[output]) << " never changed when " << (none.size() == 1 ? "it" : "they")
       << " moved (" << NeverChanged(r.method) << "), which is no noise. ";
}

// The footnote under a table: the floor's value and how it was computed, or why it is unknown.
void NoiseFootnote(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const double floor = output::OutputIndices(o, output).noise_floor;
  const int replicates = output::OutcomeReplicates(o);
  if (!std::isfinite(floor)) {
    if (Deterministic(o)) {
      r.md << "No replicates: the noise floor is unknown; the Ishigami function is deterministic, so there is no "
              "run-to-run noise to measure.\n\n";
    } else if (replicates < 2) {
      r.md << "No replicates: the noise floor is unknown, so no effect can be told apart from run-to-run noise "
              "(`replicates: 2` or more measures it).\n\n";
    } else {
      r.md << "The noise floor is unknown: no point has a finite replicate standard deviation (see the failed "
              "runs above).\n\n";
    }
    return;
  }
  const double se = OutputIndices(o, output).rms_standard_error;
  r.md << (BelowList(r, output).empty() ? "The noise floor: " : "† Below the noise floor: ")
       << ImportanceName(r.method) << " < " << FourDigits(floor) << ". A point's output is a mean over R";
  if (replicates >= 2) r.md << " = " << replicates;
  r.md << " replicates with the standard error SE = s / √R (s: the replicate standard deviation, `"
       << o.outputs[output] << "_std` in results.csv)";
  if (std::isfinite(se)) r.md << "; its root mean square over the points is SE_rms = " << FourDigits(se);
  r.md << ". ";
  switch (r.method) {
    case config::StudyMethod::kMorris:
      r.md << "An elementary effect of pure noise is N(0, s_EE²) with s_EE = √2 SE_rms / Δ";
      if (o.config != nullptr && std::isfinite(se)) r.md << " = " << FourDigits(std::sqrt(2.0) * se / sensitivity::MorrisDelta(o.config->morris.levels));
      r.md << "; μ* averages r";
      if (o.config != nullptr) r.md << " = " << o.config->morris.trajectories;
      r.md << " of their absolute values, so for pure noise it has the mean s_EE √(2/π) and the standard deviation "
              "s_EE √((1 − 2/π) / r). The floor compares μ* with that mean plus two deviations, "
              "s_EE (√(2/π) + 2 √((1 − 2/π) / r)) = "
           << FourDigits(floor) << ", which μ* of pure noise stays below about 97 % of the time (not 2 s_EE, the "
              "level of a single |EE|)";
      break;
    case config::StudyMethod::kSobol:
      r.md << "Independent noise of variance SE² adds SE² / V to every ST (V = " << FourDigits(OutputIndices(o, output).output_variance)
           << ", the variance of the outputs over the design), so the floor is 2 SE_rms² / V = " << FourDigits(floor);
      break;
    case config::StudyMethod::kOat:
      r.md << "The difference of two noisy points is N(0, 2 SE²), so a range below 2 √2 SE_rms = " << FourDigits(floor)
           << " is what noise alone gives about 95 % of the time";
      break;
  }
  r.md << ": such an effect cannot be told from run-to-run noise (sensitivity/noise_floor.hpp).";
  if (!NoEffectList(r, output).empty()) {
    r.md << " ‡ No effect: " << ImportanceName(r.method) << " is exactly 0, the output never changed when the "
         << "parameter moved; that is no noise, and no floor is needed to tell it.";
  }
  r.md << "\n\n";
}

// The noise sentence of a summary.
void NoiseSentence(Report& r, std::size_t output) {
  const double floor = output::OutputIndices(r.outcome, output).noise_floor;
  const std::vector<std::size_t> below = BelowList(r, output);
  if (!std::isfinite(floor)) {
    if (!Deterministic(r.outcome)) r.md << "Without a known noise floor, small effects may be run-to-run noise.";
  } else if (below.empty()) {
    r.md << (NoEffectList(r, output).empty() ? "Every effect" : "Every other effect") << " is above the noise floor ("
         << ImportanceName(r.method) << " = " << FourDigits(floor) << ").";
  } else {
    r.md << Capitalised(EffectsOf(r.outcome, below)) << " below the noise floor (" << ImportanceName(r.method)
         << " < " << FourDigits(floor) << ", not 0): lost in the run-to-run noise.";
  }
}

// "`a` has the largest ... (X), N times that of `b` (Y)" / "about as large as `b`'s".
void DominantSentence(Report& r, std::size_t output, const std::string& verb, const std::string& label) {
  const output::StudyOutcome& o = r.outcome;
  const std::vector<std::size_t> order = output::ImportanceOrder(o, output);
  const std::size_t top = order[0];
  const double v0 = output::Importance(o, output, top);
  r.md << Backticked(o.factors[top].name) << " " << verb << " " << Backticked(o.outputs[output]) << " the most (" << label
       << " = " << FourDigits(v0) << ")";
  if (order.size() > 1 && std::isfinite(Importance(o, output, order[1]))) {
    const double v1 = Importance(o, output, order[1]);
    const std::string next = Backticked(o.factors[order[1]].name);
    if (v1 > 0.0 && v0 / v1 >= kSimilarRatio) {
      r.md << ", " << output::FormatSignificant(v0 / v1, 2) << " times as much as the next, " << next << " (" << FourDigits(v1)
           << ")";
    } else if (v1 > 0.0 && v0 / v1 >= kCloseRatio) {
      r.md << ", a little more than the next, " << next << " (" << FourDigits(v1) << ")";
    } else {
      r.md << ", about as much as " << next << " (" << FourDigits(v1) << ")";
    }
  }
  r.md << ". ";
}

std::string Percent(const Report& r) {
  const double c = r.outcome.config != nullptr ? r.outcome.config->bootstrap.confidence : 0.95;
  return output::FormatSignificant(100.0 * c, 3) + " %";
}

// Joins the non-empty parts with "; ", capitalised, as one sentence.
void Sentence(Report& r, const std::vector<std::string>& parts) {
  std::string text;
  for (const std::string& p : parts) {
    if (p.empty()) continue;
    if (!text.empty()) text += "; ";
    text += p;
  }
  if (!text.empty()) r.md << Capitalised(text) << ". ";
}

// ---- Morris ----------------------------------------------------------------------------

void MorrisTable(Report& r, std::size_t output) {
  const sensitivity::MorrisIndices& m = output::OutputIndices(r.outcome, output).morris;
  r.md << "μ* is the mean absolute elementary effect, about how much `" << r.outcome.outputs[output]
       << "` changes when the parameter moves over its whole range; μ its signed mean (> 0: the output rises with "
          "the parameter); σ the spread of the effects (large against μ*: nonlinear or interacting). indices.csv "
          "names them mu_star, mu, sigma and mu_star_conf.\n\n"
       << "| rank | parameter | μ* ± " << Percent(r) << " | μ | σ | σ/μ* |" << NoiseHeader(r, output)
       << "\n|---|---|---|---|---|---|" << NoiseRule(r, output) << "\n";
  int rank = 1;
  for (const std::size_t i : output::ImportanceOrder(r.outcome, output)) {
    const double mu_star = At(m.mu_star, i), sigma = At(m.sigma, i);
    const double ratio = mu_star > 0.0 ? sigma / mu_star : kNaN;
    r.md << "| " << rank++ << " | " << Backticked(r.outcome.factors[i].name) << " | " << FourDigits(mu_star) << " ± "
         << ThreeDigits(At(m.mu_star_conf, i)) << " | " << FourDigits(At(m.mu, i)) << " | " << FourDigits(sigma) << " | "
         << output::FormatSignificant(ratio, 3) << " |" << NoiseCell(r, output, i) << "\n";
  }
  r.md << "\n";
}

void MorrisShape(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const sensitivity::MorrisIndices& m = output::OutputIndices(o, output).morris;
  std::vector<std::size_t> linear, moderate, strong, rises, falls, mixed;
  for (const std::size_t i : Considered(r, output)) {
    const double ratio = At(m.sigma, i) / At(m.mu_star, i);
    (ratio < kLinearRatio ? linear : ratio < kNonlinearRatio ? moderate : strong).push_back(i);
    const output::EffectDirection d = output::MorrisDirection(At(m.mu, i), At(m.mu_star, i));
    if (d == output::EffectDirection::kRises) rises.push_back(i);
    if (d == output::EffectDirection::kFalls) falls.push_back(i);
    if (d == output::EffectDirection::kMixed) mixed.push_back(i);
  }
  const std::size_t all = linear.size() + moderate.size() + strong.size();
  const bool floor_known = output::NoiseFloorKnown(o, output);
  Sentence(r, {linear.empty() ? "" : GroupIs(o, linear, all, floor_known) + " nearly linear and additive (σ/μ* < 0.5)",
               moderate.empty() ? ""
                                : GroupIs(o, moderate, all, floor_known) + " somewhat nonlinear or interacting (σ/μ* "
                                                                           "0.5 to 1)",
               strong.empty() ? ""
                              : GroupIs(o, strong, all, floor_known) + " strongly nonlinear or dependent on the "
                                                                       "other parameters (σ/μ* ≥ 1)"});
  std::string direction;
  if (!rises.empty()) direction = Backticked(o.outputs[output]) + " rises with " + NameList(o, rises) + " (μ > 0)";
  if (!falls.empty()) {
    direction += rises.empty() ? Backticked(o.outputs[output]) + " falls with " : std::string(" and falls with ");
    direction += NameList(o, falls);
    direction += " (μ < 0)";
  }
  std::string sign;
  if (!mixed.empty()) {
    sign = EffectsOf(o, mixed) + " of both signs (|μ| well below μ*): the direction depends on the other parameters";
  }
  Sentence(r, {direction, sign});
}

void MorrisSummary(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const std::vector<std::size_t> order = output::ImportanceOrder(o, output);
  const double top = order.empty() ? kNaN : output::Importance(o, output, order[0]);
  if (!std::isfinite(top)) {
    r.md << "No finite indices for " << Backticked(o.outputs[output]) << ".\n\n";
    return;
  }
  if (top == 0.0) {
    r.md << "No parameter changes " << Backticked(o.outputs[output]) << ": every elementary effect is exactly 0 (no "
         << "effect: the output never changed).\n\n";
    return;
  }
  DominantSentence(r, output, "changes", "μ*");
  const sensitivity::MorrisIndices& m = output::OutputIndices(o, output).morris;
  if (order.size() > 1) {
    const std::size_t a = order[0], b = order[1];
    if (At(m.mu_star, a) - At(m.mu_star_conf, a) < At(m.mu_star, b) + At(m.mu_star_conf, b)) {
      r.md << "Their intervals overlap, so their order is uncertain. ";
    }
  }
  MorrisShape(r, output);
  NoEffectSentence(r, output);
  NoiseSentence(r, output);
  r.md << "\n\n";
}

// ---- Sobol -----------------------------------------------------------------------------

void SobolTable(Report& r, std::size_t output) {
  const sensitivity::SobolIndices& s = output::OutputIndices(r.outcome, output).sobol;
  r.md << "S1 is the share of the variance of `" << r.outcome.outputs[output]
       << "` the parameter explains on its own, ST the share with all its interactions, ST − S1 the share of the "
          "interactions alone.\n\n"
       << "| rank | parameter | S1 ± " << Percent(r) << " | ST ± " << Percent(r) << " | ST − S1 |"
       << NoiseHeader(r, output) << "\n|---|---|---|---|---|" << NoiseRule(r, output) << "\n";
  int rank = 1;
  for (const std::size_t i : output::ImportanceOrder(r.outcome, output)) {
    r.md << "| " << rank++ << " | " << Backticked(r.outcome.factors[i].name) << " | " << FourDigits(At(s.s1, i)) << " ± "
         << ThreeDigits(At(s.s1_conf, i)) << " | " << FourDigits(At(s.st, i)) << " ± " << ThreeDigits(At(s.st_conf, i)) << " | "
         << FourDigits(At(s.st, i) - At(s.s1, i)) << " |" << NoiseCell(r, output, i) << "\n";
  }
  r.md << "\n";
}

void SobolAdditivity(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const sensitivity::SobolIndices& s = output::OutputIndices(o, output).sobol;
  double sum = 0.0;
  for (const double v : s.s1) sum += std::isfinite(v) ? v : 0.0;
  const std::string pct = output::FormatSignificant(100.0 * std::clamp(sum, 0.0, 1.0), 2);
  r.md << "The first-order indices sum to " << FourDigits(sum) << ": ";
  if (sum >= kAdditiveSum) {
    r.md << "the output is nearly additive, the parameters' separate effects explain about " << pct
         << " % of its variance";
  } else if (sum >= kInteractingSum) {
    r.md << "the separate effects explain about " << pct << " % of the variance, interactions most of the rest";
  } else {
    r.md << "interactions dominate, the separate effects explain only about " << pct << " % of the variance";
  }
  r.md << (sum > kOverfullSum ? " (a sum above 1 is estimation error). " : ". ");
  std::vector<std::size_t> only, also;
  for (const std::size_t i : Considered(r, output)) {
    const double st = At(s.st, i), s1 = At(s.s1, i);
    if (!(st - s1 > std::max(kInteractionGap, kInteractionShare * st))) continue;
    (s1 < kOnlyInteraction * st ? only : also).push_back(i);
  }
  std::vector<std::string> parts;
  if (!only.empty()) parts.push_back(NameList(o, only) + (only.size() == 1 ? " acts" : " act") +
                                     " almost only through interactions (S1 small, ST not)");
  if (!also.empty()) parts.push_back(NameList(o, also) + (also.size() == 1 ? " also interacts" : " also interact") +
                                     " (ST well above S1)");
  if (parts.empty() && sum >= kAdditiveSum) parts.push_back("ST ≈ S1 for every parameter: no notable interactions");
  Sentence(r, parts);
}

// An estimate that no share of the variance can be: outside [0, 1] by more than its own
// interval's half-width (S1 = -0.01 +- 0.03 is zero within its noise; 1.233 +- 0.1 is not).
bool ImpossibleShare(double value, double conf) {
  const double reach = std::isfinite(conf) ? conf : 0.0;
  return std::isfinite(value) && (value < -reach || value > 1.0 + reach);
}

// Whether the Sobol estimates of `output` hold at this N: every S1 and ST a possible share
// of the variance and every interval at most kWideInterval; if not, says so and what to do.
void SobolReliability(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const sensitivity::SobolIndices& s = output::OutputIndices(o, output).sobol;
  std::vector<std::string> impossible;
  double widest = 0.0;
  for (std::size_t i = 0; i < o.factors.size(); ++i) {
    if (ImpossibleShare(At(s.s1, i), At(s.s1_conf, i))) impossible.push_back(Backticked(o.factors[i].name) + " S1 = " + FourDigits(At(s.s1, i)));
    if (ImpossibleShare(At(s.st, i), At(s.st_conf, i))) impossible.push_back(Backticked(o.factors[i].name) + " ST = " + FourDigits(At(s.st, i)));
    for (const double c : {At(s.s1_conf, i), At(s.st_conf, i)}) widest = std::isfinite(c) ? std::max(widest, c) : widest;
  }
  if (impossible.empty() && widest <= kWideInterval) return;
  const int n = o.config != nullptr ? o.config->sobol.base_samples : 0;
  r.md << "**Unreliable at this N";
  if (n > 0) r.md << " (" << n << " base samples)";
  r.md << ":** ";
  if (!impossible.empty()) {
    r.md << "an index is a share of the variance, in [0, 1], yet ";
    for (std::size_t j = 0; j < impossible.size() && j < kMaxListedNames; ++j) r.md << (j == 0 ? "" : ", ") << impossible[j];
    if (impossible.size() > kMaxListedNames) r.md << ", ...";
    r.md << (widest > kWideInterval ? "; and " : ". ");
  }
  if (widest > kWideInterval) r.md << "intervals reach ±" << ThreeDigits(widest) << " (wider than ±" << kWideInterval << "). ";
  r.md << "The estimates below do not hold yet: run again with a larger `sobol: {base_samples}` (or `--base-samples`)";
  if (n > 0) r.md << ", " << 4 * n << " or more";
  r.md << "; the intervals shrink as 1/√N.\n\n";
}

void SobolSummary(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const std::vector<std::size_t> order = output::ImportanceOrder(o, output);
  if (order.empty() || !std::isfinite(output::Importance(o, output, order[0]))) {
    r.md << "No finite indices for " << Backticked(o.outputs[output]) << ".\n\n";
    return;
  }
  const sensitivity::SobolIndices& s = output::OutputIndices(o, output).sobol;
  SobolReliability(r, output);
  DominantSentence(r, output, "drives the variance of", "ST");
  const double top_s1 = At(s.s1, order[0]);
  if (ImpossibleShare(top_s1, At(s.s1_conf, order[0]))) {
    r.md << "Its S1 estimate, " << FourDigits(top_s1) << ", is no share of the variance (outside [0, 1]). ";
  } else {
    r.md << "On its own (S1) it explains " << FourDigits(top_s1) << " of the variance. ";
  }
  SobolAdditivity(r, output);
  // Below zero within its interval (SobolReliability names those beyond it).
  std::vector<std::size_t> negative;
  for (std::size_t i = 0; i < o.factors.size(); ++i) {
    if (At(s.s1, i) < 0.0 && !ImpossibleShare(At(s.s1, i), At(s.s1_conf, i))) negative.push_back(i);
  }
  if (!negative.empty()) {
    double lowest = 0.0;
    for (const std::size_t i : negative) lowest = std::min(lowest, At(s.s1, i));
    if (negative.size() == 1) r.md << "S1 below zero (" << NameList(o, negative) << ": ";
    else r.md << "S1 below zero (" << negative.size() << " parameters, down to ";
    r.md << FourDigits(lowest) << ") is estimation noise around zero. ";
  }
  r.md << "Variance-based indices give no direction (Morris' μ or an OAT sweep does). ";
  NoEffectSentence(r, output);
  NoiseSentence(r, output);
  r.md << "\n\n";
}

// ---- OAT -------------------------------------------------------------------------------

void OatTable(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const sensitivity::OatIndices& t = output::OutputIndices(o, output).oat;
  r.md << "The mean of `" << o.outputs[output] << "` with the parameter at its lower and at its upper bound (the "
       << "others at the base point), and its range (max − min) over the sweep of " << output::OatPoints(o) << " values.\n\n"
       << "| rank | parameter | base value | at lower bound | at upper bound | range |" << NoiseHeader(r, output)
       << "\n|---|---|---|---|---|---|" << NoiseRule(r, output) << "\n";
  int rank = 1;
  for (const std::size_t i : output::ImportanceOrder(o, output)) {
    const sensitivity::Factor& f = o.factors[i];
    r.md << "| " << rank++ << " | " << Backticked(f.name) << " | " << FourDigits(At(o.oat_base, i)) << " | " << FourDigits(At(t.low, i))
         << " (at " << FourDigits(f.lo) << ") | " << FourDigits(At(t.high, i)) << " (at " << FourDigits(f.hi) << ") | "
         << FourDigits(At(t.range, i)) << " |" << NoiseCell(r, output, i) << "\n";
  }
  r.md << "\n";
}

void OatSummary(Report& r, std::size_t output) {
  const output::StudyOutcome& o = r.outcome;
  const std::vector<std::size_t> order = output::ImportanceOrder(o, output);
  if (order.empty() || !std::isfinite(output::Importance(o, output, order[0]))) {
    r.md << "No finite sweep summary for " << Backticked(o.outputs[output]) << ".\n\n";
    return;
  }
  const sensitivity::OatIndices& t = output::OutputIndices(o, output).oat;
  DominantSentence(r, output, "moves", "range");
  const sensitivity::Factor& top = o.factors[order[0]];
  r.md << "Over its bounds it takes the output from " << FourDigits(At(t.low, order[0])) << " (at " << FourDigits(top.lo)
       << ") to " << FourDigits(At(t.high, order[0])) << " (at " << FourDigits(top.hi) << "). ";
  std::vector<std::size_t> rises, falls, inside;
  for (const std::size_t i : Considered(r, output)) {
    const double d = At(t.high, i) - At(t.low, i);
    if (std::abs(d) >= output::kMorrisMonotoneShare * At(t.range, i)) (d > 0.0 ? rises : falls).push_back(i);
    else inside.push_back(i);
  }
  std::string direction;
  if (!rises.empty()) direction = Backticked(o.outputs[output]) + " rises with " + NameList(o, rises);
  if (!falls.empty()) {
    direction += rises.empty() ? Backticked(o.outputs[output]) + " falls with " : std::string(" and falls with ");
    direction += NameList(o, falls);
  }
  std::string peaks;
  if (!inside.empty()) {
    peaks = inside.size() == 1 ? "the sweep of " + NameList(o, inside) +
                                     " peaks or dips inside the bounds (its ends differ by less than its range)"
                               : "the sweeps of " + NameList(o, inside) +
                                     " peak or dip inside their bounds (their ends differ by less than their ranges)";
  }
  Sentence(r, {direction, peaks});
  NoEffectSentence(r, output);
  NoiseSentence(r, output);
  r.md << " A one-at-a-time sweep moves one parameter away from the base point: it shows no interactions and holds "
          "near the base point only.\n\n";
}

// ---- the whole report -------------------------------------------------------------------

void OutputSection(Report& r, std::size_t output) {
  const std::string& name = r.outcome.outputs[output];
  r.md << "## Output " << Backticked(name) << "\n\n";
  switch (r.method) {
    case config::StudyMethod::kMorris: MorrisSummary(r, output); MorrisTable(r, output); break;
    case config::StudyMethod::kSobol: SobolSummary(r, output); SobolTable(r, output); break;
    case config::StudyMethod::kOat: OatSummary(r, output); OatTable(r, output); break;
  }
  NoiseFootnote(r, output);
  const std::string stem = plot::StudyFigureStem(r.outcome, output);
  r.md << "![" << MethodTitle(r.method) << " of " << name << "](" << stem << ".png)\n\n"
       << "Figure: [" << stem << ".png](" << stem << ".png), [" << stem << ".svg](" << stem << ".svg).\n\n";
}

}  // namespace

std::string StudyReportMarkdown(const output::StudyOutcome& outcome) {
  Report r{outcome, output::OutcomeMethod(outcome), {}};
  const std::string name = outcome.config != nullptr ? outcome.config->name : std::string("study");
  r.md << "# Sensitivity study " << Backticked(name) << ": " << MethodTitle(r.method) << "\n\n"
       << "Written by `firetrack sensitivity`";
  if (outcome.config != nullptr && !outcome.config->source.empty()) r.md << " from " << Backticked(outcome.config->source);
  r.md << " (docs/design.md section 17). The numbers behind it are in `problem.json`, `samples.csv`, `results.csv` and "
          "`indices.csv` beside it. Parameters are ranked by " << ImportanceName(r.method) << ", most important "
          "first.\n\n";
  WhatWasRun(r);
  ParameterTable(r);
  const std::size_t outputs = std::min(outcome.outputs.size(), outcome.indices.size());
  for (std::size_t o = 0; o < outputs; ++o) OutputSection(r, o);
  return r.md.str();
}

void WriteStudyReport(const std::filesystem::path& out_dir, const output::StudyOutcome& outcome) {
  output::WriteFileAtomic(out_dir / "report.md", StudyReportMarkdown(outcome));
}

}  // namespace firetrack::report
