// The checkpoint envelope (optimizer/checkpoint_format): the FNV-1a digest against published
// test vectors, a sealed body read back unchanged, and every change to a sealed file refused
// with a message that names the file.

#include "optimizer/checkpoint_format.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "core/error.hpp"

namespace firetrack::optimizer {
namespace {

// Published FNV-1a 64-bit test vectors (the FNV authors' reference test suite).
TEST(CheckpointFormatTest, Fnv1a64MatchesThePublishedTestVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ULL);
}

TEST(CheckpointFormatTest, ASealedBodyReadsBackByteForByte) {
  using namespace std::string_literals;
  const std::string body = "22 serialization::archive 18 0 0 1\n\0binary\xff"s;
  const std::string sealed = SealCheckpoint(body);
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(Fnv1a64(body)));
  EXPECT_EQ(sealed, "firetrack-checkpoint format=3 body_bytes=" + std::to_string(body.size()) + " fnv1a64=" +
                        std::string(digest) + "\n" + body);
  EXPECT_EQ(UnsealCheckpoint(sealed, "cp.txt"), body);
  // The header of "a" carries the published digest.
  EXPECT_EQ(SealCheckpoint("a"), "firetrack-checkpoint format=3 body_bytes=1 fnv1a64=af63dc4c8601ec8c\na");
}

// The message of the InputError that UnsealCheckpoint throws for `text`, or "" if none.
std::string Refusal(const std::string& text) {
  try {
    UnsealCheckpoint(text, "out/checkpoint.txt");
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.file(), "out/checkpoint.txt");
    EXPECT_EQ(e.key(), "--resume");
    return e.what();
  }
  return "";
}

TEST(CheckpointFormatTest, EveryChangeToASealedFileIsRefused) {
  const std::string body = "22 serialization::archive 18 0 0 1 9.49999999999999956e-01 7 0";
  const std::string sealed = SealCheckpoint(body);
  std::string changed = sealed;
  changed[sealed.find("9.4")] = '8';  // 0.95 -> 0.85: still a probability
  EXPECT_NE(Refusal(changed).find("checksum does not match"), std::string::npos) << Refusal(changed);
  EXPECT_NE(Refusal(sealed.substr(0, sealed.size() - 3)).find("truncated"), std::string::npos);
  EXPECT_NE(Refusal(sealed + " ").find("changed or damaged"), std::string::npos);
  EXPECT_NE(Refusal(sealed.substr(0, 20)).find("not a firetrack checkpoint"), std::string::npos);
  EXPECT_NE(Refusal("").find("not a firetrack checkpoint"), std::string::npos);
  // Each field of the header: the digest, the length, the version, and their spelling.
  std::string header = sealed;
  header[header.find('\n') - 1] = header[header.find('\n') - 1] == '0' ? '1' : '0';
  EXPECT_NE(Refusal(header).find("checksum does not match"), std::string::npos);
  EXPECT_EQ(Refusal("firetrack-checkpoint format=3 body_bytes=1 fnv1a64=af63dc4c8601ec8c\na"), "");
  EXPECT_NE(Refusal("firetrack-checkpoint format=3 body_bytes=1 fnv1a64=AF63DC4C8601EC8C\na").find("header line is damaged"),
            std::string::npos);
  EXPECT_NE(Refusal("firetrack-checkpoint format=3  body_bytes=1 fnv1a64=af63dc4c8601ec8c\na").find("damaged"),
            std::string::npos);
  // A leading zero on the length (appends, not insert: GCC 12 warns falsely on that).
  const std::size_t length_at = sealed.find("body_bytes=") + 11;
  std::string padded = sealed.substr(0, length_at);
  padded += '0';
  padded += sealed.substr(length_at);
  EXPECT_NE(Refusal(padded).find("header line is damaged"), std::string::npos);
  std::string newer = sealed;
  newer.replace(newer.find("format=3"), 8, "format=4");
  EXPECT_NE(Refusal(newer).find("a newer firetrack"), std::string::npos) << Refusal(newer);
  std::string older = sealed;
  older.replace(older.find("format=3"), 8, "format=1");
  EXPECT_NE(Refusal(older).find("an older firetrack"), std::string::npos);
}

TEST(CheckpointFormatTest, AFormat2FileIsRefusedAsWrittenByAnOlderFiretrack) {
  // Format 2: a Boost text archive under the header (firetrack before the line-oriented body).
  const std::string body = "22 serialization::archive 18 0 0 1 9.49999999999999956e-01\n";
  char digest[17];
  std::snprintf(digest, sizeof digest, "%016llx", static_cast<unsigned long long>(Fnv1a64(body)));
  const std::string message = Refusal("firetrack-checkpoint format=2 body_bytes=" + std::to_string(body.size()) +
                                      " fnv1a64=" + digest + "\n" + body);
  EXPECT_EQ(message.rfind("out/checkpoint.txt:1: key '--resume': ", 0), 0u) << message;
  EXPECT_NE(message.find("written by an older firetrack (format 2"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot be resumed; start the run again without --resume"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(CheckpointFormatTest, ABareArchiveIsTheOldFormatAndCannotBeResumed) {
  const std::string message = Refusal("22 serialization::archive 18 0 0 1 9.49999999999999956e-01\n");
  EXPECT_NE(message.find("written by an older firetrack"), std::string::npos) << message;
  EXPECT_NE(message.find("cannot be resumed"), std::string::npos) << message;
  EXPECT_EQ(message.rfind("out/checkpoint.txt:1: key '--resume': ", 0), 0u) << message;
}

}  // namespace
}  // namespace firetrack::optimizer
