// `firetrack sensitivity` end to end: the Ishigami check of Sobol indices against the
// analytic values and against the estimators recomputed here from the study's own files,
// Morris indices recomputed from samples.csv, results.csv and problem.json, a study killed
// with SIGKILL and resumed on another thread count, and bad study files refused with exit 2.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "core/sealed_text.hpp"
#include "tests/sensitivity/salib_saltelli.hpp"
#include "tests/test_support.hpp"

namespace firetrack {
namespace {

namespace fs = std::filesystem;
using test::ReadAll;
using test::RunFiretrack;
using test::TempDir;
using test::WriteFile;

// A CSV file as a header and rows of numbers ("nan" reads as NaN).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::size_t Column(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
};

Table ReadCsv(const fs::path& path, std::size_t text_columns = 0) {
  Table t;
  std::istringstream in(ReadAll(path));
  std::string line;
  std::getline(in, line);
  std::istringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) t.header.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::vector<double> row;
    std::size_t column = 0;
    for (std::string cell; std::getline(r, cell, ','); ++column) {
      row.push_back(column < text_columns ? 0.0 : std::strtod(cell.c_str(), nullptr));
    }
    t.rows.push_back(row);
  }
  return t;
}

// indices.csv as (output, parameter) -> column -> value.
std::map<std::pair<std::string, std::string>, std::map<std::string, double>> ReadIndices(const fs::path& path) {
  std::map<std::pair<std::string, std::string>, std::map<std::string, double>> out;
  std::istringstream in(ReadAll(path));
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  std::istringstream h(line);
  for (std::string cell; std::getline(h, cell, ',');) header.push_back(cell);
  while (std::getline(in, line)) {
    std::istringstream r(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(r, cell, ',');) cells.push_back(cell);
    for (std::size_t i = 2; i < cells.size(); ++i) out[{cells[0], cells[1]}][header[i]] = std::strtod(cells[i].c_str(), nullptr);
  }
  return out;
}

const std::string kPi = "3.141592653589793";

std::string IshigamiStudy(int base_samples) {
  return "name: ishigami-check\nmethod: sobol\nmodel: ishigami\noutputs: [y]\nseed: 3\nsobol: {base_samples: " +
         std::to_string(base_samples) + "}\nparameters:\n  - {name: x1, bounds: [-" + kPi + ", " + kPi +
         "]}\n  - {name: x2, bounds: [-" + kPi + ", " + kPi + "]}\n  - {name: x3, bounds: [-" + kPi + ", " + kPi + "]}\n";
}

