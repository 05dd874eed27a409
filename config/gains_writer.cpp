#include "config/gains_writer.hpp"

#include <array>

#include "core/text.hpp"

namespace firetrack::config {

namespace {

std::string List(const std::array<double, core::kGainPairs>& values) {
  std::string out = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ", ";
    out += core::ShortestNumber(values[i]);
  }
  out += ']';
  return out;
}

// YAML double-quoted scalar.
std::string Quoted(const std::string& s) {
  std::string out = "\"";
  for (char ch : s) {
    if (ch == '"' || ch == '\\') out += '\\';
    out += ch == '\n' ? ' ' : ch;
  }
  return out + "\"";
}

}  // namespace

std::string GainsYaml(const core::Gains& gains, const std::string& name, const std::string& description) {
  std::string out = "# Potential-field gains (c1..c10, e1..e10 in the paper's chromosome order), written by firetrack.\n";
  out += "name: ";
  out += Quoted(name);
  out += "\ndescription: ";
  out += Quoted(description);
  out += "\npotential_fields:\n  c: ";
  out += List(gains.c);
  out += "\n  e: ";
  out += List(gains.e);
  out += "\n";
  return out;
}

}  // namespace firetrack::config
