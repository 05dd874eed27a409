// replay.html's data (docs/design.md section 18), decoded here by a base64 reader of the test's own
// and checked against the run it shows: the fire, the boundary, the UAVs and the metrics.
#include "replay/replay.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/replay/replay_page.hpp"

#include "config/config_reader.hpp"
#include "fire/landscape.hpp"
#include "replay/viewer_assets.hpp"
#include "sim/batch.hpp"
#include "sim/run_context.hpp"

namespace firetrack::replay {
namespace {

// RFC 4648 base64, written from the table in the RFC rather than from the code under test.
std::vector<unsigned char> DecodeBase64(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<unsigned char> out;
  unsigned buffer = 0;
  int bits = 0;
  for (const char c : text) {
    if (c == '=') break;
    const std::size_t v = alphabet.find(c);
    EXPECT_NE(v, std::string::npos) << "not base64: " << c;
    buffer = (buffer << 6) | static_cast<unsigned>(v);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((buffer >> bits) & 0xFF));
    }
  }
  return out;
}

template <class T>
std::vector<T> Decode(const nlohmann::json& field) {
  const std::vector<unsigned char> bytes = DecodeBase64(field.get<std::string>());
  EXPECT_EQ(bytes.size() % sizeof(T), 0u);
  std::vector<T> out(bytes.size() / sizeof(T));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
  return out;
}

// The data element of a page.
nlohmann::json PageData(const std::string& page) { return firetrack::test::ReplayPageData(page); }

// The cell sets of every kept boundary frame: keyframes whole, the others as the previous
// frame less its removed cells plus its added ones.
std::vector<std::set<std::uint32_t>> BoundaryFrames(const nlohmann::json& fire) {
  const nlohmann::json& b = fire["boundary"];
  const std::vector<std::uint32_t> counts = Decode<std::uint32_t>(b["counts"]);
  const std::vector<std::uint32_t> cells = Decode<std::uint32_t>(b["cells"]);
  const std::size_t every = b["keyframe_every"].get<std::size_t>();
  std::vector<std::set<std::uint32_t>> frames;
  std::size_t at = 0;
  for (std::size_t f = 0; 2 * f < counts.size(); ++f) {
    std::set<std::uint32_t> frame = f % every == 0 ? std::set<std::uint32_t>{} : frames.back();
    EXPECT_TRUE(f % every != 0 || counts[2 * f] == 0) << "a keyframe removes nothing";
    for (std::uint32_t r = 0; r < counts[2 * f]; ++r) EXPECT_EQ(frame.erase(cells.at(at++)), 1u);
    for (std::uint32_t a = 0; a < counts[2 * f + 1]; ++a) EXPECT_TRUE(frame.insert(cells.at(at++)).second);
    frames.push_back(std::move(frame));
  }
  EXPECT_EQ(at, cells.size());
  return frames;
}

// A quantised series: value = offset[c] + scale[c] x code, c = index % width, 65535 not finite.
std::vector<double> Dequantise(const nlohmann::json& q) {
  const std::vector<std::uint16_t> codes = Decode<std::uint16_t>(q["u16"]);
  const std::size_t width = q["width"].get<std::size_t>();
  std::vector<double> out(codes.size());
  for (std::size_t i = 0; i < codes.size(); ++i) {
    out[i] = codes[i] == 65535 ? std::nan("") : q["offset"][i % width].get<double>() + q["scale"][i % width].get<double>() * codes[i];
  }
  return out;
}

// The largest quantisation error a series can have: half a code step of its widest component.
double HalfStep(const nlohmann::json& q) {
  double s = 0.0;
  for (const auto& v : q["scale"]) s = std::max(s, v.get<double>());
  return 0.5 * s * (1.0 + 1e-9) + 1e-12;
}

class ReplayTest : public ::testing::Test {
 protected:
  // A short kinematic run of train-1 with 6 UAVs.
  void Fly(int steps, const std::string& name = "train-1") {
    sim::Scenario scenario = config::ReadScenario("train-1");
    scenario.name = name;
    scenario.steps = steps;
    scenario.fleet.uav_count = 6;
    job_.gains = config::ReadGains("hand-tuned");
    job_.record = {.trajectory = true, .tracks = true};
    job_.scenario = context_.AddScenario(scenario);
    result_ = sim::RunJob(context_, job_);
  }
  ReplaySource Source() const {
    return {context_.scenario(job_.scenario), context_.history(job_.scenario), result_.metrics, result_.trajectory};
  }

