// Study files (docs/design.md section 17): a good file reads into its struct, and every kind of bad
// file is refused with the file, the line and the key at fault, before anything runs.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "config/config_reader.hpp"
#include "config/embedded_models.hpp"
#include "tests/config/input_error_support.hpp"

namespace firetrack::config {
namespace {

using reader_test::CatchInputError;
using reader_test::ExpectAt;

core::InputError StudyError(const std::string& yaml) {
  return CatchInputError([&] { ParseStudy(yaml, "st.yaml"); });
}

// Lines 1-4 of every case; line 5 onwards is the case's own.
const std::string kHead = "name: t\nmethod: morris\noutputs: [coverage_final]\nscenarios: [train-1]\n";
std::string WithParameter(const std::string& name, const std::string& bounds, const std::string& scale = "") {
  return kHead + "parameters:\n  - name: " + name + "\n    bounds: " + bounds + "\n" +
         (scale.empty() ? "" : "    scale: " + scale + "\n");
}

TEST(StudyReaderTest, AGoodStudyReadsEveryKey) {
  const StudyConfig s = ParseStudy(kHead +
                                       "gains: hand-tuned\nuav_count: 8\nsteps: 100\nreplicates: 3\nseed: 7\n"
                                       "morris: {trajectories: 5, levels: 6}\nbootstrap: {resamples: 200, confidence: 0.9}\n"
                                       "parameters:\n"
                                       "  - {name: gains.c5, bounds: [0.05, 5], scale: log}\n"
                                       "  - {name: scenario.fire.wind_speed_mps, bounds: [0, 10]}\n",
                                   "st.yaml");
  EXPECT_EQ(s.method, StudyMethod::kMorris);
  EXPECT_EQ(s.uav_count, 8);
  EXPECT_EQ(s.steps, 100);
  EXPECT_EQ(s.replicates, 3);
  EXPECT_EQ(s.seed, 7u);
  EXPECT_EQ(s.morris.trajectories, 5);
  EXPECT_EQ(s.morris.levels, 6);
  EXPECT_EQ(s.bootstrap.resamples, 200);
  ASSERT_EQ(s.parameters.size(), 2u);
  EXPECT_EQ(s.parameters[0].factor.name, "gains.c5");
  EXPECT_EQ(s.parameters[0].factor.scale, sensitivity::Scale::kLog);
  EXPECT_EQ(s.parameters[0].line, 13);
  EXPECT_EQ(s.parameters[1].factor.hi, 10.0);
  EXPECT_FALSE(s.parameters[1].integer);
}

TEST(StudyReaderTest, DynamicsTakesOneModelOrBoth) {
  const StudyConfig one = ParseStudy(WithParameter("gains.c5", "[0, 1]") + "dynamics: rigid-body\n", "st.yaml");
  EXPECT_EQ(one.dynamics, std::vector<sim::Dynamics>{sim::Dynamics::kRigidBody});
  const StudyConfig both =
      ParseStudy(WithParameter("gains.c5", "[0, 1]") + "dynamics: [kinematic, rigid-body]\n", "st.yaml");
  EXPECT_EQ(both.dynamics.size(), 2u);
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]") + "dynamics: [kinematic, kinematic]\n"), "st.yaml", 8,
           "dynamics[1]", "listed twice");
}

TEST(StudyReaderTest, AParameterOutsideItsKeysRangeIsRefusedAtItsBounds) {
  // fire.wind_speed_mps takes [0, 30] (docs/configuration.md).
  ExpectAt(StudyError(WithParameter("scenario.fire.wind_speed_mps", "[0, 40]")), "st.yaml", 7, "parameters[0].bounds",
           "leave the range of scenario.fire.wind_speed_mps, [0, 30]");
  // Genes: c in [-5e5, 5e5], e in [-2, 2].
  ExpectAt(StudyError(WithParameter("gains.e2", "[-3, 0]")), "st.yaml", 7, "parameters[0].bounds", "[-2, 2]");
  ExpectAt(StudyError(WithParameter("airframe.body.drag_area_side_m2", "[-1, 0.1]")), "st.yaml", 7,
           "parameters[0].bounds", "leave the range");
}

TEST(StudyReaderTest, BadParameterNamesAreRefusedAtTheirName) {
  ExpectAt(StudyError(WithParameter("scenario.fire.windspeed", "[0, 1]")), "st.yaml", 6, "parameters[0].name",
           "no scenario key");
  ExpectAt(StudyError(WithParameter("gains.c11", "[0, 1]")), "st.yaml", 6, "parameters[0].name", "names no gene");
  ExpectAt(StudyError(WithParameter("fire.wind_speed_mps", "[0, 1]")), "st.yaml", 6, "parameters[0].name",
           "is no parameter path");
  ExpectAt(StudyError(WithParameter("scenario.control.boundary_target", "[0, 1]")), "st.yaml", 6,
           "parameters[0].name", "is a choice");
  ExpectAt(StudyError(WithParameter("scenario.seed", "[0, 1]")), "st.yaml", 6, "parameters[0].name", "is a seed");
  ExpectAt(StudyError(WithParameter("airframe.controller.rate_p", "[1, 2]")), "st.yaml", 6, "parameters[0].name",
           "name one element");
}

