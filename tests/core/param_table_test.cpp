// core/param_table: ranges, number formatting, and a table over a toy struct (its get/set
// by path, range checks, checks between keys, embedding and docs rows).

#include "core/param_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>

#include "core/types.hpp"

namespace firetrack::core {
namespace {

TEST(RangeTest, ContainsOnlyFiniteValuesBetweenItsEnds) {
  EXPECT_TRUE(Closed(0, 30).Contains(0.0));
  EXPECT_TRUE(Closed(0, 30).Contains(30.0));
  EXPECT_FALSE(OpenClosed(0, 30).Contains(0.0));
  EXPECT_FALSE(ClosedOpen(0, 1).Contains(1.0));
  EXPECT_TRUE(ClosedOpen(0, 1).Contains(std::nextafter(1.0, 0.0)));
  EXPECT_FALSE(kAnyFinite.Contains(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(kAnyFinite.Contains(kInfinity));
  EXPECT_TRUE(kAnyFinite.Contains(-1e308));
}

TEST(RangeTest, PrintsAsTheReadersAlwaysDid) {
  EXPECT_EQ(OpenClosed(0, 1e6).ToString(), "(0, 1000000]");
  EXPECT_EQ(ClosedOpen(0, 1).ToString(), "[0, 1)");
  EXPECT_EQ(Closed(-500000, 500000).ToString(), "[-500000, 500000]");
  EXPECT_EQ(Closed(0, 0.1).ToString(), "[0, 0.1]");
  EXPECT_EQ(FormatNumber(30.0), "30");
  EXPECT_EQ(FormatNumber(-1.0), "-1");
  EXPECT_EQ(FormatNumber(0.05), "0.05");
  EXPECT_EQ(FormatNumber(1e20), "1e+20");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
}

struct Inner {
  double gain = 2.0;
  Vec3 axes{1.0, 2.0, 3.0};
};
struct Toy {
  double angle_rad = 0.5;
  int count = 3;
  bool on = true;
  bool launched = false;
  Inner inner;
};

const ParamTable<Inner>& InnerTable() {
  static const ParamTable<Inner> t = [] {
    ParamTable<Inner> t("inner");
    t.Real("gain", &Inner::gain, "1/s", OpenClosed(0, 10), "a gain");
    t.Vector("axes", &Inner::axes, "m", Closed(0, 5), "three lengths");
    t.Renamed("inner.k", "gain");
    t.AddCheck([](const Inner& i) -> Verdict {
      if (i.axes.x() <= i.axes.y()) return std::nullopt;
      return ParamVerdict{{"inner.axes"}, "need axes[0] <= axes[1]"};
    });
    return t;
  }();
  return t;
}

const ParamTable<Toy>& ToyTable() {
  static const ParamTable<Toy> t = [] {
    ParamTable<Toy> t("toy");
    t.Real("angle_deg", &Toy::angle_rad, "deg", Closed(0, 90), "an angle").Scaled(std::numbers::pi / 180.0);
    t.Integer("count", &Toy::count, Closed(1, 9), "a count").AfterSet([](Toy& s) { s.launched = true; });
    t.Choice("on", &Toy::on, {"false", "true"}, "a switch");
    t.Embed(InnerTable(), &Toy::inner);
    return t;
  }();
  return t;
}

TEST(ParamTableTest, PathsReachTheFieldsInTheKeysUnit) {
  Toy s;
  ToyTable().Set(s, "toy.angle_deg", 45.0);
  EXPECT_EQ(s.angle_rad, 45.0 * (std::numbers::pi / 180.0));
  EXPECT_NEAR(ToyTable().Get(s, "toy.angle_deg"), 45.0, 1e-12);
  ToyTable().Set(s, "toy.count", 7);
  EXPECT_EQ(s.count, 7);
  EXPECT_TRUE(s.launched);
  ToyTable().Set(s, "toy.on", 0);
  EXPECT_FALSE(s.on);
  ToyTable().Set(s, "inner.axes[2]", 4.5);  // an embedded table keeps its section
  EXPECT_EQ(s.inner.axes.z(), 4.5);
  EXPECT_EQ(ToyTable().Get(s, "inner.gain"), 2.0);
  EXPECT_THROW(ToyTable().Set(s, "toy.angle_deg", 91.0), std::invalid_argument);
  EXPECT_THROW(ToyTable().Set(s, "toy.count", 2.5), std::invalid_argument);
  EXPECT_THROW(ToyTable().Get(s, "inner.axes"), std::invalid_argument);
  EXPECT_THROW(ToyTable().Get(s, "toy.nothing"), std::invalid_argument);
}

TEST(ParamTableTest, ChecksNameTheKeyItsRangeAndTheValueInTheKeysUnit) {
  Toy s;
  EXPECT_FALSE(ToyTable().CheckAll(s).has_value());
  s.angle_rad = 2.0;  // 114.6 deg
  const Verdict v = ToyTable().CheckRanges(s);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->keys, std::vector<std::string>{"toy.angle_deg"});
  EXPECT_EQ(v->message.rfind("toy.angle_deg must be in [0, 90], got 114.59", 0), 0u) << v->message;
  s = Toy{};
  s.inner.axes.y() = 6.0;
  ASSERT_TRUE(ToyTable().CheckRanges(s).has_value());
  EXPECT_EQ(ToyTable().CheckRanges(s)->message, "inner.axes[1] must be in [0, 5], got 6");
  s = Toy{};
  s.inner.axes.x() = 3.0;  // in range, but breaks the embedded check
  EXPECT_FALSE(ToyTable().CheckRanges(s).has_value());
  ASSERT_TRUE(ToyTable().CheckRules(s).has_value());
  EXPECT_EQ(ToyTable().CheckRules(s)->keys, std::vector<std::string>{"inner.axes"});
  try {
    ToyTable().Validate(s, "Toy");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "Toy: need axes[0] <= axes[1]");
  }
}

TEST(ParamTableTest, DocsRowsTakeTheDefaultsFromADefaultStruct) {
  const std::vector<KeyDoc> rows = ToyTable().Docs();
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].key, "toy.angle_deg");
  EXPECT_EQ(rows[0].default_value, "28.6478897565");  // 0.5 rad, in degrees, 12 digits
  EXPECT_EQ(rows[1].range, "integer [1, 9]");
  EXPECT_EQ(rows[2].range, "`false` or `true`");
  EXPECT_EQ(rows[2].default_value, "`true`");
  EXPECT_EQ(rows[4].range, "3 numbers, each [0, 5]");
  EXPECT_EQ(rows[4].default_value, "[1, 2, 3]");
  EXPECT_EQ(KeyTableMarkdown({rows[3]}),
            "| key | unit | range | default | meaning |\n| --- | --- | --- | --- | --- |\n"
            "| `inner.gain` | 1/s | (0, 10] | 2 | a gain |\n");
  EXPECT_EQ(ToyTable().Sections(), (std::vector<std::string>{"toy", "inner"}));
  ASSERT_NE(ToyTable().RenamedKey("inner.k"), nullptr);
  EXPECT_EQ(*ToyTable().RenamedKey("inner.k"), "gain");
}