TEST(SensitivityCliTest, IshigamiSobolIndicesMatchTheAnalyticValuesAndTheFiles) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "ishigami.yaml", IshigamiStudy(1024));
  const fs::path out = dir.path() / "out";
  const test::RunOutcome run = RunFiretrack("sensitivity --study " + study.string() + " --out " + out.string(), dir.path() / "log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Table x = ReadCsv(out / "samples.csv");
  const Table y = ReadCsv(out / "results.csv");
  constexpr std::size_t kN = 1024, kK = 3;
  ASSERT_EQ(x.rows.size(), kN * (kK + 2));
  ASSERT_EQ(y.rows.size(), kN * (kK + 2));
  // y recomputed from the samples: y = sin x1 + 7 sin^2 x2 + 0.1 x3^4 sin x1, to rounding.
  for (std::size_t r = 0; r < x.rows.size(); ++r) {
    const double x1 = x.rows[r][0], x2 = x.rows[r][1], x3 = x.rows[r][2];
    const double expected = std::sin(x1) + 7.0 * std::sin(x2) * std::sin(x2) + 0.1 * std::pow(x3, 4) * std::sin(x1);
    ASSERT_NEAR(y.rows[r][1], expected, 1e-12) << "row " << r;
  }
  // The estimators of docs/design.md section 17 recomputed from results.csv alone.
  std::vector<double> all;
  for (const auto& row : y.rows) all.push_back(row[1]);
  double mean = 0.0, var = 0.0;
  for (double v : all) mean += v / static_cast<double>(all.size());
  for (double v : all) var += (v - mean) * (v - mean) / static_cast<double>(all.size());
  for (double& v : all) v = (v - mean) / std::sqrt(var);
  const auto at = [&](std::size_t j, std::size_t offset) { return all[j * (kK + 2) + offset]; };
  double v_ab = 0.0, m_ab = 0.0;
  for (std::size_t j = 0; j < kN; ++j) m_ab += (at(j, 0) + at(j, kK + 1)) / (2.0 * kN);
  for (std::size_t j = 0; j < kN; ++j) {
    v_ab += (std::pow(at(j, 0) - m_ab, 2) + std::pow(at(j, kK + 1) - m_ab, 2)) / (2.0 * kN);
  }
  const auto indices = ReadIndices(out / "indices.csv");
  const double s1_analytic[] = {0.3139, 0.4424, 0.0}, st_analytic[] = {0.5576, 0.4424, 0.2437};
  for (std::size_t i = 0; i < kK; ++i) {
    double s1 = 0.0, st = 0.0;
    for (std::size_t j = 0; j < kN; ++j) {
      s1 += at(j, kK + 1) * (at(j, 1 + i) - at(j, 0)) / kN;
      st += std::pow(at(j, 0) - at(j, 1 + i), 2) / (2.0 * kN);
    }
    s1 /= v_ab;
    st /= v_ab;
    const auto& row = indices.at({"y", "x" + std::to_string(i + 1)});
    EXPECT_NEAR(row.at("S1"), s1, 1e-9) << "x" << i + 1;
    EXPECT_NEAR(row.at("ST"), st, 1e-9) << "x" << i + 1;
    // Within 0.03 of the analytic indices at N = 1024 (the tolerance).
    EXPECT_NEAR(row.at("S1"), s1_analytic[i], 0.03) << "x" << i + 1;
    EXPECT_NEAR(row.at("ST"), st_analytic[i], 0.03) << "x" << i + 1;
    EXPECT_GT(row.at("S1_conf"), 0.0);
  }
  const nlohmann::json problem = nlohmann::json::parse(ReadAll(out / "problem.json"));
  EXPECT_EQ(problem["num_vars"], 3);
  EXPECT_EQ(problem["names"][2], "x3");
  EXPECT_TRUE(fs::exists(out / "report.md"));
  EXPECT_TRUE(fs::exists(out / "done"));
}

// Issue 25: problem.json had no dists, so SALib rescaled the log-scale factors linearly, and
// for N < 16 the skip was not SALib's. The oracle is SALib's recipe as SALib documents it:
// saltelli.sample's unit rows (tests/sensitivity/salib_saltelli.hpp), then scale_samples with
// the problem's dists (SALib.util._nonuniform_scale_samples): "unif" u * (b2 - b1) + b1,
// "logunif" scipy.stats.loguniform.ppf(u, a, b), whose documented inverse is
// G(q; a, b) = a exp(q log(b / a)).
TEST(SensitivityCliTest, SalibsSampleOfProblemJsonIsSamplesCsvOnLogAndLinearScales) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "log.yaml",
                                   "name: salib-check\nmethod: sobol\nmodel: ishigami\noutputs: [y]\n"
                                   "sobol: {base_samples: 8}\nbootstrap: {resamples: 50}\nparameters:\n"
                                   "  - {name: x1, bounds: [0.1, 3], scale: log}\n"
                                   "  - {name: x2, bounds: [-" + kPi + ", " + kPi + "]}\n"
                                   "  - {name: x3, bounds: [1, 100], scale: log}\n");
  const fs::path out = dir.path() / "out";
  const test::RunOutcome run = RunFiretrack("sensitivity --study " + study.string() + " --out " + out.string(), dir.path() / "log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json problem = nlohmann::json::parse(ReadAll(out / "problem.json"));
  ASSERT_EQ(problem["dists"], nlohmann::json::array({"logunif", "unif", "logunif"}));
  const nlohmann::json& sample = problem["salib"]["sample"];
  EXPECT_EQ(sample["function"], "SALib.sample.sobol.sample");
  EXPECT_EQ(sample["kwargs"]["calc_second_order"], false);
  EXPECT_EQ(sample["kwargs"]["scramble"], false);
  EXPECT_EQ(sample["kwargs"]["skip_values"], 16);  // SALib's default for N = 8: max(8, 16)
  EXPECT_EQ(problem["salib"]["analyze"]["kwargs"]["calc_second_order"], false);
  const std::uint64_t n = sample["kwargs"]["N"].get<std::uint64_t>();
  ASSERT_EQ(n, 8u);
  const std::vector<std::vector<double>> unit = test::SalibSaltelliUnit(3, n);
  const Table x = ReadCsv(out / "samples.csv");
  ASSERT_EQ(x.rows.size(), unit.size());
  for (std::size_t r = 0; r < unit.size(); ++r) {
    for (std::size_t c = 0; c < 3; ++c) {
      const double a = problem["bounds"][c][0].get<double>(), b = problem["bounds"][c][1].get<double>();
      const double u = unit[r][c];
      const double salib = problem["dists"][c] == "logunif" ? a * std::exp(u * std::log(b / a)) : u * (b - a) + a;
      EXPECT_NEAR(x.rows[r][c], salib, 1e-13 * std::max(1.0, std::abs(salib))) << "row " << r << " column " << c;
    }
  }
}

