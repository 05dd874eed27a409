// A study as `firetrack sensitivity` runs it (workflow/study.hpp), where only the workflow can
// tell: a checkpoint written before an output was renamed is refused with the reason.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "config/config_reader.hpp"
#include "core/error.hpp"
#include "output/evolution_output.hpp"
#include "sensitivity/study_session.hpp"
#include "sim/study.hpp"
#include "tests/test_support.hpp"
#include "workflow/study.hpp"
#include "workflow/study_design.hpp"

namespace firetrack::workflow {
namespace {

namespace fs = std::filesystem;

// Issue 25: the output max_tilt_rad (radians) became max_tilt_deg. A checkpoint of the old
// name holds radians: resumed as degrees its points would be 57 times too small, so it is
// refused, naming both names, before any run or file.
TEST(RunStudyTest, ACheckpointOfTheFormerTiltOutputIsRefusedNamingTheRename) {
  const config::StudyConfig c = config::ParseStudy(
      "name: tilt\nmethod: oat\nscenarios: [train-1]\ngains: hand-tuned\ndynamics: rigid-body\nuav_count: 1\n"
      "steps: 20\noutputs: [max_tilt_deg]\noat: {points: 2}\nparameters:\n"
      "  - {name: gains.c5, bounds: [0.5, 2]}\n",
      "tilt.yaml");
  const sim::StudyBase base = MakeBase(c);
  const Design design = MakeDesign(c, BaseValues(c, &base));
  ASSERT_EQ(sim::StudyOutputNames(base), std::vector<std::string>{"max_tilt_deg"});
  // The checkpoint an older build wrote: the same design under the output's former name.
  test::TempDir dir;
  const fs::path out = dir.path() / "out";
  fs::create_directories(out);
  output::FileCheckpoint store(out / "checkpoint.txt");
  sensitivity::StudySession old(Fingerprint(c, design, {"max_tilt_rad"}), design.run_rows, 1, 1);
  old.Run([](const std::vector<std::vector<double>>& rows) {
    return std::vector<sensitivity::RowOutputs>(rows.size(), {{0.2}, {std::numeric_limits<double>::quiet_NaN()}, 0});
  }, store);
  try {
    RunStudy(c, 1, true, out, "tilt", {});
    FAIL() << "resumed a checkpoint of max_tilt_rad";
  } catch (const core::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'max_tilt_deg' was 'max_tilt_rad'"), std::string::npos) << what;
    EXPECT_NE(what.find("start again without --resume"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(out / "report.md"));
}

}  // namespace
}  // namespace firetrack::workflow