// An optional key that supersedes another: a total given as itself, or as a part plus a
// share that a derivation adds (the shape of an airframe's dry mass and pack).
struct Sum {
  double total = 5.0;
  double part = 0.0;   // optional: 0 while not given
  double share = 2.0;
};

const ParamTable<Sum>& SumTable() {
  static const ParamTable<Sum> t = [] {
    ParamTable<Sum> t("sum");
    t.Real("total", &Sum::total, "kg", Closed(1, 100), "the total");
    t.Real("part", &Sum::part, "kg", Closed(1, 50), "a part; given, the total is part + share")
        .Optional()
        .Supersedes("sum.total");
    t.Real("share", &Sum::share, "kg", Closed(0, 50), "the share");
    t.Derive([](Sum& s) {
      if (s.part != 0.0) s.total = s.part + s.share;
    });
    return t;
  }();
  return t;
}

TEST(ParamTableTest, AnOptionalKeyIsZeroWhileNotGivenAndItsDerivationFollowsEverySet) {
  Sum s;
  EXPECT_FALSE(SumTable().CheckAll(s).has_value());  // 0: not given, not out of range
  EXPECT_EQ(SumTable().Docs()[1].default_value, "none");
  EXPECT_EQ(SumTable().Docs()[1].range, "[1, 50]");
  SumTable().Set(s, "sum.total", 7.0);  // nothing supersedes it yet
  EXPECT_EQ(s.total, 7.0);
  EXPECT_THROW(SumTable().Set(s, "sum.part", 0.0), std::invalid_argument);  // a path gives a value in range
  SumTable().Set(s, "sum.part", 3.0);
  EXPECT_EQ(s.total, 5.0);  // 3 + 2
  SumTable().Set(s, "sum.share", 4.0);
  EXPECT_EQ(s.total, 7.0);  // the derivation follows the share too
  EXPECT_EQ(SumTable().Superseded(s, "sum.total"), "'sum.total' cannot be set while sum.part is given, which makes "
                                                    "it a derived value; set sum.part instead");
  EXPECT_EQ(SumTable().Superseded(s, "sum.share"), "");
  try {
    SumTable().Set(s, "sum.total", 9.0);
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("set sum.part instead"), std::string::npos) << e.what();
  }
  EXPECT_EQ(s.total, 7.0);  // refused: nothing set
  s.part = 0.5;             // neither 0 nor in range
  ASSERT_TRUE(SumTable().CheckRanges(s).has_value());
  EXPECT_EQ(SumTable().CheckRanges(s)->message, "sum.part must be in [1, 50], got 0.5");
}

