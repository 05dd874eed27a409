// Scenarios with fire.model farsite (config/farsite_inputs.cpp, docs/landscapes.md): the rasters
// resolve beside the scenario (embedded for the embedded ridge), and every refusal the issue
// lists names its file and key before any run; a WindNinja wind pair becomes the landscape's
// gridded wind in W's convention.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>

#include "config/config_reader.hpp"
#include "fire/farsite_fire.hpp"
#include "fire/landscape.hpp"
#include "tests/config/input_error_support.hpp"
#include "tests/test_support.hpp"

namespace firetrack::config {
namespace {

using reader_test::CatchInputError;
using reader_test::ExpectAt;

// A 4 x 4 grid of 500 m cells over the default 2000 m AOI; `hole` puts no data in the cell
// holding (1250, 1250) m (the second text row, the third column).
std::string Grid(const std::string& value, bool hole = false) {
  std::string text = "ncols 4\nnrows 4\nxllcorner 0\nyllcorner 0\ncellsize 500\nNODATA_value -9999\n";
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) {
      text += (hole && row == 1 && col == 2) ? "-9999" : value;
      text += col < 3 ? " " : "\n";
    }
  }
  return text;
}

class FarsiteScenarioTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::filesystem::create_directories(dir_.path() / "land");
    test::WriteFile(dir_.path() / "land" / "z.asc", Grid("700"));
    test::WriteFile(dir_.path() / "land" / "f.asc", Grid("102"));
  }
  std::string Write(const std::string& fire_keys) {
    const std::string path = (dir_.path() / "s.yaml").string();
    test::WriteFile(path, "name: s\nfire:\n  model: farsite\n" + fire_keys);
    return path;
  }
  std::string Path(const std::string& relative) const { return (dir_.path() / relative).string(); }
  test::TempDir dir_;
};

constexpr const char* kLandscape = "  landscape:\n    elevation: land/z.asc\n    fuel: land/f.asc\n";

TEST_F(FarsiteScenarioTest, RastersResolveBesideTheScenarioFile) {
  const sim::Scenario s = ReadScenario(Write(kLandscape));
  ASSERT_TRUE(s.fire.farsite.inputs.landscape);
  const fire::Landscape& l = *s.fire.farsite.inputs.landscape;
  EXPECT_EQ(l.grid.nx, 4);
  EXPECT_EQ(l.fuel[5], 102);
  EXPECT_EQ(l.elevation_m[5], 700.0F);
}

TEST_F(FarsiteScenarioTest, TheEmbeddedRidgeReadsItsEmbeddedRasters) {
  const sim::Scenario s = ReadScenario("ridge");
  ASSERT_EQ(s.fire.model, fire::FireModel::kFarsite);
  const fire::Landscape& l = *s.fire.farsite.inputs.landscape;
  EXPECT_EQ(l.grid.nx, 100);
  EXPECT_DOUBLE_EQ(l.grid.cell_m, 20.0);
  // scripts/make_ridge_landscape.py: grass at the ignition, the lake at (1350, 650) m.
  EXPECT_EQ(l.fuel[l.grid.CellIndexAt({500.0, 500.0})], 102);
  EXPECT_EQ(l.fuel[l.grid.CellIndexAt({1350.0, 650.0})], 98);
}

TEST_F(FarsiteScenarioTest, TheEmbeddedRidgeUnderAGriddedWindReadsItsCoarserEmbeddedWindPair) {
  const sim::Scenario s = ReadScenario("ridge-gridded-wind");
  const fire::Landscape& l = *s.fire.farsite.inputs.landscape;
  ASSERT_EQ(l.wind.size(), l.grid.cells());
  // 100 m wind cells over 20 m landscape cells: the 5 x 5 block of landscape cells
  // (70..74, 70..74) on the crest holds wind cell (14, 14)'s wind; column 75 the next one's
  // (9.60 and 9.18 m/s in the file; GDAL reads an ESRI ASCII grid as Float32: 1e-6 m/s).
  const fire::OpenWind& w = l.wind[l.grid.Index(70, 70)];
  for (int iy = 70; iy < 75; ++iy) {
    for (int ix = 70; ix < 75; ++ix) {
      EXPECT_EQ(l.wind[l.grid.Index(ix, iy)].speed_mps, w.speed_mps);
      EXPECT_EQ(l.wind[l.grid.Index(ix, iy)].direction_rad, w.direction_rad);
    }
  }
  EXPECT_NEAR(w.speed_mps, 9.6, 1e-6);
  EXPECT_NEAR(l.wind[l.grid.Index(75, 70)].speed_mps, 9.18, 1e-6);
  // scripts/make_ridge_landscape.py: the inflow, 6 m/s from 225 deg (towards 45 deg), in the
  // south-west corner (its terms there below 0.005 m/s and 0.05 deg, the files' last digits).
  const fire::OpenWind& inflow = l.wind[l.grid.CellIndexAt({50.0, 50.0})];
  EXPECT_NEAR(inflow.speed_mps, 6.0, 0.005);
  EXPECT_NEAR(inflow.direction_rad, std::numbers::pi / 4.0, 0.1 * std::numbers::pi / 180.0);
}

