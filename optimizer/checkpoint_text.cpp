#include "optimizer/checkpoint_text.hpp"

#include <bit>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <system_error>

#include "core/text.hpp"

namespace firetrack::optimizer {

namespace {

constexpr char kHexDigits[] = "0123456789abcdef";
constexpr char kUpperHexDigits[] = "0123456789ABCDEF";
constexpr std::size_t kDoubleDigits = 16;
constexpr std::size_t kQuotedBytes = 40;  // of a bad token, in a message

bool Plain(unsigned char c) { return c >= '!' && c <= '~' && c != '%'; }

// The parts one after the other. Appends, not an operator+ chain: GCC 12 at -O3 warns
// falsely (-Wrestrict) on those.
std::string Cat(std::initializer_list<std::string_view> parts) {
  std::string out;
  for (const std::string_view p : parts) out += p;
  return out;
}

int UpperHexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Appends, not an operator+ chain: GCC 12 at -O3 warns falsely (-Wrestrict) on those.
std::string Quoted(std::string_view token) {
  std::string out(1, '\'');
  out += core::Printable(token, kQuotedBytes);
  out += '\'';
  return out;
}

}  // namespace

std::string HexDouble(double v) {
  auto bits = std::bit_cast<std::uint64_t>(v);
  std::string hex(kDoubleDigits, '0');
  for (std::size_t i = kDoubleDigits; i-- > 0; bits >>= 4) hex[i] = kHexDigits[bits & 0xf];
  return hex;
}

std::string EscapeText(std::string_view text) {
  if (text.empty()) return "%";
  std::string out;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (Plain(c)) {
      out += ch;
    } else {
      out += '%';
      out += kUpperHexDigits[c >> 4];
      out += kUpperHexDigits[c & 0xf];
    }
  }
  return out;
}

bool UnescapeText(std::string_view text, std::string& out) {
  out.clear();
  if (text == "%") return true;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (Plain(c)) {
      out += text[i];
      continue;
    }
    if (c != '%' || i + 2 >= text.size()) return false;
    const int hi = UpperHexValue(text[i + 1]), lo = UpperHexValue(text[i + 2]);
    if (hi < 0 || lo < 0) return false;
    const auto byte = static_cast<unsigned char>(hi * 16 + lo);
    if (Plain(byte)) return false;  // a byte written as itself has one spelling only
    out += static_cast<char>(byte);
    i += 2;
  }
  return true;
}

BodyWriter& BodyWriter::Line(std::string_view key) {
  if (open_) text_ += '\n';
  text_ += key;
  open_ = true;
  return *this;
}

BodyWriter& BodyWriter::Token(std::string_view token) {
  text_ += ' ';
  text_ += token;
  return *this;
}

BodyWriter& BodyWriter::Doubles(const std::vector<double>& v) {
  for (const double x : v) Double(x);
  return *this;
}

BodyWriter& BodyWriter::Field(std::string_view name, std::string_view value) {
  text_ += ' ';
  text_ += name;
  text_ += '=';
  text_ += value;
  return *this;
}

std::string BodyWriter::Finish() {
  if (open_) text_ += '\n';
  open_ = false;
  return std::move(text_);
}

void BodyLine::Fail(const std::string& message) const {
  throw CheckpointError(line_, Cat({"unreadable checkpoint: ", key_, ": ", message}));
}

BodyLine::BodyLine(int line, std::string_view key, std::string_view rest)
    : line_(line), key_(key), rest_(rest), left_(rest.empty() ? 0 : 1) {
  for (const char c : rest) left_ += c == ' ' ? 1 : 0;
}

std::string_view BodyLine::Next(std::string_view what) {
  if (left_ == 0) Fail(Cat({"the line ends before its ", what}));
  const std::size_t space = rest_.find(' ');
  const std::string_view token = rest_.substr(0, space);
  rest_.remove_prefix(space == std::string_view::npos ? rest_.size() : space + 1);
  --left_;
  return token;
}

std::uint64_t BodyLine::Uint(std::string_view what, std::uint64_t max) { return UintAt(what, 0, 0, max); }

std::vector<std::uint64_t> BodyLine::Uints(std::string_view what, std::size_t n, std::uint64_t max) {
  if (left() < n) {
    Fail(Cat({"it has ", std::to_string(left()), " numbers where ", std::to_string(n), " ", what, "s must be"}));
  }
  std::vector<std::uint64_t> v;
  v.reserve(n);  // n tokens are there: the line's own length bounds it
  for (std::size_t i = 0; i < n; ++i) v.push_back(UintAt(what, i + 1, n, max));
  return v;
}

std::uint64_t BodyLine::UintAt(std::string_view what, std::size_t number, std::size_t of, std::uint64_t max) {
  return UintOf(Next(what), what, number, of, max);
}

