#pragma once
// Checks shared by the reader tests: catching the InputError a read throws and where it points.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "core/error.hpp"
#include "config/config_reader.hpp"

namespace firetrack::config::reader_test {

/// Runs `read` and returns the InputError it throws; fails the test if it throws none.
inline core::InputError CatchInputError(const std::function<void()>& read) {
  try {
    read();
  } catch (const core::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "expected an InputError";
  return core::InputError("", -1, "", "no error");
}

/// Asserts where an error points and that its message contains `text`.
inline void ExpectAt(const core::InputError& e, const std::string& file, int line, const std::string& key,
                     const std::string& text) {
  EXPECT_EQ(e.file(), file) << e.what();
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_EQ(e.key(), key) << e.what();
  EXPECT_NE(std::string(e.what()).find(text), std::string::npos)
      << "message '" << e.what() << "' lacks '" << text << "'";
}

/// The InputError parsing each kind of file throws (file names s.yaml, g.yaml, e.yaml, a.yaml).
inline core::InputError ScenarioError(const std::string& yaml) {
  return CatchInputError([&] { ParseScenario(yaml, "s.yaml"); });
}
inline core::InputError GainsError(const std::string& yaml) {
  return CatchInputError([&] { ParseGains(yaml, "g.yaml"); });
}
inline core::InputError ExperimentError(const std::string& yaml) {
  return CatchInputError([&] { ParseExperiment(yaml, "e.yaml"); });
}
inline core::InputError AirframeError(const std::string& yaml) {
  return CatchInputError([&] { ParseAirframe(yaml, "a.yaml"); });
}

}  // namespace firetrack::config::reader_test
