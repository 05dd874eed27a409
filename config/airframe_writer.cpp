#include "config/airframe_writer.hpp"

#include <yaml-cpp/yaml.h>

#include <array>
#include <charconv>
#include <stdexcept>
#include <string_view>

#include "core/error.hpp"
#include "core/text.hpp"

namespace firetrack::config {
namespace {

using core::InputError;

constexpr std::string_view kCommentPrefix = "# calibrated by firetrack calibrate";
constexpr int kDefaultIndent = 2;  // columns, for a section that has no key yet

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      lines.push_back(text.substr(start));
      break;
    }
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string JoinLines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

YAML::Node Load(const std::string& text, const std::string& file) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "", "malformed YAML: " + e.msg);
  }
}

/// The key node named `name` in map `map`, with its mark; a null node if absent.
YAML::Node KeyNode(const YAML::Node& map, const std::string& name) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == name) return it->first;
  }
  return YAML::Node();
}

/// Replaces the plain scalar that starts at (line, column) with `text`.
void ReplaceScalar(std::string& line, std::size_t column, const std::string& text) {
  std::size_t end = column;
  while (end < line.size() && std::string_view(" \t#,}]").find(line[end]) == std::string_view::npos) ++end;
  std::size_t gap_end = end;
  while (gap_end < line.size() && (line[gap_end] == ' ' || line[gap_end] == '\t')) ++gap_end;
  const bool comment_follows = gap_end < line.size() && line[gap_end] == '#';
  std::string replacement = text;
  if (comment_follows) {
    // Keep the comment's column if the new value leaves a space before it.
    const std::size_t width = gap_end - column;
    replacement += std::string(width > text.size() ? width - text.size() : 1, ' ');
    line.replace(column, gap_end - column, replacement);
  } else {
    line.replace(column, end - column, replacement);
  }
}

/// `text` with `key` = `value` set, as RewriteAirframeValues describes.
std::string SetValue(const std::string& text, const std::string& file, const AirframeValue& v) {
  const std::size_t dot = v.key.find('.');
  if (dot == std::string::npos) throw std::invalid_argument("RewriteAirframeValues: key needs a section: " + v.key);
  const std::string section = v.key.substr(0, dot);
  const std::string name = v.key.substr(dot + 1);
  const YAML::Node root = Load(text, file);
  if (!root.IsMap()) throw InputError(file, 1, "", "the top level must be a map of keys");
  std::vector<std::string> lines = SplitLines(text);
  const std::string number = core::ShortestNumber(v.value);

  const YAML::Node section_key = KeyNode(root, section);
  if (!section_key.IsDefined() || section_key.IsNull()) {
    // No such section: append it.
    lines.push_back(section + ":");
    lines.push_back(std::string(kDefaultIndent, ' ') + name + ": " + number + "  # added by firetrack calibrate");
    return JoinLines(lines);
  }
  const YAML::Node map = root[section];
  const int section_line = section_key.Mark().line;
  if (map.IsMap()) {
    const YAML::Node key = KeyNode(map, name);
    if (key.IsDefined() && !key.IsNull()) {
      const YAML::Node value = map[name];
      const bool plain = value.IsScalar() && value.Tag() != "!" && value.Tag() != "tag:yaml.org,2002:str";
      if (!plain) {
        throw InputError(file, key.Mark().line + 1, v.key, "expected a plain number to replace");
      }
      const YAML::Mark mark = value.Mark();
      ReplaceScalar(lines.at(static_cast<std::size_t>(mark.line)), static_cast<std::size_t>(mark.column), number);
      return JoinLines(lines);
    }
    if (map.Style() == YAML::EmitterStyle::Flow) {
      throw InputError(file, section_line + 1, section,
                       "cannot add '" + name + "' to a flow-style map; write the section in block style");
    }
  } else if (!map.IsNull()) {
    throw InputError(file, section_line + 1, section, "expected a map of keys");
  }
  // Insert as the section's first key, indented like the keys it has.
  int indent = kDefaultIndent;
  if (map.IsMap() && map.begin() != map.end()) indent = map.begin()->first.Mark().column;
  lines.insert(lines.begin() + section_line + 1,
               std::string(static_cast<std::size_t>(indent), ' ') + name + ": " + number +
                   "  # added by firetrack calibrate");
  return JoinLines(lines);
}

}  // namespace

std::string RewriteAirframeValues(const std::string& yaml_text, const std::string& file,
                                  const std::vector<AirframeValue>& values, const std::string& comment) {
  std::string text = yaml_text;
  for (const AirframeValue& v : values) text = SetValue(text, file, v);
  // One calibration comment at the top.
  std::vector<std::string> lines = SplitLines(text);
  std::erase_if(lines, [](const std::string& line) { return line.starts_with(kCommentPrefix); });
  if (comment.find('\n') != std::string::npos) throw std::invalid_argument("RewriteAirframeValues: comment must be one line");
  lines.insert(lines.begin(), std::string(kCommentPrefix) + ": " + comment);
  return JoinLines(lines);
}

}  // namespace firetrack::config
