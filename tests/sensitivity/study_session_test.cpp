// The study session's checkpoint (sensitivity/study_session.hpp): a resumed session holds
// the rows done; a checkpoint whose seal was recomputed over edited values is refused when a
// value lies outside its output's domain, whichever row holds it (VerifyResumed flies only
// three rows again, so the domains are what catch an edit to any other).

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/sealed_text.hpp"
#include "sensitivity/study_session.hpp"

namespace firetrack::sensitivity {
namespace {

class MemoryStore : public StudyStore {
 public:
  void Save(const std::string& text) override { text_ = text; }
  std::optional<std::string> Load() const override { return text_; }
  std::string label() const override { return "memory/checkpoint.txt"; }
  std::optional<std::string> text_;
};

// Output 0 a share (x / 10), output 1 any value (-x); one run per row, none failed.
std::vector<RowOutputs> Evaluate(const std::vector<std::vector<double>>& rows) {
  std::vector<RowOutputs> out;
  for (const std::vector<double>& r : rows) out.push_back({{r[0] / 10.0, -r[0]}, {0.0, 0.0}, 0});
  return out;
}

std::vector<std::vector<double>> Rows() {
  std::vector<std::vector<double>> rows;
  for (int i = 0; i < 9; ++i) rows.push_back({static_cast<double>(i)});
  return rows;
}

constexpr core::SealKind kKind{"firetrack-study-checkpoint", 1, "--resume", "firetrack study checkpoint"};
const std::vector<std::pair<double, double>> kDomains{{0.0, 1.0},
                                                      {-std::numeric_limits<double>::infinity(),
                                                       std::numeric_limits<double>::infinity()}};

// The checkpoint text with row `row`'s output `k` mean replaced by `value`, resealed.
std::string Forge(const std::string& sealed, int row, int k, double value) {
  std::string body = core::UnsealText(kKind, sealed, "checkpoint");
  std::size_t at = 0;
  for (int line = 0; line < 2 + row; ++line) at = body.find('\n', at) + 1;  // fingerprint, sizes, rows
  for (int word = 0; word <= k; ++word) at = body.find(' ', at) + 1;       // failed runs, then means
  body.replace(at, 16, core::Hex64(std::bit_cast<std::uint64_t>(value)));
  return core::SealText(kKind, body);
}

TEST(StudySessionTest, AResumedSessionHoldsTheRowsDoneBitForBit) {
  MemoryStore store;
  StudySession first("f", Rows(), 2, 4);
  first.Run(Evaluate, store);
  StudySession again("f", Rows(), 2, 4);
  again.set_output_domains(kDomains);
  again.Resume(store);
  ASSERT_EQ(again.rows_done(), 9u);
  for (std::size_t r = 0; r < 9; ++r) EXPECT_EQ(again.outputs()[r].mean[0], static_cast<double>(r) / 10.0);
}

TEST(StudySessionTest, AValueNoRunCanGiveIsRefusedInAnyRow) {
  MemoryStore store;
  StudySession first("f", Rows(), 2, 4);
  first.Run(Evaluate, store);
  const std::string sealed = *store.text_;
  // Row 5 is none of the three VerifyResumed flies again (0, 4 and 8 of 9).
  for (const double bad : {1.7e308, -0.5, std::numeric_limits<double>::infinity()}) {
    store.text_ = Forge(sealed, 5, 0, bad);
    StudySession again("f", Rows(), 2, 4);
    again.set_output_domains(kDomains);
    try {
      again.Resume(store);
      ADD_FAILURE() << bad << " was accepted";
    } catch (const core::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("point 6 holds output 1"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--resume"), std::string::npos) << e.what();
    }
  }
  // Any value is possible for output 1: an edit there is left to VerifyResumed's rows; and
  // a NaN mean is a failed run's.
  for (const auto& [k, value] : {std::pair{1, 1.7e308}, std::pair{0, std::nan("")}}) {
    store.text_ = Forge(sealed, 5, k, value);
    StudySession again("f", Rows(), 2, 4);
    again.set_output_domains(kDomains);
    EXPECT_NO_THROW(again.Resume(store)) << "output " << k;
  }
}

}  // namespace
}  // namespace firetrack::sensitivity
