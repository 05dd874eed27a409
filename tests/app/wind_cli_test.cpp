// `firetrack wind` through the executable (docs/cli.md, "firetrack wind"): the record's
// layout (columns, row count, times), its parts against oracles computed here from the
// scenario's own numbers (the mean wind from U, the scale, the direction and the shear law;
// the turbulence rotated into the world by the direction; the 1-cosine gust's values; the
// MIL-F-8785C sigmas and the Dryden autocorrelations), determinism and the streams, and
// every bad input refused with exit 2 before any file is written.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "tests/test_support.hpp"
#include "workflow/commands.hpp"
#include "workflow/requests.hpp"

namespace {

namespace fs = std::filesystem;
using firetrack::test::ReadAll;
using firetrack::test::RunOutcome;

const std::vector<std::string> kColumns{"t_s",        "turb_u_mps", "turb_v_mps",  "turb_w_mps",  "gust_x_mps",
                                        "gust_y_mps", "gust_z_mps", "mean_x_mps",  "mean_y_mps",  "mean_z_mps",
                                        "total_x_mps", "total_y_mps", "total_z_mps"};

// wind.csv read back: its header and its rows as numbers.
struct Record {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;

  std::size_t Column(const std::string& name) const {
    for (std::size_t c = 0; c < header.size(); ++c) {
      if (header[c] == name) return c;
    }
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  std::vector<double> Values(const std::string& name) const {
    const std::size_t c = Column(name);
    std::vector<double> out;
    for (const std::vector<double>& row : rows) out.push_back(row[c]);
    return out;
  }
};

Record ReadRecord(const fs::path& path) {
  Record record;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream header(line);
  for (std::string cell; std::getline(header, cell, ',');) record.header.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) {
      char* end = nullptr;
      row.push_back(std::strtod(cell.c_str(), &end));
      EXPECT_EQ(*end, '\0') << "not a number: " << cell;
    }
    EXPECT_EQ(row.size(), kColumns.size()) << line;
    record.rows.push_back(row);
  }
  return record;
}

double Mean(const std::vector<double>& x) {
  double sum = 0.0;
  for (const double v : x) sum += v;
  return sum / static_cast<double>(x.size());
}

// Sample standard deviation (n - 1).
double Std(const std::vector<double>& x) {
  const double m = Mean(x);
  double sum = 0.0;
  for (const double v : x) sum += (v - m) * (v - m);
  return std::sqrt(sum / static_cast<double>(x.size() - 1));
}

// Sample autocorrelation at a lag of `lag` samples.
double Autocorrelation(const std::vector<double>& x, std::size_t lag) {
  const double m = Mean(x);
  double num = 0.0, den = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    den += (x[i] - m) * (x[i] - m);
    if (i + lag < x.size()) num += (x[i] - m) * (x[i + lag] - m);
  }
  return num / den;
}

// The number that follows `label` in `text` (NaN when the label is not there).
double NumberAfter(const std::string& text, const std::string& label) {
  const std::size_t at = text.find(label);
  EXPECT_NE(at, std::string::npos) << label << " not in: " << text;
  return at == std::string::npos ? std::nan("") : std::strtod(text.c_str() + at + label.size(), nullptr);
}

// A scenario file's text: 3 UAVs, the fire's wind U towards `direction_deg`, and the
// rigid_body section's lines (indented under it); `more` follows the fleet's keys.
std::string ScenarioText(double speed_mps, double direction_deg, const std::string& rigid_body,
                         const std::string& more = "") {
  std::ostringstream s;
  s << "name: windy\nfire:\n  wind_direction_deg: " << direction_deg << "\n  wind_speed_mps: " << speed_mps
    << "\nfleet:\n  uav_count: 3\n" << more;
  if (!rigid_body.empty()) s << "rigid_body:\n" << rigid_body;
  return s.str();
}

const std::string kLight = "  turbulence:\n    level: light\n";
const std::string kGust =
    "  gusts:\n    - start_s: 10\n      length_m: 120\n      amplitude_mps: [3.5, 0, 0]\n";

class WindCliTest : public ::testing::Test {
 protected:
  fs::path Write(const std::string& name, const std::string& text) {
    return firetrack::test::WriteFile(dir_ / name, text);
  }
  RunOutcome Run(const std::string& args) { return firetrack::test::RunFiretrack(args, dir_ / "log.txt"); }

