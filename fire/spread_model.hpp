#pragma once
// The paper's fire motion (eq. 2-4): length-to-breadth ratio LB, head-to-back ratio HB and
// the drift c of a heat source, from the wind speed U [m/s] and head spread rate R [m/min].

namespace firetrack::fire {

/// LB = 0.936 e^(0.2566 U) + 0.461 e^(-0.1548 U) - 0.397, U in m/s. LB(0) = 1.
double LengthToBreadth(double wind_speed_mps);
/// HB = (LB + sqrt(LB^2 - 1)) / (LB - sqrt(LB^2 - 1)); requires LB >= 1.
double HeadToBack(double length_to_breadth);
/// c = (R - R / HB) / 2 [m/min]: the distance from ignition to the ellipse centre per minute.
double CentreDriftRate_m_per_min(double spread_rate_m_per_min, double wind_speed_mps);

}  // namespace firetrack::fire
