#pragma once
// Text checks and escapes: UTF-8 validity (every text a user gives is UTF-8, docs/design.md section
// 13), and the forms in which a user's text is echoed in messages and written to outputs.

#include <cstddef>
#include <string>
#include <string_view>

namespace firetrack::core {

/// The byte offset of the first byte of `text` that does not start or continue a
/// well-formed UTF-8 sequence (Unicode 15, table 3-7: no overlong forms, no surrogates,
/// nothing above U+10FFFF); std::string_view::npos when all of `text` is well formed.
std::size_t InvalidUtf8Offset(std::string_view text);

/// True when all of `text` is well-formed UTF-8.
inline bool IsValidUtf8(std::string_view text) { return InvalidUtf8Offset(text) == std::string_view::npos; }

/// `text` with every byte that is not part of a well-formed UTF-8 sequence written as
/// `\xNN` (two upper-case hex digits): a file name that is not UTF-8, as outputs name it.
std::string EscapeInvalidUtf8(std::string_view text);

/// `text` as a message quotes it: invalid UTF-8 and control characters as `\xNN` (tab as
/// `\t`), and at most `max_bytes` of it, then "... (N bytes)".
std::string Printable(std::string_view text, std::size_t max_bytes = 80);

/// A path as a message quotes it: as Printable, but a long one keeps its last `max_bytes`
/// (where the file name is), "(N bytes) ..." before them.
std::string PrintablePath(std::string_view path, std::size_t max_bytes = 80);

/// The shortest text that reads back as exactly `value` (std::to_chars: "0.1", "5e+05",
/// "-0"): what files firetrack writes for a reader to get the same bits back (gains and
/// airframe files, messages that quote a stored double). Text for people, with integers in
/// full ("600000"), is core::FormatNumber (core/param_table.hpp).
std::string ShortestNumber(double value);

}  // namespace firetrack::core