  // `firetrack wind` on `scenario` with `args`, into dir_/NAME; expects success.
  fs::path Wind(const fs::path& scenario, const std::string& args, const std::string& name = "wind.csv") {
    const fs::path out = dir_ / name;
    last_ = Run("wind --scenario " + scenario.string() + " " + args + " --out " + out.string());
    EXPECT_EQ(last_.exit_code, 0) << last_.output;
    return out;
  }

  // Expects exit 2, one line naming each of `mentions`, and no file or directory made
  // (dir_/rec, where --out points, included).
  void ExpectRefused(const std::string& args, const std::vector<std::string>& mentions) {
    std::set<fs::path> before;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) before.insert(e.path());
    const RunOutcome o = Run("wind " + args);
    EXPECT_EQ(o.exit_code, 2) << args << "\n" << o.output;
    EXPECT_EQ(o.output.find('\n'), o.output.size() - 1) << "one line: " << o.output;
    for (const std::string& m : mentions) EXPECT_NE(o.output.find(m), std::string::npos) << m << " not in: " << o.output;
    std::set<fs::path> after;
    for (const auto& e : fs::recursive_directory_iterator(dir_)) after.insert(e.path());
    before.insert(dir_ / "log.txt");
    after.insert(dir_ / "log.txt");
    EXPECT_EQ(after, before) << args;
    EXPECT_FALSE(fs::exists(dir_ / "rec")) << args;
  }

  const firetrack::test::TempDir temp_;  // before dir_, which is initialised from it
  const fs::path dir_ = temp_.path();
  RunOutcome last_{};
};

TEST_F(WindCliTest, TheRecordHasItsColumnsTRTimesAtKOverRAndSaysWhatItDid) {
  const fs::path scenario = Write("s.yaml", ScenarioText(5, 30, kLight));
  const Record r = ReadRecord(Wind(scenario, "--seconds 10 --rate-hz 4"));
  EXPECT_EQ(r.header, kColumns);
  ASSERT_EQ(r.rows.size(), 40u);  // T R samples: t = 0, 0.25, ..., 9.75
  for (std::size_t k = 0; k < r.rows.size(); ++k) EXPECT_EQ(r.rows[k][0], static_cast<double>(k) / 4.0) << k;
  EXPECT_NE(last_.output.find("firetrack wind: windy, UAV 0 of 3"), std::string::npos) << last_.output;
  EXPECT_NE(last_.output.find("40 samples at 4 Hz (t = k / R, k = 0 to 39)"), std::string::npos) << last_.output;
  EXPECT_NE(last_.output.find("turbulence light"), std::string::npos) << last_.output;
  EXPECT_NE(last_.output.find("wrote " + (dir_ / "wind.csv").string()), std::string::npos) << last_.output;
  // T R not an integer: every t = k / R below T (ceil); 0.29 s at 100 Hz is 29 samples,
  // though 0.29 x 100 is 28.999999999999996 in doubles; at 0.1 Hz, t = 0 alone.
  EXPECT_EQ(ReadRecord(Wind(scenario, "--seconds 2.5 --rate-hz 1")).rows.size(), 3u);
  const Record fine = ReadRecord(Wind(scenario, "--seconds 0.29 --rate-hz 100"));
  ASSERT_EQ(fine.rows.size(), 29u);
  EXPECT_EQ(fine.rows.back()[0], 28.0 / 100.0);
  EXPECT_EQ(ReadRecord(Wind(scenario, "--seconds 1 --rate-hz 0.1")).rows.size(), 1u);
}

TEST_F(WindCliTest, TheTotalIsTheMeanPlusTheTurbulenceTurnedIntoTheWorldPlusTheGusts) {
  const double direction_deg = 30.0;
  const fs::path scenario = Write("s.yaml", ScenarioText(5, direction_deg, kLight + kGust));
  const Record r = ReadRecord(Wind(scenario, "--seconds 60 --rate-hz 10 --uav 2"));
  ASSERT_EQ(r.rows.size(), 600u);
  const double c = std::cos(direction_deg * std::numbers::pi / 180.0), s = std::sin(direction_deg * std::numbers::pi / 180.0);
  int gusty = 0;
  for (const std::vector<double>& row : r.rows) {
    const double u = row[1], v = row[2], w = row[3];
    const double turb_x = u * c - v * s, turb_y = u * s + v * c;  // u along the mean wind, v to its left
    EXPECT_NEAR(row[10], row[7] + turb_x + row[4], 1e-12);
    EXPECT_NEAR(row[11], row[8] + turb_y + row[5], 1e-12);
    EXPECT_NEAR(row[12], row[9] + w + row[6], 1e-12);
    if (row[4] != 0.0) ++gusty;
  }
  EXPECT_GT(gusty, 400);  // the gust from t = 10 s on
}

