// The wind field on a fleet (wind/wind_field, docs/model.md "Wind"): turbulence axes (u along
// the mean wind's direction, v to its left, w up), the sum of the parts, one stream per UAV
// that depends on nothing but the seed and the UAV's index, the airspeed and height each
// sample uses, and W20 = 0 as exactly no turbulence.

#include "wind/wind_field.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "core/rigid_body_state.hpp"
#include "wind/dryden.hpp"

namespace firetrack::wind {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDt_s = 0.02;
const core::Vec3 kAt_W(100.0, 200.0, 100.0);

WindFieldParams Turbulent(const core::Vec3& mean_W, double direction_rad, std::uint64_t seed = 7) {
  WindFieldParams p;
  p.mean_W = mean_W;
  p.mean_direction_rad = direction_rad;
  p.turbulence.level = TurbulenceLevel::kModerate;
  p.seed = seed;
  return p;
}

// n samples of `uav`, hovering at p_WB (v_WB = v_W), t = k dt.
std::vector<WindParts> Record(WindField& field, int uav, int n, const core::Vec3& p_WB = kAt_W,
                              const core::Vec3& v_WB = core::Vec3::Zero(), double dt_s = kDt_s) {
  std::vector<WindParts> out;
  for (int k = 0; k < n; ++k) out.push_back(field.SampleParts(uav, p_WB, v_WB, k * dt_s, dt_s));
  return out;
}

void ExpectRotation(const std::vector<WindParts>& record, double direction_rad) {
  const double c = std::cos(direction_rad), s = std::sin(direction_rad);
  for (std::size_t k = 0; k < record.size(); ++k) {
    const core::Vec3& uvw = record[k].turbulence_uvw;
    const core::Vec3& w = record[k].turbulence_W;
    EXPECT_NEAR(w.x(), c * uvw.x() - s * uvw.y(), 1e-14) << k;
    EXPECT_NEAR(w.y(), s * uvw.x() + c * uvw.y(), 1e-14) << k;
    EXPECT_EQ(w.z(), uvw.z()) << k;
  }
}

TEST(WindFieldTest, TurbulenceInTheWorldIsItsAxesTurnedByTheMeanWindsDirection) {
  const double theta = 30.0 * kPi / 180.0;
  WindField field(Turbulent(6.0 * core::Vec3(std::cos(theta), std::sin(theta), 0.0), theta), 1);
  const std::vector<WindParts> r = Record(field, 0, 500);
  ExpectRotation(r, theta);
  EXPECT_NE(r.back().turbulence_uvw, core::Vec3::Zero());
  // A zero mean wind keeps the axes of mean_direction_rad (the fire's wind direction).
  const double still_theta = 120.0 * kPi / 180.0;
  WindField still(Turbulent(core::Vec3::Zero(), still_theta), 1);
  ExpectRotation(Record(still, 0, 500), still_theta);
}

TEST(WindFieldTest, TheTotalIsMeanPlusTurbulencePlusGust) {
  WindFieldParams p = Turbulent(core::Vec3(4.0, 3.0, 0.0), std::atan2(3.0, 4.0));
  p.shear.law = ShearLaw::kPower;
  p.shear.reference_height_m = 20.0;
  GustParams g;
  g.start_s = 1.0;
  g.amplitude_mps = core::Vec3(2.0, -1.0, 0.5);
  p.gusts = {g};
  WindField field(p, 2);
  const core::Vec3 p_WB(0.0, 0.0, 60.0);
  for (const WindParts& w : Record(field, 1, 2000, p_WB, core::Vec3(1.0, 0.0, 0.0))) {
    EXPECT_EQ(w.mean_W, field.MeanAt_W(60.0));
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(w.total_W[i], w.mean_W[i] + w.turbulence_W[i] + w.gust_W[i], 1e-14);
  }
  // Sample is SampleParts' total.
  WindField twin(p, 2);
  core::RigidBodyState s;
  s.p_WB = p_WB;
  s.v_WB = core::Vec3(1.0, 0.0, 0.0);
  const std::vector<WindParts> parts = Record(field, 0, 50, p_WB, s.v_WB);
  for (int k = 0; k < 50; ++k) EXPECT_EQ(twin.Sample(0, s, k * kDt_s, kDt_s), parts[static_cast<std::size_t>(k)].total_W);
}

double Correlation(const std::vector<double>& a, const std::vector<double>& b) {
  double ab = 0.0, aa = 0.0, bb = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ab += a[k] * b[k];
    aa += a[k] * a[k];
    bb += b[k] * b[k];
  }
  return ab / std::sqrt(aa * bb);
}

