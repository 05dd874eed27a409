#include "sim/job.hpp"

#include <stdexcept>

#include "exec/payload.hpp"
#include "sim/airframe.hpp"
#include "sim/parameter_paths.hpp"
#include "sim/scenario.hpp"

namespace firetrack::sim {

namespace {
constexpr std::string_view kScenarioPrefix = "scenario.";
constexpr std::string_view kAirframePrefix = "airframe.";
}  // namespace

exec::Payload EncodeJob(const Job& job) {
  exec::PayloadWriter w;
  w.Integer(static_cast<long long>(job.scenario)).Integer(job.airframe);
  w.Integer(static_cast<int>(job.dynamics)).Integer(static_cast<int>(job.energy));
  w.Integer(job.steps).Integer(job.replicate);
  w.Flag(job.record.trajectory).Flag(job.record.tracks).Flag(job.record.summary_only);
  w.Numbers(job.gains.ToGenes());
  w.Integer(static_cast<long long>(job.overrides.size()));
  for (const Override& o : job.overrides) w.Text(o.path).Number(o.value);
  return w.Take();
}

Job DecodeJob(std::span<const double> payload) {
  exec::PayloadReader r(payload);
  Job job;
  const long long scenario = r.Integer();
  if (scenario < 0) throw std::invalid_argument("job payload: negative scenario index");
  job.scenario = static_cast<std::size_t>(scenario);
  job.airframe = static_cast<int>(r.Integer());
  const long long dynamics = r.Integer(), energy = r.Integer();
  if (dynamics < 0 || dynamics > 1 || energy < 0 || energy > 1) {
    throw std::invalid_argument("job payload: unknown dynamics or energy model");
  }
  job.dynamics = static_cast<Dynamics>(dynamics);
  job.energy = static_cast<EnergyModel>(energy);
  job.steps = static_cast<int>(r.Integer());
  job.replicate = static_cast<int>(r.Integer());
  job.record.trajectory = r.Flag();
  job.record.tracks = r.Flag();
  job.record.summary_only = r.Flag();
  job.gains = core::Gains::FromGenes(r.Numbers());
  job.overrides.resize(static_cast<std::size_t>(r.Size()));
  for (Override& o : job.overrides) {
    o.path = r.Text();
    o.value = r.Number();
  }
  if (!r.done()) throw std::invalid_argument("job payload: numbers left over");
  return job;
}

bool IsAirframePath(const std::string& path) { return path.starts_with(kAirframePrefix); }

bool AffectsFireHistory(std::string_view path) {
  if (!path.starts_with(kScenarioPrefix)) return false;
  const std::string_view key = path.substr(kScenarioPrefix.size());
  return key == "seed" || key == "steps" || key == "dt_s" || key.starts_with("aoi.") || key.starts_with("fire.");
}

void ApplyScenarioOverride(const Override& o, Scenario& scenario) {
  if (!o.path.starts_with(kScenarioPrefix)) {
    throw std::invalid_argument("override '" + o.path + "': not a scenario path (scenario.KEY)");
  }
  SetScenarioValue(scenario, std::string_view(o.path).substr(kScenarioPrefix.size()), o.value);
}

void ApplyAirframeOverride(const Override& o, Airframe& airframe) {
  if (!IsAirframePath(o.path)) {
    throw std::invalid_argument("override '" + o.path + "': not an airframe path (airframe.KEY)");
  }
  SetAirframeValue(airframe, std::string_view(o.path).substr(kAirframePrefix.size()), o.value);
}

}  // namespace firetrack::sim
