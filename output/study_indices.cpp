#include "output/study_indices.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "sensitivity/noise_floor.hpp"

namespace firetrack::output {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kPlainIntegerMin = 1e4;  // from here to kPlainIntegerMax: "12346", not "1.235e4"
constexpr double kPlainIntegerMax = 1e6;

// The value of `values[i]`, NaN when `values` is too short.
double At(const std::vector<double>& values, std::size_t i) { return i < values.size() ? values[i] : kNaN; }

// "1.235e+04" -> "1.235e4", "1e-05" -> "1e-5".
std::string ShortExponent(std::string text) {
  const std::size_t e = text.find('e');
  if (e == std::string::npos) return text;
  std::string mantissa = text.substr(0, e);
  const char sign = text[e + 1];
  std::size_t digits = e + 2;
  while (digits + 1 < text.size() && text[digits] == '0') ++digits;
  mantissa += 'e';
  if (sign == '-') mantissa += '-';
  mantissa += text.substr(digits);
  return mantissa;
}

}  // namespace

config::StudyMethod OutcomeMethod(const StudyOutcome& outcome) {
  if (outcome.config != nullptr) return outcome.config->method;
  for (const StudyOutputIndices& ix : outcome.indices) {
    if (!ix.sobol.st.empty()) return config::StudyMethod::kSobol;
    if (!ix.oat.range.empty()) return config::StudyMethod::kOat;
  }
  return config::StudyMethod::kMorris;
}

int OutcomeReplicates(const StudyOutcome& outcome) {
  return outcome.config != nullptr ? outcome.config->replicates : 1;
}

int OatPoints(const StudyOutcome& outcome) {
  if (outcome.config != nullptr) return outcome.config->oat.points;
  const auto k = static_cast<Eigen::Index>(outcome.factors.size());
  return k > 0 ? static_cast<int>(outcome.samples.rows() / k) : 0;
}

const StudyOutputIndices& OutputIndices(const StudyOutcome& outcome, std::size_t output) {
  if (output >= outcome.indices.size() || output >= outcome.outputs.size()) {
    std::string message = "study outcome: no output ";
    message += std::to_string(output);
    message += " (";
    message += std::to_string(outcome.outputs.size());
    message += " outputs, ";
    message += std::to_string(outcome.indices.size());
    message += " with indices)";
    throw std::out_of_range(message);
  }
  return outcome.indices[output];
}

double Importance(const StudyOutcome& outcome, std::size_t output, std::size_t factor) {
  const StudyOutputIndices& ix = OutputIndices(outcome, output);
  switch (output::OutcomeMethod(outcome)) {
    case config::StudyMethod::kMorris: return At(ix.morris.mu_star, factor);
    case config::StudyMethod::kSobol: return At(ix.sobol.st, factor);
    case config::StudyMethod::kOat: return At(ix.oat.range, factor);
  }
  return kNaN;
}

std::vector<std::size_t> ImportanceOrder(const StudyOutcome& outcome, std::size_t output) {
  std::vector<std::size_t> order(outcome.factors.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::vector<double> key(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) key[i] = Importance(outcome, output, i);
  // Largest first; NaN after every number.
  std::stable_sort(order.begin(), order.end(), [&key](std::size_t a, std::size_t b) {
    const bool fa = std::isfinite(key[a]), fb = std::isfinite(key[b]);
    if (fa != fb) return fa;
    return fa && key[a] > key[b];
  });
  return order;
}

bool NoiseFloorKnown(const StudyOutcome& outcome, std::size_t output) {
  return std::isfinite(OutputIndices(outcome, output).noise_floor);
}

bool NoEffect(const StudyOutcome& outcome, std::size_t output, std::size_t factor) {
  return Importance(outcome, output, factor) == 0.0;
}

bool BelowNoise(const StudyOutcome& outcome, std::size_t output, std::size_t factor) {
  const StudyOutputIndices& ix = OutputIndices(outcome, output);
  return std::isfinite(ix.noise_floor) && factor < ix.below_noise.size() && ix.below_noise[factor] &&
         !NoEffect(outcome, output, factor);
}

EffectDirection MorrisDirection(double mu, double mu_star) {
  if (!std::isfinite(mu) || !std::isfinite(mu_star) || !(mu_star > 0.0)) return EffectDirection::kNone;
  if (std::abs(mu) < kMorrisMonotoneShare * mu_star) return EffectDirection::kMixed;
  return mu > 0.0 ? EffectDirection::kRises : EffectDirection::kFalls;
}

std::string FormatSignificant(double value, int digits) {
  if (!std::isfinite(value)) return "n/a";
  if (value == 0.0) return "0";
  char buffer[64];
  const double magnitude = std::abs(value);
  if (magnitude >= kPlainIntegerMin && magnitude < kPlainIntegerMax) {
    std::snprintf(buffer, sizeof buffer, "%.0f", value);
    return buffer;
  }
  std::snprintf(buffer, sizeof buffer, "%.*g", std::max(digits, 1), value);
  std::string text = ShortExponent(buffer);
  if (text == "-0") text = "0";
  return text;
}

std::string FigureName(const StudyOutcome& outcome, std::size_t i) {
  const auto last = [](const std::string& path) {
    const std::size_t dot = path.rfind('.');
    return dot == std::string::npos ? path : path.substr(dot + 1);
  };
  const std::string& name = outcome.factors.at(i).name;
  for (std::size_t j = 0; j < outcome.factors.size(); ++j) {
    if (j != i && last(outcome.factors[j].name) == last(name)) return name;
  }
  return last(name);
}

std::string FileSafeName(const std::string& name) {
  std::string safe = name;
  for (char& c : safe) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
                    c == '-' || c == '.';
    if (!ok) c = '_';
  }
  return safe.empty() ? std::string("output") : safe;
}

}  // namespace firetrack::output