TEST(WindFieldTest, UavsHaveIndependentStreams) {
  // Low (L_w = 3 m) in a 20 m/s wind: 20000 samples at 0.05 s hold 870 correlation times of
  // u and 6600 of w; the sample correlation of independent streams has standard error
  // 1 / sqrt(a T) (0.034 and 0.012): 0.15 and 0.05 are over four of them.
  WindField field(Turbulent(core::Vec3(20.0, 0.0, 0.0), 0.0), 3);
  const core::Vec3 low(0.0, 0.0, 1.0);
  std::vector<double> u0, u1, w0, w1, w2;
  for (int k = 0; k < 20000; ++k) {
    const double t = k * 0.05;
    const WindParts a = field.SampleParts(0, low, core::Vec3::Zero(), t, 0.05);
    const WindParts b = field.SampleParts(1, low, core::Vec3::Zero(), t, 0.05);
    const WindParts c = field.SampleParts(2, low, core::Vec3::Zero(), t, 0.05);
    u0.push_back(a.turbulence_uvw.x());
    u1.push_back(b.turbulence_uvw.x());
    w0.push_back(a.turbulence_uvw.z());
    w1.push_back(b.turbulence_uvw.z());
    w2.push_back(c.turbulence_uvw.z());
  }
  EXPECT_NE(u0, u1);
  EXPECT_LT(std::abs(Correlation(u0, u1)), 0.15);
  EXPECT_LT(std::abs(Correlation(w0, w1)), 0.05);
  EXPECT_LT(std::abs(Correlation(w1, w2)), 0.05);
  EXPECT_LT(std::abs(Correlation(w0, w2)), 0.05);
}

TEST(WindFieldTest, AUavsStreamDependsOnItsIndexAloneNotOnTheFleetOrTheOrderOfSampling) {
  // UAV 2 of 3 and UAV 2 of 10, the larger fleet sampled in reverse order: the same bits.
  const WindFieldParams p = Turbulent(core::Vec3(5.0, 1.0, 0.0), 0.2);
  WindField three(p, 3), ten(p, 10);
  for (int k = 0; k < 1000; ++k) {
    const double t = k * kDt_s;
    core::Vec3 uav2_of_3 = core::Vec3::Zero(), uav2_of_10 = core::Vec3::Zero();
    for (int i = 0; i < 3; ++i) {
      const core::Vec3 w = three.SampleParts(i, kAt_W, core::Vec3::Zero(), t, kDt_s).total_W;
      if (i == 2) uav2_of_3 = w;
    }
    for (int i = 9; i >= 0; --i) {
      const core::Vec3 w = ten.SampleParts(i, kAt_W, core::Vec3::Zero(), t, kDt_s).total_W;
      if (i == 2) uav2_of_10 = w;
    }
    ASSERT_EQ(uav2_of_3, uav2_of_10) << "sample " << k;
  }
  // Another seed, another stream.
  WindField other(Turbulent(core::Vec3(5.0, 1.0, 0.0), 0.2, 8), 3);
  WindField again(p, 3);
  EXPECT_NE(Record(other, 2, 10).back().total_W, Record(again, 2, 10).back().total_W);
}

TEST(WindFieldTest, ResetRepeatsAUavsTurbulenceAndGusts) {
  WindFieldParams p = Turbulent(core::Vec3(5.0, 0.0, 0.0), 0.0);
  GustParams g;
  g.start_s = 2.0;
  g.amplitude_mps = core::Vec3(3.0, 0.0, 0.0);
  p.gusts = {g};
  WindField field(p, 2);
  const std::vector<WindParts> first = Record(field, 1, 300);
  (void)Record(field, 0, 300);
  field.Reset(1);
  const std::vector<WindParts> second = Record(field, 1, 300);
  for (std::size_t k = 0; k < first.size(); ++k) {
    EXPECT_EQ(first[k].total_W, second[k].total_W) << k;
    EXPECT_EQ(first[k].gust_W, second[k].gust_W) << k;
  }
  EXPECT_GT(first.back().gust_W.x(), 0.0);
}

TEST(WindFieldTest, ZeroW20IsExactlyNoTurbulence) {
  WindFieldParams p = Turbulent(core::Vec3(5.0, 2.0, 0.0), 0.4);
  p.turbulence.level = TurbulenceLevel::kOff;
  p.turbulence.w20_mps = 0.0;
  GustParams g;  // a gust, so that the field is not constant
  g.amplitude_mps = core::Vec3(1.0, 0.0, 0.0);
  p.gusts = {g};
  WindField field(p, 2);
  EXPECT_FALSE(field.IsConstant());
  EXPECT_EQ(field.w20_mps(), 0.0);
  EXPECT_EQ(field.ScalesAt(50.0).sigma_u_mps, 0.0);
  EXPECT_EQ(field.ScalesAt(50.0).sigma_w_mps, 0.0);
  for (const WindParts& w : Record(field, 1, 500)) {
    EXPECT_EQ(w.turbulence_uvw, core::Vec3::Zero());
    EXPECT_EQ(w.turbulence_W, core::Vec3::Zero());
  }
  // Without the gust nothing varies: the field is constant (the fleet then has no source).
  p.gusts.clear();
  EXPECT_TRUE(WindField(p, 2).IsConstant());
  p.turbulence.w20_mps = 0.5;
  EXPECT_FALSE(WindField(p, 2).IsConstant());
}

