#pragma once
// The two choices every run makes (docs/design.md sections 7 and 9): how the fleet moves and how
// its flight is paid for.

#include <optional>
#include <string_view>

#include "control/potential_field_params.hpp"

namespace firetrack::sim {

/// How the fleet moves: the paper's instant velocity, or Bullet rigid bodies under the cascade.
enum class Dynamics { kKinematic, kRigidBody };

/// How a run pays for flight: the paper's per-step constants, or rotor power from every
/// physics step into a battery (rigid body only).
enum class EnergyModel { kIdealised, kPhysical };

/// "kinematic" | "rigid-body": the CLI's --dynamics values and metrics.json's `dynamics`.
constexpr const char* DynamicsName(Dynamics d) { return d == Dynamics::kRigidBody ? "rigid-body" : "kinematic"; }

/// "idealised" | "physical": the CLI's --energy values and metrics.json's `energy_model`.
constexpr const char* EnergyModelName(EnergyModel e) {
  return e == EnergyModel::kPhysical ? "physical" : "idealised";
}

/// The choice a name stands for; nullopt for any other text.
constexpr std::optional<Dynamics> ParseDynamics(std::string_view name) {
  if (name == DynamicsName(Dynamics::kKinematic)) return Dynamics::kKinematic;
  if (name == DynamicsName(Dynamics::kRigidBody)) return Dynamics::kRigidBody;
  return std::nullopt;
}
constexpr std::optional<EnergyModel> ParseEnergyModel(std::string_view name) {
  if (name == EnergyModelName(EnergyModel::kIdealised)) return EnergyModel::kIdealised;
  if (name == EnergyModelName(EnergyModel::kPhysical)) return EnergyModel::kPhysical;
  return std::nullopt;
}

/// "paper" | "smooth": control.field_mode's names, the CLI's --field-mode values and
/// metrics.json's `field_mode`.
constexpr const char* FieldModeName(control::FieldMode f) {
  return f == control::FieldMode::kSmooth ? "smooth" : "paper";
}
constexpr std::optional<control::FieldMode> ParseFieldMode(std::string_view name) {
  if (name == FieldModeName(control::FieldMode::kPaper)) return control::FieldMode::kPaper;
  if (name == FieldModeName(control::FieldMode::kSmooth)) return control::FieldMode::kSmooth;
  return std::nullopt;
}

}  // namespace firetrack::sim