TEST_F(WindCliTest, WithoutTurbulenceGustsOrShearTheRecordIsTheConstantMeanWind) {
  const double speed = 6.0, scale = 0.8, direction_deg = 30.0;
  const fs::path scenario = Write("s.yaml", ScenarioText(speed, direction_deg, "  wind_on_uav_scale: 0.8\n"));
  const Record r = ReadRecord(Wind(scenario, "--seconds 5 --rate-hz 2"));
  ASSERT_EQ(r.rows.size(), 10u);
  EXPECT_NE(last_.output.find("no turbulence, gusts or shear: the record is the constant mean wind"), std::string::npos)
      << last_.output;
  const double theta = direction_deg * std::numbers::pi / 180.0;
  for (const std::vector<double>& row : r.rows) {
    for (int c = 1; c <= 6; ++c) EXPECT_EQ(row[c], 0.0) << kColumns[c];
    EXPECT_NEAR(row[7], speed * scale * std::cos(theta), 1e-12);
    EXPECT_NEAR(row[8], speed * scale * std::sin(theta), 1e-12);
    EXPECT_EQ(row[9], 0.0);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(row[10 + c], row[7 + c]);
  }
}

TEST_F(WindCliTest, ShearScalesTheMeanWindToTheLaunchHeight) {
  // The UAVs launch at 50 m; the power law holds the scenario's 8 m/s at 100 m.
  const std::string shear = "  shear:\n    law: power\n    exponent: 0.14\n    reference_height_m: 100\n";
  const fs::path scenario =
      Write("s.yaml", ScenarioText(8, 0, shear, "  start_altitude_m: 50\ncontrol:\n  min_altitude_m: 40\n"));
  const Record r = ReadRecord(Wind(scenario, "--seconds 3 --rate-hz 1"));
  ASSERT_EQ(r.rows.size(), 3u);
  for (const std::vector<double>& row : r.rows) {
    EXPECT_NEAR(row[7], 8.0 * std::pow(0.5, 0.14), 1e-12);
    EXPECT_NEAR(row[8], 0.0, 1e-12);
    EXPECT_EQ(row[1], 0.0);  // no turbulence
  }
  EXPECT_EQ(last_.output.find("constant mean wind"), std::string::npos) << last_.output;
}

