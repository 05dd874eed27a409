#include "sim/run_context.hpp"

#include <map>
#include <mutex>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace firetrack::sim {

// One curve per key, each flown once: the map's lock is held only to find or add an entry,
// the entry's once_flag while its curve is flown.
struct RunContext::SteadyPowerMemo {
  using Key = std::tuple<int, std::vector<std::pair<std::string, double>>, double, double>;
  struct Entry {
    std::once_flag flown;
    std::unique_ptr<const SteadyPowerCurve> curve;
  };
  std::mutex mutex;
  std::map<Key, std::unique_ptr<Entry>> entries;
};

RunContext::RunContext() : steady_power_(std::make_unique<SteadyPowerMemo>()) {}
RunContext::~RunContext() = default;
RunContext::RunContext(RunContext&&) noexcept = default;
RunContext& RunContext::operator=(RunContext&&) noexcept = default;

std::size_t RunContext::AddScenario(Scenario scenario, int airframe) {
  histories_.push_back(
      std::make_unique<const fire::FireHistory>(scenario.fire, scenario.aoi, scenario.steps, scenario.dt_s));
  scenarios_.push_back(std::make_unique<const Scenario>(std::move(scenario)));
  scenario_airframes_.push_back(airframe);
  return scenarios_.size() - 1;
}

std::size_t RunContext::AddAirframe(Airframe airframe) {
  airframes_.push_back(std::make_unique<const Airframe>(std::move(airframe)));
  return airframes_.size() - 1;
}

const SteadyPowerCurve& RunContext::SteadyPower(const Airframe& resolved, int airframe,
                                                std::span<const Override> overrides, double physics_hz,
                                                double top_mps) const {
  if (!steady_power_) throw std::logic_error("RunContext::SteadyPower: a moved-from context");
  SteadyPowerMemo::Key key{airframe, {}, physics_hz, top_mps};
  for (const Override& o : overrides) std::get<1>(key).emplace_back(o.path, o.value);
  SteadyPowerMemo::Entry* entry = nullptr;
  {
    const std::lock_guard<std::mutex> lock(steady_power_->mutex);
    std::unique_ptr<SteadyPowerMemo::Entry>& e = steady_power_->entries[std::move(key)];
    if (!e) e = std::make_unique<SteadyPowerMemo::Entry>();
    entry = e.get();
  }
  // A throw leaves the flag unset: the next caller flies it again (and throws the same).
  std::call_once(entry->flown, [&] {
    entry->curve = std::make_unique<const SteadyPowerCurve>(SteadyPowerCurve::Fly(resolved, physics_hz, top_mps));
  });
  return *entry->curve;
}

}  // namespace firetrack::sim
