#include "wind/wind_params.hpp"

#include <cmath>
#include <numbers>

#include "core/param_table.hpp"

namespace firetrack::wind {
namespace {

constexpr double kRadPerDeg = std::numbers::pi / 180.0;
constexpr double kLevelKnots[] = {0.0, 15.0, 30.0, 45.0};  // MIL-F-8785C: light, moderate, severe

core::Verdict ShearNeedsItsHeights(const ShearParams& s) {
  if (s.law == ShearLaw::kNone) return std::nullopt;
  if (s.reference_height_m == 0.0) {
    return core::ParamVerdict{{"shear.law", "shear.reference_height_m"},
                              "a shear law needs shear.reference_height_m, the height at which the mean wind is the "
                              "scenario's"};
  }
  if (s.law == ShearLaw::kLog && !(s.roughness_length_m < s.reference_height_m)) {
    return core::ParamVerdict{{"shear.roughness_length_m", "shear.reference_height_m"},
                              "shear.roughness_length_m must be below shear.reference_height_m = " +
                                  core::FormatNumber(s.reference_height_m) + ", got " +
                                  core::FormatNumber(s.roughness_length_m)};
  }
  return std::nullopt;
}

}  // namespace

double LevelW20_mps(TurbulenceLevel level) { return kLevelKnots[static_cast<int>(level)] * kMpsPerKnot; }

double W20_mps(const TurbulenceParams& t) {
  return t.level == TurbulenceLevel::kOff ? t.w20_mps : LevelW20_mps(t.level);
}

const char* LevelName(double w20_mps) {
  // Within 1e-9 relative: a file's 23.15 is 45 kt, though 45 x 1852 / 3600 rounds otherwise.
  const auto is = [w20_mps](TurbulenceLevel level) {
    return std::abs(w20_mps - LevelW20_mps(level)) <= 1e-9 * LevelW20_mps(level);
  };
  if (w20_mps == 0.0) return "off";
  if (is(TurbulenceLevel::kLight)) return "light";
  if (is(TurbulenceLevel::kModerate)) return "moderate";
  if (is(TurbulenceLevel::kSevere)) return "severe";
  return "custom";
}

double ShearFactor(const ShearParams& s, double z_m) {
  switch (s.law) {
    case ShearLaw::kNone: return 1.0;
    case ShearLaw::kPower: return z_m <= 0.0 ? 0.0 : std::pow(z_m / s.reference_height_m, s.exponent);
    case ShearLaw::kLog:
      return z_m <= s.roughness_length_m
                 ? 0.0
                 : std::log(z_m / s.roughness_length_m) / std::log(s.reference_height_m / s.roughness_length_m);
  }
  return 1.0;
}

double OneMinusCosineGust(double x_m, double d_m, double v_m) {
  if (x_m <= 0.0) return 0.0;
  if (x_m >= d_m) return v_m;
  return 0.5 * v_m * (1.0 - std::cos(std::numbers::pi * x_m / d_m));
}

const core::ParamTable<TurbulenceParams>& TurbulenceParamTable() {
  static const core::ParamTable<TurbulenceParams> table = [] {
    using core::Closed;
    using T = TurbulenceParams;
    core::ParamTable<T> t("turbulence");
    t.Choice("level", &T::level, {"off", "light", "moderate", "severe"},
             "MIL-F-8785C's named intensities: W20 = 15, 30, 45 kt (7.72, 15.43, 23.15 m/s); off: `w20_mps` "
             "as given")
        .Supersedes("turbulence.w20_mps");
    t.Real("w20_mps", &T::w20_mps, "m/s", Closed(0, 100),
           "Dryden turbulence (MIL-F-8785C, low altitude) of the wind speed W20 at 20 ft: sigma_w = 0.1 W20; "
           "0 is off and costs nothing");
    return t;
  }();
  return table;
}

const core::ParamTable<ShearParams>& ShearParamTable() {
  static const core::ParamTable<ShearParams> table = [] {
    using core::Closed, core::OpenClosed;
    using S = ShearParams;
    core::ParamTable<S> t("shear");
    t.Choice("law", &S::law, {"none", "power", "log"},
             "the UAVs' mean wind with height z: none, U (z / z_ref)^exponent, or U ln(z / z0) / ln(z_ref / z0); "
             "the fire spreads with U whatever the law");
    t.Real("exponent", &S::exponent, "-", Closed(0, 1), "power law exponent (1/7: open terrain)").DefaultNote("1/7");
    t.Real("reference_height_m", &S::reference_height_m, "m", OpenClosed(0, 1e4),
           "z_ref: the height at which the mean wind is the scenario's (`fire.wind_speed_mps` x "
           "`rigid_body.wind_on_uav_scale`); required by a law")
        .Optional();
    t.Real("roughness_length_m", &S::roughness_length_m, "m", OpenClosed(0, 10),
           "log law z0 (MIL-F-8785C: 0.15 ft); below `reference_height_m`");
    t.AddCheck(ShearNeedsItsHeights);
    return t;
  }();
  return table;
}

const core::ParamTable<GustParams>& GustParamTable() {
  static const core::ParamTable<GustParams> table = [] {
    using core::Closed, core::OpenClosed;
    using G = GustParams;
    core::ParamTable<G> t;
    t.Real("start_s", &G::start_s, "s", Closed(0, 1e7), "time the UAVs meet the gust").Required();
    t.Real("length_m", &G::length_m, "m", OpenClosed(0, 1e5),
           "build-up length d_m: the distance the air carries the gust past a UAV until it is at full strength");
    t.Vector("amplitude_mps", &G::amplitude_mps, "m/s", Closed(-100, 100),
             "v_m along the gust's direction, across it (to its left) and up")
        .Required();
    t.Real("direction_deg", &G::direction_rad, "deg", core::kAnyFinite,
           "direction of the gust's first axis, CCW from east (+x)")
        .Scaled(kRadPerDeg)
        .Wrapped(360.0)
        .AfterSet([](G& g) { g.direction_given = true; })
        .DefaultNote("the mean wind's");
    return t;
  }();
  return table;
}

}  // namespace firetrack::wind
