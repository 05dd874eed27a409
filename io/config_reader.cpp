#include "io/config_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "energy/battery_params.hpp"
#include "sim/steady_flight.hpp"

namespace firetrack::io {
namespace {

using core::InputError;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegPerTurn = 360.0;                    // [deg]
constexpr double kRadPerDeg = std::numbers::pi / 180.0;  // [rad/deg]
constexpr double kCellMultipleTolerance_m = 1e-9;        // AOI size vs. cell size [m]
constexpr double kMaxFireCells = 1e8;                    // grid cells, bounds memory
constexpr std::size_t kMaxSources = 10000;               // explicit heat sources
constexpr std::size_t kMaxScenarioEntries = 1000;        // per experiment list
constexpr std::string_view kScenarioDir = "models/scenarios";
constexpr std::string_view kGainsDir = "models/gains";
constexpr std::string_view kAirframeDir = "models/airframes";
constexpr std::string_view kExperimentDir = "models/experiments";

// ---------------------------------------------------------------------------------------
// Numbers, ranges and node descriptions, for messages.

/// A number as a reader writes it: "30", "-1", "0.05", "1000000" (not "1e+06").
std::string FormatNumber(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == std::trunc(v) && std::abs(v) < 1e15) return std::to_string(static_cast<long long>(v));
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return std::string(buffer.data(), result.ptr);
}

std::string Join(const std::vector<std::string>& items) {
  if (items.empty()) return "(none)";
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

/// An interval of allowed values; either end may be open.
struct Range {
  double lo = -kInf;
  double hi = kInf;
  bool lo_open = false;
  bool hi_open = false;

  bool Contains(double v) const {
    return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string ToString() const {
    return std::string(lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) +
           (hi_open ? ")" : "]");
  }
};

constexpr Range Closed(double lo, double hi) { return {lo, hi, false, false}; }
constexpr Range OpenClosed(double lo, double hi) { return {lo, hi, true, false}; }
constexpr Range ClosedOpen(double lo, double hi) { return {lo, hi, false, true}; }
constexpr Range kAnyFinite{};

/// Quoted scalars ("5") and explicit !!str are strings, never numbers.
bool IsStringTagged(const YAML::Node& node) {
  return node.Tag() == "!" || node.Tag() == "tag:yaml.org,2002:str";
}

/// What a node is, for "expected X, got Y".
std::string Describe(const YAML::Node& node) {
  switch (node.Type()) {
    case YAML::NodeType::Null: return "nothing (an empty value)";
    case YAML::NodeType::Map: return "a map";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Scalar:
      return IsStringTagged(node) ? "the quoted string \"" + node.Scalar() + "\""
                                  : "'" + node.Scalar() + "'";
    default: return "an undefined value";
  }
}

/// A plain scalar as a number, YAML's .nan / .inf included; nullopt if it is none.
std::optional<double> ParseNumber(const YAML::Node& node) {
  if (!node.IsScalar() || IsStringTagged(node)) return std::nullopt;
  std::string_view body = node.Scalar();
  if (body == ".nan" || body == ".NaN" || body == ".NAN") {
    return std::numeric_limits<double>::quiet_NaN();
  }
  bool negative = false;
  if (!body.empty() && (body.front() == '+' || body.front() == '-')) {
    negative = body.front() == '-';
    body.remove_prefix(1);
  }
  if (body == ".inf" || body == ".Inf" || body == ".INF") return negative ? -kInf : kInf;
  if (body.empty() || body.front() == '+' || body.front() == '-') return std::nullopt;
  double v = 0.0;
  const auto [end, error] = std::from_chars(body.data(), body.data() + body.size(), v);
  if (end != body.data() + body.size()) return std::nullopt;
  // Too large or too small for a double: let strtod say which (inf or 0).
  if (error == std::errc::result_out_of_range) {
    v = std::strtod(std::string(body).c_str(), nullptr);
  } else if (error != std::errc()) {
    return std::nullopt;
  }
  return negative ? -v : v;
}

/// Integer text: an optional sign, then decimal digits only.
bool IsIntegerText(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-')) text.remove_prefix(1);
  if (text.empty()) return false;
  for (const char ch : text) {
    if (ch < '0' || ch > '9') return false;
  }
  return true;
}

// ---------------------------------------------------------------------------------------
// Value: a YAML node with its file, dotted key and line, and typed conversions that throw
// InputError naming all three.

class Value {
 public:
  /// `fallback_line` is used for empty (null) nodes, whose mark points at the next token.
  Value(const std::string* file, YAML::Node node, std::string key, int fallback_line)
      : file_(file), node_(std::move(node)), key_(std::move(key)) {
    const YAML::Mark mark = node_.Mark();
    const bool has_mark = !node_.IsNull() && mark.line >= 0;
    line_ = has_mark ? mark.line + 1 : fallback_line;
    column_ = has_mark ? mark.column : 0;
  }

  const std::string& file() const { return *file_; }
  const YAML::Node& node() const { return node_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  /// True when this node starts after `other` in the file.
  bool After(const Value& other) const {
    return line_ != other.line_ ? line_ > other.line_ : column_ > other.column_;
  }

  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(*file_, line_, key_, message);
  }

  /// A finite number inside `range`.
  double AsNumber(const Range& range) const {
    const std::optional<double> v = ParseNumber(node_);
    if (!v) Fail("expected a number, got " + Describe(node_));
    if (!std::isfinite(*v)) Fail("expected a finite number, got " + node_.Scalar());
    if (!range.Contains(*v)) Fail("must be in " + range.ToString() + ", got " + node_.Scalar());
    return *v;
  }

  /// An integer inside `range` (written as one: 15, not 15.0 or "15").
  long long AsInteger(const Range& range) const {
    if (!node_.IsScalar() || IsStringTagged(node_) || !IsIntegerText(node_.Scalar())) {
      Fail("expected an integer, got " + Describe(node_));
    }
    std::string_view text = node_.Scalar();
    if (text.front() == '+') text.remove_prefix(1);
    long long v = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (error != std::errc() || end != text.data() + text.size() ||
        !range.Contains(static_cast<double>(v))) {
      Fail("must be in " + range.ToString() + ", got " + node_.Scalar());
    }
    return v;
  }

  /// A non-negative integer that fits T.
  template <class T>
  T AsUnsigned() const {
    if (!node_.IsScalar() || IsStringTagged(node_) || !IsIntegerText(node_.Scalar())) {
      Fail("expected a non-negative integer, got " + Describe(node_));
    }
    std::string_view text = node_.Scalar();
    if (text.front() == '+') text.remove_prefix(1);
    T v = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.front() == '-' || error != std::errc() || end != text.data() + text.size()) {
      Fail("must be in [0, " + std::to_string(std::numeric_limits<T>::max()) + "], got " +
           node_.Scalar());
    }
    return v;
  }

  /// A non-empty scalar, plain or quoted.
  std::string AsString() const {
    if (!node_.IsScalar()) Fail("expected a string, got " + Describe(node_));
    if (node_.Scalar().empty()) Fail("must not be empty");
    return node_.Scalar();
  }

  /// One of the named `choices`.
  template <class E>
  E AsChoice(std::initializer_list<std::pair<std::string_view, E>> choices) const {
    std::vector<std::string> names;
    for (const auto& [name, value] : choices) {
      if (node_.IsScalar() && node_.Scalar() == name) return value;
      names.emplace_back(name);
    }
    Fail("must be one of " + Join(names) + ", got " + Describe(node_));
  }

  /// A list with [min_size, max_size] entries; entry i has key "key[i]".
  std::vector<Value> AsList(std::size_t min_size, std::size_t max_size) const {
    if (!node_.IsSequence()) Fail("expected a list, got " + Describe(node_));
    const std::size_t size = node_.size();
    if (size < min_size || size > max_size) {
      Fail("expected a list of " + std::to_string(min_size) + " to " + std::to_string(max_size) +
           " entries, got " + std::to_string(size));
    }
    return Elements();
  }

  /// A list of exactly N finite numbers inside `range`.
  template <std::size_t N>
  std::array<double, N> AsNumbers(const Range& range) const {
    const std::string expected = "expected a list of " + std::to_string(N) + " numbers";
    if (!node_.IsSequence()) Fail(expected + ", got " + Describe(node_));
    if (node_.size() != N) Fail(expected + ", got " + std::to_string(node_.size()));
    std::array<double, N> out{};
    const std::vector<Value> elements = Elements();
    for (std::size_t i = 0; i < N; ++i) out[i] = elements[i].AsNumber(range);
    return out;
  }

  /// A point [x_m, y_m] of two finite numbers.
  core::Vec2 AsPoint() const {
    const std::array<double, 2> xy = AsNumbers<2>(kAnyFinite);
    return {xy[0], xy[1]};
  }

 private:
  std::vector<Value> Elements() const {
    std::vector<Value> out;
    for (std::size_t i = 0; i < node_.size(); ++i) {
      out.emplace_back(file_, node_[i], key_ + "[" + std::to_string(i) + "]", line_);
    }
    return out;
  }

  const std::string* file_;
  YAML::Node node_;
  std::string key_;
  int line_ = 0;
  int column_ = 0;
};

using Given = std::optional<Value>;  // a key's value, if the file gave the key

enum class Presence { kOptional, kRequired };

// ---------------------------------------------------------------------------------------
// MapReader: reads the keys of one map, each in one line, and reports the keys it was
// never asked for. The keys asked for are the allowed keys.

class MapReader {
 public:
  explicit MapReader(const Value& map) : map_(map) {
    if (!map.node().IsMap()) map.Fail("expected a map of keys, got " + Describe(map.node()));
    for (auto it = map.node().begin(); it != map.node().end(); ++it) {
      const int line = it->first.Mark().line + 1;
      if (!it->first.IsScalar()) {
        throw InputError(map.file(), line, map.key(),
                         "keys must be plain names, got " + Describe(it->first));
      }
      const std::string name = it->first.Scalar();
      for (const Entry& seen : entries_) {
        if (seen.name == name) {
          throw InputError(map.file(), line, ChildKey(name),
                           "duplicate key '" + name + "' (first given on line " +
                               std::to_string(seen.line) + ")");
        }
      }
      entries_.push_back({name, line, it->second, false});
    }
  }

  /// The value of `key`, or nullopt when the file does not give it. Marks `key` allowed.
  Given Get(std::string_view key, Presence presence = Presence::kOptional) {
    asked_.emplace_back(key);
    for (Entry& entry : entries_) {
      if (entry.name != key) continue;
      entry.consumed = true;
      return Value(&map_.file(), entry.value, ChildKey(entry.name), entry.line);
    }
    if (presence == Presence::kRequired) {
      throw InputError(map_.file(), map_.line(), ChildKey(std::string(key)),
                       "missing required key '" + std::string(key) + "'");
    }
    return std::nullopt;
  }

  // One-liners: store the checked value in `out` when the key is given; return the Value
  // for later consistency checks.
  Given Number(std::string_view key, double& out, const Range& range,
               Presence presence = Presence::kOptional) {
    Given v = Get(key, presence);
    if (v) out = v->AsNumber(range);
    return v;
  }
  Given Integer(std::string_view key, int& out, const Range& range) {
    Given v = Get(key);
    if (v) out = static_cast<int>(v->AsInteger(range));
    return v;
  }
  template <class T>
  Given Unsigned(std::string_view key, T& out) {
    Given v = Get(key);
    if (v) out = v->AsUnsigned<T>();
    return v;
  }
  Given String(std::string_view key, std::string& out, Presence presence = Presence::kOptional) {
    Given v = Get(key, presence);
    if (v) out = v->AsString();
    return v;
  }
  Given Point(std::string_view key, core::Vec2& out) {
    Given v = Get(key);
    if (v) out = v->AsPoint();
    return v;
  }

  /// Reads the sub-map `key`, if given, with `read(MapReader&)`, then checks its keys.
  template <class Read>
  Given Section(std::string_view key, Read&& read) {
    Given v = Get(key);
    if (v) {
      MapReader section(*v);
      read(section);
      section.Finish();
    }
    return v;
  }

  /// Throws for the first key of the map that was never asked for.
  void Finish() const {
    for (const Entry& entry : entries_) {
      if (entry.consumed) continue;
      throw InputError(map_.file(), entry.line, ChildKey(entry.name),
                       "unknown key '" + entry.name + "'; allowed keys: " + Join(asked_));
    }
  }

 private:
  struct Entry {
    std::string name;  // the key as written
    int line;          // 1-based line of the key
    YAML::Node value;
    bool consumed;  // asked for by Get
  };

  std::string ChildKey(const std::string& name) const {
    return map_.key().empty() ? name : map_.key() + "." + name;
  }

  Value map_;
  std::vector<Entry> entries_;
  std::vector<std::string> asked_;
};

/// Fails on the key, among those the file gave, that comes last in it (the one that made
/// the set inconsistent); on `fallback` when the file gave none of them.
[[noreturn]] void FailOnLastGiven(std::initializer_list<const Given*> keys, const Value& fallback,
                                  const std::string& message) {
  const Value* blamed = nullptr;
  for (const Given* key : keys) {
    if (key->has_value() && (blamed == nullptr || (*key)->After(*blamed))) blamed = &**key;
  }
  (blamed != nullptr ? *blamed : fallback).Fail(message);
}

/// Parses `text` into its single document, which must be a map.
Value LoadRoot(const std::string& text, const std::string* file) {
  std::vector<YAML::Node> documents;
  try {
    documents = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    // A truncated file fails at its end: name its last line, not the one past it.
    const int last_line = static_cast<int>(std::count(text.begin(), text.end(), '\n')) +
                          (!text.empty() && text.back() != '\n' ? 1 : 0);
    const int line = e.mark.line >= 0 ? std::min(e.mark.line + 1, std::max(last_line, 1)) : 0;
    throw InputError(*file, line, "", "malformed YAML: " + e.msg);
  }
  if (documents.empty() || (documents.size() == 1 && documents[0].IsNull())) {
    throw InputError(*file, 0, "", "the file is empty; expected a map of keys");
  }
  if (documents.size() > 1) {
    throw InputError(*file, documents[1].Mark().line + 1, "",
                     "expected one YAML document, got " + std::to_string(documents.size()));
  }
  Value root(file, documents[0], "", 1);
  if (!root.node().IsMap()) {
    root.Fail("the top level must be a map of keys, got " + Describe(root.node()));
  }
  return root;
}

// ---------------------------------------------------------------------------------------
// Name resolution

struct ModelText {
  std::string text;   // the YAML
  std::string label;  // the file name used in messages
};

/// "train-1" is a name; "train-1.yaml", "./x" and "dir/x" are paths.
bool IsPlainName(std::string_view s) {
  return !s.empty() && s.find('/') == std::string_view::npos &&
         s.find('\\') == std::string_view::npos && !s.ends_with(".yaml") && !s.ends_with(".yml");
}

std::string EmbeddedPath(std::string_view dir, const std::string& name) {
  return std::string(dir) + "/" + name + ".yaml";
}

ModelText Resolve(const std::string& name_or_path, std::string_view dir, const std::string& kind) {
  namespace fs = std::filesystem;
  if (name_or_path.empty()) throw InputError("", 0, "", "no " + kind + " name or path given");
  std::error_code error;
  if (fs::exists(name_or_path, error)) {
    if (fs::is_directory(name_or_path, error)) {
      throw InputError(name_or_path, 0, "", "cannot open file: it is a directory");
    }
    std::ifstream in(name_or_path, std::ios::binary);
    if (!in) throw InputError(name_or_path, 0, "", "cannot open file");
    std::ostringstream text;
    text << in.rdbuf();
    return {text.str(), name_or_path};
  }
  if (!IsPlainName(name_or_path)) throw InputError(name_or_path, 0, "", "cannot open file");
  const std::string path = EmbeddedPath(dir, name_or_path);
  if (const EmbeddedModel* model = FindEmbeddedModel(path)) {
    return {std::string(model->text), path + " (embedded)"};
  }
  throw InputError(name_or_path, 0, "",
                   "no such file, and no embedded " + kind +
                       " of that name; known names: " + Join(EmbeddedNames(std::string(dir))));
}

// ---------------------------------------------------------------------------------------
// Scenario

/// The keys that consistency checks name, kept with where the file gave them.
struct ScenarioKeys {
  Given size_x, size_y;         // aoi
  Given ignition_center, cell;  // fire
  Given intensity_mean, intensity_sd, intensity_min, intensity_max;
  Given start_altitude, launch_center;  // fleet
  Given min_altitude, max_altitude;     // control
};

void ReadAoi(MapReader& m, core::Aoi& aoi, ScenarioKeys& k) {
  k.size_x = m.Number("size_x_m", aoi.size_x_m, OpenClosed(0, 1e5));
  k.size_y = m.Number("size_y_m", aoi.size_y_m, OpenClosed(0, 1e5));
}

fire::HeatSourceSpec ReadSource(const Value& item) {
  MapReader m(item);
  fire::HeatSourceSpec source;
  m.Number("x_m", source.x_m, kAnyFinite, Presence::kRequired);
  m.Number("y_m", source.y_m, kAnyFinite, Presence::kRequired);
  m.Number("intensity_kw_per_m", source.intensity_kw_per_m, OpenClosed(0, 1e5));
  m.Finish();
  return source;
}

void ReadFire(MapReader& m, fire::FireParams& p, ScenarioKeys& k) {
  double wind_direction_deg = p.wind_direction_rad / kRadPerDeg;
  if (m.Number("wind_direction_deg", wind_direction_deg, kAnyFinite)) {
    // Any angle is accepted and normalised to [0, 360).
    double normalised = std::fmod(wind_direction_deg, kDegPerTurn);
    if (normalised < 0.0) normalised += kDegPerTurn;
    if (normalised >= kDegPerTurn) normalised = 0.0;  // -1e-20 + 360 rounds to 360
    p.wind_direction_rad = normalised * kRadPerDeg;
  }
  m.Number("wind_speed_mps", p.wind_speed_mps, Closed(0, 30));
  m.Number("spread_rate_m_per_min", p.spread_rate_m_per_min, OpenClosed(0, 200));
  m.Integer("source_count", p.source_count, Closed(1, static_cast<double>(kMaxSources)));
  k.ignition_center = m.Point("ignition_center_m", p.ignition_center_m);
  m.Number("ignition_spread_m", p.ignition_spread_m, Closed(0, 1000));
  k.intensity_mean =
      m.Number("intensity_mean_kw_per_m", p.intensity_mean_kw_per_m, OpenClosed(0, 1e5));
  k.intensity_sd = m.Number("intensity_sd_kw_per_m", p.intensity_sd_kw_per_m, Closed(0, 1e5));
  k.intensity_min =
      m.Number("intensity_min_kw_per_m", p.intensity_min_kw_per_m, OpenClosed(0, 1e5));
  k.intensity_max =
      m.Number("intensity_max_kw_per_m", p.intensity_max_kw_per_m, OpenClosed(0, 1e5));
  k.cell = m.Number("cell_m", p.cell_m, Closed(0.5, 100));
  if (Given sources = m.Get("sources")) {
    p.sources.clear();
    for (const Value& item : sources->AsList(1, kMaxSources)) p.sources.push_back(ReadSource(item));
  }
}

void ReadFleet(MapReader& m, sim::FleetParams& p, ScenarioKeys& k) {
  m.Integer("uav_count", p.uav_count, Closed(1, 200));
  k.start_altitude = m.Number("start_altitude_m", p.start_altitude_m, OpenClosed(0, 10000));
  k.launch_center = m.Point("launch_center_m", p.launch_center_m);
  if (k.launch_center) p.launch_at_ignition = false;
  m.Number("collision_distance_m", p.collision_distance_m, Closed(0, 100));
}

void ReadControl(MapReader& m, control::PotentialFieldParams& p, ScenarioKeys& k) {
  using control::BoundaryTarget;
  m.Integer("boundary_points", p.boundary_points, Closed(1, 100));
  if (Given v = m.Get("boundary_target")) {
    p.boundary_target = v->AsChoice<BoundaryTarget>(
        {{"nearest", BoundaryTarget::kNearest}, {"centroid", BoundaryTarget::kCentroid}});
  }
  m.Number("neighbour_range_m", p.neighbour_range_m, Closed(0, 1e5));
  m.Number("max_speed_mps", p.max_speed_mps, OpenClosed(0, 50));
  m.Number("max_climb_rate_mps", p.max_climb_rate_mps, OpenClosed(0, 20));
  k.min_altitude = m.Number("min_altitude_m", p.min_altitude_m, OpenClosed(0, 10000));
  k.max_altitude = m.Number("max_altitude_m", p.max_altitude_m, OpenClosed(0, 10000));
}

void ReadRigidBody(MapReader& m, sim::RigidBodySettings& p) {
  m.String("airframe", p.airframe);
  m.Number("physics_hz", p.physics_hz, Closed(50, 10000));
  m.Number("wind_on_uav_scale", p.wind_on_uav_scale, Closed(0, 10));
  m.Number("power_sample_hz", p.power_sample_hz, Closed(1, 10000));
}

void ReadEnergy(MapReader& m, energy::IdealisedEnergyParams& p) {
  m.Number("initial_energy_j", p.initial_energy_j, OpenClosed(0, 1e12));
  m.Number("hover_energy_j", p.hover_energy_j, Closed(0, 1e9));
  m.Number("altitude_energy_j", p.altitude_energy_j, Closed(0, 1e9));
  m.Number("linear_energy_j", p.linear_energy_j, Closed(0, 1e9));
}

std::string FormatPoint(const core::Vec2& p) {
  return "[" + FormatNumber(p.x()) + ", " + FormatNumber(p.y()) + "]";
}

/// Checks between keys, each failing on the last-given key involved.
void CheckScenario(const sim::Scenario& s, const ScenarioKeys& k, const Value& root) {
  const fire::FireParams& f = s.fire;
  const std::string aoi =
      "[0, " + FormatNumber(s.aoi.size_x_m) + "] x [0, " + FormatNumber(s.aoi.size_y_m) + "]";

  // The fire grid: whole cells, and not so many that memory runs out.
  const std::pair<const Given*, double> sizes[] = {{&k.size_x, s.aoi.size_x_m},
                                                   {&k.size_y, s.aoi.size_y_m}};
  for (const auto& [given, size] : sizes) {
    const double cells = std::round(size / f.cell_m);
    if (std::abs(size - cells * f.cell_m) > kCellMultipleTolerance_m || cells < 1.0) {
      const std::string axis = given == &k.size_x ? "aoi.size_x_m" : "aoi.size_y_m";
      FailOnLastGiven({given, &k.cell}, root,
                      axis + " must be a multiple of fire.cell_m, got " + FormatNumber(size) +
                          " and " + FormatNumber(f.cell_m));
    }
  }
  const double cell_count =
      std::round(s.aoi.size_x_m / f.cell_m) * std::round(s.aoi.size_y_m / f.cell_m);
  if (cell_count > kMaxFireCells) {
    FailOnLastGiven({&k.size_x, &k.size_y, &k.cell}, root,
                    "the fire grid (AOI / fire.cell_m) must have at most " +
                        FormatNumber(kMaxFireCells) + " cells, got " + FormatNumber(cell_count));
  }

  if (!s.aoi.Contains(f.ignition_center_m)) {
    FailOnLastGiven({&k.size_x, &k.size_y, &k.ignition_center}, root,
                    "fire.ignition_center_m must lie inside the AOI " + aoi + ", got " +
                        FormatPoint(f.ignition_center_m));
  }
  if (!s.fleet.launch_at_ignition && !s.aoi.Contains(s.fleet.launch_center_m)) {
    FailOnLastGiven({&k.size_x, &k.size_y, &k.launch_center}, root,
                    "fleet.launch_center_m must lie inside the AOI " + aoi + ", got " +
                        FormatPoint(s.fleet.launch_center_m));
  }

  // Intensities: a truncated normal that can be drawn.
  if (!(f.intensity_min_kw_per_m <= f.intensity_mean_kw_per_m &&
        f.intensity_mean_kw_per_m <= f.intensity_max_kw_per_m)) {
    FailOnLastGiven({&k.intensity_min, &k.intensity_mean, &k.intensity_max}, root,
                    "need fire.intensity_min_kw_per_m <= fire.intensity_mean_kw_per_m <= "
                    "fire.intensity_max_kw_per_m, got " +
                        FormatNumber(f.intensity_min_kw_per_m) + ", " +
                        FormatNumber(f.intensity_mean_kw_per_m) + ", " +
                        FormatNumber(f.intensity_max_kw_per_m));
  }
  if (f.intensity_sd_kw_per_m > 0.0 && f.intensity_min_kw_per_m == f.intensity_max_kw_per_m) {
    FailOnLastGiven({&k.intensity_sd, &k.intensity_min, &k.intensity_max}, root,
                    "fire.intensity_max_kw_per_m must exceed fire.intensity_min_kw_per_m when "
                    "fire.intensity_sd_kw_per_m > 0 (no draw could land inside), got both " +
                        FormatNumber(f.intensity_min_kw_per_m));
  }

  // Altitude band, and the start altitude inside it.
  const control::PotentialFieldParams& c = s.control;
  if (!(c.min_altitude_m < c.max_altitude_m)) {
    FailOnLastGiven({&k.min_altitude, &k.max_altitude}, root,
                    "need control.min_altitude_m < control.max_altitude_m, got " +
                        FormatNumber(c.min_altitude_m) + " and " + FormatNumber(c.max_altitude_m));
  }
  if (s.fleet.start_altitude_m < c.min_altitude_m || s.fleet.start_altitude_m > c.max_altitude_m) {
    FailOnLastGiven({&k.start_altitude, &k.min_altitude, &k.max_altitude}, root,
                    "fleet.start_altitude_m must lie in [control.min_altitude_m, "
                    "control.max_altitude_m] = [" +
                        FormatNumber(c.min_altitude_m) + ", " + FormatNumber(c.max_altitude_m) +
                        "], got " + FormatNumber(s.fleet.start_altitude_m));
  }
}

// ---------------------------------------------------------------------------------------
// Experiment

bool ScenarioExists(const std::string& name) {
  std::error_code error;
  if (std::filesystem::is_regular_file(name, error)) return true;
  return IsPlainName(name) && FindEmbeddedModel(EmbeddedPath(kScenarioDir, name)) != nullptr;
}

bool GainsExists(const std::string& name) {
  std::error_code error;
  if (std::filesystem::is_regular_file(name, error)) return true;
  return IsPlainName(name) && FindEmbeddedModel(EmbeddedPath(kGainsDir, name)) != nullptr;
}

/// A list of scenario names or files, each of which must resolve.
Given ScenarioList(MapReader& m, std::string_view key, std::vector<std::string>& out,
                   std::size_t min_size) {
  Given list = m.Get(key);
  if (!list) return list;
  out.clear();
  for (const Value& item : list->AsList(min_size, kMaxScenarioEntries)) {
    std::string name = item.AsString();
    if (!ScenarioExists(name)) {
      item.Fail("unknown scenario '" + name +
                "': no such file, and no embedded scenario of that name; known names: " +
                Join(EmbeddedNames(std::string(kScenarioDir))));
    }
    out.push_back(std::move(name));
  }
  return list;
}

void ReadOptimizer(MapReader& m, OptimizerConfig& o) {
  if (Given v = m.Integer("population", o.population, Closed(8, 100000));
      v && o.population % 4 != 0) {
    v->Fail("must be a multiple of 4 (pagmo's NSGA-II), got " + std::to_string(o.population));
  }
  m.Integer("generations", o.generations, Closed(1, 100000));
  m.Number("crossover_probability", o.crossover_probability, ClosedOpen(0, 1));
  m.Number("mutation_probability", o.mutation_probability, Closed(0, 1));
  m.Number("eta_c", o.eta_c, Closed(1, 100));
  m.Number("eta_m", o.eta_m, Closed(1, 100));
  m.Unsigned("seed", o.seed);
  if (Given list = m.Get("initial_gains")) {
    o.initial_gains.clear();
    for (const Value& item : list->AsList(0, kMaxScenarioEntries)) {
      std::string name = item.AsString();
      if (!GainsExists(name)) {
        item.Fail("unknown gains '" + name + "': no such file, and no embedded gains of that name; known names: " +
                  Join(EmbeddedNames(std::string(kGainsDir))));
      }
      o.initial_gains.push_back(std::move(name));
    }
    if (o.initial_gains.size() >= static_cast<std::size_t>(o.population)) {
      list->Fail("at most population - 1 = " + std::to_string(o.population - 1) + " entries, got " +
                 std::to_string(o.initial_gains.size()));
    }
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Airframe

struct AirframeKeys {
  Given inertia, speed_min, speed_max, thrust_coefficient, mass, arm, radius;  // body, rotors
  Given thrust_min, thrust_max, max_ascent;                                    // controller
  Given climb_rate;                                                            // calibration
};

Given ReadVec3(MapReader& m, std::string_view key, core::Vec3& out, const Range& range) {
  Given v = m.Get(key);
  if (v) {
    const std::array<double, 3> x = v->AsNumbers<3>(range);
    out = core::Vec3(x[0], x[1], x[2]);
  }
  return v;
}

void ReadBody(MapReader& m, core::AirframeParams& p, AirframeKeys& k) {
  k.mass = m.Number("mass_kg", p.mass_kg, OpenClosed(0, 1000));
  k.inertia = ReadVec3(m, "inertia_kg_m2", p.inertia_kg_m2, OpenClosed(0, 1e4));
  k.arm = m.Number("arm_length_m", p.arm_length_m, OpenClosed(0, 10));
  m.Number("collision_radius_m", p.collision_radius_m, OpenClosed(0, 20));
  m.Number("drag_area_side_m2", p.drag_area_side_m2, Closed(0, 100));
  m.Number("drag_area_top_m2", p.drag_area_top_m2, Closed(0, 100));
}

void ReadRotors(MapReader& m, core::AirframeParams& p, AirframeKeys& k) {
  k.radius = m.Number("radius_m", p.rotor_radius_m, OpenClosed(0, 5));
  k.thrust_coefficient = m.Number("thrust_coefficient", p.thrust_coefficient, OpenClosed(0, 1));
  m.Number("torque_coefficient", p.torque_coefficient, OpenClosed(0, 1));
  m.Number("motor_time_constant_s", p.motor_time_constant_s, OpenClosed(0, 1));
  k.speed_min = m.Number("speed_min_rad_s", p.rotor_speed_min_rad_s, Closed(0, 1e5));
  k.speed_max = m.Number("speed_max_rad_s", p.rotor_speed_max_rad_s, OpenClosed(0, 1e5));
}

void ReadController(MapReader& m, control::CascadeParams& p, AirframeKeys& k) {
  constexpr double kRadPerDeg = std::numbers::pi / 180.0;
  m.Number("velocity_xy_p", p.velocity_xy_p, OpenClosed(0, 50));
  m.Number("velocity_xy_i", p.velocity_xy_i, Closed(0, 50));
  m.Number("velocity_xy_d", p.velocity_xy_d, Closed(0, 5));
  m.Number("velocity_z_p", p.velocity_z_p, OpenClosed(0, 50));
  m.Number("velocity_z_i", p.velocity_z_i, Closed(0, 50));
  m.Number("velocity_z_d", p.velocity_z_d, Closed(0, 5));
  m.Number("velocity_integrator_max_mps2", p.velocity_integrator_max_mps2, Closed(0, 20));
  m.Number("anti_windup_scale", p.anti_windup_scale, Closed(0, 10));
  if (Given v = m.Get("velocity_integrator_hold")) {
    p.velocity_integrator_hold = v->AsChoice<bool>({{"true", true}, {"false", false}});
  }
  double tilt_deg = p.max_tilt_rad / kRadPerDeg;
  if (m.Number("tilt_max_deg", tilt_deg, OpenClosed(0, 80))) p.max_tilt_rad = tilt_deg * kRadPerDeg;
  k.thrust_min = m.Number("thrust_min_fraction", p.thrust_min_fraction, ClosedOpen(0, 1));
  k.thrust_max = m.Number("thrust_max_fraction", p.thrust_max_fraction, OpenClosed(0, 1));
  m.Number("max_descent_rate_mps", p.max_descent_rate_mps, OpenClosed(0, 100));
  k.max_ascent = m.Number("max_ascent_rate_mps", p.max_ascent_rate_mps, OpenClosed(0, 100));
  m.Number("attitude_roll_pitch_p", p.attitude_roll_pitch_p, OpenClosed(0, 50));
  m.Number("attitude_yaw_p", p.attitude_yaw_p, Closed(0, 50));
  double rp_deg = p.rate_roll_pitch_max_rad_s / kRadPerDeg;
  if (m.Number("rate_roll_pitch_max_deg_s", rp_deg, OpenClosed(0, 1000))) p.rate_roll_pitch_max_rad_s = rp_deg * kRadPerDeg;
  double yaw_deg = p.rate_yaw_max_rad_s / kRadPerDeg;
  if (m.Number("rate_yaw_max_deg_s", yaw_deg, OpenClosed(0, 1000))) p.rate_yaw_max_rad_s = yaw_deg * kRadPerDeg;
  ReadVec3(m, "rate_p", p.rate_p, OpenClosed(0, 200));
  ReadVec3(m, "rate_i", p.rate_i, Closed(0, 1000));
  ReadVec3(m, "rate_d", p.rate_d, Closed(0, 2));
  m.Number("rate_integrator_max_rad_s2", p.rate_integrator_max_rad_s2, Closed(0, 1000));
}

void ReadEnvironment(MapReader& m, core::AirframeParams& p) {
  m.Number("air_density_kg_m3", p.air_density_kg_m3, OpenClosed(0, 10));
}

// Ranges of energy/rotor_power_params.hpp (RotorPowerModel's checks).
void ReadPower(MapReader& m, energy::RotorPowerParams& p) {
  m.Number("induced_power_factor", p.induced_power_factor, Closed(0, 1));
  m.Number("profile_drag_coefficient", p.profile_drag_coefficient, Closed(0, 0.1));
  m.Number("solidity", p.solidity, OpenClosed(0, 1));
  m.Number("electrical_efficiency", p.electrical_efficiency, OpenClosed(0, 1));
  m.Number("avionics_power_w", p.avionics_power_w, Closed(0, 1000));
}

/// The battery keys, kept to name the one energy::ValidateBatteryParams objects to.
struct BatteryKeys {
  Given series_cells, capacity, r0, r1, c1, cutoff, soc_floor, initial_soc, ocv_curve;
};

constexpr std::size_t kMaxOcvPoints = 1000;  // table rows

void ReadBattery(MapReader& m, energy::BatteryParams& p, BatteryKeys& k) {
  k.series_cells = m.Integer("series_cells", p.series_cells, Closed(1, 100));
  k.capacity = m.Number("capacity_ah", p.capacity_ah, OpenClosed(0, 1e6));
  k.r0 = m.Number("r0_ohm", p.r0_ohm, Closed(0, 100));
  k.r1 = m.Number("r1_ohm", p.r1_ohm, Closed(0, 100));
  k.c1 = m.Number("c1_f", p.c1_f, OpenClosed(0, 1e9));
  k.cutoff = m.Number("cutoff_cell_v", p.cutoff_cell_v, OpenClosed(0, 10));
  k.soc_floor = m.Number("soc_floor", p.soc_floor, ClosedOpen(0, 1));
  k.initial_soc = m.Number("initial_soc", p.initial_soc, OpenClosed(0, 1));
  k.ocv_curve = m.Get("ocv_curve");
  if (k.ocv_curve) {
    p.ocv_curve.clear();
    for (const Value& point : k.ocv_curve->AsList(2, kMaxOcvPoints)) {
      const std::array<double, 2> row = point.AsNumbers<2>(kAnyFinite);
      if (!(row[0] >= 0.0 && row[0] <= 1.0)) point.Fail("soc must be in [0, 1], got " + FormatNumber(row[0]));
      if (!(row[1] > 0.0 && row[1] <= 10.0)) point.Fail("cell_v must be in (0, 10], got " + FormatNumber(row[1]));
      p.ocv_curve.push_back({row[0], row[1]});
    }
  }
}

/// energy::ValidateBatteryParams' verdict on the whole pack, as an InputError on the key
/// its message names (the last given of them when it names two).
void CheckBattery(const energy::BatteryParams& p, const BatteryKeys& k, const Value& fallback) {
  try {
    energy::ValidateBatteryParams(p);
  } catch (const std::invalid_argument& e) {
    std::string message = e.what();
    if (const std::string prefix = "BatteryParams: "; message.starts_with(prefix)) message.erase(0, prefix.size());
    // The struct's field names, and the keys they are read from.
    const std::array<std::pair<std::string_view, const Given*>, 9> fields{{
        {"series_cells", &k.series_cells}, {"capacity_ah", &k.capacity}, {"r0_ohm", &k.r0},
        {"r1_ohm", &k.r1}, {"c1_f", &k.c1}, {"cutoff_cell_v", &k.cutoff}, {"soc_floor", &k.soc_floor},
        {"initial_soc", &k.initial_soc}, {"ocv_curve", &k.ocv_curve}}};
    const std::array<std::pair<std::string_view, std::string_view>, 3> renamed{
        {{"capacity_ah", "capacity_ah"}, {"c1_f", "c1_f"}, {"cutoff_cell_v", "cutoff_cell_v"}}};
    std::vector<const Given*> named;
    for (const auto& [field, key] : fields) {
      if (message.find(field) != std::string::npos) named.push_back(key);
    }
    for (const auto& [from, to] : renamed) {
      for (std::size_t at = message.find(from); at != std::string::npos; at = message.find(from, at + to.size())) {
        message.replace(at, from.size(), to);
      }
    }
    const Value* blamed = nullptr;
    for (const Given* key : named) {
      if (key->has_value() && (blamed == nullptr || (*key)->After(*blamed))) blamed = &**key;
    }
    (blamed != nullptr ? *blamed : fallback).Fail(message);
  }
}

/// The calibration section: targets, regimes and the names of the free parameters.
void ReadCalibration(MapReader& m, sim::CalibrationSettings& c, AirframeKeys& k) {
  m.Number("hover_target_w", c.hover_target_w, OpenClosed(0, 1e5));
  m.Number("climb_target_w", c.climb_target_w, OpenClosed(0, 1e5));
  m.Number("level_target_w", c.level_target_w, OpenClosed(0, 1e5));
  k.climb_rate = m.Number("climb_rate_mps", c.climb_rate_mps, OpenClosed(0, 10));
  m.Number("level_speed_mps", c.level_speed_mps, OpenClosed(0, 30));
  if (Given list = m.Get("free")) {
    const std::vector<std::string>& known = sim::CalibrationParameterNames();
    c.free.clear();
    for (const Value& item : list->AsList(0, sim::kCalibrationRegimes)) {
      std::string name = item.AsString();
      if (!sim::IsCalibrationParameter(name)) {
        item.Fail("unknown calibration parameter '" + name + "'; known: " + Join(known));
      }
      if (std::find(c.free.begin(), c.free.end(), name) != c.free.end()) {
        item.Fail("'" + name + "' is listed twice");
      }
      c.free.push_back(std::move(name));
    }
  }
}

/// Checks between keys of an airframe, each failing on the last-given key involved.
void CheckAirframe(const sim::Airframe& a, const AirframeKeys& k, const Value& root) {
  const core::AirframeParams& p = a.physics;
  const core::Vec3& j = p.inertia_kg_m2;
  // Principal moments of a real body satisfy the triangle inequalities.
  if (j.x() + j.y() < j.z() || j.y() + j.z() < j.x() || j.z() + j.x() < j.y()) {
    FailOnLastGiven({&k.inertia}, root,
                    "body.inertia_kg_m2 must satisfy the triangle inequalities of a rigid body "
                    "(each moment at most the sum of the other two), got [" +
                        FormatNumber(j.x()) + ", " + FormatNumber(j.y()) + ", " + FormatNumber(j.z()) + "]");
  }
  if (!(p.rotor_speed_min_rad_s < p.rotor_speed_max_rad_s)) {
    FailOnLastGiven({&k.speed_min, &k.speed_max}, root,
                    "need rotors.speed_min_rad_s < rotors.speed_max_rad_s, got " +
                        FormatNumber(p.rotor_speed_min_rad_s) + " and " + FormatNumber(p.rotor_speed_max_rad_s));
  }
  if (!(a.controller.thrust_min_fraction < a.controller.thrust_max_fraction)) {
    FailOnLastGiven({&k.thrust_min, &k.thrust_max}, root,
                    "need controller.thrust_min_fraction < controller.thrust_max_fraction, got " +
                        FormatNumber(a.controller.thrust_min_fraction) + " and " +
                        FormatNumber(a.controller.thrust_max_fraction));
  }
  // The controller's thrust ceiling must carry the weight.
  const double weight = p.mass_kg * core::kGravity;
  const double ceiling = a.controller.thrust_max_fraction * 4.0 * p.RotorThrust_n(p.rotor_speed_max_rad_s);
  if (!(ceiling > weight)) {
    FailOnLastGiven({&k.mass, &k.thrust_coefficient, &k.speed_max, &k.thrust_max}, root,
                    "the airframe cannot hover: controller.thrust_max_fraction x 4 x "
                    "rotors.thrust_coefficient x rotors.speed_max_rad_s^2 = " +
                        FormatNumber(ceiling) + " N must exceed the weight body.mass_kg x g = " +
                        FormatNumber(weight) + " N");
  }
  const double floor = 4.0 * p.RotorThrust_n(p.rotor_speed_min_rad_s);
  if (!(floor < weight)) {
    FailOnLastGiven({&k.mass, &k.thrust_coefficient, &k.speed_min}, root,
                    "the airframe cannot descend: 4 x rotors.thrust_coefficient x "
                    "rotors.speed_min_rad_s^2 = " +
                        FormatNumber(floor) + " N must be below the weight body.mass_kg x g = " +
                        FormatNumber(weight) + " N");
  }
  // The climb regime must be one the controller flies (it clamps the climb setpoint).
  if (!(a.calibration.climb_rate_mps <= a.controller.max_ascent_rate_mps)) {
    FailOnLastGiven({&k.climb_rate, &k.max_ascent}, root,
                    "need calibration.climb_rate_mps <= controller.max_ascent_rate_mps, got " +
                        FormatNumber(a.calibration.climb_rate_mps) + " and " +
                        FormatNumber(a.controller.max_ascent_rate_mps));
  }
  // Neighbouring rotors must not overlap: hubs sqrt(2) x arm apart.
  if (!(2.0 * p.rotor_radius_m < std::sqrt(2.0) * p.arm_length_m)) {
    FailOnLastGiven({&k.arm, &k.radius}, root,
                    "neighbouring rotors overlap: need 2 x rotors.radius_m < sqrt(2) x "
                    "body.arm_length_m, got radius " +
                        FormatNumber(p.rotor_radius_m) + " m and arm " + FormatNumber(p.arm_length_m) + " m");
  }
}

// ---------------------------------------------------------------------------------------
// Public API

sim::Airframe ParseAirframe(const std::string& yaml_text, const std::string& file) {
  const Value root = LoadRoot(yaml_text, &file);
  MapReader top(root);
  sim::Airframe a;
  a.source = file;
  AirframeKeys keys;
  top.String("name", a.name, Presence::kRequired);
  std::string unused;
  top.String("description", unused);
  top.Section("body", [&](MapReader& m) { ReadBody(m, a.physics, keys); });
  top.Section("rotors", [&](MapReader& m) { ReadRotors(m, a.physics, keys); });
  top.Section("environment", [&](MapReader& m) { ReadEnvironment(m, a.physics); });
  top.Section("controller", [&](MapReader& m) { ReadController(m, a.controller, keys); });
  top.Section("power", [&](MapReader& m) { ReadPower(m, a.power); });
  BatteryKeys battery_keys;
  const Given battery =
      top.Section("battery", [&](MapReader& m) { ReadBattery(m, a.battery, battery_keys); });
  top.Section("calibration", [&](MapReader& m) { ReadCalibration(m, a.calibration, keys); });
  top.Finish();
  CheckAirframe(a, keys, root);
  CheckBattery(a.battery, battery_keys, battery ? *battery : root);
  return a;
}

AirframeSource ReadAirframeSource(const std::string& name_or_path) {
  ModelText model = Resolve(name_or_path, kAirframeDir, "airframe");
  return {std::move(model.text), std::move(model.label)};
}

sim::Airframe ReadAirframe(const std::string& name_or_path) {
  const ModelText model = Resolve(name_or_path, kAirframeDir, "airframe");
  return ParseAirframe(model.text, model.label);
}

sim::Scenario ParseScenario(const std::string& yaml_text, const std::string& file) {
  const Value root = LoadRoot(yaml_text, &file);
  MapReader top(root);
  sim::Scenario s;
  s.source = file;
  ScenarioKeys keys;
  top.String("name", s.name, Presence::kRequired);
  top.Unsigned("seed", s.fire.seed);
  top.Integer("steps", s.steps, Closed(1, 1e6));
  top.Number("dt_s", s.dt_s, OpenClosed(0, 60));
  top.Section("aoi", [&](MapReader& m) { ReadAoi(m, s.aoi, keys); });
  top.Section("fire", [&](MapReader& m) { ReadFire(m, s.fire, keys); });
  top.Section("fleet", [&](MapReader& m) { ReadFleet(m, s.fleet, keys); });
  top.Section("control", [&](MapReader& m) { ReadControl(m, s.control, keys); });
  top.Section("energy", [&](MapReader& m) { ReadEnergy(m, s.energy); });
  top.Section("rigid_body", [&](MapReader& m) { ReadRigidBody(m, s.rigid_body); });
  top.Finish();
  CheckScenario(s, keys, root);
  return s;
}

core::Gains ParseGains(const std::string& yaml_text, const std::string& file) {
  const Value root = LoadRoot(yaml_text, &file);
  MapReader top(root);
  core::Gains gains;
  std::string unused;
  top.String("name", unused);
  top.String("description", unused);
  const Value fields = *top.Get("potential_fields", Presence::kRequired);
  MapReader m(fields);
  using core::kCoefficientBound, core::kExponentBound, core::kGainPairs;
  gains.c = m.Get("c", Presence::kRequired)
                ->AsNumbers<kGainPairs>(Closed(-kCoefficientBound, kCoefficientBound));
  gains.e = m.Get("e", Presence::kRequired)
                ->AsNumbers<kGainPairs>(Closed(-kExponentBound, kExponentBound));
  m.Finish();
  top.Finish();
  return gains;
}

ExperimentConfig ParseExperiment(const std::string& yaml_text, const std::string& file) {
  const Value root = LoadRoot(yaml_text, &file);
  MapReader top(root);
  ExperimentConfig e;
  top.String("name", e.name);
  top.Integer("uav_count", e.uav_count, Closed(1, 200));
  top.Integer("steps", e.steps, Closed(1, 1e6));
  top.Number("dt_s", e.dt_s, OpenClosed(0, 60));
  ScenarioList(top, "train_scenarios", e.train_scenarios, 1);
  ScenarioList(top, "test_scenarios", e.test_scenarios, 0);
  top.Integer("ablation_uav_count", e.ablation_uav_count, Closed(1, 200));
  top.Section("optimizer", [&](MapReader& m) { ReadOptimizer(m, e.optimizer); });
  top.Finish();
  return e;
}

sim::Scenario ReadScenario(const std::string& name_or_path) {
  const ModelText model = Resolve(name_or_path, kScenarioDir, "scenario");
  return ParseScenario(model.text, model.label);
}

core::Gains ReadGains(const std::string& name_or_path) {
  const ModelText model = Resolve(name_or_path, kGainsDir, "gains");
  return ParseGains(model.text, model.label);
}

ExperimentConfig ReadExperiment(const std::string& name_or_path) {
  const ModelText model = Resolve(name_or_path, kExperimentDir, "experiment");
  return ParseExperiment(model.text, model.label);
}

}  // namespace firetrack::io
