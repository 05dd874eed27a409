#include "sensitivity/study_session.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <system_error>
#include <utility>

#include "core/error.hpp"
#include "core/sealed_text.hpp"
#include "core/text.hpp"

namespace firetrack::sensitivity {

namespace {

constexpr core::SealKind kKind{"firetrack-study-checkpoint", 1, "--resume", "firetrack study checkpoint"};
constexpr int kHexDigits = 16;

// A double as the 16 hex digits of its bits: every value (NaN included) comes back exactly.
std::string Bits(double v) { return core::Hex64(std::bit_cast<std::uint64_t>(v)); }

bool ParseBits(const std::string& word, double& v) {
  std::uint64_t b = 0;
  if (word.size() != kHexDigits) return false;
  const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), b, 16);
  if (error != std::errc{} || end != word.data() + word.size()) return false;
  v = std::bit_cast<double>(b);
  return true;
}

// Whether `mean` and `std` of one output lie in `domain`, with a rounding allowance of 1e-9
// of its width (a pack drained to its cut-off may end a hair below 0).
bool InDomain(double mean, double std, const std::pair<double, double>& domain) {
  const auto [lo, hi] = domain;
  const double width = hi - lo;
  const double slack = std::isfinite(width) ? 1e-9 * width : 0.0;
  if (!std::isnan(mean) && !(mean >= lo - slack && mean <= hi + slack)) return false;
  return std::isnan(std) || (std >= 0.0 && std <= width + slack);
}

}  // namespace

void StudySession::set_output_domains(std::vector<std::pair<double, double>> domains) {
  if (domains.size() != output_count_) throw std::invalid_argument("StudySession: one domain per output");
  domains_ = std::move(domains);
}

StudySession::StudySession(std::string fingerprint, std::vector<std::vector<double>> rows, std::size_t outputs,
                           std::size_t block_rows)
    : fingerprint_(std::move(fingerprint)), rows_(std::move(rows)), output_count_(outputs), block_rows_(block_rows) {
  if (block_rows_ == 0) throw std::invalid_argument("StudySession: block_rows must be >= 1");
}

std::string StudySession::Checkpoint() const {
  std::string body = "fingerprint " + core::Hex64(core::Fnv1a64(fingerprint_)) + "\n";
  body += "rows " + std::to_string(rows_.size()) + " outputs " + std::to_string(output_count_) + " done " +
          std::to_string(done_) + "\n";
  for (const RowOutputs& row : outputs_) {
    body += std::to_string(row.failed_runs);
    for (double v : row.mean) (body += ' ') += Bits(v);
    for (double v : row.std) (body += ' ') += Bits(v);
    body += '\n';
  }
  return core::SealText(kKind, body);
}

