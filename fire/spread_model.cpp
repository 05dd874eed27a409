#include "fire/spread_model.hpp"

#include <cmath>
#include <stdexcept>

namespace firetrack::fire {

double LengthToBreadth(double wind_speed_mps) {
  const double u = wind_speed_mps;
  return 0.936 * std::exp(0.2566 * u) + 0.461 * std::exp(-0.1548 * u) - 0.397;
}

double HeadToBack(double length_to_breadth) {
  const double lb = length_to_breadth;
  // LB(0) evaluates to 1 up to rounding; below that the ellipse is degenerate (a circle).
  if (lb < 1.0 - 1e-12) throw std::invalid_argument("HeadToBack: need LB >= 1");
  const double root = std::sqrt(std::max(0.0, lb * lb - 1.0));
  return (lb + root) / (lb - root);
}

double CentreDriftRate_m_per_min(double spread_rate_m_per_min, double wind_speed_mps) {
  const double hb = HeadToBack(LengthToBreadth(wind_speed_mps));
  return (spread_rate_m_per_min - spread_rate_m_per_min / hb) / 2.0;
}

}  // namespace firetrack::fire