  sim::RunContext context_;
  sim::Job job_;
  sim::RunResult result_;
};

TEST_F(ReplayTest, CoverageRecomputedFromTheTrajectoryIsTheRunsOwn) {
  Fly(400);
  const nlohmann::json d = PageData(ReplayHtml(Source()));
  ASSERT_EQ(d["format"], 2);
  ASSERT_EQ(d["runs"].size(), 1u);
  const nlohmann::json& run = d["runs"][0];
  const std::vector<float> fc = Decode<float>(run["series"]["fc"]);
  ASSERT_EQ(fc.size(), 400u);
  double sum = 0.0;
  for (const float v : fc) sum += v;
  // Float32 keeps 24 bits: 6e-8 relative.
  EXPECT_NEAR(fc.back(), result_.metrics.coverage_final, 1e-7);
  EXPECT_EQ(ReplayFinalCoverage(Source()), ReplayCoverage(Source()).back());
  EXPECT_NEAR(sum / 400.0, result_.metrics.coverage_mean, 1e-6);
  EXPECT_EQ(d["title"], "train-1");
  EXPECT_EQ(run["steps"], 400);
  EXPECT_EQ(run["uav_count"], 6);
  EXPECT_EQ(run["field_mode"], "paper");
}

TEST_F(ReplayTest, BurntAreaAndBoundaryAreTheFiresOwn) {
  Fly(300);
  const ReplaySource source = Source();
  const nlohmann::json d = PageData(ReplayHtml(source, 7));
  ASSERT_EQ(d["fires"].size(), 1u);
  const nlohmann::json& fire = d["fires"][0];
  // A cell shows burnt at step K when first_burn <= K: at K = steps exactly the final map's cells.
  const std::vector<std::uint32_t> first = Decode<std::uint32_t>(fire["grid"]["first_burn"]);
  const std::vector<double>& values = source.history.final_map().values();
  ASSERT_EQ(first.size(), values.size());
  // The paper's fire has no cells that cannot burn, nor another ramp: neither key is written.
  EXPECT_FALSE(fire["grid"].contains("unburnable"));
  EXPECT_FALSE(fire["grid"].contains("burnt_label"));
  std::size_t burnt = 0;
  for (std::size_t c = 0; c < first.size(); ++c) {
    EXPECT_EQ(first[c] <= 300u, values[c] > 0.0) << "cell " << c;
    burnt += values[c] > 0.0 ? 1 : 0;
  }
  EXPECT_GT(burnt, 100u);
  // Frames at K = 1, 8, ..., 295 and the last step 300: 43 + 1; each rebuilt from its
  // keyframe and the changes after it is the cell set of B(K - 1).
  const std::vector<std::uint32_t> frames = Decode<std::uint32_t>(fire["boundary"]["frame_steps"]);
  ASSERT_EQ(frames.size(), 44u);
  EXPECT_EQ(frames[1], 8u);
  EXPECT_EQ(frames.back(), 300u);
  const std::vector<std::set<std::uint32_t>> shown = BoundaryFrames(fire);
  ASSERT_EQ(shown.size(), frames.size());
  const int nx = source.history.final_map().nx();
  for (std::size_t f = 0; f < frames.size(); ++f) {
    std::set<std::uint32_t> expected;
    for (const core::BoundaryPoint& p : source.history.Boundary(static_cast<int>(frames[f]) - 1)) {
      // Cell centres: (i + 0.5) x 5 m.
      expected.insert(static_cast<std::uint32_t>((p.y_m / 5.0 - 0.5) * nx + (p.x_m / 5.0 - 0.5)));
    }
    EXPECT_EQ(shown[f], expected) << "frame " << f << ", step " << frames[f];
    EXPECT_GT(expected.size(), 10u);
  }
}