// Every regular file under `dir`, name -> bytes.
std::map<std::string, std::string> FilesOf(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir)) {
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = ReadAll(e.path());
  }
  return files;
}

// Issue 25: resuming a finished study rewrote report.md with this invocation's wall time.
// With nothing to run, --resume leaves every file as it was, byte for byte.
TEST(SensitivityCliTest, ResumingAFinishedStudyLeavesEveryFileByteIdentical) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "i.yaml", IshigamiStudy(64));
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(RunFiretrack("sensitivity --study " + study.string() + " --threads 2 --out " + out.string(), dir.path() / "log1")
                .exit_code, 0);
  const std::map<std::string, std::string> before = FilesOf(out);
  ASSERT_TRUE(before.contains("report.md") && before.contains("done") && before.contains("checkpoint.txt"));
  const auto written = fs::last_write_time(out / "report.md");
  const test::RunOutcome resumed =
      RunFiretrack("sensitivity --study " + study.string() + " --threads 1 --resume --out " + out.string(), dir.path() / "log2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("nothing to resume, every file left as it was"), std::string::npos) << resumed.output;
  EXPECT_EQ(FilesOf(out), before);
  EXPECT_EQ(fs::last_write_time(out / "report.md"), written);
}

// Issue 25: the Ishigami study printed 172 progress lines in 0.24 s (one per block). Lines
// come at most every 2 s, plus the first and the last run: at most 2 + wall / 2 s of them.
TEST(SensitivityCliTest, AFastStudyPrintsAFewProgressLinesEndingWithTheLastRun) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "i.yaml", IshigamiStudy(1024));
  const auto start = std::chrono::steady_clock::now();
  const test::RunOutcome run =
      RunFiretrack("sensitivity --study " + study.string() + " --out " + (dir.path() / "out").string(), dir.path() / "log");
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::istringstream lines(run.output);
  std::size_t progress = 0;
  std::string last;
  for (std::string line; std::getline(lines, line);) {
    if (line.find(": point ") == std::string::npos) continue;
    ++progress;
    last = line;
  }
  EXPECT_GE(progress, 1u) << run.output;
  EXPECT_LE(static_cast<double>(progress), 2.0 + wall_s / 2.0) << run.output;
  EXPECT_NE(last.find("point 5120/5120, run 5120/5120"), std::string::npos) << run.output;
}

// An OAT study of the Ishigami function, x1 over `x1_bounds` on `scale`, x2 and x3 over
// [-pi, pi].
std::string IshigamiOat(const std::string& x1_bounds, const std::string& scale) {
  return "name: extreme\nmethod: oat\nmodel: ishigami\noutputs: [y]\noat: {points: 5}\nparameters:\n"
         "  - {name: x1, bounds: " + x1_bounds + ", scale: " + scale + "}\n  - {name: x2, bounds: [-" + kPi + ", " +
         kPi + "]}\n  - {name: x3, bounds: [-" + kPi + ", " + kPi + "]}\n";
}

