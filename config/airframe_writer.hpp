#pragma once
// Writes a calibrated airframe (`firetrack calibrate`): the input file's text with only the
// fitted values changed, so its comments, order and layout survive.

#include <string>
#include <vector>

#include "sim/airframe.hpp"

namespace firetrack::config {

/// One value to write: "body.mass_kg", "rotors.radius_m", "calibration.climb_rate_mps".
struct AirframeValue {
  std::string key;  // section.key
  double value;
};

/// `yaml_text` (an airframe file; `file` names it in messages) with each value replaced:
/// the scalar of an existing key is rewritten in place (shortest text that reads back to
/// the same double; a trailing comment keeps its column where the new text fits); a missing
/// key is added as the last key of its block-style section, a missing section at the end of
/// the file. `comment` (one line, without '#') goes into a line "# calibrated by firetrack
/// calibrate: <comment>" at the top, replacing an earlier such line. Throws
/// core::InputError naming file, line and key when the text cannot be parsed, a key to
/// replace is not a plain scalar, or a section to extend is not a block map.
std::string RewriteAirframeValues(const std::string& yaml_text, const std::string& file,
                                  const std::vector<AirframeValue>& values, const std::string& comment);

}  // namespace firetrack::config