void StudySession::Resume(const StudyStore& store) {
  const std::optional<std::string> text = store.Load();
  const std::string label = store.label();
  const auto refuse = [&](int line, const std::string& message) {
    throw core::InputError(label, line, "--resume", message);
  };
  if (!text) refuse(0, "there is no checkpoint to resume from (run the study without --resume first)");
  std::istringstream in(core::UnsealText(kKind, *text, label));
  std::string word, fingerprint;
  std::size_t rows = 0, outputs = 0, done = 0;
  std::string w_rows, w_outputs, w_done;
  if (!(in >> word >> fingerprint) || word != "fingerprint" || !(in >> w_rows >> rows >> w_outputs >> outputs >> w_done >> done) ||
      w_rows != "rows" || w_outputs != "outputs" || w_done != "done") {
    refuse(2, "the checkpoint's body is damaged");
  }
  for (const auto& [former, why] : former_) {
    if (fingerprint == core::Hex64(core::Fnv1a64(former))) refuse(2, why);
  }
  if (fingerprint != core::Hex64(core::Fnv1a64(fingerprint_)) || rows != rows_.size() ||
      outputs != output_count_) {
    refuse(2, "the checkpoint belongs to another study (another study file, design, base point or --steps, "
              "--trajectories, --base-samples, --replicates); resume with the same ones, or start again without "
              "--resume");
  }
  if (done > rows) refuse(3, "the checkpoint's body is damaged");
  std::vector<RowOutputs> read(done);
  for (std::size_t r = 0; r < done; ++r) {
    RowOutputs& row = read[r];
    row.mean.resize(outputs);
    row.std.resize(outputs);
    if (!(in >> row.failed_runs) || row.failed_runs < 0) refuse(0, "the checkpoint's body is damaged");
    if (max_failed_runs_ >= 0 && row.failed_runs > max_failed_runs_) {
      refuse(0, "the checkpoint's point " + std::to_string(r + 1) + " claims " + std::to_string(row.failed_runs) +
                    " failed runs of " + std::to_string(max_failed_runs_) + "; start again without --resume");
    }
    for (std::vector<double>* values : {&row.mean, &row.std}) {
      for (double& v : *values) {
        if (!(in >> word) || !ParseBits(word, v)) refuse(0, "the checkpoint's body is damaged");
      }
    }
    for (std::size_t k = 0; k < domains_.size(); ++k) {
      if (!InDomain(row.mean[k], row.std[k], domains_[k])) {
        refuse(0, "the checkpoint's point " + std::to_string(r + 1) + " holds output " + std::to_string(k + 1) + " = " +
                      core::ShortestNumber(row.mean[k]) + " (sd " + core::ShortestNumber(row.std[k]) +
                      "), which no run can give; start again without --resume");
      }
    }
  }
  if (in >> word) refuse(0, "the checkpoint's body is damaged");
  outputs_ = std::move(read);
  done_ = done;
}

void StudySession::VerifyResumed(const RowsFunction& evaluate, const std::string& label, std::size_t count) const {
  if (done_ == 0 || count == 0) return;
  std::vector<std::size_t> picked;
  for (std::size_t i = 0; i < count; ++i) {
    const std::size_t r = count == 1 ? done_ - 1 : i * (done_ - 1) / (count - 1);
    if (picked.empty() || picked.back() != r) picked.push_back(r);
  }
  std::vector<std::vector<double>> rows;
  for (const std::size_t r : picked) rows.push_back(rows_[r]);
  const std::vector<RowOutputs> again = evaluate(rows);
  if (again.size() != rows.size()) throw std::logic_error("StudySession: the evaluator lost rows");
  const auto same = [](const std::vector<double>& a, const std::vector<double>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (std::bit_cast<std::uint64_t>(a[i]) != std::bit_cast<std::uint64_t>(b[i])) return false;
    }
    return true;
  };
  for (std::size_t i = 0; i < picked.size(); ++i) {
    const RowOutputs& stored = outputs_[picked[i]];
    if (again[i].failed_runs != stored.failed_runs || !same(again[i].mean, stored.mean) || !same(again[i].std, stored.std)) {
      throw core::InputError(label, 0, "--resume",
                             "the checkpoint's point " + std::to_string(picked[i] + 1) +
                                 " does not match its run (flown again, it gives other outputs): the checkpoint was "
                                 "edited, or written by another build; start again without --resume");
    }
  }
}

void StudySession::Run(const RowsFunction& evaluate, StudyStore& store,
                       const std::function<void(const StudySession&)>& after_block) {
  while (done_ < rows_.size()) {
    const std::size_t end = std::min(rows_.size(), done_ + block_rows_);
    const std::vector<std::vector<double>> block(rows_.begin() + static_cast<std::ptrdiff_t>(done_),
                                                 rows_.begin() + static_cast<std::ptrdiff_t>(end));
    std::vector<RowOutputs> results = evaluate(block);
    if (results.size() != block.size()) throw std::logic_error("StudySession: the evaluator lost rows");
    for (RowOutputs& r : results) {
      if (r.mean.size() != output_count_ || r.std.size() != output_count_) {
        throw std::logic_error("StudySession: a row with the wrong number of outputs");
      }
      outputs_.push_back(std::move(r));
    }
    done_ = end;
    store.Save(Checkpoint());
    if (after_block) after_block(*this);
  }
}

}  // namespace firetrack::sensitivity
