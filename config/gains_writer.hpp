#pragma once
// A gains file as text (docs/design.md section 12): what evolve writes as balanced.yaml, and what
// ReadGains reads back bit for bit.

#include <string>

#include "core/gains.hpp"

namespace firetrack::config {

/// A gains file that ReadGains reads back bit-identically (numbers in shortest round-trip form).
std::string GainsYaml(const core::Gains& gains, const std::string& name, const std::string& description);

}  // namespace firetrack::config
