#include "core/gains.hpp"

#include <stdexcept>
#include <string>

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

}  // namespace firetrack::core