TEST_F(WindCliTest, LightTurbulenceAt100MetresHasMilF8785CsSigmasAndDrydensCorrelations) {
  // MIL-F-8785C at h = 100 m, W20 = 15 kt: sigma_u = sigma_v = 1.0649 m/s, sigma_w = 0.7717 m/s,
  // L_u = L_v = 262.79 m, L_w = 100 m. In 20 m/s of mean wind (V = 20 m/s) u's correlation time
  // is 13 s: 60000 s at 1 Hz gives sigma_u to about 1 % (one standard error), so 5 % is
  // more than 4 of them.
  const fs::path scenario = Write("s.yaml", ScenarioText(20, 30, kLight));
  const auto start = std::chrono::steady_clock::now();
  const Record r = ReadRecord(Wind(scenario, "--seconds 60000 --rate-hz 1"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 30.0) << "60000 samples, written and read back";
  ASSERT_EQ(r.rows.size(), 60000u);
  const std::vector<double> u = r.Values("turb_u_mps"), v = r.Values("turb_v_mps"), w = r.Values("turb_w_mps");
  EXPECT_NEAR(Std(u), 1.0649, 0.05 * 1.0649);
  EXPECT_NEAR(Std(v), 1.0649, 0.05 * 1.0649);
  EXPECT_NEAR(Std(w), 0.7717, 0.05 * 0.7717);
  // Autocorrelation one sample (1 s, x = V dt / L) apart: exp(-x) for u, (1 - x / 2) exp(-x)
  // for v and w (docs/model.md, "Wind").
  const double xu = 20.0 / 262.79, xw = 20.0 / 100.0;
  EXPECT_NEAR(Autocorrelation(u, 1), std::exp(-xu), 0.01);
  EXPECT_NEAR(Autocorrelation(v, 1), (1 - xu / 2) * std::exp(-xu), 0.02);
  EXPECT_NEAR(Autocorrelation(w, 1), (1 - xw / 2) * std::exp(-xw), 0.02);
  // The summary states the scales the record was drawn with.
  EXPECT_NEAR(NumberAfter(last_.output, "L_u = L_v "), 262.79, 0.005);
  EXPECT_NEAR(NumberAfter(last_.output, "L_w "), 100.0, 1e-9);
  EXPECT_NEAR(NumberAfter(last_.output, "sigma_u = sigma_v "), 1.0649, 5e-5);
  EXPECT_NEAR(NumberAfter(last_.output, "sigma_w "), 0.7717, 5e-5);
  EXPECT_NEAR(NumberAfter(last_.output, "W20 "), 15.0 * 1852.0 / 3600.0, 1e-5);  // 15 kt
  EXPECT_NEAR(NumberAfter(last_.output, "airspeed V "), 20.0, 1e-9);
  EXPECT_NEAR(NumberAfter(last_.output, "sample std turb_u "), Std(u), 1e-5);
}

TEST_F(WindCliTest, AGustRisesAsOneMinusCosineOverTheDistanceTheAirCarriesIt) {
  // 5 m/s of mean wind, no turbulence: V = 5 m/s, so at t = 10 s + x / 5 the gust is x into
  // its 120 m: 3.5 / 2 (1 - cos(pi x / 120)). At 4 Hz the distance, summed sample by sample,
  // is exact at these times.
  const double direction_deg = 30.0;
  const fs::path scenario = Write("s.yaml", ScenarioText(5, direction_deg, kGust));
  const Record r = ReadRecord(Wind(scenario, "--seconds 40 --rate-hz 4"));
  ASSERT_EQ(r.rows.size(), 160u);
  EXPECT_NE(last_.output.find("turbulence off, W20 0 m/s; 1 gust\n"), std::string::npos) << last_.output;
  const auto gust = [&](double t_s) {
    const std::vector<double>& row = r.rows[static_cast<std::size_t>(std::lround(t_s * 4))];
    EXPECT_EQ(row[0], t_s);
    EXPECT_EQ(row[6], 0.0);
    const double theta = direction_deg * std::numbers::pi / 180.0;
    EXPECT_NEAR(row[4] * std::sin(theta) - row[5] * std::cos(theta), 0.0, 1e-12) << "along the mean wind";
    return std::hypot(row[4], row[5]);
  };
  EXPECT_EQ(gust(0.0), 0.0);
  EXPECT_EQ(gust(10.0), 0.0);
  const double expected[] = {0.5126, 1.75, 2.9874, 3.5};  // at x = 30, 60, 90, 120 m
  for (int i = 0; i < 4; ++i) {
    const double x = 30.0 * (i + 1);
    const double g = gust(10.0 + x / 5.0);
    EXPECT_NEAR(g, 1.75 * (1 - std::cos(std::numbers::pi * x / 120.0)), 1e-9) << x;
    EXPECT_NEAR(g, expected[i], 5e-5) << x;
  }
  EXPECT_NEAR(gust(39.75), 3.5, 1e-12);  // a step gust: v_m beyond d_m
}

TEST_F(WindCliTest, RecordsAreDeterministicAndEachReplicateAndUavHasItsOwnStream) {
  const fs::path scenario = Write("s.yaml", ScenarioText(5, 30, kLight + kGust));
  const std::string args = "--seconds 30 --rate-hz 20";
  const std::string first = ReadAll(Wind(scenario, args, "a.csv"));
  EXPECT_EQ(ReadAll(Wind(scenario, args, "b.csv")), first);
  EXPECT_EQ(ReadAll(Wind(scenario, args + " --uav 0 --replicate 0", "c.csv")), first);  // the defaults
  const Record base = ReadRecord(dir_ / "a.csv");
  for (const std::string other : {"--replicate 1", "--uav 1"}) {
    const Record r = ReadRecord(Wind(scenario, args + " " + other, "d.csv"));
    ASSERT_EQ(r.rows.size(), base.rows.size());
    int differ = 0;
    for (std::size_t k = 0; k < r.rows.size(); ++k) {
      if (r.rows[k][1] != base.rows[k][1] && r.rows[k][3] != base.rows[k][3]) ++differ;
      EXPECT_EQ(r.rows[k][7], base.rows[k][7]) << "the same mean wind at the same height";
    }
    EXPECT_EQ(differ, static_cast<int>(r.rows.size())) << other;
  }
}

TEST_F(WindCliTest, BadInputIsRefusedNamingTheOptionBeforeAnyFileIsWritten) {
  const std::string scenario = Write("s.yaml", ScenarioText(5, 30, kLight)).string();
  Write("bad.yaml", "name: bad\nfire:\n  wind_speed_mps: 99\n");
  fs::create_directory(dir_ / "existing");
  const std::string out = " --out " + (dir_ / "rec" / "wind.csv").string();
  const std::string good = "--scenario " + scenario + " --seconds 10 --rate-hz 4";
  const auto with = [&](const std::string& options) { return "--scenario " + scenario + " " + options + out; };
  ExpectRefused("--scenario " + (dir_ / "missing.yaml").string() + " --seconds 10 --rate-hz 4" + out,
                {"missing.yaml", "--scenario"});
  ExpectRefused("--scenario " + (dir_ / "bad.yaml").string() + " --seconds 10 --rate-hz 4" + out,
                {"bad.yaml:3", "fire.wind_speed_mps", "[0, 30]"});
  for (const std::string seconds : {"0", "-1", "10000001", "nan", "inf", "abc"}) {
    ExpectRefused(with("--seconds " + seconds + " --rate-hz 4"), {"--seconds", "(0, 10000000]"});
  }
  for (const std::string rate : {"0", "-2", "10000.5", "nan", "1e400"}) {
    ExpectRefused(with("--seconds 10 --rate-hz " + rate), {"--rate-hz", "(0, 10000]"});
  }
  ExpectRefused(with("--seconds 1e7 --rate-hz 11"), {"--seconds", "110000000 samples", "100000000"});
  ExpectRefused(good + " --uav 3" + out, {"--uav", "has 3 UAVs", "0 to 2"});
  ExpectRefused(good + " --uav -1" + out, {"--uav"});
  ExpectRefused(good + " --uav 1.5" + out, {"--uav"});
  ExpectRefused(good + " --replicate -1" + out, {"--replicate"});
  ExpectRefused(with("--rate-hz 4" ), {"--seconds", "required"});
  ExpectRefused(good, {"--out", "required"});
  ExpectRefused(good + " --out " + (dir_ / "rec").string() + "/", {"--out", "give a file"});
  ExpectRefused(good + " --out " + (dir_ / "rec").string() + "/.", {"--out", "give a file"});
  ExpectRefused(good + " --out " + (dir_ / "existing").string(), {"--out", "is a directory"});
  ExpectRefused(good + " --out " + scenario, {"--out", "--scenario"});
  ExpectRefused(good + " --uavs 3" + out, {"--uavs"});
}

TEST_F(WindCliTest, OutIsOneFileReplacedWholeOrNotAtAll) {
  const fs::path scenario = Write("s.yaml", ScenarioText(5, 30, kLight));
  // Into a directory that does not exist yet: it is made.
  const fs::path nested = Wind(scenario, "--seconds 2 --rate-hz 2", "new/deeper/w.csv");
  EXPECT_EQ(ReadRecord(nested).rows.size(), 4u);
  // A record that cannot be written whole (here: a file-size limit) fails with exit 1 and
  // leaves the earlier file as it was, and no staging directory.
  const fs::path out = Write("old.csv", "earlier\n");
  const std::string cmd = "sh -c \"trap '' XFSZ; ulimit -f 64; exec " + std::string(FIRETRACK_BINARY) +
                          " wind --scenario " + scenario.string() + " --seconds 2000 --rate-hz 10 --out " +
                          out.string() + "\" > " + (dir_ / "log.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string log = ReadAll(dir_ / "log.txt");
  EXPECT_EQ(WEXITSTATUS(status), 1) << log;
  EXPECT_NE(log.find("File too large"), std::string::npos) << log;
  EXPECT_NE(log.find(out.string()), std::string::npos) << "names the file as it would be: " << log;
  EXPECT_EQ(ReadAll(out), "earlier\n");
  for (const fs::directory_entry& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename().string().find("staging"), std::string::npos) << e.path();
  }
  // Without the limit it is replaced by the whole record.
  EXPECT_EQ(ReadRecord(Wind(scenario, "--seconds 2000 --rate-hz 10", "old.csv")).rows.size(), 20000u);
}

// As a library caller sees it (workflow/commands.hpp): the file it returns is the one it
// left, its lines go to the sink one per call, and a request the command line would have
// refused is refused again, naming the option, with nothing written.
TEST(WindWorkflowTest, ReturnsTheFileItWroteAndRefusesARequestOutOfRange) {
  const firetrack::test::TempDir dir;
  firetrack::workflow::WindRequest r;
  r.scenario = firetrack::test::WriteFile(dir.path() / "s.yaml", ScenarioText(5, 30, kLight)).string();
  r.seconds = 10;
  r.rate_hz = 4;
  r.out = (dir.path() / "rec" / "w.csv").string();
  std::vector<std::string> lines;
  const auto sink = [&lines](const std::string& line) { lines.push_back(line); };
  const firetrack::workflow::Written written = firetrack::workflow::Wind(r, sink);
  EXPECT_EQ(written.files, std::vector<fs::path>{dir.path() / "rec" / "w.csv"});
  EXPECT_EQ(ReadRecord(dir.path() / "rec" / "w.csv").rows.size(), 40u);
  ASSERT_GE(lines.size(), 3u);
  EXPECT_EQ(lines.front().rfind("firetrack wind: windy, UAV 0 of 3", 0), 0u) << lines.front();
  for (const std::string& line : lines) EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  fs::remove_all(dir.path() / "rec");
  const auto refused = [&](firetrack::workflow::WindRequest bad, const std::string& key) {
    try {
      firetrack::workflow::Wind(bad, {});
      ADD_FAILURE() << key << ": not refused";
    } catch (const firetrack::core::InputError& e) {
      EXPECT_EQ(e.key(), key) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir.path() / "rec")) << key;
  };
  for (const double seconds : {std::nan(""), 0.0, 2e7}) {
    firetrack::workflow::WindRequest bad = r;
    bad.seconds = seconds;
    refused(bad, "--seconds");
  }
  for (const double rate : {-1.0, std::numeric_limits<double>::infinity(), 20000.0}) {
    firetrack::workflow::WindRequest bad = r;
    bad.rate_hz = rate;
    refused(bad, "--rate-hz");
  }
  firetrack::workflow::WindRequest bad = r;
  bad.uav = 3;
  refused(bad, "--uav");
  bad = r;
  bad.replicate = -1;
  refused(bad, "--replicate");
  bad = r;
  bad.out = (dir.path() / "rec" / "..").string();
  refused(bad, "--out");
}

