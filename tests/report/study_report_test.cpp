#include "report/study_report.hpp"

#include <cairo/cairo.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "plot/study_figures.hpp"
#include "output/study_indices.hpp"
#include "tests/plot/png_probe.hpp"
#include "sensitivity/factor.hpp"
#include "sensitivity/ishigami.hpp"
#include "sensitivity/morris.hpp"
#include "sensitivity/sobol.hpp"
#include "tests/test_support.hpp"

namespace firetrack::report {
namespace {

namespace fs = std::filesystem;
using test::Head;
using test::LoadPng;
using test::ReadAll;
using test::TempDir;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A study's config and outcome together (the outcome points at the config).
struct Study {
  config::StudyConfig config;
  output::StudyOutcome outcome;
  Study() = default;
  Study(const Study&) = delete;
  Study& operator=(const Study&) = delete;
};

sensitivity::Factor MakeFactor(const std::string& name, double lo, double hi,
                               sensitivity::Scale scale = sensitivity::Scale::kLinear) {
  return {name, lo, hi, scale};
}

// The design's rows with one output each: `mean` per row, `std` per row.
void FillRows(output::StudyOutcome& o, int rows, double mean, double std) {
  o.samples = Eigen::MatrixXd::Zero(rows, static_cast<Eigen::Index>(o.factors.size()));
  o.mean.assign(static_cast<std::size_t>(rows), std::vector<double>(o.outputs.size(), mean));
  o.std.assign(static_cast<std::size_t>(rows), std::vector<double>(o.outputs.size(), std));
  o.failed_runs.assign(static_cast<std::size_t>(rows), 0);
}

// Morris, four parameters whose mu_star order is known: b.beta (0.4) > d.delta (0.15) >
// a.alpha (0.05) > c.gamma (0.002); the noise floor 0.01 lies between the last two.
void MakeMorris(Study& s) {
  s.config.name = "morris-check";
  s.config.method = config::StudyMethod::kMorris;
  s.config.replicates = 3;
  s.config.morris = {4, 4};
  s.outcome.config = &s.config;
  s.outcome.factors = {MakeFactor("a.alpha", 0, 1), MakeFactor("b.beta", 1, 3), MakeFactor("c.gamma", 0, 5),
                       MakeFactor("d.delta", 10, 20)};
  s.outcome.outputs = {"coverage_final"};
  FillRows(s.outcome, 4 * 5, 0.8, 0.01);
  s.outcome.failed_runs[3] = 1;
  output::StudyOutputIndices ix;
  ix.output = "coverage_final";
  ix.morris.mu_star = {0.05, 0.4, 0.002, 0.15};
  ix.morris.mu = {0.05, -0.1, 0.0005, -0.15};
  ix.morris.sigma = {0.01, 0.5, 0.001, 0.03};
  ix.morris.mu_star_conf = {0.01, 0.1, 0.001, 0.02};
  ix.noise_floor = 0.01;
  ix.below_noise = {false, false, true, false};
  s.outcome.indices = {ix};
  s.outcome.base_description = {"scenarios: `train-1`", "gains: `paper-balanced`"};
  s.outcome.jobs_per_point = 3;
  s.outcome.wall_s = 12.5;
  s.outcome.threads = 2;
}

// Sobol on the Ishigami function's analytic indices, one replicate: no noise floor.
void MakeSobol(Study& s) {
  s.config.name = "ishigami-check";
  s.config.method = config::StudyMethod::kSobol;
  s.config.model = config::StudyModel::kIshigami;
  s.config.sobol.base_samples = 64;
  s.outcome.config = &s.config;
  s.outcome.factors = {MakeFactor("x1", -std::numbers::pi, std::numbers::pi),
                       MakeFactor("x2", -std::numbers::pi, std::numbers::pi),
                       MakeFactor("x3", -std::numbers::pi, std::numbers::pi)};
  s.outcome.outputs = {"y"};
  FillRows(s.outcome, 64 * 5, 3.5, kNaN);
  output::StudyOutputIndices ix;
  ix.output = "y";
  ix.sobol.s1 = {0.3139, 0.4424, -0.01};
  ix.sobol.s1_conf = {0.05, 0.06, 0.03};
  ix.sobol.st = {0.5576, 0.4424, 0.2437};
  ix.sobol.st_conf = {0.07, 0.05, 0.04};
  ix.noise_floor = kNaN;
  s.outcome.indices = {ix};
}

// OAT, three parameters swept over 5 values with 3 replicates: gains.c5 lifts coverage
// linearly, the battery capacity (log scale) rises then saturates, the wind does nothing.
void MakeOat(Study& s) {
  constexpr int kPoints = 5;
  s.config.name = "oat-check";
  s.config.method = config::StudyMethod::kOat;
  s.config.replicates = 3;
  s.config.oat.points = kPoints;
  s.outcome.config = &s.config;
  s.outcome.factors = {MakeFactor("gains.c5", 0.5, 2.0), MakeFactor("airframe.battery.capacity_ah", 2.0, 8.0,
                                                                    sensitivity::Scale::kLog),
                       MakeFactor("scenario.fire.wind_speed_mps", 0.0, 10.0)};
  s.outcome.outputs = {"coverage_final"};
  s.outcome.oat_base = {1.0, 4.0, 5.0};
  FillRows(s.outcome, 3 * kPoints, 0.0, 0.01);
  output::StudyOutputIndices ix;
  ix.output = "coverage_final";
  for (int f = 0; f < 3; ++f) {
    const sensitivity::Factor& factor = s.outcome.factors[static_cast<std::size_t>(f)];
    double lo = 1e9, hi = -1e9;
    for (int j = 0; j < kPoints; ++j) {
      const double u = j / (kPoints - 1.0);
      const Eigen::Index row = f * kPoints + j;
      for (int c = 0; c < 3; ++c) s.outcome.samples(row, c) = s.outcome.oat_base[static_cast<std::size_t>(c)];
      s.outcome.samples(row, f) = sensitivity::FromUnit(factor, u);
      const double y = f == 0 ? 0.6 + 0.2 * u : f == 1 ? 0.7 + 0.1 * (1.0 - std::exp(-4.0 * u)) : 0.7 + 0.002 * (j % 2);
      s.outcome.mean[static_cast<std::size_t>(row)][0] = y;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
      if (j == 0) ix.oat.low.push_back(y);
      if (j == kPoints - 1) ix.oat.high.push_back(y);
    }
    ix.oat.range.push_back(hi - lo);
  }
  ix.rms_standard_error = 0.01 / std::sqrt(3.0);
  ix.noise_floor = 2.0 * std::numbers::sqrt2 * ix.rms_standard_error;
  ix.below_noise = {false, false, true};
  s.outcome.indices = {ix};
}

// The table row of `parameter` in `md` (the line starting "| N | `parameter` |").
std::string TableRow(const std::string& md, const std::string& parameter) {
  std::istringstream in(md);
  for (std::string line; std::getline(in, line);) {
    const bool ranked = line.size() > 2 && line.rfind("| ", 0) == 0 && line[2] >= '0' && line[2] <= '9';
    if (ranked && line.find("| `" + parameter + "` |") != std::string::npos) {
      return line;
    }
  }
  return "";
}

void ExpectValidFigure(const fs::path& dir, const std::string& stem) {
  const fs::path png = dir / (stem + ".png"), svg = dir / (stem + ".svg");
  ASSERT_TRUE(fs::exists(png)) << png;
  ASSERT_TRUE(fs::exists(svg)) << svg;
  EXPECT_EQ(Head(png, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const test::Surface image = LoadPng(png);
  EXPECT_EQ(cairo_surface_status(image.get()), CAIRO_STATUS_SUCCESS);
  const std::string text = ReadAll(svg);
  EXPECT_EQ(text.rfind("<?xml", 0), 0u);
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
}

TEST(StudyReportTest, MorrisReportRanksParametersByMuStar) {
  Study s;
  MakeMorris(s);
  const std::string md = StudyReportMarkdown(s.outcome);
  const std::size_t first = md.find("| 1 | `b.beta` |");
  const std::size_t second = md.find("| 2 | `d.delta` |");
  const std::size_t third = md.find("| 3 | `a.alpha` |");
  const std::size_t fourth = md.find("| 4 | `c.gamma` |");
  ASSERT_NE(first, std::string::npos) << md;
  ASSERT_NE(second, std::string::npos) << md;
  ASSERT_NE(third, std::string::npos) << md;
  ASSERT_NE(fourth, std::string::npos) << md;
  EXPECT_LT(first, second);
  EXPECT_LT(second, third);
  EXPECT_LT(third, fourth);
  // The settings and the run counts are stated.
  EXPECT_NE(md.find("# Sensitivity study `morris-check`: Morris elementary effects"), std::string::npos);
  EXPECT_NE(md.find("r = 4 trajectories"), std::string::npos);
  EXPECT_NE(md.find("Δ = 0.6667"), std::string::npos);
  EXPECT_NE(md.find("20 points × 3 runs per point = 60 runs"), std::string::npos);
  EXPECT_NE(md.find("**Failed runs: 1 of 60**"), std::string::npos);
  EXPECT_NE(md.find("  - scenarios: `train-1`"), std::string::npos);
  // The plain-words reading: the dominant parameter, the directions.
  EXPECT_NE(md.find("`b.beta` changes `coverage_final` the most"), std::string::npos) << md;
  EXPECT_NE(md.find("rises with `a.alpha`"), std::string::npos) << md;
  EXPECT_NE(md.find("falls with `d.delta`"), std::string::npos) << md;
}

TEST(StudyReportTest, MorrisReportMarksTheEffectBelowTheNoiseFloorAndNoOther) {
  Study s;
  MakeMorris(s);
  const std::string md = StudyReportMarkdown(s.outcome);
  const std::string gamma = TableRow(md, "c.gamma");
  const std::string alpha = TableRow(md, "a.alpha");
  ASSERT_FALSE(gamma.empty()) << md;
  ASSERT_FALSE(alpha.empty()) << md;
  EXPECT_NE(gamma.find("yes †"), std::string::npos) << gamma;
  EXPECT_EQ(alpha.find("†"), std::string::npos) << alpha;
  EXPECT_NE(alpha.find("| no |"), std::string::npos) << alpha;
  // The footnote gives the floor and how it came about.
  EXPECT_NE(md.find("† Below the noise floor: μ* < 0.01"), std::string::npos) << md;
  EXPECT_NE(md.find("s_EE (√(2/π) + 2 √((1 − 2/π) / r)) = 0.01"), std::string::npos) << md;
  EXPECT_NE(md.find("The effect of `c.gamma` is below the noise floor"), std::string::npos) << md;
}

TEST(StudyReportTest, ReportWithoutReplicatesSaysTheNoiseFloorIsUnknown) {
  Study s;
  MakeSobol(s);
  const std::string md = StudyReportMarkdown(s.outcome);
  EXPECT_NE(md.find("No replicates: the noise floor is unknown"), std::string::npos) << md;
  EXPECT_EQ(md.find("below noise |"), std::string::npos);
  EXPECT_EQ(md.find("†"), std::string::npos);
  // Ranked by ST; S1 and ST with their intervals.
  EXPECT_LT(md.find("| 1 | `x1` |"), md.find("| 2 | `x2` |"));
  EXPECT_LT(md.find("| 2 | `x2` |"), md.find("| 3 | `x3` |"));
  EXPECT_NE(md.find("| 0.3139 ± 0.05 | 0.5576 ± 0.07 |"), std::string::npos) << md;
  EXPECT_NE(md.find("`x3` acts almost only through interactions"), std::string::npos) << md;
  EXPECT_NE(md.find("N = 64 base samples, the first 64 points"), std::string::npos) << md;
}

// Sobol on the Ishigami function from its own design at N base samples, as a study runs it.
void MakeIshigamiSobol(Study& s, int n) {
  MakeSobol(s);
  s.config.sobol.base_samples = n;
  s.config.bootstrap = {.resamples = 200, .confidence = 0.95};
  const Eigen::MatrixXd x = sensitivity::ToPhysical(s.outcome.factors, sensitivity::SaltelliSample(3, s.config.sobol));
  std::vector<double> y;
  for (Eigen::Index r = 0; r < x.rows(); ++r) y.push_back(sensitivity::Ishigami(x(r, 0), x(r, 1), x(r, 2)));
  FillRows(s.outcome, static_cast<int>(x.rows()), 0.0, kNaN);
  s.outcome.indices[0].sobol = sensitivity::AnalyzeSobol(3, y, s.config.bootstrap, 1);
}

// Issue 25: at small N the report said S1 "explains 1.233 of the variance". Every true
// index is a share of the variance, in [0, 1]; at N = 4 the Ishigami estimates are not (or
// their intervals are wider than +-0.1), at N = 4096 they lie within 0.02 of the analytic
// 0.3139, 0.4424, 0 and 0.5576, 0.4424, 0.2437.
TEST(StudyReportTest, SobolReportCallsEstimatesOutsideZeroOneOrWithWideIntervalsUnreliable) {
  Study small;
  MakeIshigamiSobol(small, 4);
  const sensitivity::SobolIndices& s = small.outcome.indices[0].sobol;
  bool outside_or_wide = false;
  for (std::size_t i = 0; i < 3; ++i) {
    for (const double v : {s.s1[i], s.st[i]}) outside_or_wide |= v < 0.0 || v > 1.0;
    for (const double c : {s.s1_conf[i], s.st_conf[i]}) outside_or_wide |= c > 0.1;
  }
  ASSERT_TRUE(outside_or_wide) << "N = 4 gave sound estimates: the test needs another N";
  const std::string md = StudyReportMarkdown(small.outcome);
  EXPECT_NE(md.find("**Unreliable at this N (4 base samples):**"), std::string::npos) << md;
  EXPECT_NE(md.find("a larger `sobol: {base_samples}`"), std::string::npos) << md;
  EXPECT_NE(md.find("16 or more"), std::string::npos) << md;

  Study large;
  MakeIshigamiSobol(large, 4096);
  const double s1[] = {0.3139, 0.4424, 0.0}, st[] = {0.5576, 0.4424, 0.2437};
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_NEAR(large.outcome.indices[0].sobol.s1[i], s1[i], 0.02);
    ASSERT_NEAR(large.outcome.indices[0].sobol.st[i], st[i], 0.02);
  }
  EXPECT_EQ(StudyReportMarkdown(large.outcome).find("Unreliable"), std::string::npos);

  // The issue's numbers: S1 = 1.233 is no share, whatever the sentence around it.
  Study issue;
  MakeSobol(issue);
  issue.outcome.indices[0].sobol.s1[0] = 1.233;
  issue.outcome.indices[0].sobol.st[0] = 1.3;
  const std::string text = StudyReportMarkdown(issue.outcome);
  EXPECT_EQ(text.find("explains 1.233"), std::string::npos) << text;
  EXPECT_NE(text.find("`x1` S1 = 1.233"), std::string::npos) << text;
  EXPECT_NE(text.find("Its S1 estimate, 1.233, is no share of the variance"), std::string::npos) << text;
}

TEST(StudyReportTest, OatReportGivesTheSweepEndsAndFlagsTheFlatParameter) {
  Study s;
  MakeOat(s);
  const std::string md = StudyReportMarkdown(s.outcome);
  EXPECT_LT(md.find("| 1 | `gains.c5` |"), md.find("| 2 | `airframe.battery.capacity_ah` |")) << md;
  EXPECT_NE(TableRow(md, "scenario.fire.wind_speed_mps").find("yes †"), std::string::npos) << md;
  EXPECT_EQ(TableRow(md, "gains.c5").find("†"), std::string::npos);
  EXPECT_NE(md.find("| 0.6 (at 0.5) | 0.8 (at 2) | 0.2 |"), std::string::npos) << md;
  EXPECT_NE(md.find("`coverage_final` rises with `gains.c5` and `airframe.battery.capacity_ah`"),
            std::string::npos)
      << md;
}

// The figures, then the report that links them (as workflow::WriteStudyOutputs does).
void WriteReportAndFigures(const fs::path& dir, const output::StudyOutcome& outcome) {
  fs::create_directories(dir);
  plot::RenderStudyFigures(dir, outcome);
  WriteStudyReport(dir, outcome);
}

TEST(StudyReportTest, WritesTheReportAndValidFiguresOfEveryMethod) {
  const TempDir tmp;
  Study morris, sobol, oat;
  MakeMorris(morris);
  MakeSobol(sobol);
  MakeOat(oat);
  const std::vector<std::pair<const Study*, std::string>> cases = {
      {&morris, "morris_coverage_final"}, {&sobol, "sobol_y"}, {&oat, "oat_coverage_final"}};
  for (const auto& [study, stem] : cases) {
    const fs::path dir = tmp.path() / stem;
    WriteReportAndFigures(dir, study->outcome);
    ASSERT_TRUE(fs::exists(dir / "report.md"));
    EXPECT_EQ(plot::StudyFigureStem(study->outcome, 0), stem);
    EXPECT_NE(ReadAll(dir / "report.md").find("](" + stem + ".png)"), std::string::npos);
    ExpectValidFigure(dir, stem);
  }
}

TEST(StudyReportTest, OutcomeWithoutConfigStillGivesReportAndFigures) {
  const TempDir tmp;
  Study s;
  MakeMorris(s);
  s.outcome.config = nullptr;  // the method is read from the filled indices
  EXPECT_NO_THROW(WriteReportAndFigures(tmp.path(), s.outcome));
  EXPECT_NE(ReadAll(tmp.path() / "report.md").find("Morris elementary effects"), std::string::npos);
  ExpectValidFigure(tmp.path(), "morris_coverage_final");
  EXPECT_THROW(plot::RenderMorrisFigure(s.outcome, 1, tmp.path() / "x.png", tmp.path() / "x.svg"), std::out_of_range);
}

TEST(StudyIndicesTest, NumbersKeepFourSignificantDigits) {
  EXPECT_EQ(output::FormatSignificant(0.313912), "0.3139");
  EXPECT_EQ(output::FormatSignificant(1234.56), "1235");
  EXPECT_EQ(output::FormatSignificant(123456.7), "123457");
  EXPECT_EQ(output::FormatSignificant(1.2e-5), "1.2e-5");
  EXPECT_EQ(output::FormatSignificant(0.0), "0");
  EXPECT_EQ(output::FormatSignificant(kNaN), "n/a");
  EXPECT_EQ(output::FileSafeName("coverage final/x"), "coverage_final_x");
}

TEST(StudyIndicesTest, FiguresLabelAParameterByTheLastPartOfItsPathUnlessTwoShareIt) {
  output::StudyOutcome o;
  o.factors = {{"airframe.body.dry_mass_kg", 1, 2}, {"gains.c5", 0, 1}, {"scenario.fire.seed_like", 0, 1},
               {"airframe.body.seed_like", 0, 1}};
  EXPECT_EQ(output::FigureName(o, 0), "dry_mass_kg");
  EXPECT_EQ(output::FigureName(o, 1), "c5");
  EXPECT_EQ(output::FigureName(o, 2), "scenario.fire.seed_like");
  EXPECT_EQ(output::FigureName(o, 3), "airframe.body.seed_like");
}

// Issue 25: an effect that is exactly zero was called "lost in the noise". y = 0.3 u_a +
// 0.001 u_b + 0.01 replicate-like wobble per row, and no u_c at all: every elementary effect
// of c is y(b) - y(a) with only c moved, the same value twice, so exactly 0; b's effect is
// small but not zero. The floor 0.01 lies above both.
TEST(StudyReportTest, AnExactlyZeroEffectIsNoEffectNotNoise) {
  Study s;
  MakeMorris(s);
  s.outcome.factors.resize(3);
  const Eigen::MatrixXd u = sensitivity::MorrisSample(3, s.config.morris, 7);
  std::vector<double> y;
  for (Eigen::Index r = 0; r < u.rows(); ++r) y.push_back(0.3 * u(r, 0) + 0.001 * u(r, 1));
  FillRows(s.outcome, static_cast<int>(u.rows()), 0.5, 0.01);
  output::StudyOutputIndices& ix = s.outcome.indices[0];
  ix.morris = sensitivity::AnalyzeMorris(u, y, {.resamples = 100, .confidence = 0.95}, 1);
  ASSERT_EQ(ix.morris.mu_star[2], 0.0);  // the fact the report must tell
  ASSERT_GT(ix.morris.mu_star[1], 0.0);
  ix.noise_floor = 0.01;
  ix.below_noise = {false, true, true};  // as the floor alone would say
  const std::string md = StudyReportMarkdown(s.outcome);
  EXPECT_TRUE(output::NoEffect(s.outcome, 0, 2));
  EXPECT_FALSE(output::BelowNoise(s.outcome, 0, 2));
  EXPECT_TRUE(output::BelowNoise(s.outcome, 0, 1));
  EXPECT_NE(md.find("`c.gamma` has no effect: `coverage_final` never changed when it moved"), std::string::npos) << md;
  EXPECT_NE(TableRow(md, "c.gamma").find("no effect ‡"), std::string::npos) << md;
  EXPECT_NE(TableRow(md, "b.beta").find("yes †"), std::string::npos) << md;
  EXPECT_NE(md.find("The effect of `b.beta` is below the noise floor"), std::string::npos) << md;
  EXPECT_EQ(md.find("`c.gamma` is below the noise floor"), std::string::npos) << md;
  EXPECT_EQ(md.find("`b.beta` and `c.gamma`"), std::string::npos) << md;
  // The figure draws it as its own kind of dot (a valid file).
  TempDir dir;
  WriteReportAndFigures(dir.path(), s.outcome);
  ExpectValidFigure(dir.path(), "morris_coverage_final");
}

}  // namespace
}  // namespace firetrack::report