// A table nested into a section of another (as rigid_body.turbulence in a scenario).
struct Gusty {
  double level = 0.0;
  double speed = 1.0;
  double height = 0.0;
};
struct Outer {
  Gusty gusty;
};

const ParamTable<Outer>& NestingTable() {
  static const ParamTable<Outer> t = [] {
    ParamTable<Gusty> sub("gusty");
    sub.Real("level", &Gusty::level, "-", Closed(0, 3), "a level").Optional().Supersedes("gusty.speed");
    sub.Real("speed", &Gusty::speed, "m/s", Closed(0, 9), "a speed");
    sub.Real("height", &Gusty::height, "m", Closed(0, 100), "a height");
    sub.AddCheck([](const Gusty& g) -> Verdict {
      if (g.height < 50.0 || g.speed > 2.0) return std::nullopt;
      // Mentions of the keys by path, a longer path, and words that are no path.
      return ParamVerdict{{"gusty.height", "gusty.speed"},
                          "gusty.height above 50 needs gusty.speed > 2 (gusty.speed_max and x.gusty.height are "
                          "other keys; a gusty speed is no key), got gusty.speed."};
    });
    ParamTable<Outer> o;
    o.Embed(sub, &Outer::gusty, "air");
    return o;
  }();
  return t;
}

TEST(ParamTableTest, ANestedTableGainsThePrefixInSectionsSupersessionsAndVerdicts) {
  const ParamTable<Outer>& t = NestingTable();
  EXPECT_EQ(t.Sections(), std::vector<std::string>{"air.gusty"});
  Outer s;
  t.Set(s, "air.gusty.speed", 2.0);
  EXPECT_EQ(s.gusty.speed, 2.0);
  t.Set(s, "air.gusty.level", 1.0);
  EXPECT_EQ(t.Superseded(s, "air.gusty.speed"),
            "'air.gusty.speed' cannot be set while air.gusty.level is given, which makes it a derived value; set "
            "air.gusty.level instead");
  s = Outer{};
  s.gusty.height = 60.0;
  const Verdict v = t.CheckRules(s);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(v->keys, (std::vector<std::string>{"air.gusty.height", "air.gusty.speed"}));
  EXPECT_EQ(v->message,
            "air.gusty.height above 50 needs air.gusty.speed > 2 (gusty.speed_max and x.gusty.height are other keys; a "
            "gusty speed is no key), got air.gusty.speed.");
}

}  // namespace
}  // namespace firetrack::core
