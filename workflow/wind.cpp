#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>

#include "config/config_reader.hpp"
#include "core/error.hpp"
#include "core/param_table.hpp"
#include "core/text.hpp"
#include "output/csv_file_writer.hpp"
#include "output/output_paths.hpp"
#include "output/staged_output.hpp"
#include "output/wind_output.hpp"
#include "sim/flight_model.hpp"
#include "sim/simulation.hpp"
#include "wind/dryden.hpp"
#include "wind/wind_field.hpp"
#include "wind/wind_params.hpp"
#include "workflow/commands.hpp"

namespace firetrack::workflow {

namespace {

constexpr std::int64_t kSamplesPerClockCheck = 1 << 16;  // the loop looks at the clock this often
constexpr double kProgressEvery_s = 2.0;                 // and says how far it is at most this often
// T R within this (relative) of an integer counts as that integer: 0.29 s at 100 Hz is 29
// samples, though 0.29 * 100 is 28.999999999999996.
constexpr double kCountTolerance = 1e-9;
constexpr double kBytesPerMiB = 1024.0 * 1024.0;

// What the checks resolved: the scenario, the record's length and where the UAV hovers.
struct WindPlan {
  sim::Scenario scenario;
  std::int64_t samples = 0;
  core::Vec3 p_WB = core::Vec3::Zero();
  std::filesystem::path out;
};

// The turbulence's running mean and sum of squared deviations per axis (Welford).
struct TurbulenceMoments {
  std::int64_t n = 0;
  core::Vec3 mean = core::Vec3::Zero();
  core::Vec3 m2 = core::Vec3::Zero();

