#include "fire/fire_history.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string_view>

#include "core/sealed_text.hpp"
#include "fire/boundary_tracker.hpp"
#include "fire/spread_model.hpp"

namespace firetrack::fire {

namespace {
constexpr double kSecondsPerMinute = 60.0;
constexpr std::size_t kBlockPoints = std::size_t{1} << 18;  // 4 MiB of points per block
constexpr int kBitsPerByte = 8;
constexpr unsigned kByteMask = 0xffU;

// FNV-1a continued over the little-endian bytes of `value` (whatever the host's order).
template <typename Unsigned>
std::uint64_t HashLittleEndian(Unsigned value, std::uint64_t hash) {
  std::array<char, sizeof(Unsigned)> bytes{};
  for (std::size_t b = 0; b < bytes.size(); ++b) {
    bytes[b] = static_cast<char>(static_cast<unsigned>(value >> (kBitsPerByte * b)) & kByteMask);
  }
  return core::Fnv1a64(std::string_view(bytes.data(), bytes.size()), hash);
}
std::uint64_t HashInt32(std::int32_t v, std::uint64_t hash) { return HashLittleEndian(static_cast<std::uint32_t>(v), hash); }
std::uint64_t HashDouble(double v, std::uint64_t hash) { return HashLittleEndian(std::bit_cast<std::uint64_t>(v), hash); }
}  // namespace

FireHistory::FireHistory(const FireParams& params, const core::Aoi& aoi, int steps, double dt_s)
    : ignition_(MakeHeatSources(params)), map_(aoi, params.cell_m) {
  if (steps < 1 || !(dt_s > 0.0)) throw std::invalid_argument("FireHistory: need steps >= 1, dt_s > 0");
  const double c_mps =
      CentreDriftRate_m_per_min(params.spread_rate_m_per_min, params.wind_speed_mps) /
      kSecondsPerMinute;
  drift_per_step_m_ = dt_s * c_mps *
                      core::Vec2(std::cos(params.wind_direction_rad), std::sin(params.wind_direction_rad));

  BoundaryTracker tracker(map_.nx(), map_.ny());
  first_burn_step_.assign(static_cast<std::size_t>(map_.nx()) * static_cast<std::size_t>(map_.ny()), kNeverBurnt);
  int step = 0;
  auto on_ignite = [this, &tracker, &step](Cell cell) {
    tracker.OnIgnite(cell);
    first_burn_step_[static_cast<std::size_t>(cell.iy) * static_cast<std::size_t>(map_.nx()) +
                     static_cast<std::size_t>(cell.ix)] = step;
  };
  std::vector<core::Vec2> p_W;
  for (const HeatSource& s : ignition_) p_W.push_back(s.p_W);

  boundaries_.reserve(static_cast<std::size_t>(steps));
  std::vector<core::BoundaryPoint> scratch;
  for (int k = 0; k < steps; ++k) {
    step = k;
    for (std::size_t i = 0; i < p_W.size(); ++i) {
      const core::Vec2 next = p_W[i] + drift_per_step_m_;
      map_.AddSegment(p_W[i], next, ignition_[i].intensity_kw_per_m, on_ignite);
      p_W[i] = next;
    }
    scratch.clear();
    tracker.Extract(map_, scratch);
    if (blocks_.empty() || blocks_.back().capacity() - blocks_.back().size() < scratch.size()) {
      blocks_.emplace_back().reserve(std::max(kBlockPoints, scratch.size()));
    }
    std::vector<core::BoundaryPoint>& block = blocks_.back();
    const std::size_t begin = block.size();
    block.insert(block.end(), scratch.begin(), scratch.end());  // within capacity: no move
    boundaries_.emplace_back(block.data() + begin, scratch.size());
    stored_points_ += scratch.size();
  }
}

std::string FireDigest(const FireHistory& history) {
  const FireInfluenceMap& map = history.final_map();
  std::uint64_t h = core::kFnv1a64Basis;
  for (const int n : {map.nx(), map.ny(), history.steps()}) h = HashInt32(n, h);
  for (const std::int32_t k : history.first_burn_step()) h = HashInt32(k, h);
  for (const double v : map.values()) h = HashDouble(v, h);
  return "fnv1a64:" + core::Hex64(h);
}

}  // namespace firetrack::fire
