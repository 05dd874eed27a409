// `firetrack calibrate` end to end: a perturbed copy of the shipped airframe is calibrated
// back to the paper's powers; bad input exits with 2 and writes nothing.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "config/config_reader.hpp"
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

/// `text` with `line` added after the line starting with `key_prefix` ("  initial_soc:").
std::string WithLineAfter(std::string text, const std::string& key_prefix, const std::string& line) {
  const std::size_t at = text.find("\n" + key_prefix);
  EXPECT_NE(at, std::string::npos) << key_prefix;
  return text.insert(text.find('\n', at + 1) + 1, line + "\n");
}

// The 1 MJ pack of both shipped airframes at 175 Wh/kg: 1e6 J / 3600 s/h / 175 Wh/kg.
constexpr double kPackAt175_kg = 1e6 / 3600.0 / 175.0;

nlohmann::json ReadJson(const fs::path& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << path;
  return in ? nlohmann::json::parse(in) : nlohmann::json();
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
  EXPECT_EQ(j["mode"].get<std::string>(), "fit");
  // The calibrated airframe's pack: 1e6 J at the assumed 175 Wh/kg, 87 % of 1.82 kg.
  EXPECT_NEAR(j["pack"]["pack_mass_kg"].get<double>(), kPackAt175_kg, 1e-9);
  EXPECT_EQ(j["pack"]["take_off_mass_kg"].get<double>(), j["fitted"]["body.mass_kg"].get<double>());
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(o.output.find("warning: the pack alone is 87.1 % of the take-off mass"), std::string::npos) << o.output;

  // The written airframe holds the fitted values and the input's comments.
  const firetrack::sim::Airframe a = firetrack::config::ReadAirframe(out.string());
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

TEST_F(CalibrateCliTest, ACheckOfThePaperQuadReportsItsHeavyPackAndWarns) {
  const fs::path report = dir_ / "check" / "calibration.json";
  const RunOutcome o = Run("calibrate --check --airframe paper-quad --report " + report.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json j = ReadJson(report);
  EXPECT_EQ(j["mode"].get<std::string>(), "check");
  EXPECT_TRUE(j["airframe_out"].is_null());
  EXPECT_TRUE(j["parameters"].empty());
  EXPECT_EQ(j["flights"].get<int>(), 3);
  // No specific energy in the file: the default 175 Wh/kg; 1.587 kg of 1.822 kg.
  EXPECT_EQ(j["pack"]["specific_energy_wh_per_kg"].get<double>(), 175.0);
  EXPECT_TRUE(j["pack"]["specific_energy_assumed"].get<bool>());
  EXPECT_FALSE(j["pack"]["coupled"].get<bool>());
  EXPECT_NEAR(j["pack"]["stored_energy_j"].get<double>(), 1e6, 1e-6);
  EXPECT_NEAR(j["pack"]["pack_mass_kg"].get<double>(), kPackAt175_kg, 1e-9);
  EXPECT_NEAR(j["pack"]["take_off_mass_kg"].get<double>(), 1.8218856335, 1e-9);
  EXPECT_NEAR(j["pack"]["pack_share"].get<double>(), kPackAt175_kg / 1.8218856335, 1e-9);
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("more than 80 %"), std::string::npos) << j["warnings"];
  EXPECT_NE(o.output.find("= 1.587 kg, 87.1 % of the 1.822 kg take-off mass"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("warning: the pack alone is 87.1 %"), std::string::npos) << o.output;
  // The shipped airframe is calibrated: the check flies it at the targets.
  for (const auto& [regime, target] : {std::pair<std::string, double>{"hover", 138.24}, {"climb", 164.16},
                                       {"level", 109.44}}) {
    EXPECT_LT(std::abs(j["residuals"][regime].get<double>()), 1e-5) << regime;
    EXPECT_NE(o.output.find("  " + regime + ": "), std::string::npos) << o.output;
  }
}

TEST_F(CalibrateCliTest, ACheckWithoutReportWritesNothingAndTheFilesSpecificEnergySetsThePack) {
  // 200 Wh/kg in the file: 1e6 / 3600 / 200 = 1.389 kg, 76 % of 1.822 kg: no warning.
  const std::string text = WithLineAfter(ShippedText(), "  initial_soc:", "  specific_energy_wh_per_kg: 200");
  const fs::path in = firetrack::test::WriteFile(dir_ / "light.yaml", text);
  const RunOutcome o = Run("calibrate --check --airframe " + in.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  EXPECT_NE(o.output.find("at 200 Wh/kg = 1.389 kg, 76.2 % of the 1.822 kg take-off mass"), std::string::npos)
      << o.output;
  EXPECT_EQ(o.output.find("warning"), std::string::npos) << o.output;
  EXPECT_EQ(o.output.find("assumed"), std::string::npos) << o.output;
  std::size_t files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) files += e.path().filename() != "log.txt";
  EXPECT_EQ(files, 1u);  // light.yaml only
}

TEST_F(CalibrateCliTest, ACheckOfTheConsistentQuadReportsItsCoupledPackWithoutAWarning) {
  const fs::path report = dir_ / "calibration.json";
  const RunOutcome o = Run("calibrate --check --airframe consistent-quad --report " + report.string());
  ASSERT_EQ(o.exit_code, 0) << o.output;
  const nlohmann::json j = ReadJson(report);
  EXPECT_TRUE(j["pack"]["coupled"].get<bool>());
  EXPECT_FALSE(j["pack"]["specific_energy_assumed"].get<bool>());
  EXPECT_NEAR(j["pack"]["pack_mass_kg"].get<double>(), kPackAt175_kg, 1e-9);
  EXPECT_NEAR(j["pack"]["take_off_mass_kg"].get<double>(), 1.227 + kPackAt175_kg, 1e-9);  // the parts plus the pack
  EXPECT_TRUE(j["warnings"].empty());
  EXPECT_EQ(o.output.find("warning"), std::string::npos) << o.output;
  // Heavier than paper-quad, so every regime costs more than the paper's constants.
  for (const std::string regime : {"hover", "climb", "level"}) {
    EXPECT_GT(j["achieved_w"][regime].get<double>(), j["targets_w"][regime].get<double>()) << regime;
  }
  // It is not calibrated: nothing to fit.
  const RunOutcome fit = Run("calibrate --airframe consistent-quad --out " + (dir_ / "o.yaml").string());
  EXPECT_EQ(fit.exit_code, 2) << fit.output;
  EXPECT_NE(fit.output.find("calibrate --check"), std::string::npos) << fit.output;
}

}  // namespace