// Issue 22: bounds one ulp apart, or whose span overflows, on a key that takes any finite
// value, made the OAT figure's tick loop run without end after the last run. The contract
// (docs/sensitivity.md, "Extreme bounds"): accepted, and the study finishes with its report.
TEST(SensitivityCliTest, ExtremeBoundsOnAnyFiniteKeyFinishWithTheirReportWithinSeconds) {
  struct Case {
    std::string bounds, scale;
    double lo, hi;
  };
  const std::vector<Case> cases{
      {"[1, 1.0000000000000002]", "linear", 1.0, std::nextafter(1.0, 2.0)},
      {"[-1e308, 1e308]", "linear", -1e308, 1e308},
      {"[-1.7976931348623157e308, 1.7976931348623157e308]", "linear", -std::numeric_limits<double>::max(),
       std::numeric_limits<double>::max()},
      {"[5e-324, 1.7976931348623157e308]", "log", 5e-324, std::numeric_limits<double>::max()},
  };
  for (const Case& c : cases) {
    TempDir dir;
    const fs::path study = WriteFile(dir.path() / "extreme.yaml", IshigamiOat(c.bounds, c.scale));
    const fs::path out = dir.path() / "out";
    // Killed after 60 s: a runaway loop must fail the test, not hang it.
    const std::string cmd = "timeout -s KILL 60 " + std::string(FIRETRACK_BINARY) + " sensitivity --study " +
                            study.string() + " --out " + out.string() + " > " + (dir.path() / "log").string() + " 2>&1";
    const auto start = std::chrono::steady_clock::now();
    const int status = std::system(cmd.c_str());
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_EQ(WEXITSTATUS(status), 0) << c.bounds << "\n" << ReadAll(dir.path() / "log");
    // 15 Ishigami points and one figure: about 0.2 s measured; 30 s is slack for a loaded
    // machine, far below what an endless tick loop takes to be killed.
    EXPECT_LT(seconds, 30.0) << c.bounds;
    for (const char* file : {"report.md", "done", "oat_y.png", "oat_y.svg", "indices.csv"}) {
      EXPECT_TRUE(fs::exists(out / file)) << c.bounds << ": " << file;
    }
    std::uintmax_t bytes = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(out)) bytes += e.file_size();
    EXPECT_LT(bytes, std::uintmax_t{5} << 20) << c.bounds;  // about 200 KB; the runaway loop grew gigabytes
    // x1's sweep, the others at the base point 0: its ends exactly, y = sin x1 (the
    // Ishigami function with x2 = x3 = 0), finite everywhere.
    const Table x = ReadCsv(out / "samples.csv"), y = ReadCsv(out / "results.csv");
    ASSERT_EQ(x.rows.size(), 15u);
    EXPECT_EQ(x.rows[0][0], c.lo) << c.bounds;
    EXPECT_EQ(x.rows[4][0], c.hi) << c.bounds;
    for (std::size_t r = 0; r < 5; ++r) {
      EXPECT_TRUE(x.rows[r][0] >= c.lo && x.rows[r][0] <= c.hi) << c.bounds << " row " << r;
      if (r > 0) {
        EXPECT_GE(x.rows[r][0], x.rows[r - 1][0]) << c.bounds << " row " << r;
      }
      EXPECT_NEAR(y.rows[r][1], std::sin(x.rows[r][0]), 1e-12) << c.bounds << " row " << r;
    }
  }
}

// A small kinematic Morris study: three parameters, two replicates, short runs.
std::string MorrisStudy(int steps) {
  return "name: small-morris\nmethod: morris\nscenarios: [train-1]\ngains: paper-balanced\nuav_count: 6\nsteps: " +
         std::to_string(steps) +
         "\nreplicates: 2\nseed: 5\noutputs: [coverage_mean, energy_remaining]\nmorris: {trajectories: 6}\n"
         "parameters:\n  - {name: gains.c5, bounds: [0.05, 5], scale: log}\n"
         "  - {name: gains.e5, bounds: [0.5, 1.5]}\n  - {name: scenario.control.max_speed_mps, bounds: [2, 8]}\n";
}