// r(lag) of a zero-mean series.
double Autocorrelation(const std::vector<double>& y, std::size_t lag) {
  double c0 = 0.0, ck = 0.0;
  for (const double v : y) c0 += v * v;
  for (std::size_t n = 0; n + lag < y.size(); ++n) ck += y[n] * y[n + lag];
  return (ck / static_cast<double>(y.size() - lag)) / (c0 / static_cast<double>(y.size()));
}

TEST(WindFieldTest, TurbulencePassesAUavAtItsAirspeedThroughTheMeanWind) {
  // 1 m up (L_u = 23.05 m), flying upwind at 15 m/s in a 5 m/s wind: V = 20 m/s, so u's
  // correlation at lag tau is exp(-V tau / L_u); at V tau = L_u (23 samples of 0.05 s) it is
  // exp(-1) = 0.37 (hovering, V = 5 m/s, it would be 0.78). 230000 samples: 1e4 correlation
  // times, standard error 0.008, tolerance 0.04.
  WindField field(Turbulent(core::Vec3(5.0, 0.0, 0.0), 0.0), 1);
  const core::Vec3 low(0.0, 0.0, 1.0), upwind(-15.0, 0.0, 0.0);
  const double dt = 0.05, length_u = field.ScalesAt(1.0).length_u_m;
  std::vector<double> u;
  for (int k = 0; k < 230000; ++k) u.push_back(field.SampleParts(0, low, upwind, k * dt, dt).turbulence_uvw.x());
  const std::size_t lag = static_cast<std::size_t>(std::lround(length_u / (20.0 * dt)));
  EXPECT_NEAR(Autocorrelation(u, lag), std::exp(-20.0 * dt * static_cast<double>(lag) / length_u), 0.04);
}

double StandardDeviation(const std::vector<double>& y) {
  double ss = 0.0;
  for (const double v : y) ss += v * v;
  return std::sqrt(ss / static_cast<double>(y.size()));
}

TEST(WindFieldTest, TheScalesAreTakenAtTheUavsHeight) {
  // At 100 m, moderate (W20 = 30 kt): sigma_u = 2 x 1.0649 m/s and sigma_w = 2 x 0.7717 m/s
  // (the light values doubled); at 1 s samples in a 20 m/s wind, 1.4e5 samples hold
  // 1.07e4 correlation times of u (exact at any step): 3 %.
  WindField field(Turbulent(core::Vec3(20.0, 0.0, 0.0), 0.0), 1);
  std::vector<double> u, w;
  for (int k = 0; k < 140000; ++k) {
    const WindParts p = field.SampleParts(0, core::Vec3(0.0, 0.0, 100.0), core::Vec3::Zero(), k * 1.0, 1.0);
    u.push_back(p.turbulence_uvw.x());
    w.push_back(p.turbulence_uvw.z());
  }
  EXPECT_NEAR(StandardDeviation(u), 2.0 * 1.0649, 0.03 * 2.0 * 1.0649);
  EXPECT_NEAR(StandardDeviation(w), 2.0 * 0.7717, 0.03 * 2.0 * 0.7717);
}

TEST(WindFieldTest, BadParametersThrow) {
  WindFieldParams p;
  p.mean_W = core::Vec3(std::nan(""), 0.0, 0.0);
  EXPECT_THROW(WindField(p, 1), std::invalid_argument);
  p = WindFieldParams{};
  p.turbulence.w20_mps = -1.0;
  EXPECT_THROW(WindField(p, 1), std::invalid_argument);
  p = WindFieldParams{};
  p.shear.law = ShearLaw::kPower;  // no reference height
  EXPECT_THROW(WindField(p, 1), std::invalid_argument);
  p = WindFieldParams{};
  p.gusts.push_back(GustParams{});
  p.gusts[0].length_m = 0.0;
  EXPECT_THROW(WindField(p, 1), std::invalid_argument);
  EXPECT_THROW(WindField(WindFieldParams{}, -1), std::invalid_argument);
}

}  // namespace
}  // namespace firetrack::wind
