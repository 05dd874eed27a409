// `firetrack calibrate` end to end: a perturbed copy of the shipped airframe is calibrated
// back to the paper's powers; bad input exits with 2 and writes nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "io/config_reader.hpp"
#include "tests/test_support.hpp"

namespace {

namespace fs = std::filesystem;
using firetrack::test::RunOutcome;

std::string ShippedText() {
  return firetrack::test::ReadAll(fs::path(FIRETRACK_SOURCE_DIR) / "models/airframes/paper-quad.yaml");
}

/// `text` with the value of the line starting with `key_prefix` ("  mass_kg:") replaced.
std::string WithValue(std::string text, const std::string& key_prefix, const std::string& value) {
  const std::size_t at = text.find("\n" + key_prefix);
  EXPECT_NE(at, std::string::npos) << key_prefix;
  const std::size_t start = at + 1 + key_prefix.size();
  const std::size_t end = text.find_first_of(" #\n", start + 1);
  return text.replace(start, end - start, " " + value);
}

class CalibrateCliTest : public ::testing::Test {
 protected:
  RunOutcome Run(const std::string& args) { return firetrack::test::RunFiretrack(args, dir_ / "log.txt"); }
  const firetrack::test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_F(CalibrateCliTest, APerturbedAirframeIsCalibratedBackToTheTargets) {
  std::string text = WithValue(ShippedText(), "  mass_kg:", "2.0");
  text = WithValue(text, "  radius_m:", "0.2");
  const fs::path in = firetrack::test::WriteFile(dir_ / "perturbed.yaml", text);
  const fs::path out = dir_ / "out" / "calibrated.yaml";
  const RunOutcome o = Run("calibrate --airframe " + in.string() + " --out " + out.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("flights iteration"), std::string::npos) << o.output;  // progress on stderr

  // calibration.json beside the airframe: achieved within 1 % of the targets (to 1e-5 in fact).
  std::ifstream report(dir_ / "out" / "calibration.json");
  ASSERT_TRUE(report) << o.output;
  const nlohmann::json j = nlohmann::json::parse(report);
  for (const auto& [regime, target] : {std::pair<std::string, double>{"hover", 138.24}, {"climb", 164.16},
                                       {"level", 109.44}}) {
    EXPECT_EQ(j["targets_w"][regime].get<double>(), target);
    EXPECT_NEAR(j["achieved_w"][regime].get<double>(), target, 0.01 * target) << regime;
    EXPECT_LT(std::abs(j["residuals"][regime].get<double>()), 1e-5) << regime;
  }
  EXPECT_EQ(j["physics_hz"].get<double>(), 400.0);
  EXPECT_EQ(j["parameters"][0]["before"].get<double>(), 2.0);
  EXPECT_GT(j["flights"].get<int>(), 3);

  // The written airframe holds the fitted values and the input's comments.
  const firetrack::sim::Airframe a = firetrack::io::ReadAirframe(out.string());
  EXPECT_EQ(a.physics.mass_kg, j["fitted"]["body.mass_kg"].get<double>());
  EXPECT_EQ(a.physics.rotor_radius_m, j["fitted"]["rotors.radius_m"].get<double>());
  EXPECT_EQ(a.calibration.climb_rate_mps, j["fitted"]["calibration.climb_rate_mps"].get<double>());
  const std::string written = firetrack::test::ReadAll(out);
  EXPECT_EQ(written.rfind("# calibrated by firetrack calibrate: body.mass_kg 2 -> ", 0), 0u) << written;
  EXPECT_NE(written.find("# propeller radius (15-inch from the start)"), std::string::npos);
}

TEST_F(CalibrateCliTest, ABadAirframeExitsWithTwoNamingFileLineAndKey) {
  const std::string text = WithValue(ShippedText(), "  solidity:", "-0.1");
  const fs::path in = firetrack::test::WriteFile(dir_ / "bad.yaml", text);
  const fs::path out = dir_ / "out" / "calibrated.yaml";
  const RunOutcome o = Run("calibrate --airframe " + in.string() + " --out " + out.string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find(in.string() + ":"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("power.solidity"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir_ / "out"));
}

TEST_F(CalibrateCliTest, OldKeyAndParameterNamesExitWithTwoNamingTheNewOnes) {
  std::string text = ShippedText();
  text.replace(text.find("  max_tilt_deg:"), std::string("  max_tilt_deg:").size(), "  tilt_max_deg:");
  const fs::path old_key = firetrack::test::WriteFile(dir_ / "old-key.yaml", text);
  RunOutcome o = Run("calibrate --airframe " + old_key.string() + " --out " + (dir_ / "o.yaml").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("key 'controller.tilt_max_deg': unknown key 'tilt_max_deg'; renamed 'max_tilt_deg'"),
            std::string::npos)
      << o.output;
  const fs::path old_free = firetrack::test::WriteFile(
      dir_ / "old-free.yaml", "name: x\ncalibration:\n  free: [mass_kg, rotor_radius_m, climb_rate_mps]\n");
  o = Run("calibrate --airframe " + old_free.string() + " --out " + (dir_ / "o.yaml").string());
  EXPECT_EQ(o.exit_code, 2) << o.output;
  EXPECT_NE(o.output.find("key 'calibration.free[0]': 'mass_kg' is now 'body.mass_kg'"), std::string::npos) << o.output;
  EXPECT_FALSE(fs::exists(dir_ / "o.yaml"));
}

TEST_F(CalibrateCliTest, NothingToFitAndAMissingOutAreBadUsage) {
  const fs::path in = firetrack::test::WriteFile(dir_ / "none.yaml", "name: x\ncalibration:\n  free: []\n");
  EXPECT_EQ(Run("calibrate --airframe " + in.string() + " --out " + (dir_ / "o.yaml").string()).exit_code, 2);
  EXPECT_EQ(Run("calibrate --airframe paper-quad").exit_code, 2);
  EXPECT_EQ(Run("calibrate --airframe no-such-quad --out " + (dir_ / "o.yaml").string()).exit_code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "o.yaml"));
}

}  // namespace
