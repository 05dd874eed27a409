#include "wind/wind_field.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "core/param_table.hpp"
#include "core/rng.hpp"

namespace firetrack::wind {
namespace {

core::Vec3 Horizontal(double angle_rad) { return {std::cos(angle_rad), std::sin(angle_rad), 0.0}; }
core::Vec3 LeftOf(const core::Vec3& along) { return {-along.y(), along.x(), 0.0}; }

}  // namespace

WindField::WindField(const WindFieldParams& p, int uav_count) : params_(p) {
  if (!p.mean_W.allFinite()) throw std::invalid_argument("WindField: mean_W must be finite");
  if (!std::isfinite(p.mean_direction_rad)) throw std::invalid_argument("WindField: mean_direction_rad must be finite");
  if (uav_count < 0) throw std::invalid_argument("WindField: uav_count must be >= 0");
  TurbulenceParamTable().Validate(p.turbulence, "WindField turbulence");
  ShearParamTable().Validate(p.shear, "WindField shear");
  for (const GustParams& g : p.gusts) GustParamTable().Validate(g, "WindField gust");
  w20_mps_ = W20_mps(p.turbulence);
  along_W_ = Horizontal(p.mean_direction_rad);
  across_W_ = LeftOf(along_W_);
  for (const GustParams& g : p.gusts) {
    const core::Vec3 along = g.direction_given ? Horizontal(g.direction_rad) : along_W_;
    gust_axes_.push_back(along);
    gust_axes_.push_back(LeftOf(along));
  }
  if (w20_mps_ > 0.0) {
    turbulence_.reserve(static_cast<std::size_t>(uav_count));
    for (int i = 0; i < uav_count; ++i) {
      turbulence_.emplace_back(core::SplitMix64(p.seed ^ core::SplitMix64(static_cast<std::uint64_t>(i))));
    }
  }
  gust_distance_m_.assign(static_cast<std::size_t>(uav_count) * p.gusts.size(), 0.0);
}

bool WindField::IsConstant() const {
  return w20_mps_ == 0.0 && params_.gusts.empty() && params_.shear.law == ShearLaw::kNone;
}

core::Vec3 WindField::MeanAt_W(double z_m) const {
  if (params_.shear.law == ShearLaw::kNone) return params_.mean_W;
  return ShearFactor(params_.shear, z_m) * params_.mean_W;
}

DrydenScales WindField::ScalesAt(double z_m) const { return DrydenLowAltitude(w20_mps_, z_m); }

void WindField::Reset(int uav) {
  if (!turbulence_.empty()) turbulence_.at(static_cast<std::size_t>(uav)).Reset();
  const std::size_t n = params_.gusts.size();
  std::fill_n(gust_distance_m_.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(uav) * n), n, 0.0);
}

core::Vec3 WindField::Sample(int uav, const core::RigidBodyState& state, double t_s, double dt_s) {
  return SampleParts(uav, state.p_WB, state.v_WB, t_s, dt_s).total_W;
}

WindParts WindField::SampleParts(int uav, const core::Vec3& p_WB, const core::Vec3& v_WB, double t_s,
                                 double dt_s) {
  WindParts w;
  w.mean_W = MeanAt_W(p_WB.z());
  const double airspeed = FrozenFieldAirspeed(w.mean_W, v_WB);
  if (!turbulence_.empty()) {
    DrydenTurbulence& stream = turbulence_[static_cast<std::size_t>(uav)];
    const DrydenScales scales = ScalesAt(p_WB.z());
    w.turbulence_uvw = stream.Value(scales);
    w.turbulence_W = w.turbulence_uvw.x() * along_W_ + w.turbulence_uvw.y() * across_W_;
    w.turbulence_W.z() = w.turbulence_uvw.z();
    stream.Advance(scales, airspeed, dt_s);
  }
  const std::size_t n = params_.gusts.size();
  double* distance = gust_distance_m_.data() + static_cast<std::size_t>(uav) * n;
  for (std::size_t g = 0; g < n; ++g) {
    const GustParams& gust = params_.gusts[g];
    const core::Vec3& a = gust.amplitude_mps;
    const double x = distance[g];
    w.gust_W += OneMinusCosineGust(x, gust.length_m, a.x()) * gust_axes_[2 * g] +
                OneMinusCosineGust(x, gust.length_m, a.y()) * gust_axes_[2 * g + 1];
    w.gust_W.z() += OneMinusCosineGust(x, gust.length_m, a.z());
    // The air carries the gust past the UAV while t is after its start.
    const double inside_s = std::max(0.0, t_s + dt_s - std::max(t_s, gust.start_s));
    distance[g] = x + airspeed * inside_s;
  }
  w.total_W = w.mean_W + w.turbulence_W + w.gust_W;
  return w;
}

}  // namespace firetrack::wind
