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
std::vector<std::set<std::uint32_t>> BoundaryFrames(const nlohmann::json& d) {
  const std::vector<std::uint32_t> counts = Decode<std::uint32_t>(d["boundary"]["counts"]);
  const std::vector<std::uint32_t> cells = Decode<std::uint32_t>(d["boundary"]["cells"]);
  const std::size_t every = d["boundary"]["keyframe_every"].get<std::size_t>();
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
  const std::vector<float> fc = Decode<float>(d["series"]["fc"]);
  ASSERT_EQ(fc.size(), 400u);
  double sum = 0.0;
  for (const float v : fc) sum += v;
  // Float32 keeps 24 bits: 6e-8 relative.
  EXPECT_NEAR(fc.back(), result_.metrics.coverage_final, 1e-7);
  EXPECT_EQ(ReplayFinalCoverage(Source()), ReplayCoverage(Source()).back());
  EXPECT_NEAR(sum / 400.0, result_.metrics.coverage_mean, 1e-6);
  EXPECT_EQ(d["title"], "train-1");
  EXPECT_EQ(d["steps"], 400);
  EXPECT_EQ(d["uav_count"], 6);
}

TEST_F(ReplayTest, BurntAreaAndBoundaryAreTheFiresOwn) {
  Fly(300);
  const ReplaySource source = Source();
  const nlohmann::json d = PageData(ReplayHtml(source, 7));
  // A cell shows burnt at step K when first_burn <= K: at K = steps exactly the final map's cells.
  const std::vector<std::uint32_t> first = Decode<std::uint32_t>(d["grid"]["first_burn"]);
  const std::vector<double>& values = source.history.final_map().values();
  ASSERT_EQ(first.size(), values.size());
  std::size_t burnt = 0;
  for (std::size_t c = 0; c < first.size(); ++c) {
    EXPECT_EQ(first[c] <= 300u, values[c] > 0.0) << "cell " << c;
    burnt += values[c] > 0.0 ? 1 : 0;
  }
  EXPECT_GT(burnt, 100u);
  // Frames at K = 1, 8, ..., 295 and the last step 300: 43 + 1; each rebuilt from its
  // keyframe and the changes after it is the cell set of B(K - 1).
  const std::vector<std::uint32_t> frames = Decode<std::uint32_t>(d["boundary"]["frame_steps"]);
  ASSERT_EQ(frames.size(), 44u);
  EXPECT_EQ(frames[1], 8u);
  EXPECT_EQ(frames.back(), 300u);
  const std::vector<std::set<std::uint32_t>> shown = BoundaryFrames(d);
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

TEST_F(ReplayTest, UavSeriesAreTheTrajectorysAtFloatPrecision) {
  Fly(120);
  const nlohmann::json d = PageData(ReplayHtml(Source()));
  const std::vector<float> p = Decode<float>(d["uav"]["p"]);
  const std::vector<float> speed = Decode<float>(d["uav"]["speed_mps"]);
  const std::vector<float> soc = Decode<float>(d["uav"]["soc"]);
  ASSERT_EQ(p.size(), 3u * 120u * 6u);
  for (std::size_t r = 0; r < result_.trajectory.size(); ++r) {
    const sim::TrajectorySample& t = result_.trajectory[r];
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(p[3 * r + a], t.p_WB[a], 1e-7 * std::abs(t.p_WB[a]) + 1e-12);
    EXPECT_NEAR(speed[r], t.v_WB.norm(), 1e-6 * t.v_WB.norm() + 1e-12);
    EXPECT_NEAR(soc[r], t.energy_j / result_.metrics.per_uav[t.uav].energy_initial_j, 1e-6);
  }
  EXPECT_TRUE(d["uav"]["tilt_deg"].is_null());  // a kinematic fleet stays level: not kept
  EXPECT_TRUE(d["series"]["energy_idealised_j"].is_null());  // idealised run: one energy only
  // Launch positions at the start altitude of the scenario.
  const std::vector<float> start = Decode<float>(d["uav"]["start"]);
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
}

}  // namespace
}  // namespace firetrack::replay
