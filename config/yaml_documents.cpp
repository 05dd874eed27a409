#include "config/yaml_documents.hpp"

#include <cstddef>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

namespace firetrack::config::detail {

namespace {

// Follows the parser's documents and throws where one starts where the one before started:
// the parser has consumed nothing since, and would go on so forever.
class ProgressCheck final : public YAML::EventHandler {
 public:
  explicit ProgressCheck(const std::string& text) : text_(text) {}

  void OnDocumentStart(const YAML::Mark& mark) override {
    if (documents_ > 0 && mark.pos == last_start_.pos) {
      const std::size_t at = static_cast<std::size_t>(mark.pos);
      const std::string token = at < text_.size() ? std::string(1, text_[at]) : std::string("end of file");
      throw YAML::ParserException(mark, "unexpected '" + token + "' (outside a [...] or {...} list)");
    }
    last_start_ = mark;
    ++documents_;
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  const std::string& text_;
  YAML::Mark last_start_;
  int documents_ = 0;
};

}  // namespace

std::vector<YAML::Node> LoadDocuments(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  ProgressCheck check(text);
  while (parser.HandleNextDocument(check)) {
  }
  return YAML::LoadAll(text);
}

}  // namespace firetrack::config::detail
