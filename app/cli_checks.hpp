#pragma once
// Checks of command-line values in firetrack's own words, before any file is read: every
// number finite and inside its documented range ("--uavs: expected an integer in [1, 200],
// got 'abc'"), every choice one of its names. Ranges: docs/cli.md; an option that replaces
// a file's key takes the key's range from its table (workflow::KeyRange).

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/param_table.hpp"

namespace firetrack::app {

/// An integer (decimal digits, optional sign) in [lo, hi].
CLI::Validator IntegerIn(long long lo, long long hi);
/// A finite number in [lo, hi] (NaN and infinities refused).
CLI::Validator NumberIn(double lo, double hi);

/// The same, for the range of a file's key (workflow::KeyRange): an integer inside it, a
/// number inside it.
CLI::Validator IntegerIn(const core::Range& range);
CLI::Validator NumberIn(const core::Range& range);
/// A name or a path: not empty (an empty one would be taken for none given).
CLI::Validator NonEmpty();
/// One of `names`.
CLI::Validator OneOf(std::vector<std::string> names);
/// --threads: an integer in [1, 1024]; more than the machine's cores runs on as many as it has.
CLI::Validator ThreadCount();

/// A comma-separated list option's values (each occurrence may hold several, "a,b"), split;
/// throws core::InputError naming `key` for an empty entry ("a,,b", a trailing comma).
std::vector<std::string> SplitList(const std::vector<std::string>& values, const std::string& key);

/// The message for argv when its first argument is not a command ("unknown command 'fly';
/// commands: ..."), or empty when it is one (or an option such as --help).
std::string CommandProblem(int argc, char** argv, const std::vector<std::string>& commands);

}  // namespace firetrack::app
