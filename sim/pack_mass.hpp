#pragma once
// Pack mass (docs/design.md section 9, "Pack mass"; docs/model.md, "Pack mass"): a battery that
// stores E joules at a pack-level specific energy e [Wh/kg] weighs E / (3600 e). An airframe
// that gives `body.dry_mass_kg` (with `battery.specific_energy_wh_per_kg`) takes off with
// its dry mass plus that pack mass, so a bigger pack costs lift; one without keeps
// `body.mass_kg`. ResolvePackMass is the one place the coupled mass is computed: the
// airframe schema runs it after a file is read and after every parameter path it sets
// (core::ParamTable::Derive), so overrides, calibration points and the checks between keys
// all see it.

#include <string>

#include "sim/airframe.hpp"

namespace firetrack::sim {

/// Pack-level specific energy of a LiPo pack [Wh/kg] that `firetrack calibrate` assumes
/// for an airframe without `battery.specific_energy_wh_per_kg`: the middle of the
/// 150-200 Wh/kg that S. D. Prior gives for lithium-polymer packs ("Lithium Polymer Battery
/// Power Supply", chapter 2 of "Optimizing Small Multi-Rotor Unmanned Aircraft", CRC Press
/// 2018, https://doi.org/10.1201/9780429428364-2).
inline constexpr double kDefaultPackSpecificEnergy_wh_per_kg = 175.0;

/// `firetrack calibrate` warns when the pack alone is more than this share of the take-off
/// mass [-] (docs/design.md section 9).
inline constexpr double kHeavyPackShare = 0.8;

/// The take-off mass [kg]: body.dry_mass_kg + the pack's mass at
/// battery.specific_energy_wh_per_kg when the dry mass is given (both must be; infinite if
/// the specific energy is not), else body.mass_kg.
double TakeOffMass_kg(const Airframe& airframe);

/// Sets physics.mass_kg to TakeOffMass_kg when body.dry_mass_kg and
/// battery.specific_energy_wh_per_kg are given; changes nothing otherwise (every airframe
/// without a dry mass keeps its bits).
void ResolvePackMass(Airframe& airframe);

/// The coupling's checks between keys: a dry mass needs a specific energy, the take-off
/// mass it gives stays inside body.mass_kg's range, and body.mass_kg holds it.
core::Verdict PackMassVerdict(const Airframe& airframe);

/// What the pack weighs against the take-off mass, as `firetrack calibrate` reports it.
struct PackMass {
  double stored_energy_j = 0.0;            // energy of the full pack [J] (energy::StoredEnergy_j)
  double specific_energy_wh_per_kg = 0.0;  // the airframe's, or kDefaultPackSpecificEnergy_wh_per_kg [Wh/kg]
  bool assumed = false;                    // true: the airframe gives no specific energy, the default is used
  bool coupled = false;                    // true: the take-off mass is the dry mass plus this pack
  double pack_mass_kg = 0.0;               // stored energy / (3600 x specific energy) [kg]
  double take_off_mass_kg = 0.0;           // physics.mass_kg [kg]

  /// The pack's share of the take-off mass [-].
  double share() const { return pack_mass_kg / take_off_mass_kg; }
  /// True when the pack outweighs kHeavyPackShare of the take-off mass.
  bool heavy() const { return share() > kHeavyPackShare; }
};

/// The implied pack mass of `airframe` (a resolved one: physics.mass_kg is its take-off mass).
PackMass ImpliedPackMass(const Airframe& airframe);

/// The warning for a heavy pack (PackMass::heavy), "" for one that is not.
std::string PackMassWarning(const PackMass& pack);

/// One line for stderr: "pack 1 MJ (277.8 Wh) at 175 Wh/kg (assumed: ...) = 1.587 kg,
/// 87.1 % of the 1.822 kg take-off mass"; a heavy pack's line ends with the warning.
std::string PackMassLine(const PackMass& pack);

}  // namespace firetrack::sim
