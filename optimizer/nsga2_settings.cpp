#include "optimizer/nsga2_settings.hpp"

#include <string>

#include "core/param_table.hpp"

namespace firetrack::optimizer {

namespace {

constexpr int kPopulationMultiple = 4;  // pagmo's NSGA-II takes populations of 4 k

core::Verdict PopulationVerdict(const Nsga2Settings& s) {
  if (s.population % kPopulationMultiple != 0) {
    return core::ParamVerdict{{"optimizer.population"},
                              "optimizer.population must be a multiple of 4 (pagmo's NSGA-II), got " +
                                  std::to_string(s.population)};
  }
  return std::nullopt;
}

}  // namespace

const core::ParamTable<Nsga2Settings>& Nsga2ParamTable() {
  static const core::ParamTable<Nsga2Settings> table = [] {
    using core::Closed, core::ClosedOpen;
    using N = Nsga2Settings;
    core::ParamTable<N> t("optimizer");
    t.Integer("population", &N::population, Closed(8, 100000),
              "NSGA-II population (Table I: 20; pagmo's NSGA-II needs a multiple of 4)")
        .Note("a multiple of 4");
    t.Real("crossover_probability", &N::crossover_probability, "-", ClosedOpen(0, 1),
           "SBX crossover probability (Table I: 0.95)");
    t.Real("mutation_probability", &N::mutation_probability, "-", Closed(0, 1),
           "polynomial mutation probability (Table I: 0.05)");
    t.Real("eta_c", &N::eta_c, "-", Closed(1, 100), "SBX distribution index");
    t.Real("eta_m", &N::eta_m, "-", Closed(1, 100), "polynomial mutation distribution index");
    t.Unsigned("seed", &N::seed, "NSGA-II seed (pagmo takes a 32-bit unsigned)");
    t.AddCheck(PopulationVerdict);
    return t;
  }();
  return table;
}

}  // namespace firetrack::optimizer
