#include "core/param_table.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace firetrack::core {

std::string FormatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::trunc(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

std::string FormatList(const std::vector<std::string>& items) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + items[i];
  return out + "]";
}

bool Range::Contains(double v) const {
  return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

std::string Range::ToString() const {
  // Appends, not operator+ chains: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
  std::string out = lo_open ? "(" : "[";
  out += FormatNumber(lo);
  out += ", ";
  out += FormatNumber(hi);
  out += hi_open ? ")" : "]";
  return out;
}

bool ParamKeyInfo::Accepts(double value) const {
  if (!range.Contains(value)) return false;
  return (kind != ParamKind::kInteger && kind != ParamKind::kChoice) || value == std::trunc(value);
}

double ParamFacts::FromYaml(double v) const {
  if (wrap > 0.0) {
    double normalised = std::fmod(v, wrap);
    if (normalised < 0.0) normalised += wrap;
    if (normalised >= wrap) normalised = 0.0;  // -1e-20 + 360 rounds to 360
    v = normalised;
  }
  return scale == 1.0 ? v : v * scale;
}

ParamKeyInfo ParamFacts::Info() const {
  return {Path(), kind, unit, range, meaning, choices, size};
}

void ThrowVerdict(std::string_view who, const ParamVerdict& verdict) {
  throw std::invalid_argument(std::string(who) + ": " + verdict.message);
}

void RequireValid(std::string_view who, const Verdict& verdict) {
  if (verdict) ThrowVerdict(who, *verdict);
}

namespace detail {
namespace {

std::string Choices(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    out += (i == 0 ? "" : i + 1 == names.size() ? " or " : ", ") + ("`" + names[i] + "`");
  }
  return out;
}

std::string NumberRange(const Range& r) { return r.IsAnyFinite() ? "any finite" : r.ToString(); }

}  // namespace

std::string DocRange(const ParamFacts& f) {
  std::string out;
  if (!f.range_text.empty()) {
    out = f.range_text;
  } else {
    switch (f.kind) {
      case ParamKind::kReal: out = NumberRange(f.range); break;
      case ParamKind::kInteger:
        out = f.unsigned_bits > 0 ? "integer [0, 2^" + std::to_string(f.unsigned_bits) + " - 1]"
                                  : "integer " + NumberRange(f.range);
        break;
      case ParamKind::kChoice: out = Choices(f.choices); break;
      case ParamKind::kVector: out = std::to_string(f.size) + " numbers, each " + NumberRange(f.range); break;
      case ParamKind::kText: out = f.ignored ? "string" : "non-empty string"; break;
      case ParamKind::kCustom: out = "see below"; break;
    }
  }
  return f.range_note.empty() ? out : out + ", " + f.range_note;
}

std::string DocNumber(const ParamFacts& f, double yaml_value) {
  if (f.scale == 1.0) return FormatNumber(yaml_value);
  // A scaled default (35 deg held as radians) comes back with rounding noise.
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.12g", yaml_value);
  return FormatNumber(std::strtod(buffer.data(), nullptr));
}

std::string PathValueProblem(const ParamFacts& f, std::string_view path, double value) {
  const std::string p(path);
  switch (f.kind) {
    case ParamKind::kReal:
    case ParamKind::kVector:
      if (!f.range.Contains(value)) {
        return "'" + p + "' must be in " + NumberRange(f.range) + ", got " + FormatNumber(value);
      }
      return "";
    case ParamKind::kInteger:
      if (!f.range.Contains(value) || value != std::trunc(value)) {
        const std::string range =
            f.unsigned_bits > 0 ? "[0, 2^" + std::to_string(f.unsigned_bits) + " - 1]" : f.range.ToString();
        return "'" + p + "' must be an integer in " + range + ", got " + FormatNumber(value);
      }
      return "";
    case ParamKind::kChoice:
      if (!f.range.Contains(value) || value != std::trunc(value)) {
        std::string names;
        for (std::size_t i = 0; i < f.choices.size(); ++i) {
          names += (i ? ", " : "") + std::to_string(i) + " " + f.choices[i];
        }
        return "'" + p + "' must be a choice index in [0, " + std::to_string(f.choices.size() - 1) + "] (" + names +
               "), got " + FormatNumber(value);
      }
      return "";
    case ParamKind::kText:
    case ParamKind::kCustom: break;
  }
  return "'" + p + "' is not a number";
}

std::pair<std::string, int> SplitPath(std::string_view path) {
  const std::size_t open = path.find('[');
  if (open == std::string_view::npos) return {std::string(path), -1};
  const std::string_view digits = path.substr(open + 1, path.size() - open - 2);
  int index = -1;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), index);
  if (!path.ends_with("]") || digits.empty() || error != std::errc() || end != digits.data() + digits.size() ||
      index < 0) {
    throw std::invalid_argument("'" + std::string(path) + "': malformed element index (expected key[0], key[1], ...)");
  }
  return {std::string(path.substr(0, open)), index};
}

