#include "core/gains.hpp"

#include <stdexcept>
#include <string>

#include "core/param_table.hpp"

namespace firetrack::core {

std::vector<double> Gains::ToGenes() const {
  std::vector<double> genes(c.begin(), c.end());
  genes.insert(genes.end(), e.begin(), e.end());
  return genes;
}

Gains Gains::FromGenes(const std::vector<double>& genes) {
  if (genes.size() != static_cast<std::size_t>(kGeneCount)) {
    throw std::invalid_argument("Gains::FromGenes: need " + std::to_string(kGeneCount) +
                                " genes, got " + std::to_string(genes.size()));
  }
  Gains g;
  for (int i = 0; i < kGainPairs; ++i) {
    g.c[i] = genes[i];
    g.e[i] = genes[kGainPairs + i];
  }
  return g;
}

const ParamTable<Gains>& GainsParamTable() {
  static const ParamTable<Gains> table = [] {
    ParamTable<Gains> t;
    t.IgnoredText("name", "label, not used by the program");
    t.IgnoredText("description", "free text, not used by the program");
    t.InSection("potential_fields");
    t.Vector("c", &Gains::c, "see below", Closed(-kCoefficientBound, kCoefficientBound), "coefficients c1..c10")
        .Required();
    t.Vector("e", &Gains::e, "-", Closed(-kExponentBound, kExponentBound), "exponents e1..e10").Required();
    return t;
  }();
  return table;
}

}  // namespace firetrack::core
