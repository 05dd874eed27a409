#pragma once
// What a params header needs to declare its table and its checks between keys without
// pulling in core/param_table.hpp: the table template, declared, and the verdict type.

#include <optional>
#include <string>
#include <vector>

namespace firetrack::core {

template <class S>
class ParamTable;

/// A rule that values break: the full YAML key paths involved ("battery.soc_floor",
/// "battery.initial_soc") and a message naming them. A constructor throws it as
/// std::invalid_argument; a reader blames the last-given of the keys, with its line.
struct ParamVerdict {
  std::vector<std::string> keys;
  std::string message;
};

/// No value: the values keep the rule.
using Verdict = std::optional<ParamVerdict>;

}  // namespace firetrack::core