void CheckPathIndex(const ParamFacts& f, std::string_view path, int index) {
  const std::string p(path);
  if (!f.IsNumeric()) {
    throw std::invalid_argument("'" + p + "' is not a number (a " +
                                (f.kind == ParamKind::kText ? std::string("text") : std::string("list")) +
                                " key); parameter paths name numbers");
  }
  if (f.kind == ParamKind::kVector) {
    if (index < 0) {
      throw std::invalid_argument("'" + p + "' is a list of " + std::to_string(f.size) +
                                  " numbers: name one element, e.g. '" + p + "[0]'");
    }
    if (index >= f.size) {
      throw std::invalid_argument("'" + p + "': element index must be in [0, " + std::to_string(f.size - 1) + "]");
    }
  } else if (index >= 0) {
    throw std::invalid_argument("'" + p + "': '" + f.Path() + "' is one number, not a list");
  }
}

void ThrowUnknownPath(std::string_view path) {
  throw std::invalid_argument("'" + std::string(path) + "': unknown parameter path");
}

ParamVerdict OutOfRange(const std::string& path, const ParamFacts& f, double yaml_value) {
  std::string range;
  if (f.kind == ParamKind::kChoice) {
    range = "[0, " + std::to_string(f.choices.size() - 1) + "] (a choice index)";
  } else {
    range = NumberRange(f.range);
  }
  return {{path}, path + " must be in " + range + ", got " + FormatNumber(yaml_value)};
}

namespace {
bool IsPathChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}
}  // namespace

std::string ReplacePath(const std::string& text, const std::string& path, const std::string& replacement) {
  if (path.empty()) return text;
  std::string out;
  std::size_t from = 0;
  for (std::size_t at = text.find(path); at != std::string::npos; at = text.find(path, at + 1)) {
    const std::size_t end = at + path.size();
    // A whole path: not the tail of a longer one ("x.shear.z") nor the head ("shear.z_m.b").
    const bool starts = at == 0 || !(IsPathChar(text[at - 1]) || text[at - 1] == '.');
    const bool ends = end == text.size() || !(IsPathChar(text[end]) ||
                                              (text[end] == '.' && end + 1 < text.size() && IsPathChar(text[end + 1])));
    if (!starts || !ends || at < from) continue;
    out.append(text, from, at - from);
    out.append(replacement);
    from = end;
  }
  out.append(text, from, std::string::npos);
  return out;
}

}  // namespace detail

std::string KeyTableMarkdown(const std::vector<KeyDoc>& rows) {
  std::string out = "| key | unit | range | default | meaning |\n| --- | --- | --- | --- | --- |\n";
  for (const KeyDoc& r : rows) {
    out += "| `" + r.key + "` | " + r.unit + " | " + r.range + " | " + r.default_value + " | " + r.meaning + " |\n";
  }
  return out;
}

}  // namespace firetrack::core
