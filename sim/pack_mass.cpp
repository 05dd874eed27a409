#include "sim/pack_mass.hpp"

#include <iomanip>
#include <limits>
#include <sstream>

#include "core/param_table.hpp"

namespace firetrack::sim {
namespace {

constexpr double kJoulesPerWattHour = 3600.0;  // [J/Wh]
constexpr double kJoulesPerMegajoule = 1e6;    // [J/MJ]
constexpr double kPercent = 100.0;             // [%]

}  // namespace

double TakeOffMass_kg(const Airframe& a) {
  if (!a.physics.MassFromPack()) return a.physics.mass_kg;
  const double specific_energy = a.battery.specific_energy_wh_per_kg;
  if (!(specific_energy > 0.0)) return std::numeric_limits<double>::infinity();
  return a.physics.dry_mass_kg + energy::PackMass_kg(a.battery, specific_energy);
}

void ResolvePackMass(Airframe& a) {
  // Not coupled, or not yet complete (PackMassVerdict names the missing key): nothing to do.
  if (!a.physics.MassFromPack() || !(a.battery.specific_energy_wh_per_kg > 0.0)) return;
  a.physics.mass_kg = TakeOffMass_kg(a);
}

core::Verdict PackMassVerdict(const Airframe& a) {
  if (!a.physics.MassFromPack()) return std::nullopt;
  if (!(a.battery.specific_energy_wh_per_kg > 0.0)) {
    return core::ParamVerdict{{"body.dry_mass_kg", "battery.specific_energy_wh_per_kg"},
                              "body.dry_mass_kg needs battery.specific_energy_wh_per_kg: the take-off mass is the "
                              "dry mass plus the pack's, its stored energy over its specific energy"};
  }
  const double take_off = TakeOffMass_kg(a);
  const core::Range& allowed = core::AirframeParamTable().Find("body.mass_kg")->range;
  if (!allowed.Contains(take_off)) {
    return core::ParamVerdict{
        {"body.dry_mass_kg", "battery.capacity_ah", "battery.specific_energy_wh_per_kg"},
        "the take-off mass body.dry_mass_kg + pack mass = " + core::FormatNumber(a.physics.dry_mass_kg) + " + " +
            core::FormatNumber(take_off - a.physics.dry_mass_kg) + " kg must be in body.mass_kg's range " +
            allowed.ToString()};
  }
  if (a.physics.mass_kg != take_off) {
    return core::ParamVerdict{{"body.mass_kg"}, "body.mass_kg must be body.dry_mass_kg + pack mass = " +
                                                    core::FormatNumber(take_off) + " kg, got " +
                                                    core::FormatNumber(a.physics.mass_kg) +
                                                    " (sim::ResolvePackMass sets it)"};
  }
  return std::nullopt;
}

PackMass ImpliedPackMass(const Airframe& a) {
  PackMass p;
  p.stored_energy_j = energy::StoredEnergy_j(a.battery);
  p.assumed = !(a.battery.specific_energy_wh_per_kg > 0.0);
  p.specific_energy_wh_per_kg = p.assumed ? kDefaultPackSpecificEnergy_wh_per_kg : a.battery.specific_energy_wh_per_kg;
  p.coupled = a.physics.MassFromPack();
  p.pack_mass_kg = energy::PackMass_kg(a.battery, p.specific_energy_wh_per_kg);
  p.take_off_mass_kg = a.physics.mass_kg;
  return p;
}

std::string PackMassLine(const PackMass& p) {
  std::ostringstream out;
  out << std::setprecision(4) << "pack " << p.stored_energy_j / kJoulesPerMegajoule << " MJ ("
      << p.stored_energy_j / kJoulesPerWattHour << " Wh) at " << p.specific_energy_wh_per_kg << " Wh/kg"
      << (p.assumed ? " (assumed: the airframe gives no battery.specific_energy_wh_per_kg)" : "") << " = "
      << p.pack_mass_kg << " kg, " << std::setprecision(3) << kPercent * p.share() << " % of the "
      << std::setprecision(4) << p.take_off_mass_kg << " kg take-off mass"
      << (p.coupled ? " (body.dry_mass_kg + pack)" : "");
  if (p.heavy()) out << "; " << PackMassWarning(p);
  return out.str();
}

std::string PackMassWarning(const PackMass& p) {
  if (!p.heavy()) return "";
  std::ostringstream out;
  out << std::setprecision(3) << "warning: the pack alone is " << kPercent * p.share() << " % of the take-off mass, "
      << "more than " << kPercent * kHeavyPackShare << " %: too little is left for frame, motors and avionics, so "
      << "this pack and this take-off mass cannot describe one vehicle";
  return out.str();
}

}  // namespace firetrack::sim