TEST_F(FarsiteScenarioTest, AMissingRasterNamesTheScenarioLineAndKey) {
  const core::InputError e = CatchInputError(
      [&] { ReadScenario(Write("  landscape:\n    elevation: land/z.asc\n    fuel: land/none.asc\n")); });
  ExpectAt(e, Path("s.yaml"), 6, "fire.landscape.fuel", "no such raster file: " + Path("land/none.asc"));
}

TEST_F(FarsiteScenarioTest, FarsiteWithoutALandscapeIsRefusedAtTheModelKey) {
  const core::InputError e = CatchInputError([&] { ReadScenario(Write("  wind_speed_mps: 3\n")); });
  ExpectAt(e, Path("s.yaml"), 3, "fire.model", "needs fire.landscape.elevation");
}

TEST_F(FarsiteScenarioTest, AnIgnitionOutsideTheAoiOrOnNoDataIsRefusedNamingTheRaster) {
  const core::InputError outside = CatchInputError(
      [&] { ReadScenario(Write(std::string(kLandscape) + "  ignitions:\n    - {x_m: 100, y_m: 2100}\n")); });
  ExpectAt(outside, Path("s.yaml"), 8, "fire.ignitions[0]", "lies outside the AOI");
  test::WriteFile(dir_.path() / "land" / "f.asc", Grid("102", true));
  const core::InputError hole = CatchInputError([&] {
    ReadScenario(Write(std::string(kLandscape) +
                       "  ignitions:\n    - {x_m: 100, y_m: 100}\n    - {x_m: 1250, y_m: 1000, line_length_m: 300, "
                       "line_direction_deg: 90}\n"));
  });
  ExpectAt(hole, Path("s.yaml"), 9, "fire.ignitions[1]", "lies on a cell of " + Path("land/f.asc") + " with no data");
}

TEST_F(FarsiteScenarioTest, ALandscapeSmallerThanTheAoiIsRefusedNamingTheElevation) {
  const core::InputError e =
      CatchInputError([&] { ReadScenario(Write(std::string(kLandscape) + "aoi: {size_x_m: 2500}\n")); });
  ExpectAt(e, Path("land/z.asc"), 0, "fire.landscape.elevation", "not the whole AOI [0, 2500] x [0, 2000] m");
}

// A 2 x 2 grid of 1000 m cells over the AOI (a WindNinja-like coarser grid), all `value`, or
// `hole` no data in its south-east cell (the second text row, the second column).
std::string WindGrid(const std::string& value, bool hole = false) {
  std::string text = "ncols 2\nnrows 2\nxllcorner 0\nyllcorner 0\ncellsize 1000\nNODATA_value -9999\n";
  text += value + " " + value + "\n" + value + " " + (hole ? std::string("-9999") : value) + "\n";
  return text;
}

constexpr const char* kWind = "    wind_speed: land/w_vel.asc\n    wind_direction: land/w_ang.asc\n";