TEST(FarsiteReplayTest, TheCellsThatCannotBurnAreTheLandscapesNonBurnableFuelsAndThePaperFireHasNone) {
  // The ridge's road and lake: a 5 m fire cell cannot burn exactly where the landscape cell
  // under its centre holds one of Scott and Burgan's non-burnable models NB1..NB9 (fuel numbers
  // 91..99, Scott and Burgan 2005, table 7) or no fuel; the ridge's grass, shrub and timber all
  // burn at its moistures. The page draws those cells grey and names its ramp by intensity.
  sim::RunContext context;
  sim::Scenario ridge = config::ReadScenario("ridge");
  ridge.steps = 20;
  ridge.fleet.uav_count = 3;
  sim::Job job;
  job.gains = config::ReadGains("hand-tuned");
  job.record = {.trajectory = true, .tracks = true};
  job.scenario = context.AddScenario(ridge);
  const sim::RunResult run = sim::RunJob(context, job);
  const sim::Scenario& s = context.scenario(job.scenario);
  const ReplaySource source{s, context.history(job.scenario), run.metrics, run.trajectory};
  const nlohmann::json fire = PageData(ReplayHtml(source, 1))["fires"][0];
  const std::vector<std::uint32_t> shown = Decode<std::uint32_t>(fire["grid"]["unburnable"]);
  const fire::Landscape& land = *s.fire.farsite.inputs.landscape;
  const fire::FireInfluenceMap& map = source.history.final_map();
  std::vector<std::uint32_t> expected;
  for (int iy = 0; iy < map.ny(); ++iy) {
    for (int ix = 0; ix < map.nx(); ++ix) {
      const core::Vec2 centre((ix + 0.5) * map.cell_m(), (iy + 0.5) * map.cell_m());
      const int fuel = land.fuel[land.grid.CellIndexAt(centre)];
      if (fuel == fire::Landscape::kNoFuel || (fuel >= 91 && fuel <= 99)) {
        expected.push_back(static_cast<std::uint32_t>(iy * map.nx() + ix));
      }
    }
  }
  // The lake alone is 320 m x 200 m: 64 x 40 cells of 5 m.
  EXPECT_GT(expected.size(), 64u * 40u);
  EXPECT_EQ(shown, expected);
  EXPECT_EQ(fire["grid"]["burnt_label"], "burnt (log fireline intensity)");
}

TEST_F(ReplayTest, UavSeriesAreTheTrajectorysToHalfAQuantisationStep) {
  Fly(120);
  const nlohmann::json d = PageData(ReplayHtml(Source()));
  const nlohmann::json& u = d["runs"][0]["uav"];
  const std::vector<double> p = Dequantise(u["p"]);
  const std::vector<double> sp = Dequantise(u["sp"]);
  const std::vector<double> soc = Dequantise(u["soc"]);
  ASSERT_EQ(p.size(), 3u * 120u * 6u);
  ASSERT_EQ(u["series_stride"], 1);
  // 16 bits over the data's own range: on a 2 km AOI half a step is under 1.6 cm.
  const double dp = HalfStep(u["p"]), dv = HalfStep(u["sp"]), ds = HalfStep(u["soc"]);
  EXPECT_LT(dp, 2000.0 / 65534.0);
  for (std::size_t r = 0; r < result_.trajectory.size(); ++r) {
    const sim::TrajectorySample& t = result_.trajectory[r];
    for (int a = 0; a < 3; ++a) {
      // ... plus the Float32 rounding the values get first (6e-8 relative).
      EXPECT_NEAR(p[3 * r + a], t.p_WB[a], dp + 6e-8 * std::abs(t.p_WB[a]));
      EXPECT_NEAR(sp[3 * r + a], t.v_sp_W[a], dv + 6e-8 * std::abs(t.v_sp_W[a]));
    }
    EXPECT_NEAR(soc[r], t.energy_j / result_.metrics.per_uav[t.uav].energy_initial_j, ds + 6e-8);
  }
  // A kinematic fleet flies its setpoint exactly (v = v_sp) and stays level: neither the
  // velocity nor the tilt is kept twice or at all, and an idealised run has one energy.
  EXPECT_TRUE(u["v"].is_null());
  EXPECT_TRUE(u["tilt_deg"].is_null());
  EXPECT_TRUE(d["runs"][0]["series"]["energy_idealised_j"].is_null());
  // Launch positions at the start altitude of the scenario.
  const std::vector<float> start = Decode<float>(u["start"]);
  ASSERT_EQ(start.size(), 18u);
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(start[3 * i + 2], context_.scenario(job_.scenario).fleet.start_altitude_m, 1e-4);
}