TEST(StudyReaderTest, BoundsMustBeOrderedFiniteAndPositiveOnALogScale) {
  ExpectAt(StudyError(WithParameter("gains.c5", "[1, 1]")), "st.yaml", 7, "parameters[0].bounds", "lo < hi");
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]", "log")), "st.yaml", 7, "parameters[0].bounds",
           "log scale needs bounds above 0");
  ExpectAt(StudyError(WithParameter("gains.c5", "[.nan, 1]")), "st.yaml", 7, "parameters[0].bounds[0]", "finite");
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]", "cubic")), "st.yaml", 8, "parameters[0].scale", "linear");
}

TEST(StudyReaderTest, AParameterListedTwiceIsRefused) {
  const std::string twice = kHead + "parameters:\n  - {name: gains.c5, bounds: [0, 1]}\n  - {name: gains.c5, bounds: [0, 2]}\n";
  ExpectAt(StudyError(twice), "st.yaml", 7, "parameters[1]", "listed twice");
}

TEST(StudyReaderTest, ChecksBetweenKeysNameTheKeyGivenLast) {
  // An integer key only in OAT.
  ExpectAt(StudyError(WithParameter("scenario.fleet.uav_count", "[4, 20]")), "st.yaml", 6, "parameters",
           "only method oat");
  // An odd level count; second-order indices.
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]") + "morris: {levels: 5}\n"), "st.yaml", 8, "morris.levels",
           "must be even");
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]") + "sobol: {second_order: true}\n"), "st.yaml", 8,
           "sobol.second_order", "not computed");
  // Physical energy needs rigid-body dynamics; its metric needs physical energy.
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]") + "energy: physical\n"), "st.yaml", 8, "energy",
           "needs rigid-body");
  const std::string physical_output =
      "name: t\nmethod: morris\noutputs: [energy_remaining_physical]\nparameters:\n  - {name: gains.c5, bounds: [0, 1]}\n";
  ExpectAt(StudyError(physical_output), "st.yaml", 3, "outputs", "needs energy: physical");
}

TEST(StudyReaderTest, UnknownOutputsKeysAndMethodsAreRefused) {
  ExpectAt(StudyError("name: t\nmethod: morris\noutputs: [coverage]\nparameters: [{name: gains.c5, bounds: [0, 1]}]\n"),
           "st.yaml", 3, "outputs[0]", "unknown output 'coverage'");
  // Renamed (issue 25): the message names the new output and its unit.
  ExpectAt(StudyError("name: t\nmethod: morris\noutputs: [max_tilt_rad]\nparameters: [{name: gains.c5, bounds: [0, 1]}]\n"),
           "st.yaml", 3, "outputs[0]", "output 'max_tilt_rad' is now 'max_tilt_deg' (in degrees");
  ExpectAt(StudyError("name: t\nmethod: fast\noutputs: [coverage_final]\n"), "st.yaml", 2, "method", "morris");
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]") + "trajectories: 4\n"), "st.yaml", 8, "trajectories",
           "unknown key");
  ExpectAt(StudyError("name: t\nmethod: morris\nparameters: [{name: gains.c5, bounds: [0, 1]}]\n"), "st.yaml", 1,
           "outputs", "required");
}

TEST(StudyReaderTest, TheIshigamiModelTakesX1ToX3AndTheOutputY) {
  const std::string ishigami =
      "name: i\nmethod: sobol\nmodel: ishigami\noutputs: [y]\nparameters:\n"
      "  - {name: x1, bounds: [-3.141592653589793, 3.141592653589793]}\n"
      "  - {name: x2, bounds: [-3.141592653589793, 3.141592653589793]}\n";
  ExpectAt(StudyError(ishigami), "st.yaml", 6, "parameters", "x1, x2, x3");
  const StudyConfig ok = ParseStudy(ishigami + "  - {name: x3, bounds: [-3.141592653589793, 3.141592653589793]}\n", "st.yaml");
  EXPECT_EQ(ok.model, StudyModel::kIshigami);
  ExpectAt(StudyError(WithParameter("x1", "[0, 1]")), "st.yaml", 6, "parameters", "factor of model ishigami");
}

TEST(StudyReaderTest, FilesTheStudyNamesAreReadUpFront) {
  ExpectAt(StudyError("name: t\nmethod: morris\noutputs: [coverage_final]\nscenarios: [train-1, nowhere/s.yaml]\n"
                      "parameters: [{name: gains.c5, bounds: [0, 1]}]\n"),
           "st.yaml", 4, "scenarios[1]", "the scenario it names cannot be used");
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]") + "gains: no-such-gains\n"), "st.yaml", 8, "gains",
           "the gains file it names cannot be used");
  ExpectAt(StudyError(WithParameter("gains.c5", "[0, 1]") + "airframe: no-such-quad\n"), "st.yaml", 8, "airframe",
           "the airframe it names cannot be used");
}

TEST(StudyReaderTest, EveryShippedStudyReads) {
  const std::vector<std::string> names = EmbeddedNames("models/studies");
  EXPECT_GE(names.size(), 3u);
  for (const std::string& name : names) {
    const StudyConfig s = ReadStudy(name);
    EXPECT_EQ(s.name, name) << "the study's name is its file's";
    EXPECT_FALSE(s.parameters.empty()) << name;
  }
}

}  // namespace
}  // namespace firetrack::config