std::uint64_t BodyLine::UintOf(std::string_view token, std::string_view what, std::size_t number, std::size_t of,
                               std::uint64_t max) const {
  std::uint64_t v = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v);
  const bool canonical = !token.empty() && (token[0] != '0' || token.size() == 1);
  if (error != std::errc{} || end != token.data() + token.size() || !canonical || v > max) {
    const std::string which =
        number == 0 ? std::string(what) : Cat({what, " ", std::to_string(number), " of ", std::to_string(of)});
    Fail(Cat({which, " ", Quoted(token), " is not an integer in [0, ", std::to_string(max),
              "] written without leading zeros"}));
  }
  return v;
}

double BodyLine::Double(std::string_view what) { return DoubleAt(what, 0); }

double BodyLine::DoubleAt(std::string_view what, std::size_t number) { return DoubleOf(Next(what), what, number); }

double BodyLine::DoubleOf(std::string_view token, std::string_view what, std::size_t number) const {
  std::uint64_t bits = 0;
  bool hex = token.size() == kDoubleDigits;
  for (const char c : token) {
    const char* digit = hex ? std::char_traits<char>::find(kHexDigits, 16, c) : nullptr;
    if (digit == nullptr) {
      hex = false;
      break;
    }
    bits = bits << 4 | static_cast<std::uint64_t>(digit - kHexDigits);
  }
  const double v = std::bit_cast<double>(bits);
  if (!hex || !std::isfinite(v)) {
    const std::string which = number == 0 ? std::string(what) : Cat({what, " ", std::to_string(number)});
    Fail(Cat({which, " ", Quoted(token),
              hex ? " is not finite" : " is not a number as 16 lower-case hex digits of its bits"}));
  }
  return v;
}

std::vector<double> BodyLine::Doubles(std::string_view what, std::size_t n) {
  if (left() < n) {
    Fail(Cat({"it has ", std::to_string(left()), " numbers where ", std::to_string(n), " ", what, " must be"}));
  }
  std::vector<double> v;
  v.reserve(n);  // n tokens are there: the line's own length bounds it
  for (std::size_t i = 0; i < n; ++i) v.push_back(DoubleAt(what, i + 1));
  return v;
}

std::string_view BodyLine::FieldValue(std::string_view name) {
  const std::string_view token = Next(Cat({"'", name, "='"}));
  if (token.size() <= name.size() || token.substr(0, name.size()) != name || token[name.size()] != '=') {
    Fail(Cat({"expected '", name, "=...', found ", Quoted(token)}));
  }
  return token.substr(name.size() + 1);
}

std::uint64_t BodyLine::UintField(std::string_view name, std::uint64_t max) {
  return UintOf(FieldValue(name), name, 0, 0, max);
}

double BodyLine::DoubleField(std::string_view name) { return DoubleOf(FieldValue(name), name, 0); }

namespace {

std::string TextOf(const BodyLine& line, std::string_view what, std::string_view token) {
  std::string text;
  if (!UnescapeText(token, text)) {
    line.Fail(Cat({what, " ", Quoted(token),
                   " is not a text with each byte outside '!'..'~' and each '%' as %XX (upper-case), '%' alone if "
                   "empty"}));
  }
  return text;
}

}  // namespace

std::string BodyLine::Text(std::string_view what) { return TextOf(*this, what, Next(what)); }

std::string BodyLine::TextField(std::string_view name) { return TextOf(*this, name, FieldValue(name)); }

void BodyLine::Word(std::string_view word) {
  const std::string_view token = Next(Cat({"'", word, "'"}));
  if (token != word) Fail(Cat({"expected '", word, "', found ", Quoted(token)}));
}

void BodyLine::Done() const {
  if (left() != 0) {
    Fail(Cat({std::to_string(left()), left() == 1 ? " more token" : " more tokens", " than it should have, from ",
              Quoted(rest_.substr(0, rest_.find(' ')))}));
  }
}

BodyLine BodyReader::Next(std::string_view key) {
  ++line_;
  const auto fail = [&](const std::string& message) {
    throw CheckpointError(line_, Cat({"unreadable checkpoint: ", message}));
  };
  if (pos_ >= body_.size()) fail(Cat({"it ends before its '", key, "' line"}));
  const std::size_t newline = body_.find('\n', pos_);
  if (newline == std::string_view::npos) fail("its last line does not end with a line break (the body is cut short)");
  const std::string_view text = body_.substr(pos_, newline - pos_);
  pos_ = newline + 1;
  if (text.empty()) fail(Cat({"an empty line where its '", key, "' line must be"}));
  if (text.front() == ' ' || text.back() == ' ' || text.find("  ") != std::string_view::npos) {
    fail("an empty token (two spaces, or a space at either end of the line)");
  }
  const std::size_t space = text.find(' ');
  const std::string_view first = text.substr(0, space);
  if (first != key) {
    fail(Cat({key.starts_with("individual") ? "expected an '" : "expected a '", key, "' line, found ",
              Quoted(first)}));
  }
  return BodyLine(line_, key, space == std::string_view::npos ? std::string_view() : text.substr(space + 1));
}

void BodyReader::End() const {
  if (pos_ != body_.size()) {
    throw CheckpointError(line_ + 1, "unreadable checkpoint: more text after its 'end' line");
  }
}

}  // namespace firetrack::optimizer