TEST(SensitivityCliTest, MorrisIndicesAreTheElementaryEffectsOfTheFiles) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "m.yaml", MorrisStudy(200));
  const fs::path out = dir.path() / "out";
  const test::RunOutcome run = RunFiretrack("sensitivity --study " + study.string() + " --out " + out.string(), dir.path() / "log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const nlohmann::json problem = nlohmann::json::parse(ReadAll(out / "problem.json"));
  const Table x = ReadCsv(out / "samples.csv"), y = ReadCsv(out / "results.csv");
  const std::size_t k = problem["num_vars"], r = 6;
  ASSERT_EQ(x.rows.size(), r * (k + 1));
  // Unit coordinates from problem.json's bounds and scales.
  const auto unit = [&](std::size_t row, std::size_t i) {
    const double lo = problem["bounds"][i][0], hi = problem["bounds"][i][1], v = x.rows[row][i];
    return problem["scales"][i] == "log" ? std::log(v / lo) / std::log(hi / lo) : (v - lo) / (hi - lo);
  };
  const auto indices = ReadIndices(out / "indices.csv");
  for (const std::string output : {"coverage_mean", "energy_remaining"}) {
    const std::size_t column = y.Column(output);
    std::vector<std::vector<double>> effects(k);
    for (std::size_t t = 0; t < r; ++t) {
      for (std::size_t step = 0; step < k; ++step) {
        const std::size_t a = t * (k + 1) + step, b = a + 1;
        std::size_t moved = k;
        for (std::size_t i = 0; i < k; ++i) {
          if (std::abs(unit(b, i) - unit(a, i)) > 1e-9) moved = i;
        }
        ASSERT_LT(moved, k) << "rows " << a << ", " << b << " differ in no factor";
        effects[moved].push_back((y.rows[b][column] - y.rows[a][column]) / (unit(b, moved) - unit(a, moved)));
      }
    }
    for (std::size_t i = 0; i < k; ++i) {
      ASSERT_EQ(effects[i].size(), r) << "each factor moves once per trajectory";
      double mu = 0.0, mu_star = 0.0, ss = 0.0;
      for (double e : effects[i]) mu += e / r, mu_star += std::abs(e) / r;
      for (double e : effects[i]) ss += (e - mu) * (e - mu);
      const auto& row = indices.at({output, problem["names"][i].get<std::string>()});
      // Tolerance: the unit coordinates above are recomputed from 17-digit physical values.
      const double tolerance = 1e-9 * (1.0 + mu_star);
      EXPECT_NEAR(row.at("mu"), mu, tolerance) << output << " " << i;
      EXPECT_NEAR(row.at("mu_star"), mu_star, tolerance) << output << " " << i;
      EXPECT_NEAR(row.at("sigma"), std::sqrt(ss / (r - 1)), tolerance) << output << " " << i;
    }
  }
  // Two replicates: every output has a finite replicate standard deviation.
  for (const auto& row : y.rows) EXPECT_TRUE(std::isfinite(row[y.Column("coverage_mean_std")]));
}

// Starts firetrack in the background; returns its pid.
pid_t Spawn(const std::string& args, const fs::path& log) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string cmd = "exec " + std::string(FIRETRACK_BINARY) + " " + args + " > " + log.string() + " 2>&1";
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(SensitivityCliTest, AStudyKilledWithSigkillResumesToTheSameBitsOnAnotherThreadCount) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "m.yaml", MorrisStudy(3000));
  const fs::path straight = dir.path() / "straight", killed = dir.path() / "killed";
  ASSERT_EQ(RunFiretrack("sensitivity --study " + study.string() + " --threads 2 --out " + straight.string(),
                         dir.path() / "log1").exit_code, 0);
  // Killed as soon as its first block of rows is checkpointed.
  const pid_t pid = Spawn("sensitivity --study " + study.string() + " --threads 2 --out " + killed.string(), dir.path() / "log2");
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!fs::exists(killed / "checkpoint.txt") && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the study ended before it was killed";
  ASSERT_FALSE(fs::exists(killed / "done"));
  const test::RunOutcome resumed =
      RunFiretrack("sensitivity --study " + study.string() + " --threads 1 --resume --out " + killed.string(), dir.path() / "log3");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("resuming after point "), std::string::npos) << resumed.output;
  EXPECT_EQ(resumed.output.find("resuming after point 0/"), std::string::npos) << resumed.output;
  for (const char* file : {"results.csv", "indices.csv", "samples.csv", "problem.json"}) {
    EXPECT_EQ(ReadAll(straight / file), ReadAll(killed / file)) << file;
  }
}

