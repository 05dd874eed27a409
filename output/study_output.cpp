#include "output/study_output.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "output/atomic_file.hpp"
#include "output/csv_writer.hpp"
#include "output/study_indices.hpp"

namespace firetrack::output {
namespace {

using Json = nlohmann::ordered_json;

const char* ScaleName(sensitivity::Scale s) { return s == sensitivity::Scale::kLog ? "log" : "linear"; }
// SALib's name for the scale's distribution (SALib.util._nonuniform_scale_samples): "unif"
// maps u to lo + u (hi - lo), "logunif" to scipy's loguniform.ppf(u, lo, hi) =
// lo (hi / lo)^u, our FromUnit on each scale.
const char* SalibDist(sensitivity::Scale s) { return s == sensitivity::Scale::kLog ? "logunif" : "unif"; }

// A number, or null for NaN and infinities (JSON has neither).
Json Number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json MethodSettings(const config::StudyConfig& c, const StudyOutcome& o) {
  switch (c.method) {
    case config::StudyMethod::kMorris:
      return {{"trajectories", c.morris.trajectories},
              {"levels", c.morris.levels},
              {"delta", sensitivity::MorrisDelta(c.morris.levels)}};
    case config::StudyMethod::kSobol:
      return {{"base_samples", c.sobol.base_samples},
              {"skip", sensitivity::SobolSkip(c.sobol.base_samples)},
              {"second_order", false}};
    case config::StudyMethod::kOat: {
      Json base = Json::array();
      for (double v : o.oat_base) base.push_back(Number(v));
      return {{"points", c.oat.points}, {"base", base}};
    }
  }
  return {};
}

// How SALib reads the files: the functions, their keyword arguments, and which file holds
// X and Y (docs/sensitivity.md, "With SALib").
Json SalibRecipe(const config::StudyConfig& c) {
  const Json files = {{"X", "samples.csv: one row per point, columns in `names` order"},
                      {"Y", "results.csv: the column named as the output; its row i is samples.csv's row i"}};
  Json recipe = {{"requires", "SALib >= 1.4.8 (the 'logunif' dist)"}, {"files", files}};
  switch (c.method) {
    case config::StudyMethod::kMorris:
      recipe["sample"] = {{"function", "SALib.sample.morris.sample"},
                          {"kwargs", {{"N", c.morris.trajectories}, {"num_levels", c.morris.levels},
                                      {"optimal_trajectories", nullptr}}},
                          {"reproduces_samples_csv", false},
                          {"note", "firetrack draws its trajectories from its own seeded generator: analyze "
                                   "samples.csv as X, not a new SALib sample"}};
      recipe["analyze"] = {{"function", "SALib.analyze.morris.analyze"},
                           {"kwargs", {{"num_levels", c.morris.levels}, {"num_resamples", c.bootstrap.resamples},
                                       {"conf_level", c.bootstrap.confidence}}},
                           {"call", "analyze(problem, X, Y, **kwargs)"}};
      break;
    case config::StudyMethod::kSobol:
      recipe["sample"] = {{"function", "SALib.sample.sobol.sample"},
                          {"kwargs", {{"N", c.sobol.base_samples}, {"calc_second_order", false}, {"scramble", false},
                                      {"skip_values", sensitivity::SobolSkip(c.sobol.base_samples)}}},
                          {"reproduces_samples_csv", true},
                          {"note", "the same rows as SALib.sample.saltelli.sample(problem, N, "
                                   "calc_second_order=False) with its default skip_values"}};
      recipe["analyze"] = {{"function", "SALib.analyze.sobol.analyze"},
                           {"kwargs", {{"calc_second_order", false}, {"num_resamples", c.bootstrap.resamples},
                                       {"conf_level", c.bootstrap.confidence}}},
                           {"call", "analyze(problem, Y, **kwargs)"},
                           {"note", "calc_second_order must be False: the rows hold no BA blocks, and with True "
                                    "SALib reads them as N (2k + 2) rows"}};
      break;
    case config::StudyMethod::kOat:
      recipe["sample"] = nullptr;
      recipe["analyze"] = nullptr;
      recipe["note"] = "SALib has no one-at-a-time method; indices.csv holds the sweep summary";
      break;
  }
  return recipe;
}

}  // namespace

std::string ProblemJson(const StudyOutcome& o) {
  const config::StudyConfig& c = *o.config;
  Json j;
  j["num_vars"] = o.factors.size();
  Json names = Json::array(), bounds = Json::array(), dists = Json::array(), scales = Json::array(),
       integer = Json::array();
  for (std::size_t i = 0; i < o.factors.size(); ++i) {
    const sensitivity::Factor& f = o.factors[i];
    names.push_back(f.name);
    bounds.push_back(Json::array({f.lo, f.hi}));
    dists.push_back(SalibDist(f.scale));
    scales.push_back(ScaleName(f.scale));
    integer.push_back(c.parameters[i].integer);
  }
  j["names"] = names;
  j["bounds"] = bounds;
  // Without dists SALib rescales every factor linearly, a log factor's samples too.
  j["dists"] = dists;
  j["scales"] = scales;
  j["integer"] = integer;
  j["name"] = c.name;
  j["method"] = config::StudyMethodName(c.method);
  j["model"] = c.model == config::StudyModel::kIshigami ? "ishigami" : "simulation";
  j[StudyMethodName(c.method)] = MethodSettings(c, o);
  j["outputs"] = o.outputs;
  j["replicates"] = c.replicates;
  j["seed"] = c.seed;
  j["bootstrap"] = {{"resamples", c.bootstrap.resamples}, {"confidence", c.bootstrap.confidence}};
  j["rows"] = o.samples.rows();
  j["jobs_per_point"] = o.jobs_per_point;
  j["salib"] = SalibRecipe(c);
  return j.dump(2) + "\n";
}

void WriteProblemJson(const std::filesystem::path& path, const StudyOutcome& o) { WriteFileAtomic(path, ProblemJson(o)); }

void WriteSamplesCsv(const std::filesystem::path& path, const StudyOutcome& o) {
  std::vector<std::string> header;
  for (const sensitivity::Factor& f : o.factors) header.push_back(f.name);
  CsvWriter csv(header);
  csv.Reserve(static_cast<std::size_t>(o.samples.rows()));
  for (Eigen::Index r = 0; r < o.samples.rows(); ++r) {
    for (Eigen::Index c = 0; c < o.samples.cols(); ++c) csv.Add(o.samples(r, c));
    csv.EndRow();
  }
  csv.Save(path);
}

void WriteResultsCsv(const std::filesystem::path& path, const StudyOutcome& o) {
  std::vector<std::string> header{"row"};
  for (const std::string& name : o.outputs) header.push_back(name);
  for (const std::string& name : o.outputs) header.push_back(name + "_std");
  header.emplace_back("failed_runs");
  CsvWriter csv(header);
  csv.Reserve(o.mean.size());
  for (std::size_t r = 0; r < o.mean.size(); ++r) {
    csv.Add(r);
    for (double v : o.mean[r]) csv.Add(v);
    for (double v : o.std[r]) csv.Add(v);
    csv.Add(o.failed_runs[r]).EndRow();
  }
  csv.Save(path);
}

void WriteIndicesCsv(const std::filesystem::path& path, const StudyOutcome& o) {
  const config::StudyMethod method = o.config->method;
  std::vector<std::string> header{"output", "parameter"};
  switch (method) {
    case config::StudyMethod::kMorris: header.insert(header.end(), {"mu", "mu_star", "sigma", "mu_star_conf"}); break;
    case config::StudyMethod::kSobol: header.insert(header.end(), {"S1", "S1_conf", "ST", "ST_conf"}); break;
    case config::StudyMethod::kOat: header.insert(header.end(), {"low", "high", "range"}); break;
  }
  header.insert(header.end(), {"noise_floor", "below_noise", "no_effect"});
  CsvWriter csv(header);
  for (std::size_t output = 0; output < o.indices.size(); ++output) {
    const StudyOutputIndices& x = o.indices[output];
    for (std::size_t i = 0; i < o.factors.size(); ++i) {
      csv.Add(x.output).Add(o.factors[i].name);
      switch (method) {
        case config::StudyMethod::kMorris:
          csv.Add(x.morris.mu[i]).Add(x.morris.mu_star[i]).Add(x.morris.sigma[i]).Add(x.morris.mu_star_conf[i]);
          break;
        case config::StudyMethod::kSobol:
          csv.Add(x.sobol.s1[i]).Add(x.sobol.s1_conf[i]).Add(x.sobol.st[i]).Add(x.sobol.st_conf[i]);
          break;
        case config::StudyMethod::kOat: csv.Add(x.oat.low[i]).Add(x.oat.high[i]).Add(x.oat.range[i]); break;
      }
      // Exactly zero: the output never changed when the parameter moved (not noise).
      csv.Add(x.noise_floor).Add(static_cast<bool>(x.below_noise[i])).Add(NoEffect(o, output, i)).EndRow();
    }
  }
  csv.Save(path);
}

void WriteStudyData(const std::filesystem::path& out, const StudyOutcome& o) {
  WriteProblemJson(out / "problem.json", o);
  WriteSamplesCsv(out / "samples.csv", o);
  WriteResultsCsv(out / "results.csv", o);
  WriteIndicesCsv(out / "indices.csv", o);
}

}  // namespace firetrack::output
