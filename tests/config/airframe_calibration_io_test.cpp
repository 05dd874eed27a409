// The airframe file's power, battery and calibration sections, and the writer that puts the
// calibrated values back into an airframe file (io/config_reader, io/airframe_writer).

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "config/airframe_writer.hpp"
#include "config/config_reader.hpp"

namespace firetrack::config {
namespace {

core::InputError AirframeError(const std::string& yaml) {
  try {
    ParseAirframe(yaml, "a.yaml");
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return core::InputError("", 0, "", "");
}

void ExpectAt(const core::InputError& e, int line, const std::string& key, const std::string& text) {
  EXPECT_EQ(e.file(), "a.yaml") << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << "'" << e.what() << "' lacks '" << text << "'";
}

const std::string kGood =
    "name: x\n"
    "power:\n"
    "  induced_power_factor: 0.2\n"
    "  profile_drag_coefficient: 0.01\n"
    "  solidity: 0.08\n"
    "  electrical_efficiency: 0.75\n"
    "  avionics_power_w: 7\n"
    "battery:\n"
    "  series_cells: 4\n"
    "  capacity_ah: 5.2\n"
    "  r0_ohm: 0.02\n"
    "  r1_ohm: 0\n"
    "  c1_f: 1000\n"
    "  cutoff_cell_v: 3.2\n"
    "  soc_floor: 0.1\n"
    "  initial_soc: 0.9\n"
    "  ocv_curve: [[0, 3.3], [0.5, 3.8], [1, 4.2]]\n"
    "calibration:\n"
    "  hover_target_w: 100\n"
    "  climb_target_w: 120\n"
    "  level_target_w: 80\n"
    "  climb_rate_mps: 1.5\n"
    "  level_speed_mps: 6\n"
    "  free: [body.mass_kg, rotors.radius_m]\n";

TEST(AirframeCalibrationIoTest, PowerBatteryAndCalibrationSectionsAreRead) {
  const sim::Airframe a = ParseAirframe(kGood, "a.yaml");
  EXPECT_EQ(a.power.induced_power_factor, 0.2);
  EXPECT_EQ(a.power.profile_drag_coefficient, 0.01);
  EXPECT_EQ(a.power.solidity, 0.08);
  EXPECT_EQ(a.power.electrical_efficiency, 0.75);
  EXPECT_EQ(a.power.avionics_power_w, 7.0);
  EXPECT_EQ(a.battery.series_cells, 4);
  EXPECT_EQ(a.battery.capacity_ah, 5.2);
  EXPECT_EQ(a.battery.r0_ohm, 0.02);
  EXPECT_EQ(a.battery.r1_ohm, 0.0);
  EXPECT_EQ(a.battery.c1_f, 1000.0);
  EXPECT_EQ(a.battery.cutoff_cell_v, 3.2);
  EXPECT_EQ(a.battery.soc_floor, 0.1);
  EXPECT_EQ(a.battery.initial_soc, 0.9);
  ASSERT_EQ(a.battery.ocv_curve.size(), 3u);
  EXPECT_EQ(a.battery.ocv_curve[1].soc, 0.5);
  EXPECT_EQ(a.battery.ocv_curve[1].cell_v, 3.8);
  EXPECT_EQ(a.calibration.hover_target_w, 100.0);
  EXPECT_EQ(a.calibration.climb_target_w, 120.0);
  EXPECT_EQ(a.calibration.level_target_w, 80.0);
  EXPECT_EQ(a.calibration.climb_rate_mps, 1.5);
  EXPECT_EQ(a.calibration.level_speed_mps, 6.0);
  EXPECT_EQ(a.calibration.free, (std::vector<std::string>{"body.mass_kg", "rotors.radius_m"}));
}

TEST(AirframeCalibrationIoTest, BadValuesNameLineAndKey) {
  ExpectAt(AirframeError("name: x\npower:\n  solidity: 0\n"), 3, "power.solidity", "[0.001, 1]");
  ExpectAt(AirframeError("name: x\npower:\n  electrical_efficiency: .nan\n"), 3, "power.electrical_efficiency",
           "finite");
  ExpectAt(AirframeError("name: x\npower:\n  efficiency: 0.8\n"), 3, "power.efficiency", "unknown key");
  ExpectAt(AirframeError("name: x\nbattery:\n  series_cells: 0\n"), 3, "battery.series_cells", "[1, 100]");
  ExpectAt(AirframeError("name: x\nbattery:\n  capacity_ah: -1\n"), 3, "battery.capacity_ah", "[0.001, 1000000]");
  ExpectAt(AirframeError("name: x\nbattery:\n  capacity_mah: 5000\n"), 3, "battery.capacity_mah", "unknown key");
  ExpectAt(AirframeError("name: x\nbattery:\n  initial_soc: .inf\n"), 3, "battery.initial_soc", "finite");
  ExpectAt(AirframeError("name: x\nbattery:\n  ocv_curve: [[0, 3.3], [0.5]]\n"), 3, "battery.ocv_curve[1]",
           "2 numbers");
  ExpectAt(AirframeError("name: x\ncalibration:\n  climb_rate_mps: 0\n"), 3, "calibration.climb_rate_mps",
           "[0.1, 10]");
  ExpectAt(AirframeError("name: x\ncalibration:\n  level_target_w: .nan\n"), 3, "calibration.level_target_w",
           "finite");
  ExpectAt(AirframeError("name: x\ncalibration:\n  free: [body.mass_kg, body.arm_length]\n"), 3,
           "calibration.free[1]", "unknown calibration parameter 'body.arm_length'");
  ExpectAt(AirframeError("name: x\ncalibration:\n  free: [body.mass_kg, battery.series_cells]\n"), 3,
           "calibration.free[1]", "'battery.series_cells' is not a real-valued key");
  ExpectAt(AirframeError("name: x\ncalibration:\n  free: [body.mass_kg, body.mass_kg]\n"), 3, "calibration.free[1]",
           "twice");
  ExpectAt(AirframeError("name: x\ncalibration:\n  target_w: 5\n"), 3, "calibration.target_w", "unknown key");
  ExpectAt(AirframeError("name: x\ncalibration:\n  free: [body.mass_kg, rotors.radius_m, body.drag_area_side_m2, "
                         "calibration.climb_rate_mps]\n"),
           3, "calibration.free", "0 to 3 entries");
  // A climb the controller's setpoint clamp would not let it fly.
  ExpectAt(AirframeError("name: x\ncontroller:\n  max_ascent_rate_mps: 2\ncalibration:\n  climb_rate_mps: 2.5\n"), 5,
           "calibration.climb_rate_mps", "controller.max_ascent_rate_mps");
}

TEST(AirframeCalibrationIoTest, OldCalibrationNamesAreErrorsThatNameTheNewPath) {
  // calibration.free lists key paths since the parameter tables; the four old names say
  // what they are now (no deprecation period).
  ExpectAt(AirframeError("name: x\ncalibration:\n  free: [mass_kg]\n"), 3, "calibration.free[0]",
           "'mass_kg' is now 'body.mass_kg'");
  ExpectAt(AirframeError("name: x\ncalibration:\n  free: [body.mass_kg, rotor_radius_m]\n"), 3, "calibration.free[1]",
           "'rotor_radius_m' is now 'rotors.radius_m'");
  ExpectAt(AirframeError("name: x\ncalibration:\n  free:\n    - drag_area_side_m2\n"), 4, "calibration.free[0]",
           "'drag_area_side_m2' is now 'body.drag_area_side_m2'");
  ExpectAt(AirframeError("name: x\ncalibration:\n  free: [climb_rate_mps]\n"), 3, "calibration.free[0]",
           "'climb_rate_mps' is now 'calibration.climb_rate_mps'");
}

TEST(AirframeCalibrationIoTest, TheBatteryValidatorsVerdictNamesTheKeyItObjectsTo) {
  // energy::BatteryParamsVerdict: soc_floor < initial_soc; an OCV table from 0 to 1,
  // rising; the message names the keys by their paths, the error the last given of them.
  ExpectAt(AirframeError("name: x\nbattery:\n  soc_floor: 0.5\n  initial_soc: 0.4\n"), 4, "battery.initial_soc",
           "need battery.soc_floor < battery.initial_soc, got 0.5 and 0.4");
  // The curve's own rules name the entry at fault and its line: the last entry (line 5)
  // that does not end at soc 1; entry 10 (line 14) that does not rise.
  ExpectAt(AirframeError("name: x\nbattery:\n  ocv_curve:\n    - [0, 3.3]\n    - [0.9, 4.2]\n"), 5,
           "battery.ocv_curve[1]", "must end at soc 1, got 0.9");
  ExpectAt(AirframeError("name: x\nbattery:\n  ocv_curve: [[0, 3.9], [1, 3.5]]\n"), 3, "battery.ocv_curve[1]",
           "cell_v must not decrease with soc, got 3.5 after 3.9");
  std::string curve = "name: x\nbattery:\n  ocv_curve:\n";
  for (int k = 0; k <= 11; ++k) {
    const double soc = k == 10 ? 0.8 : k / 11.0;  // entry 10 (0.8) falls below entry 9 (9/11 = 0.818)
    curve += "    - [" + (k == 11 ? std::string("1") : core::FormatNumber(soc)) + ", " + std::to_string(3 + k / 10) + "]\n";
  }
  ExpectAt(AirframeError(curve), 4 + 10, "battery.ocv_curve[10]", "soc must increase strictly");
}

const std::string kCommented =
    "# An airframe with comments.\n"
    "name: x\n"
    "body:\n"
    "  mass_kg: 1.9          # take-off mass\n"
    "  arm_length_m: 0.32    # hub distance\n"
    "rotors:\n"
    "  radius_m: 0.19  # 15-inch\n"
    "controller:\n"
    "  velocity_xy_p: 3.5\n";

TEST(AirframeWriterTest, FittedValuesReplaceOnlyTheirScalarsAndCommentsSurvive) {
  const std::string out = RewriteAirframeValues(
      kCommented, "a.yaml", {{"body.mass_kg", 1.8124882660196355}, {"rotors.radius_m", 0.185}}, "test run");
  EXPECT_EQ(out,
            "# calibrated by firetrack calibrate: test run\n"
            "# An airframe with comments.\n"
            "name: x\n"
            "body:\n"
            "  mass_kg: 1.8124882660196355 # take-off mass\n"
            "  arm_length_m: 0.32    # hub distance\n"
            "rotors:\n"
            "  radius_m: 0.185 # 15-inch\n"
            "controller:\n"
            "  velocity_xy_p: 3.5\n");
  const sim::Airframe a = ParseAirframe(out, "a.yaml");
  EXPECT_EQ(a.physics.mass_kg, 1.8124882660196355);  // the same bits: shortest round-trip text
  EXPECT_EQ(a.physics.rotor_radius_m, 0.185);
  EXPECT_EQ(a.physics.arm_length_m, 0.32);
}

TEST(AirframeWriterTest, MissingKeysAndSectionsAreAddedAndAnOldCalibrationLineIsReplaced) {
  const std::string once = RewriteAirframeValues(
      kCommented, "a.yaml", {{"body.drag_area_side_m2", 0.02}, {"calibration.climb_rate_mps", 2.09}}, "first");
  const std::string twice = RewriteAirframeValues(once, "a.yaml", {{"calibration.climb_rate_mps", 2.1}}, "second");
  EXPECT_EQ(twice.find("first"), std::string::npos) << twice;
  EXPECT_EQ(twice.rfind("# calibrated by firetrack calibrate: second\n", 0), 0u) << twice;
  const sim::Airframe a = ParseAirframe(twice, "a.yaml");
  EXPECT_EQ(a.physics.drag_area_side_m2, 0.02);
  EXPECT_EQ(a.calibration.climb_rate_mps, 2.1);
  EXPECT_EQ(a.physics.mass_kg, 1.9);
  EXPECT_NE(twice.find("  mass_kg: 1.9          # take-off mass\n"), std::string::npos) << twice;
}

TEST(AirframeWriterTest, AKeyThatIsNotAPlainNumberOrAFlowSectionIsAnInputError) {
  try {
    RewriteAirframeValues("name: x\nbody:\n  mass_kg: \"1.9\"\n", "a.yaml", {{"body.mass_kg", 2.0}}, "c");
    ADD_FAILURE() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.line(), 3) << e.what();
    EXPECT_EQ(e.key(), "body.mass_kg") << e.what();
  }
  EXPECT_THROW(RewriteAirframeValues("name: x\nbody: {arm_length_m: 0.32}\n", "a.yaml",
                                     {{"body.mass_kg", 2.0}}, "c"),
               core::InputError);
}

TEST(AirframeWriterTest, TheShippedAirframeRewrittenWithItsOwnValuesReadsBackTheSame) {
  const AirframeSource source = ReadAirframeSource("paper-quad");
  const sim::Airframe a = ParseAirframe(source.text, source.label);
  const std::string out = RewriteAirframeValues(
      source.text, source.label,
      {{"body.mass_kg", a.physics.mass_kg},
       {"body.drag_area_side_m2", a.physics.drag_area_side_m2},
       {"calibration.climb_rate_mps", a.calibration.climb_rate_mps}},
      "same values");
  const sim::Airframe b = ParseAirframe(out, "b.yaml");
  EXPECT_EQ(b.physics.mass_kg, a.physics.mass_kg);
  EXPECT_EQ(b.physics.drag_area_side_m2, a.physics.drag_area_side_m2);
  EXPECT_EQ(b.calibration.climb_rate_mps, a.calibration.climb_rate_mps);
  // Only the first line (the calibration comment) differs.
  EXPECT_EQ(out.substr(out.find('\n') + 1), source.text.substr(source.text.find('\n') + 1));
}

}  // namespace
}  // namespace firetrack::config