TEST_F(FarsiteScenarioTest, AWindNinjaWindFromTheSouthWestIsTheConstantWindTowardsTheNorthEast) {
  // WindNinja's "from 225 deg clockwise from north" is W's "towards 45 deg counter-clockwise
  // from east" (analytic): every landscape cell's wind equals fire.wind_direction_deg: 45 as
  // the scenario reads it, bit for bit (both are 45 x pi / 180), and the two burn the same
  // fire to the bit; its burnt cells' centroid lies north-east of the ignition (within 2 deg:
  // the 5 m cells and the ignition's 16-gon are symmetric about the diagonal only to a cell).
  test::WriteFile(dir_.path() / "land" / "w_vel.asc", WindGrid("6"));
  test::WriteFile(dir_.path() / "land" / "w_ang.asc", WindGrid("225"));
  const sim::Scenario gridded = ReadScenario(Write(std::string(kLandscape) + kWind + "  wind_speed_mps: 1\n"));
  const sim::Scenario constant =
      ReadScenario(Write(std::string(kLandscape) + "  wind_speed_mps: 6\n  wind_direction_deg: 45\n"));
  const fire::Landscape& l = *gridded.fire.farsite.inputs.landscape;
  ASSERT_EQ(l.wind.size(), 16U);
  EXPECT_TRUE(constant.fire.farsite.inputs.landscape->wind.empty());
  for (const fire::OpenWind& w : l.wind) {
    EXPECT_EQ(w.speed_mps, 6.0);
    EXPECT_EQ(w.direction_rad, constant.fire.wind_direction_rad);
    EXPECT_NEAR(w.direction_rad, std::numbers::pi / 4.0, 1e-15);
  }
  const fire::BurnRaster a = fire::BurnFarsite(gridded.fire, gridded.aoi, 300, 1.0);
  const fire::BurnRaster b = fire::BurnFarsite(constant.fire, constant.aoi, 300, 1.0);
  ASSERT_EQ(a.arrival_s, b.arrival_s);
  const int nx = static_cast<int>(gridded.aoi.size_x_m / gridded.fire.cell_m);
  core::Vec2 sum(0.0, 0.0);
  int burnt = 0;
  for (std::size_t c = 0; c < a.arrival_s.size(); ++c) {
    if (!std::isfinite(a.arrival_s[c])) continue;
    const int ix = static_cast<int>(c) % nx, iy = static_cast<int>(c) / nx;
    sum += core::Vec2((ix + 0.5) * gridded.fire.cell_m, (iy + 0.5) * gridded.fire.cell_m) - gridded.fire.ignition_center_m;
    ++burnt;
  }
  ASSERT_GT(burnt, 50);
  EXPECT_NEAR(std::atan2(sum.y(), sum.x()), std::numbers::pi / 4.0, 2.0 * std::numbers::pi / 180.0);
}

TEST_F(FarsiteScenarioTest, HalfAWindPairOrAWindRasterWithAScheduleIsRefusedAtItsKey) {
  test::WriteFile(dir_.path() / "land" / "w_vel.asc", WindGrid("6"));
  test::WriteFile(dir_.path() / "land" / "w_ang.asc", WindGrid("225"));
  const core::InputError half =
      CatchInputError([&] { ReadScenario(Write(std::string(kLandscape) + "    wind_speed: land/w_vel.asc\n")); });
  ExpectAt(half, Path("s.yaml"), 7, "fire.landscape.wind_speed", "needs fire.landscape.wind_direction");
  const core::InputError schedule = CatchInputError([&] {
    ReadScenario(Write(std::string(kLandscape) + kWind + "  wind_schedule:\n    - {start_s: 60, speed_mps: 3, direction_deg: 0}\n"));
  });
  EXPECT_EQ(schedule.key(), "fire.wind_schedule") << schedule.what();
  EXPECT_NE(std::string(schedule.what()).find("cannot be combined with the wind rasters"), std::string::npos)
      << schedule.what();
}

TEST_F(FarsiteScenarioTest, NoWindDataUnderACellThatBurnsIsRefusedNamingTheRasterButAroundALakeItIsNot) {
  test::WriteFile(dir_.path() / "land" / "w_vel.asc", WindGrid("6", true));
  test::WriteFile(dir_.path() / "land" / "w_ang.asc", WindGrid("225"));
  const core::InputError e = CatchInputError([&] { ReadScenario(Write(std::string(kLandscape) + kWind)); });
  ExpectAt(e, Path("land/w_vel.asc"), 0, "fire.landscape.wind_speed", "no data under the landscape cell at (1250, 250) m");
  // NB8 (open water) under the wind's hole: the four 500 m cells of its south-east quarter.
  std::string fuel = "ncols 4\nnrows 4\nxllcorner 0\nyllcorner 0\ncellsize 500\nNODATA_value -9999\n";
  fuel += "102 102 102 102\n102 102 102 102\n102 102 98 98\n102 102 98 98\n";
  test::WriteFile(dir_.path() / "land" / "f.asc", fuel);
  const sim::Scenario s = ReadScenario(Write(std::string(kLandscape) + kWind));
  EXPECT_TRUE(std::isnan(s.fire.farsite.inputs.landscape->wind[s.fire.farsite.inputs.landscape->grid.Index(3, 0)].speed_mps));
}

}  // namespace
}  // namespace firetrack::config
