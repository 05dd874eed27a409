#include "core/airframe_params.hpp"

#include "core/param_table.hpp"

namespace firetrack::core {
namespace {

// The largest dry mass: a pack on top must keep the take-off mass within mass_kg's 1000 kg.
constexpr double kMaxDryMass_kg = 999.0;

}  // namespace

const ParamTable<AirframeParams>& AirframeParamTable() {
  static const ParamTable<AirframeParams> table = [] {
    using A = AirframeParams;
    ParamTable<A> t("body");
    t.Real("mass_kg", &A::mass_kg, "kg", Closed(0.01, 1000),
           "take-off mass, battery included; calibrated; derived, not given, with `dry_mass_kg`");
    t.Real("dry_mass_kg", &A::dry_mass_kg, "kg", Closed(0.01, kMaxDryMass_kg),
           "mass without the battery; given, the take-off mass is this plus the pack's, its stored energy over "
           "`battery.specific_energy_wh_per_kg` (docs/model.md, \"Pack mass\")")
        .Optional()
        .Supersedes("body.mass_kg")
        .Note("not with `mass_kg`");
    t.Vector("inertia_kg_m2", &A::inertia_kg_m2, "kg m^2", Closed(1e-7, 1e4),
             "principal moments about x_B (forward), y_B (left), z_B (up); must satisfy the triangle "
             "inequalities of a rigid body");
    t.Real("arm_length_m", &A::arm_length_m, "m", Closed(0.01, 10), "hub distance from the centre of mass");
    t.Real("collision_radius_m", &A::collision_radius_m, "m", Closed(0.01, 20),
           "radius of the contact sphere; two UAVs closer than twice this touch");
    t.Real("drag_area_side_m2", &A::drag_area_side_m2, "m^2", Closed(0, 100),
           "S_fp: drag coefficient times area for horizontal air flow (docs/model.md, \"Calibration\")");
    t.Real("drag_area_top_m2", &A::drag_area_top_m2, "m^2", Closed(0, 100), "S_top: the same for vertical air flow");
    t.InSection("rotors");
    t.Real("radius_m", &A::rotor_radius_m, "m", Closed(0.005, 5),
           "rotor radius R, calibrated; neighbouring rotors must not overlap (2 R < sqrt(2) x arm)");
    t.Real("thrust_coefficient", &A::thrust_coefficient, "N s^2/rad^2", Closed(1e-10, 1),
           "k_f: rotor thrust T = k_f w^2");
    t.Real("torque_coefficient", &A::torque_coefficient, "N m s^2/rad^2", Closed(1e-14, 1),
           "k_m: reaction torque Q = k_m w^2");
    t.Real("motor_time_constant_s", &A::motor_time_constant_s, "s", Closed(1e-4, 1),
           "first-order lag of the rotor speed behind its command");
    t.Real("speed_min_rad_s", &A::rotor_speed_min_rad_s, "rad/s", ClosedOpen(0, 1e5),
           "idle speed; 4 k_f w_min^2 must be below the weight")
        .Note("below `speed_max_rad_s`");
    t.Real("speed_max_rad_s", &A::rotor_speed_max_rad_s, "rad/s", Closed(1, 1e5), "full-throttle speed");
    t.InSection("environment");
    t.Real("air_density_kg_m3", &A::air_density_kg_m3, "kg/m^3", Closed(0.01, 10),
           "air density rho (drag and rotor power)");
    t.AddCheck(AirframeParamsVerdict);
    return t;
  }();
  return table;
}

Verdict AirframeParamsVerdict(const AirframeParams& p) {
  const Vec3& j = p.inertia_kg_m2;
  // Principal moments of a real body satisfy the triangle inequalities.
  if (j.x() + j.y() < j.z() || j.y() + j.z() < j.x() || j.z() + j.x() < j.y()) {
    return ParamVerdict{{"body.inertia_kg_m2"},
                        "body.inertia_kg_m2 must satisfy the triangle inequalities of a rigid body (each moment "
                        "at most the sum of the other two), got [" +
                            FormatNumber(j.x()) + ", " + FormatNumber(j.y()) + ", " + FormatNumber(j.z()) + "]"};
  }
  if (!(p.rotor_speed_min_rad_s < p.rotor_speed_max_rad_s)) {
    return ParamVerdict{{"rotors.speed_min_rad_s", "rotors.speed_max_rad_s"},
                        "need rotors.speed_min_rad_s < rotors.speed_max_rad_s, got " +
                            FormatNumber(p.rotor_speed_min_rad_s) + " and " + FormatNumber(p.rotor_speed_max_rad_s)};
  }
  const double weight = p.mass_kg * kGravity;
  const double floor = 4.0 * p.RotorThrust_n(p.rotor_speed_min_rad_s);
  if (!(floor < weight)) {
    return ParamVerdict{{p.MassKey(), "rotors.thrust_coefficient", "rotors.speed_min_rad_s"},
                        "the airframe cannot descend: 4 x rotors.thrust_coefficient x rotors.speed_min_rad_s^2 = " +
                            FormatNumber(floor) + " N must be below the weight " + p.MassText() + " x g = " +
                            FormatNumber(weight) + " N"};
  }
  // Neighbouring rotors must not overlap: hubs sqrt(2) x arm apart.
  if (!(2.0 * p.rotor_radius_m < std::sqrt(2.0) * p.arm_length_m)) {
    return ParamVerdict{{"body.arm_length_m", "rotors.radius_m"},
                        "neighbouring rotors overlap: need 2 x rotors.radius_m < sqrt(2) x body.arm_length_m, got "
                        "radius " +
                            FormatNumber(p.rotor_radius_m) + " m and arm " + FormatNumber(p.arm_length_m) + " m"};
  }
  return std::nullopt;
}

void ValidateAirframeParams(const AirframeParams& airframe, const char* who) {
  AirframeParamTable().Validate(airframe, who);
}

}  // namespace firetrack::core
