#pragma once
// The paper's reported numbers (Shrestha et al., section V): the one place they live. The
// reproduction report sets ours beside them and quotes them from here.

#include <array>

namespace firetrack::report {

/// FC and RE of one scenario, 15 UAVs, as fractions.
struct PaperScenarioResult {
  double coverage;
  double energy_remaining;
};

struct PaperResults {
  std::array<PaperScenarioResult, 3> train;  // the three training fires
  std::array<PaperScenarioResult, 3> test;   // the three test fires
  double ablation_coverage;                  // "about 88 %": 8 UAVs, all six scenarios
  double ablation_energy;                    // 76.3 %
  double balanced_energy;                    // RE of the picked front member (1, 0.72)

  /// The lowest and highest RE the paper reports for its six scenarios.
  double MinEnergy() const;
  double MaxEnergy() const;
};

inline constexpr PaperResults kPaper{
    {{{1.0, 0.822}, {1.0, 0.699}, {1.0, 0.668}}}, {{{1.0, 0.797}, {1.0, 0.775}, {1.0, 0.797}}}, 0.88, 0.763, 0.72};

inline double PaperResults::MinEnergy() const {
  double v = train[0].energy_remaining;
  for (const auto* set : {&train, &test}) {
    for (const PaperScenarioResult& r : *set) v = r.energy_remaining < v ? r.energy_remaining : v;
  }
  return v;
}

inline double PaperResults::MaxEnergy() const {
  double v = train[0].energy_remaining;
  for (const auto* set : {&train, &test}) {
    for (const PaperScenarioResult& r : *set) v = r.energy_remaining > v ? r.energy_remaining : v;
  }
  return v;
}

}  // namespace firetrack::report