TEST_F(ReplayTest, PageIsSelfContainedAndItsSizeIsTheEstimatePlusThePageCode) {
  Fly(500);
  const ReplaySource source = Source();
  const std::string page = ReplayHtml(source, 1);
  for (const char* external : {"http://", "https://", "src=", "@import", "url("}) {
    EXPECT_EQ(page.find(external), std::string::npos) << external;
  }
  // The data are the estimate to within the JSON keys and numbers around them (< 4 KiB);
  // the rest is viewer/ as built in.
  std::size_t code = 0;
  for (const char* name : {"replay.html", "replay.css"}) code += ViewerFile(name)->size();
  for (const std::string_view name : ReplayScriptParts()) code += ViewerFile(name)->size();
  const double data = static_cast<double>(page.size()) - static_cast<double>(code);
  EXPECT_NEAR(data, static_cast<double>(ReplayDataBytes(source, 1)), 4096.0);
  // A coarser stride keeps fewer boundary points: the file shrinks by what the estimate says.
  const std::string coarse = ReplayHtml(source, 10);
  EXPECT_NEAR(static_cast<double>(page.size() - coarse.size()),
              static_cast<double>(ReplayDataBytes(source, 1) - ReplayDataBytes(source, 10)), 256.0);
}

TEST_F(ReplayTest, AScenarioNameCannotCloseTheDataElement) {
  Fly(20, "fire</script><script>alert(1)</script>");
  const std::string page = ReplayHtml(Source());
  // Every element is closed once: as many "</script>" as "<script" (the data's and the code's).
  std::size_t opens = 0, closes = 0;
  for (std::size_t at = page.find("<script"); at != std::string::npos; at = page.find("<script", at + 1)) ++opens;
  for (std::size_t at = page.find("</script>"); at != std::string::npos; at = page.find("</script>", at + 1)) ++closes;
  EXPECT_EQ(closes, opens);
  EXPECT_GE(opens, 2u);
  EXPECT_EQ(PageData(page)["title"], "fire</script><script>alert(1)</script>");
}

TEST_F(ReplayTest, TheAutomaticStrideKeepsEveryStepAndTheChangesAreFewerThanThePoints) {
  Fly(300);
  const ReplaySource source = Source();
  EXPECT_EQ(AutomaticReplayStride(source), 1);
  EXPECT_LE(ReplayDataBytes(source, 1), kReplayDataBudgetBytes);
  // Kept as changes, every step's boundary costs less than a tenth of its points.
  std::size_t points = 0;
  for (int k = 0; k < 300; ++k) points += source.history.Boundary(k).size();
  EXPECT_LT(static_cast<double>(ReplayBoundaryBytes(source, 1)), 0.1 * 4.0 / 3.0 * 4.0 * static_cast<double>(points));
}

TEST_F(ReplayTest, ATrajectoryThatIsNotTheRunsIsRefused) {
  Fly(50);
  sim::RunResult cut = result_;
  cut.trajectory.pop_back();
  const ReplaySource source{context_.scenario(job_.scenario), context_.history(job_.scenario), cut.metrics, cut.trajectory};
  EXPECT_THROW(ReplayHtml(source), std::invalid_argument);
  EXPECT_THROW(ReplayHtml(Source(), -1), std::invalid_argument);
  EXPECT_THROW(ReplayHtml(std::span<const ReplaySource>()), std::invalid_argument);
}