// Issue 22: the docs' own example, an element of a list, was refused. Two sweep points of
// the roll-rate gain on a one-UAV rigid-body flight: samples.csv and problem.json name the
// element, and the two values fly differently (the element reaches the flight).
TEST(SensitivityCliTest, AListElementIsAParameterThatReachesTheFlight) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "rate.yaml",
                                   "name: rate-p\nmethod: oat\nscenarios: [train-1]\ngains: hand-tuned\n"
                                   "dynamics: rigid-body\nuav_count: 1\nsteps: 20\n"
                                   "outputs: [tracking_error_mps, max_tilt_deg]\noat: {points: 2}\nparameters:\n"
                                   "  - name: airframe.controller.rate_p[0]\n    bounds: [0.5, 150]\n");
  const fs::path out = dir.path() / "out";
  const test::RunOutcome run = RunFiretrack("sensitivity --study " + study.string() + " --out " + out.string(), dir.path() / "log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Table x = ReadCsv(out / "samples.csv"), y = ReadCsv(out / "results.csv");
  ASSERT_EQ(x.header, std::vector<std::string>{"airframe.controller.rate_p[0]"});
  ASSERT_EQ(x.rows.size(), 2u);
  EXPECT_EQ(x.rows[0][0], 0.5);
  EXPECT_EQ(x.rows[1][0], 150.0);
  const nlohmann::json problem = nlohmann::json::parse(ReadAll(out / "problem.json"));
  EXPECT_EQ(problem["names"][0], "airframe.controller.rate_p[0]");
  ASSERT_EQ(y.rows.size(), 2u);
  // Same fire, gains, launch and steps: any difference comes from the gain. A roll gain 300
  // times larger changes the attitude response, so both outputs move.
  for (const char* output : {"tracking_error_mps", "max_tilt_deg"}) {
    const std::size_t column = y.Column(output);
    EXPECT_TRUE(std::isfinite(y.rows[0][column]) && std::isfinite(y.rows[1][column])) << output;
    EXPECT_NE(y.rows[0][column], y.rows[1][column]) << output << ": rate_p[0] did not reach the flight";
  }
}

