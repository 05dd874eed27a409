#pragma once
// The line-oriented text of a checkpoint body (docs/optimizer.md, "The checkpoint file"):
// each line is a key and tokens separated by single spaces, ending in '\n'. A token is a
// decimal integer (no sign, no leading zero), a double as the 16 lower-case hex digits of
// its IEEE-754 bits, a `name=value` pair of those, or a text with every byte outside
// '!'..'~' and every '%' written as %XX (upper-case hex). Each value has exactly one
// spelling, so an accepted body written again is the same bytes. The reader checks every
// token as it reads it and refuses the first bad one with a CheckpointError that names its
// line; it never reserves memory for a count it has not yet seen the items of.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace firetrack::optimizer {

/// A checkpoint body refused: what is wrong (never a library's text), and the 1-based line
/// of the body on which it is.
class CheckpointError : public std::runtime_error {
 public:
  CheckpointError(int line, const std::string& message) : std::runtime_error(message), line_(line) {}
  int line() const { return line_; }

 private:
  int line_;
};

/// `v` as the 16 lower-case hex digits of its bits ("3fee666666666666" for 0.95).
std::string HexDouble(double v);
/// `text` with every byte outside '!'..'~' and every '%' as %XX: one token, never empty
/// ("%" alone stands for the empty text).
std::string EscapeText(std::string_view text);

/// Appends lines to a body.
class BodyWriter {
 public:
  /// Starts a line with `key` (the line before it is ended).
  BodyWriter& Line(std::string_view key);
  BodyWriter& Token(std::string_view token);
  BodyWriter& Uint(std::uint64_t v) { return Token(std::to_string(v)); }
  BodyWriter& Double(double v) { return Token(HexDouble(v)); }
  BodyWriter& Doubles(const std::vector<double>& v);
  BodyWriter& Field(std::string_view name, std::string_view value);
  BodyWriter& Field(std::string_view name, std::uint64_t v) { return Field(name, std::to_string(v)); }
  BodyWriter& DoubleField(std::string_view name, double v) { return Field(name, HexDouble(v)); }
  /// The body, its last line ended.
  std::string Finish();

 private:
  std::string text_;
  bool open_ = false;
};

/// One line of a body being read: its tokens after the key, taken in order.
class BodyLine {
 public:
  /// `rest`: the tokens after the key, separated by single spaces (BodyReader checks that),
  /// taken one by one as they are read: nothing is kept per token.
  BodyLine(int line, std::string_view key, std::string_view rest);

  int line() const { return line_; }
  /// Tokens not yet taken.
  std::size_t left() const { return left_; }
  /// The next token, an integer in [0, max] (`what` names it in messages).
  std::uint64_t Uint(std::string_view what, std::uint64_t max);
  /// The next `n` tokens, integers in [0, max] ("WHAT i of n" in messages).
  std::vector<std::uint64_t> Uints(std::string_view what, std::size_t n, std::uint64_t max);
  /// The next token, a finite double.
  double Double(std::string_view what);
  /// The next `n` tokens, finite doubles (n checked against the tokens left first).
  std::vector<double> Doubles(std::string_view what, std::size_t n);
  /// The next token, an escaped text (EscapeText).
  std::string Text(std::string_view what);
  /// The next token, `name=` and an integer in [0, max].
  std::uint64_t UintField(std::string_view name, std::uint64_t max);
  /// The next token, `name=` and a finite double.
  double DoubleField(std::string_view name);
  /// The next token, `name=` and an escaped text.
  std::string TextField(std::string_view name);
  /// The next token, which must be `word`.
  void Word(std::string_view word);
  /// Refuses tokens left over.
  void Done() const;
  /// Refuses the line: "unreadable checkpoint: KEY: message".
  [[noreturn]] void Fail(const std::string& message) const;

 private:
  std::string_view Next(std::string_view what);
  double DoubleAt(std::string_view what, std::size_t number);  // "WHAT NUMBER" in messages, WHAT if 0
  std::uint64_t UintAt(std::string_view what, std::size_t number, std::size_t of, std::uint64_t max);
  std::uint64_t UintOf(std::string_view token, std::string_view what, std::size_t number, std::size_t of,
                       std::uint64_t max) const;
  double DoubleOf(std::string_view token, std::string_view what, std::size_t number) const;
  std::string_view FieldValue(std::string_view name);

  int line_;
  std::string_view key_;
  std::string_view rest_;  // the tokens not yet taken
  std::size_t left_;       // how many
};

/// Reads a body line by line.
class BodyReader {
 public:
  explicit BodyReader(std::string_view body) : body_(body) {}
  /// The next line, which must start with `key`. Refuses a missing line, another key, a
  /// line without its '\n', and empty tokens (two spaces, a space at either end).
  BodyLine Next(std::string_view key);
  /// Refuses anything after the last line read.
  void End() const;
  /// The number of the line Next read last (0 before the first).
  int line() const { return line_; }

 private:
  std::string_view body_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

/// `text` unescaped (EscapeText's inverse); false if it is not a canonical escaped text.
bool UnescapeText(std::string_view text, std::string& out);

}  // namespace firetrack::optimizer