TEST_F(ReplayTest, AComparisonSharesOneFireAndKeepsEachRunsOwnSeries) {
  Fly(200);
  const sim::RunResult first = result_;
  // A second run of the same fire with other gains: the UAVs differ, the fire does not.
  sim::Job other = job_;
  other.gains = config::ReadGains("paper-balanced");
  const sim::RunResult second = sim::RunJob(context_, other);
  const sim::Scenario& scenario = context_.scenario(job_.scenario);
  const fire::FireHistory& history = context_.history(job_.scenario);
  std::vector<ReplaySource> runs{{scenario, history, first.metrics, first.trajectory},
                                 {scenario, history, second.metrics, second.trajectory}};
  runs[0].name = "hand";
  runs[1].name = "paper";
  runs[1].gains = "paper-balanced";
  const nlohmann::json d = PageData(ReplayHtml(runs));
  EXPECT_EQ(d["title"], "hand vs paper");
  ASSERT_EQ(d["fires"].size(), 1u);
  ASSERT_EQ(d["runs"].size(), 2u);
  EXPECT_EQ(d["runs"][1]["fire"], 0);
  EXPECT_EQ(d["runs"][1]["gains"], "paper-balanced");
  for (std::size_t r = 0; r < 2; ++r) {
    const sim::RunResult& result = r == 0 ? first : second;
    const std::vector<float> fc = Decode<float>(d["runs"][r]["series"]["fc"]);
    EXPECT_NEAR(fc.back(), result.metrics.coverage_final, 1e-7) << "run " << r;
    const std::vector<double> p = Dequantise(d["runs"][r]["uav"]["p"]);
    const double dp = HalfStep(d["runs"][r]["uav"]["p"]);
    for (std::size_t i = 0; i < result.trajectory.size(); i += 97) {
      EXPECT_NEAR(p[3 * i], result.trajectory[i].p_WB.x(), dp + 6e-8 * result.trajectory[i].p_WB.x());
    }
  }
  // The shared fire is stored once: the pair costs one fire less than two pages.
  const std::size_t fire_bytes = ReplayDataBytes(runs[0], 1) + ReplayDataBytes(runs[1], 1) - ReplayDataBytes(runs, {1, 1});
  EXPECT_EQ(fire_bytes, 2 * ((4 * history.first_burn_step().size() + 2) / 3 * 4) + ReplayBoundaryBytes(runs[0], 1));
}

TEST_F(ReplayTest, RunsOfDifferentFiresEachKeepTheirOwn) {
  Fly(100);
  const sim::RunResult first = result_;
  const std::size_t a = job_.scenario;
  Fly(100, "train-1 again");
  sim::Scenario other = config::ReadScenario("train-2");
  other.steps = 100;
  other.fleet.uav_count = 6;
  sim::Job job = job_;
  job.scenario = context_.AddScenario(other);
  const sim::RunResult second = sim::RunJob(context_, job);
  std::vector<ReplaySource> runs{{context_.scenario(a), context_.history(a), first.metrics, first.trajectory},
                                 {context_.scenario(job.scenario), context_.history(job.scenario), second.metrics, second.trajectory}};
  const nlohmann::json d = PageData(ReplayHtml(runs));
  ASSERT_EQ(d["fires"].size(), 2u);
  EXPECT_EQ(d["fires"][1]["scenario"], "train-2");
  EXPECT_EQ(d["runs"][1]["fire"], 1);
}

TEST_F(ReplayTest, TheSeriesStrideKeepsEverySthRowOfTheUavSeries) {
  // The rule on its sizes alone: at series stride s the kept rows are ceil(steps / s) x n.
  Fly(300);
  const ReplaySource source = Source();
  const std::span<const ReplaySource> one(&source, 1);
  EXPECT_EQ(AutomaticStrides(one).series, 1);
  const std::size_t at1 = ReplayDataBytes(one, {1, 1}), at2 = ReplayDataBytes(one, {1, 2});
  // sp (3), power and soc as 16-bit codes, base64: 4/3 x 2 bytes x 5 values x 1800 rows, halved.
  EXPECT_NEAR(static_cast<double>(at1 - at2), 4.0 / 3.0 * 2.0 * 5.0 * 900.0, 16.0);
}

TEST(DistinctRunNamesTest, TakesAsManyTrailingComponentsAsMakeTheNamesDiffer) {
  const std::vector<std::filesystem::path> a{"out/a/run", "out/b/run"};
  EXPECT_EQ(DistinctRunNames(a), (std::vector<std::string>{"a/run", "b/run"}));
  const std::vector<std::filesystem::path> b{"x/kinematic/", "y/rigid"};
  EXPECT_EQ(DistinctRunNames(b), (std::vector<std::string>{"kinematic", "rigid"}));
  const std::vector<std::filesystem::path> c{"/tmp/same", "/tmp/same"};
  EXPECT_EQ(DistinctRunNames(c), (std::vector<std::string>{"tmp/same", "tmp/same"}));
}

}  // namespace
}  // namespace firetrack::replay