  void Add(const core::Vec3& x) {
    ++n;
    const core::Vec3 d = x - mean;
    mean += d / static_cast<double>(n);
    m2 += d.cwiseProduct(x - mean);
  }
  // Sample standard deviations (n - 1).
  core::Vec3 Std() const {
    if (n < 2) return core::Vec3::Zero();
    return (m2 / static_cast<double>(n - 1)).cwiseSqrt();
  }
};

void CheckOption(double value, const core::Range& range, const char* key) {
  if (std::isfinite(value) && range.Contains(value)) return;
  std::string message = "must be in ";
  message.append(range.ToString()).append(", got ").append(core::FormatNumber(value));
  throw core::InputError("", 0, key, message);
}

// The samples t_k = k / R with t_k < T: T R of them, rounded up when T R is not an integer.
std::int64_t SampleCount(const WindRequest& o) {
  CheckOption(o.seconds, kWindSeconds, "--seconds");
  CheckOption(o.rate_hz, kWindRateHz, "--rate-hz");
  const double product = o.seconds * o.rate_hz;  // at most 1e11: exact enough, and fits
  const double nearest = std::round(product);
  const bool whole = std::abs(product - nearest) <= kCountTolerance * std::max(1.0, product);
  const auto samples = std::max<std::int64_t>(1, static_cast<std::int64_t>(whole ? nearest : std::ceil(product)));
  if (samples > kWindMaxSamples) {
    std::string message = core::FormatNumber(o.seconds);
    message.append(" s at ").append(core::FormatNumber(o.rate_hz)).append(" Hz is ").append(std::to_string(samples));
    message.append(" samples, more than the ").append(std::to_string(kWindMaxSamples));
    message.append(" a record may have (some 170 bytes each); lower --seconds or --rate-hz");
    throw core::InputError("", 0, "--seconds", message);
  }
  return samples;
}

// Reads the scenario and checks every option and path before anything is written.
WindPlan ReadAndCheck(const WindRequest& o) {
  WindPlan plan;
  plan.samples = SampleCount(o);
  plan.out = std::filesystem::path(o.out).lexically_normal();
  if (o.out.empty() || !plan.out.has_filename() || plan.out.filename() == "." || plan.out.filename() == "..") {
    throw core::InputError(core::Printable(o.out), 0, "--out",
                           "is empty or a directory's name ('/', '.' or '..' at its end); give a file");
  }
  CheckOption(o.replicate, core::Closed(0, kWindMaxReplicate), "--replicate");
  plan.scenario = config::ReadScenario(o.scenario);
  const int uavs = plan.scenario.fleet.uav_count;
  if (o.uav < 0 || o.uav >= uavs) {
    std::string message = "is ";
    message.append(std::to_string(o.uav)).append(", but scenario '").append(core::Printable(plan.scenario.name));
    message.append("' has ").append(std::to_string(uavs)).append(" UAVs: give 0 to ").append(std::to_string(uavs - 1));
    throw core::InputError("", 0, "--uav", message);
  }
  output::PathPlan paths;
  paths.Input(o.scenario, "--scenario");
  paths.OutputFile(plan.out, "--out");
  paths.Check();
  plan.p_WB = sim::DeployFleet(plan.scenario, o.replicate)[static_cast<std::size_t>(o.uav)].p_WB;
  return plan;
}

void SayStart(const ProgressSink& say, const WindRequest& o, const WindPlan& plan, const wind::WindField& field) {
  const core::Vec3& p = plan.p_WB;
  Line(say) << "firetrack wind: " << plan.scenario.name << ", UAV " << o.uav << " of " << plan.scenario.fleet.uav_count
            << " hovering at its launch point (" << p.x() << ", " << p.y() << ", " << p.z() << ") m, replicate "
            << o.replicate << "; " << plan.samples << " samples at " << o.rate_hz << " Hz (t = k / R, k = 0 to "
            << plan.samples - 1 << ")";
  if (field.IsConstant()) {
    const core::Vec3 mean = field.MeanAt_W(p.z());
    Line(say) << "  note: " << plan.scenario.name << " has no turbulence, gusts or shear: the record is the constant "
              << "mean wind (" << mean.x() << ", " << mean.y() << ", " << mean.z() << ") m/s";
  }
}

// "  sample K/N (t = X s), E s elapsed, ETA R s", at most every kProgressEvery_s.
void SayProgress(const ProgressSink& say, std::int64_t done, std::int64_t total, double rate_hz,
                 Clock::time_point start, double& last_said_s) {
  const double elapsed = SecondsSince(start);
  if (elapsed - last_said_s < kProgressEvery_s) return;
  last_said_s = elapsed;
  const double left = elapsed / static_cast<double>(done) * static_cast<double>(total - done);
  Line(say) << "  sample " << done << "/" << total << " (t = " << static_cast<double>(done) / rate_hz << " s), "
            << static_cast<int>(elapsed) << " s elapsed, ETA " << static_cast<int>(left) << " s";
}

// Samples UAV o.uav's wind at t_k = k / R with dt = 1 / R, hovering at plan.p_WB, into `file`.
TurbulenceMoments WriteRecord(wind::WindField& field, const WindPlan& plan, const WindRequest& o,
                              const std::filesystem::path& file, const ProgressSink& say) {
  output::CsvFileWriter csv(file, output::WindColumns());
  TurbulenceMoments moments;
  const double dt_s = 1.0 / o.rate_hz;
  const auto start = Clock::now();
  double last_said_s = 0.0;
  for (std::int64_t k = 0; k < plan.samples; ++k) {
    const double t_s = static_cast<double>(k) / o.rate_hz;
    const wind::WindParts parts = field.SampleParts(o.uav, plan.p_WB, core::Vec3::Zero(), t_s, dt_s);
    output::AddWindRow(csv, t_s, parts);
    moments.Add(parts.turbulence_uvw);
    if ((k + 1) % kSamplesPerClockCheck == 0) SayProgress(say, k + 1, plan.samples, o.rate_hz, start, last_said_s);
  }
  csv.Close();
  return moments;
}

// The scales a user compares an analysis with, what the record holds, what was written.
void SaySummary(const ProgressSink& say, const WindPlan& plan, const wind::WindField& field,
                const TurbulenceMoments& moments, Clock::time_point start) {
  const double z = plan.p_WB.z();
  const core::Vec3 mean = field.MeanAt_W(z);
  {
    Line line(say);
    line << "  at z = " << z << " m: mean wind (" << mean.x() << ", " << mean.y() << ", " << mean.z()
         << ") m/s, airspeed V " << wind::FrozenFieldAirspeed(mean, core::Vec3::Zero()) << " m/s (|mean wind|, at least "
         << wind::kMinAirspeed_mps << " m/s); turbulence " << wind::LevelName(field.w20_mps()) << ", W20 "
         << field.w20_mps() << " m/s";
    if (field.w20_mps() > 0.0) {
      const wind::DrydenScales s = field.ScalesAt(z);
      line << ": L_u = L_v " << s.length_u_m << " m, L_w " << s.length_w_m << " m, sigma_u = sigma_v "
           << s.sigma_u_mps << " m/s, sigma_w " << s.sigma_w_mps << " m/s";
      if (z < wind::kDrydenMinHeight_m || z > wind::kDrydenMaxHeight_m) line << " (height clamped to [10, 1000] ft)";
    }
    const std::size_t gusts = plan.scenario.rigid_body.gusts.size();
    line << "; " << gusts << (gusts == 1 ? " gust" : " gusts");
  }
  const core::Vec3 spread = moments.Std();
  Line(say) << "  record: sample std turb_u " << spread.x() << ", turb_v " << spread.y() << ", turb_w " << spread.z()
            << " m/s";
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(plan.out, ec);
  Line line(say);
  line << "  wrote " << plan.out.string() << " (" << plan.samples << " rows, ";
  if (ec || bytes < kBytesPerMiB) {
    line << (ec ? 0 : bytes) << " bytes";
  } else {
    line << static_cast<double>(bytes) / kBytesPerMiB << " MiB";
  }
  line << ") in " << SecondsSince(start) << " s";
}

}  // namespace

Written Wind(const WindRequest& o, const ProgressSink& say) {
  const auto start = Clock::now();
  const WindPlan plan = ReadAndCheck(o);
  // The generator the flights use: the same parameters (sim::WindFieldOf) and one stream per UAV.
  wind::WindField field(sim::WindFieldOf(plan.scenario, o.replicate), plan.scenario.fleet.uav_count);
  SayStart(say, o, plan, field);
  // Staged beside the file: a failed or stopped record leaves no file and no directory.
  const std::filesystem::path dir = plan.out.has_parent_path() ? plan.out.parent_path() : std::filesystem::path(".");
  output::StagedOutput staged(dir.string(), "--out");
  const TurbulenceMoments moments = WriteRecord(field, plan, o, staged.dir() / plan.out.filename(), say);
  Written written{staged.Commit()};
  SaySummary(say, plan, field, moments, start);
  return written;
}

}  // namespace firetrack::workflow
