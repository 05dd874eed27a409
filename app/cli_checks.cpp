#include "app/cli_checks.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string_view>
#include <system_error>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "core/text.hpp"

namespace firetrack::app {
namespace {

constexpr long long kMaxThreads = 1024;

std::string Got(const std::string& value) { return "got '" + core::Printable(value) + "'"; }

std::string Join(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

CLI::Validator IntegerIn(long long lo, long long hi) {
  const std::string range = "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  return CLI::Validator(
      [lo, hi, range](std::string& value) -> std::string {
        std::string_view text = value;
        if (!text.empty() && text.front() == '+') text.remove_prefix(1);
        long long v = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (text.empty() || error != std::errc() || end != text.data() + text.size() || v < lo || v > hi) {
          return "expected an integer in " + range + ", " + Got(value);
        }
        return {};
      },
      "INT in " + range);
}

CLI::Validator NumberIn(double lo, double hi) {
  const std::string range = core::Closed(lo, hi).ToString();
  return CLI::Validator(
      [lo, hi, range](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = value.empty() ? 0.0 : std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size()) return "expected a number in " + range + ", " + Got(value);
        if (!std::isfinite(v)) return "expected a finite number in " + range + ", " + Got(value);
        if (v < lo || v > hi) return "must be in " + range + ", " + Got(value);
        return {};
      },
      "NUMBER in " + range);
}

CLI::Validator IntegerIn(const core::Range& range) {
  const double lo = range.lo_open ? std::floor(range.lo) + 1 : std::ceil(range.lo);
  const double hi = range.hi_open ? std::ceil(range.hi) - 1 : std::floor(range.hi);
  return IntegerIn(static_cast<long long>(lo), static_cast<long long>(hi));
}

CLI::Validator NumberIn(const core::Range& range) {
  if (!range.lo_open && !range.hi_open) return NumberIn(range.lo, range.hi);
  const std::string text = range.ToString();
  return CLI::Validator(
      [range, text](std::string& value) -> std::string {
        char* end = nullptr;
        const double v = value.empty() ? 0.0 : std::strtod(value.c_str(), &end);
        if (value.empty() || end != value.c_str() + value.size()) return "expected a number in " + text + ", " + Got(value);
        if (!std::isfinite(v)) return "expected a finite number in " + text + ", " + Got(value);
        if (!range.Contains(v)) return "must be in " + text + ", " + Got(value);
        return {};
      },
      "NUMBER in " + text);
}

CLI::Validator NonEmpty() {
  return CLI::Validator([](std::string& value) -> std::string { return value.empty() ? "must not be empty" : ""; },
                        "TEXT");
}

std::vector<std::string> SplitList(const std::vector<std::string>& values, const std::string& key) {
  std::vector<std::string> out;
  for (const std::string& value : values) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = value.find(',', start);
      const std::string entry = value.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (entry.empty()) {
        throw core::InputError("", 0, key,
                               "entry " + std::to_string(out.size() + 1) + " of '" + core::Printable(value) +
                                   "' is empty; give names or files separated by single commas");
      }
      out.push_back(entry);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

CLI::Validator OneOf(std::vector<std::string> names) {
  const std::string list = Join(names);
  return CLI::Validator(
      [names = std::move(names), list](std::string& value) -> std::string {
        for (const std::string& n : names) {
          if (value == n) return {};
        }
        return "must be one of " + list + ", " + Got(value);
      },
      "{" + list + "}");
}

CLI::Validator ThreadCount() { return IntegerIn(1, kMaxThreads); }

std::string CommandProblem(int argc, char** argv, const std::vector<std::string>& commands) {
  const std::string list = Join(commands);
  if (argc < 2) return "no command given; commands: " + list + " (firetrack --help)";
  const std::string first = argv[1];
  if (first.rfind("-", 0) == 0) return {};
  for (const std::string& c : commands) {
    if (first == c) return {};
  }
  return "unknown command '" + core::Printable(first) + "'; commands: " + list;
}

}  // namespace firetrack::app
