// Landscape rasters through GDAL (landscape/): the grid and values as written (an ESRI ASCII
// grid typed by hand, GeoTIFFs written by GDAL), rows counted from the south, no data as NaN,
// and the refusals the issue lists: CRS without metres, mismatched grids, bad fuel numbers;
// the wind rasters' own coarser grid, sampled at each landscape cell's centre, and WindNinja's
// direction convention turned into W's.

#include "landscape/landscape_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.hpp"
#include "core/param_table.hpp"
#include "landscape/raster_reader.hpp"
#include "tests/test_support.hpp"

namespace firetrack::landscape {
namespace {

// 3 columns, 2 rows of 10 m cells, lower-left corner (500000, 4100000); the first text row is
// the northern one.
constexpr const char* kAscii =
    "ncols 3\nnrows 2\nxllcorner 500000\nyllcorner 4100000\ncellsize 10\nNODATA_value -9999\n"
    "1 2 3\n4 -9999 6\n";

RasterSource Source(const std::string& path, const std::string& key = "fire.landscape.elevation") {
  return RasterSource{path, key, path, {}, {}};
}

fire::RasterLayer Layer(int nx, int ny, double cell_m, core::Vec2 origin, double (*z)(int, int)) {
  fire::RasterLayer l;
  l.grid = fire::GridGeometry{nx, ny, cell_m, origin};
  l.values.resize(l.grid.cells());
  for (int iy = 0; iy < ny; ++iy) {
    for (int ix = 0; ix < nx; ++ix) l.values[l.grid.Index(ix, iy)] = z(ix, iy);
  }
  return l;
}

std::string MessageOf(const RasterSource& s) {
  try {
    ReadRaster(s);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RasterReaderTest, AnEsriAsciiGridReadsWithRowsFromTheSouthAndNoDataAsNaN) {
  const test::TempDir dir;
  const std::string path = (dir.path() / "e.asc").string();
  test::WriteFile(path, kAscii);
  const fire::RasterLayer l = ReadRaster(Source(path));
  EXPECT_EQ(l.grid.nx, 3);
  EXPECT_EQ(l.grid.ny, 2);
  EXPECT_DOUBLE_EQ(l.grid.cell_m, 10.0);
  EXPECT_DOUBLE_EQ(l.grid.origin.x(), 500000.0);
  EXPECT_DOUBLE_EQ(l.grid.origin.y(), 4100000.0);
  EXPECT_EQ(l.values[l.grid.Index(0, 1)], 1.0);  // north-west
  EXPECT_EQ(l.values[l.grid.Index(2, 0)], 6.0);  // south-east
  EXPECT_TRUE(std::isnan(l.values[l.grid.Index(1, 0)]));
}

TEST(RasterReaderTest, AnInMemoryGridReadsAsTheSameFileOnDisk) {
  const RasterSource memory{"models/landscapes/e.asc", "fire.landscape.elevation", "", kAscii, {}};
  const fire::RasterLayer l = ReadRaster(memory);
  EXPECT_EQ(l.grid.nx, 3);
  EXPECT_EQ(l.values[l.grid.Index(1, 1)], 2.0);
}

TEST(RasterReaderTest, AGeoTiffRoundTripsItsGridValuesAndNoData) {
  const test::TempDir dir;
  const std::string path = (dir.path() / "z.tif").string();
  fire::RasterLayer l = Layer(5, 4, 30.0, {600000.0, 4200000.0}, [](int ix, int iy) { return 100.0 * iy + ix; });
  l.values[l.grid.Index(4, 3)] = std::nan("");
  WriteGeoTiff(path, l, "EPSG:32610");
  const fire::RasterLayer r = ReadRaster(Source(path));
  ASSERT_TRUE(r.grid.SameAs(l.grid, 1e-9));
  for (std::size_t i = 0; i + 1 < l.values.size(); ++i) EXPECT_EQ(r.values[i], l.values[i]) << i;
  EXPECT_TRUE(std::isnan(r.values.back()));
}

TEST(RasterReaderTest, AGeographicOrFeetCrsIsRefusedNamingFileAndKey) {
  const test::TempDir dir;
  const fire::RasterLayer l = Layer(2, 2, 1.0, {10.0, 40.0}, [](int, int) { return 1.0; });
  const std::string degrees = (dir.path() / "deg.tif").string(), feet = (dir.path() / "ft.tif").string();
  WriteGeoTiff(degrees, l, "EPSG:4326");
  WriteGeoTiff(feet, l, "EPSG:2227");  // NAD83 / California zone 3, US survey feet
  const std::string d = MessageOf(Source(degrees));
  EXPECT_NE(d.find("deg.tif"), std::string::npos) << d;
  EXPECT_NE(d.find("fire.landscape.elevation"), std::string::npos) << d;
  EXPECT_NE(d.find("geographic"), std::string::npos) << d;
  const std::string f = MessageOf(Source(feet));
  EXPECT_NE(f.find("needs metres"), std::string::npos) << f;
}

TEST(RasterReaderTest, AMissingFileOrABandThatIsNotThereIsRefused) {
  const test::TempDir dir;
  EXPECT_NE(MessageOf(Source((dir.path() / "none.tif").string())).find("no such raster file"), std::string::npos);
  const std::string path = (dir.path() / "e.asc").string();
  test::WriteFile(path, kAscii);
  try {
    ReadRaster(Source(path), 2);
    FAIL() << "band 2 read";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(band 2)"), std::string::npos) << e.what();
  }
  test::WriteFile(path, "ncols 3\nnrows two\n");
  EXPECT_NE(MessageOf(Source(path)).find("GDAL cannot read it"), std::string::npos);
}

TEST(LandscapeReaderTest, LayersOnOneGridBecomeALandscapeAtWsOrigin) {
  const test::TempDir dir;
  const std::string e = (dir.path() / "e.tif").string(), f = (dir.path() / "f.tif").string(),
                    c = (dir.path() / "c.tif").string();
  const core::Vec2 corner{600000.0, 4200000.0};
  WriteGeoTiff(e, Layer(4, 3, 20.0, corner, [](int ix, int) { return 10.0 * ix; }), "EPSG:32610");
  WriteGeoTiff(f, Layer(4, 3, 20.0, corner, [](int ix, int) { return ix < 2 ? 1.0 : 102.0; }), "EPSG:32610");
  WriteGeoTiff(c, Layer(4, 3, 20.0, corner, [](int, int iy) { return 25.0 * iy; }), "EPSG:32610");
  LandscapeFiles files{Source(e), Source(f, "fire.landscape.fuel"), Source(c, "fire.landscape.canopy_cover"), {}, {}, {}};
  const fire::Landscape l = ReadLandscape(files);
  EXPECT_EQ(l.grid.origin, core::Vec2(0.0, 0.0));
  EXPECT_NEAR(l.terrain.slope[l.grid.Index(1, 1)], 0.5, 1e-6);  // 10 m per 20 m cell
  EXPECT_EQ(l.fuel[l.grid.Index(3, 0)], 102);
  EXPECT_FLOAT_EQ(l.canopy_cover[l.grid.Index(0, 2)], 0.5F);
  EXPECT_EQ(DistinctFuels(l), (std::vector<int>{1, 102}));
  files.origin = corner - core::Vec2(40.0, 20.0);  // W's origin 40 m west, 20 m south of the corner
  EXPECT_EQ(ReadLandscape(files).grid.origin, core::Vec2(40.0, 20.0));
}

TEST(LandscapeReaderTest, AFuelGridOfAnotherExtentOrWithFractionsIsRefusedNamingIt) {
  const test::TempDir dir;
  const std::string e = (dir.path() / "e.tif").string(), f = (dir.path() / "fuel.tif").string();
  WriteGeoTiff(e, Layer(4, 3, 20.0, {0.0, 0.0}, [](int, int) { return 0.0; }));
  WriteGeoTiff(f, Layer(4, 3, 20.0, {20.0, 0.0}, [](int, int) { return 1.0; }));
  const LandscapeFiles files{Source(e), Source(f, "fire.landscape.fuel"), {}, {}, {}, {}};
  try {
    ReadLandscape(files);
    FAIL() << "a shifted fuel grid was read";
  } catch (const core::InputError& x) {
    EXPECT_NE(std::string(x.what()).find("fuel.tif: key 'fire.landscape.fuel': its grid"), std::string::npos) << x.what();
  }
  WriteGeoTiff(f, Layer(4, 3, 20.0, {0.0, 0.0}, [](int ix, int) { return ix == 2 ? 1.5 : 1.0; }));
  try {
    ReadLandscape(files);
    FAIL() << "fuel 1.5 was read";
  } catch (const core::InputError& x) {
    EXPECT_NE(std::string(x.what()).find("fuel model number 1.5 at column 2"), std::string::npos) << x.what();
  }
}


// An ESRI ASCII grid (as WindNinja writes its *_vel.asc and *_ang.asc) of `layer`, its first
// text row the northern one, NaN as -9999.
std::string Ascii(const fire::RasterLayer& layer) {
  const fire::GridGeometry& g = layer.grid;
  std::string text = "ncols " + std::to_string(g.nx) + "\nnrows " + std::to_string(g.ny) + "\nxllcorner ";
  text += core::FormatNumber(g.origin.x());
  text += "\nyllcorner ";
  text += core::FormatNumber(g.origin.y());
  text += "\ncellsize ";
  text += core::FormatNumber(g.cell_m);
  text += "\nNODATA_value -9999\n";
  for (int iy = g.ny - 1; iy >= 0; --iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const double v = layer.values[g.Index(ix, iy)];
      text += std::isnan(v) ? std::string("-9999") : core::FormatNumber(v);
      text += ix + 1 < g.nx ? " " : "\n";
    }
  }
  return text;
}

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;

TEST(WindNinjaDirectionTest, FromClockwiseFromNorthBecomesTowardsCounterClockwiseFromEast) {
  // A wind from the south-west (225 deg) blows towards the north-east: 45 deg CCW from east,
  // as fire.wind_direction_deg: 45 reads (45 x pi / 180, bit for bit: the same product).
  EXPECT_EQ(WindTowardsFromWindNinja_rad(225.0), 45.0 * kRadPerDeg);
  EXPECT_EQ(WindTowardsFromWindNinja_rad(-135.0), 45.0 * kRadPerDeg);  // -135 is 225
  // From the north: towards the south (270 deg); from the east: towards the west (180); from
  // the south: towards the north (90); from the west: towards the east (0); 1e-15 rad.
  EXPECT_NEAR(WindTowardsFromWindNinja_rad(0.0), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(WindTowardsFromWindNinja_rad(360.0), 1.5 * kPi, 1e-15);
  EXPECT_NEAR(WindTowardsFromWindNinja_rad(90.0), kPi, 1e-15);
  EXPECT_NEAR(WindTowardsFromWindNinja_rad(180.0), 0.5 * kPi, 1e-15);
  EXPECT_EQ(WindTowardsFromWindNinja_rad(270.0), 0.0);
  EXPECT_TRUE(std::isnan(WindTowardsFromWindNinja_rad(std::nan(""))));
}

// A landscape of 6 x 4 cells of 20 m at (600000, 4200000) and a wind grid of 3 x 2 cells of
// 50 m from (599990, 4199985): the wind grid holds every landscape cell and more.
class WindRasterTest : public ::testing::Test {
 protected:
  static constexpr double kX0 = 600000.0, kY0 = 4200000.0;
  void SetUp() override {
    WriteGeoTiff(Path("e.tif"), Layer(6, 4, 20.0, {kX0, kY0}, [](int, int) { return 100.0; }));
    WriteGeoTiff(Path("f.tif"), Layer(6, 4, 20.0, {kX0, kY0}, [](int, int) { return 102.0; }));
  }
  std::string Path(const std::string& name) const { return (dir_.path() / name).string(); }
  // Writes the wind pair as ESRI ASCII grids of nx x ny cells of 50 m from `origin`.
  LandscapeFiles Files(int nx, int ny, core::Vec2 origin, double (*speed)(int, int), double (*from_deg)(int, int)) {
    test::WriteFile(Path("w_vel.asc"), Ascii(Layer(nx, ny, 50.0, origin, speed)));
    test::WriteFile(Path("w_ang.asc"), Ascii(Layer(nx, ny, 50.0, origin, from_deg)));
    LandscapeFiles f{Source(Path("e.tif")), Source(Path("f.tif"), "fire.landscape.fuel"), {}, {}, {}, {}};
    f.wind_speed = Source(Path("w_vel.asc"), "fire.landscape.wind_speed");
    f.wind_direction = Source(Path("w_ang.asc"), "fire.landscape.wind_direction");
    return f;
  }
  static std::string MessageOf(const LandscapeFiles& files) {
    try {
      ReadLandscape(files);
    } catch (const core::InputError& e) {
      return e.what();
    }
    return "";
  }
  test::TempDir dir_;
};

TEST_F(WindRasterTest, EachLandscapeCellTakesTheCoarserWindCellHoldingItsCentre) {
  // Speed 1 + wx + 3 wy names the wind cell (wx, wy); from 90 wx deg turns it too.
  const fire::Landscape l = ReadLandscape(Files(
      3, 2, {kX0 - 10.0, kY0 - 15.0}, [](int wx, int wy) { return 1.0 + wx + 3.0 * wy; },
      [](int wx, int) { return 90.0 * wx; }));
  ASSERT_EQ(l.wind.size(), l.grid.cells());
  // Cell (ix, iy)'s centre lies 10 + 20 ix m east of the wind grid's corner plus its 10 m,
  // and 10 + 20 iy m north plus its 15 m: wx = floor((20 + 20 ix) / 50) = 0 0 1 1 2 2 for
  // ix = 0..5, wy = floor((25 + 20 iy) / 50) = 0 0 1 1 for iy = 0..3 (exact index arithmetic).
  constexpr int kWx[6] = {0, 0, 1, 1, 2, 2};
  constexpr int kWy[4] = {0, 0, 1, 1};
  // From 0 (north), 90 (east), 180 (south): towards 270, 180, 90 deg CCW from east.
  constexpr double kTowards[3] = {1.5 * kPi, kPi, 0.5 * kPi};
  for (int iy = 0; iy < 4; ++iy) {
    for (int ix = 0; ix < 6; ++ix) {
      const fire::OpenWind& w = l.wind[l.grid.Index(ix, iy)];
      EXPECT_EQ(w.speed_mps, 1.0 + kWx[ix] + 3.0 * kWy[iy]) << ix << ", " << iy;
      EXPECT_NEAR(w.direction_rad, kTowards[kWx[ix]], 1e-15) << ix << ", " << iy;
    }
  }
}

TEST_F(WindRasterTest, AWindGridOnTheLandscapesOwnGridIsTakenCellForCell) {
  // 20 m wind cells on the landscape's grid: cell (ix, iy) takes wind cell (ix, iy).
  test::WriteFile(Path("w_vel.asc"), Ascii(Layer(6, 4, 20.0, {kX0, kY0}, [](int ix, int iy) { return ix + 6.0 * iy; })));
  test::WriteFile(Path("w_ang.asc"), Ascii(Layer(6, 4, 20.0, {kX0, kY0}, [](int, int) { return 225.0; })));
  LandscapeFiles f{Source(Path("e.tif")), Source(Path("f.tif"), "fire.landscape.fuel"), {}, {}, {}, {}};
  f.wind_speed = Source(Path("w_vel.asc"), "fire.landscape.wind_speed");
  f.wind_direction = Source(Path("w_ang.asc"), "fire.landscape.wind_direction");
  const fire::Landscape l = ReadLandscape(f);
  for (std::size_t c = 0; c < l.wind.size(); ++c) {
    EXPECT_EQ(l.wind[c].speed_mps, static_cast<double>(c));
    EXPECT_EQ(l.wind[c].direction_rad, 45.0 * kRadPerDeg);
  }
}

TEST_F(WindRasterTest, AWindGridMissingALandscapeCellsCentreIsRefusedNamingTheSpeedFile) {
  // 3 x 2 cells of 50 m from (kX0 + 15, kY0): its west edge lies east of the first column's
  // centre (kX0 + 10).
  const std::string m = MessageOf(Files(
      3, 2, {kX0 + 15.0, kY0}, [](int, int) { return 5.0; }, [](int, int) { return 0.0; }));
  EXPECT_NE(m.find("w_vel.asc: key 'fire.landscape.wind_speed'"), std::string::npos) << m;
  EXPECT_NE(m.find("does not cover the landscape"), std::string::npos) << m;
  // Holding the centres is enough: from kX0 + 10 the grid reaches kX0 + 160, past the last centre.
  EXPECT_EQ(MessageOf(Files(3, 2, {kX0 + 10.0, kY0}, [](int, int) { return 5.0; }, [](int, int) { return 0.0; })), "");
}

TEST_F(WindRasterTest, ASpeedOutOfRangeADirectionOnAnotherGridOrAHalfPairIsRefused) {
  const std::string fast = MessageOf(Files(
      3, 2, {kX0, kY0}, [](int wx, int) { return wx == 2 ? 30.5 : 5.0; }, [](int, int) { return 0.0; }));
  EXPECT_NE(fast.find("w_vel.asc: key 'fire.landscape.wind_speed': wind speed 30.5 m/s at column 2, row 1"),
            std::string::npos)
      << fast;
  LandscapeFiles f = Files(3, 2, {kX0, kY0}, [](int, int) { return 5.0; }, [](int, int) { return 0.0; });
  test::WriteFile(Path("w_ang.asc"), Ascii(Layer(3, 3, 50.0, {kX0, kY0}, [](int, int) { return 0.0; })));
  const std::string other = MessageOf(f);
  EXPECT_NE(other.find("w_ang.asc: key 'fire.landscape.wind_direction': its grid (3 x 3"), std::string::npos) << other;
  f.wind_direction.reset();
  const std::string half = MessageOf(f);
  EXPECT_NE(half.find("needs its pair"), std::string::npos) << half;
}

TEST_F(WindRasterTest, NoDataStaysNaNForConfigToHoldAgainstTheFuels) {
  // The speed's wind cell (1, 0) has no data: landscape columns 2 and 3 of rows 0 and 1.
  const fire::Landscape l = ReadLandscape(Files(
      3, 2, {kX0 - 10.0, kY0 - 15.0}, [](int wx, int wy) { return wx == 1 && wy == 0 ? std::nan("") : 4.0; },
      [](int, int) { return 10.0; }));
  for (int iy = 0; iy < 4; ++iy) {
    for (int ix = 0; ix < 6; ++ix) {
      EXPECT_EQ(std::isnan(l.wind[l.grid.Index(ix, iy)].speed_mps), (ix == 2 || ix == 3) && iy < 2) << ix << ", " << iy;
    }
  }
}

}  // namespace
}  // namespace firetrack::landscape