TEST(SensitivityCliTest, BadStudiesAndOptionsExit2BeforeAnyRun) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "m.yaml", MorrisStudy(50));
  struct Case {
    std::string args, mentions;
  };
  const std::vector<Case> cases{
      {"--study " + study.string() + " --base-samples 64", "'--base-samples': applies to method sobol"},
      {"--study " + study.string() + " --resume", "no checkpoint to resume from"},
      {"--study " + study.string() + " --trajectories 1", "--trajectories"},
      {"--study no-such-study", "known names"},
      {"--study " + WriteFile(dir.path() / "heavy.yaml",
                              "name: heavy\nmethod: morris\ndynamics: rigid-body\nsteps: 20\nuav_count: 2\n"
                              "outputs: [mean_power_w]\nparameters:\n  - {name: airframe.body.mass_kg, bounds: [1, 900]}\n")
                        .string(),
       "cannot be flown"},
  };
  for (const Case& c : cases) {
    const fs::path out = dir.path() / "out";
    const test::RunOutcome run = RunFiretrack("sensitivity " + c.args + " --out " + out.string(), dir.path() / "log");
    EXPECT_EQ(run.exit_code, 2) << c.args << "\n" << run.output;
    EXPECT_NE(run.output.find(c.mentions), std::string::npos) << c.args << "\n" << run.output;
    EXPECT_FALSE(fs::exists(out / "results.csv")) << c.args;
  }
}

}  // namespace
// A forger who knows the checkpoint's format and recomputes its seal: a resumed study flies
// three of its points again (first, middle, last) and refuses a checkpoint whose bits differ;
// a failed-run count above a point's runs is refused as read.
TEST(SensitivityCliTest, AForgedCheckpointWithARecomputedSealIsRefusedOnResume) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "ishigami.yaml", IshigamiStudy(64));
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(RunFiretrack("sensitivity --study " + study.string() + " --out " + out.string(), dir.path() / "log").exit_code, 0);
  constexpr core::SealKind kKind{"firetrack-study-checkpoint", 1, "--resume", "firetrack study checkpoint"};
  const std::string sealed = test::ReadAll(out / "checkpoint.txt");
  const std::string body = core::UnsealText(kKind, sealed, "checkpoint");
  // The last row: "FAILED MEAN STD" (a bit pattern of 16 hex digits each).
  const std::size_t last = body.rfind('\n', body.size() - 2) + 1;
  const std::string huge = core::Hex64(std::bit_cast<std::uint64_t>(1.7e308));
  const std::size_t mean_at = body.find(' ', last) + 1;
  const std::string forged_mean = body.substr(0, mean_at) + huge + body.substr(mean_at + 16);
  const std::string forged_failed = body.substr(0, last) + "2147483647" + body.substr(body.find(' ', last));
  for (const auto& [forged, mention] : {std::pair{forged_mean, std::string("does not match its run")},
                                        std::pair{forged_failed, std::string("claims 2147483647 failed runs of 1")}}) {
    WriteFile(out / "checkpoint.txt", core::SealText(kKind, forged));
    const test::RunOutcome run =
        RunFiretrack("sensitivity --study " + study.string() + " --resume --out " + out.string(), dir.path() / "log2");
    EXPECT_EQ(run.exit_code, 2) << run.output;
    EXPECT_NE(run.output.find(mention), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("--resume"), std::string::npos) << run.output;
  }
  // The untouched checkpoint resumes (and finds every point done).
  WriteFile(out / "checkpoint.txt", sealed);
  const test::RunOutcome ok = RunFiretrack("sensitivity --study " + study.string() + " --resume --out " + out.string(), dir.path() / "log3");
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
}

// A forged value in a point VerifyResumed does not fly again (point 6 of 24: it flies 1, 12
// and 24) is refused when no run can give it: coverage_mean is a share, [0, 1].
TEST(SensitivityCliTest, AForgedValueOutsideItsOutputsDomainIsRefusedInAnyPoint) {
  TempDir dir;
  const fs::path study = WriteFile(dir.path() / "m.yaml", MorrisStudy(20));
  const fs::path out = dir.path() / "out";
  ASSERT_EQ(RunFiretrack("sensitivity --study " + study.string() + " --out " + out.string(), dir.path() / "log").exit_code, 0);
  constexpr core::SealKind kKind{"firetrack-study-checkpoint", 1, "--resume", "firetrack study checkpoint"};
  std::string body = core::UnsealText(kKind, test::ReadAll(out / "checkpoint.txt"), "checkpoint");
  std::size_t at = 0;
  for (int line = 0; line < 2 + 5; ++line) at = body.find('\n', at) + 1;  // fingerprint, sizes, points 1-5
  at = body.find(' ', at) + 1;                                            // past the failed runs: coverage_mean
  body.replace(at, 16, core::Hex64(std::bit_cast<std::uint64_t>(1.7e308)));
  WriteFile(out / "checkpoint.txt", core::SealText(kKind, body));
  const test::RunOutcome run =
      RunFiretrack("sensitivity --study " + study.string() + " --resume --out " + out.string(), dir.path() / "log2");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("point 6 holds output 1 = 1.7e+308"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("no run can give"), std::string::npos) << run.output;
}

}  // namespace firetrack
