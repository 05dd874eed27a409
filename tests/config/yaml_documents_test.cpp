// Found by the fuzz targets of the four YAML readers: yaml-cpp 0.7 never returns from
// YAML::LoadAll on a ',' outside a flow collection, its list of empty documents growing
// without end. Each reader must refuse such a file at once, naming its line.

#include "config/yaml_documents.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <functional>
#include <future>
#include <string>
#include <thread>

#include "tests/config/input_error_support.hpp"

namespace firetrack::config::reader_test {
namespace {

// The InputError `read` throws, or the end of the test binary if it has not returned in 10 s
// (a thread stuck in yaml-cpp cannot be stopped, and it would eat the machine's memory).
core::InputError WithinTenSeconds(const std::function<core::InputError()>& read) {
  std::packaged_task<core::InputError()> task(read);
  std::future<core::InputError> result = task.get_future();
  std::thread(std::move(task)).detach();
  if (result.wait_for(std::chrono::seconds(10)) != std::future_status::ready) {
    std::fprintf(stderr, "the YAML reader hangs\n");
    ::_exit(1);
  }
  return result.get();
}

TEST(YamlDocumentsTest, AStrayCommaIsRefusedAtItsLineInsteadOfHanging) {
  // The inputs the fuzzers found, one per reader (the scenario one without its invalid UTF-8).
  ExpectAt(WithinTenSeconds([] { return ScenarioError(", a\n"); }), "s.yaml", 1, "", "unexpected ','");
  ExpectAt(WithinTenSeconds([] { return GainsError(","); }), "g.yaml", 1, "", "unexpected ','");
  ExpectAt(WithinTenSeconds([] { return ExperimentError(", 1\n- 2\n"); }), "e.yaml", 1, "", "unexpected ','");
  ExpectAt(WithinTenSeconds([] { return AirframeError(",ame: a10.0\n"); }), "a.yaml", 1, "", "unexpected ','");
  // After a whole document, on its own line (after a block map yaml-cpp itself refuses it).
  ExpectAt(WithinTenSeconds([] { return GainsError("[1, 2]\n,\n"); }), "g.yaml", 2, "", "unexpected ','");
  ExpectAt(WithinTenSeconds([] { return GainsError("name: a\n,\n"); }), "g.yaml", 2, "", "malformed YAML");
}

TEST(YamlDocumentsTest, DocumentsAreLoadedAsLoadAllDoes) {
  const std::vector<YAML::Node> two = detail::LoadDocuments("a: 1\n---\nb: [2, 3]\n");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0]["a"].as<int>(), 1);
  EXPECT_EQ(two[1]["b"][1].as<int>(), 3);
  EXPECT_TRUE(detail::LoadDocuments("").empty());
  EXPECT_EQ(detail::LoadDocuments("[1, 2]\n")[0].size(), 2u);  // commas inside a flow list are fine
  // Two documents still get the readers' own message.
  ExpectAt(GainsError("name: a\n---\nname: b\n"), "g.yaml", 3, "", "expected one YAML document, got 2");
}

}  // namespace
}  // namespace firetrack::config::reader_test