TEST(WindRangesTest, TheRateCeilingIsTheFlightsOwnWindAndPhysicsRatesCeiling) {
  using firetrack::workflow::KeyFile;
  using firetrack::workflow::KeyRange;
  EXPECT_EQ(firetrack::workflow::kWindRateHz.hi, KeyRange(KeyFile::kScenario, "rigid_body.wind_sample_hz").hi);
  EXPECT_EQ(firetrack::workflow::kWindRateHz.hi, KeyRange(KeyFile::kScenario, "rigid_body.physics_hz").hi);
}

#ifdef FIRETRACK_MPIEXEC
TEST_F(WindCliTest, UnderMpirunWindIsRefused) {
  const fs::path scenario = Write("s.yaml", ScenarioText(5, 30, kLight));
  const std::string cmd = std::string(FIRETRACK_MPIEXEC) + " --allow-run-as-root --oversubscribe -np 2 " +
                          FIRETRACK_BINARY + " wind --scenario " + scenario.string() +
                          " --seconds 1 --rate-hz 1 --out " + (dir_ / "rec.csv").string() + " > " +
                          (dir_ / "log.txt").string() + " 2>&1";
  const int status = std::system(cmd.c_str());
  const std::string log = ReadAll(dir_ / "log.txt");
  EXPECT_EQ(WEXITSTATUS(status), 2) << log;
  EXPECT_NE(log.find("wind writes one record and does not use MPI ranks"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(dir_ / "rec.csv"));
}
#endif

}  // namespace
