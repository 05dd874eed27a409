#pragma once
// The two kinds of failure the command line reports (docs/design.md section 13):
// InputError -> exit code 2 (bad usage or bad input), RunError -> exit code 1.

#include <stdexcept>
#include <string>

#include "core/text.hpp"

namespace firetrack::core {

/// Bad input: names the file, the 1-based line (0 when unknown) and the key at fault.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string key, const std::string& message)
      : std::runtime_error(Format(file, line, key, message)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)),
        message_(message) {}

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }  // what() without file, line and key

 private:
  static std::string Format(const std::string& file, int line, const std::string& key,
                            const std::string& message) {
    // Appends, not operator+ chains: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
    // A command-line option with no file of its own ("--out") is blamed on the command line.
    // The file and the key as a message may quote them (core/text.hpp): one line, bounded;
    // a long path keeps its end (the file name).
    std::string out = !file.empty() ? PrintablePath(file, kMaxFileBytes)
                      : key.rfind("--", 0) == 0 ? std::string("command line")
                                                : std::string("input");
    if (line > 0) {
      out += ':';
      out += std::to_string(line);
    }
    if (!key.empty()) {
      out += ": key '";
      out += Printable(key, kMaxKeyBytes);
      out += '\'';
    }
    out += ": ";
    out += message;
    return out;
  }

  static constexpr std::size_t kMaxFileBytes = 512;  // in a message; the key's and a value's: 200, 80
  static constexpr std::size_t kMaxKeyBytes = 200;

  std::string file_;
  int line_;
  std::string key_;
  std::string message_;
};

/// A run that could not complete (for instance a non-finite potential field).
class RunError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace firetrack::core
