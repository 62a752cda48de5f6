// Outside input: excerpts fit for one-line messages, and the bounded file reader.
#include "rpb/worlds/input.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

namespace rpb {
namespace {

TEST(Excerpt, EscapesControlBytesBackslashesAndBrokenUtf8) {
  EXPECT_EQ(excerpt("plain text"), "plain text");
  EXPECT_EQ(excerpt("a\nb\tc\rd\x01\x7f"), "a\\nb\\tc\\rd\\x01\\x7f");
  EXPECT_EQ(excerpt("back\\slash"), "back\\\\slash");
  EXPECT_EQ(excerpt("caf\xc3\xa9"), "caf\xc3\xa9");                            // valid UTF-8 is kept
  EXPECT_EQ(excerpt("bad \xc3 \xff \xc2\x85"), "bad \\xc3 \\xff \\xc2\\x85");  // C1 control U+0085 too
  EXPECT_EQ(excerpt(std::string_view("nul\0byte", 8)), "nul\\x00byte");
}

TEST(Excerpt, CutsLongTextAfterTheLimit) {
  EXPECT_EQ(excerpt(std::string(100, 'x')), std::string(kExcerptBytes, 'x') + "...");
  EXPECT_EQ(excerpt("abcdef", 3), "abc...");
  EXPECT_EQ(excerpt("abc", 3), "abc");
  EXPECT_EQ(quote_path(std::string(1000, 'p')).size(), kPathExcerptBytes + 3);
}

std::string read_error(const std::string& path, std::size_t limit) {
  try {
    read_input_file(path, limit, "test file");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ReadInputFile, ReadsAWholeFileWithinTheLimit) {
  const std::string path = ::testing::TempDir() + "/input-ok.txt";
  std::ofstream(path, std::ios::binary) << std::string(5000, 'a') << "\n";
  EXPECT_EQ(read_input_file(path, 5001, "test file"), std::string(5000, 'a') + "\n");
  EXPECT_EQ(read_error(path, 5000), path + ": the test file is larger than the 5000-byte limit");
}

TEST(ReadInputFile, RefusesDirectoriesAndMissingFilesAndBoundsEndlessDevices) {
  EXPECT_EQ(read_error("/", 100), "/: is a directory, not a test file");
  EXPECT_EQ(read_error("/nonexistent/x", 100),
            "/nonexistent/x: cannot read test file: No such file or directory");
  EXPECT_EQ(read_error("/dev/zero", 1 << 16), "/dev/zero: the test file is larger than the 65536-byte limit");
  EXPECT_EQ(read_error("/nonexistent/\n\x1b[2J", 100),
            "/nonexistent/\\n\\x1b[2J: cannot read test file: No such file or directory");
}

TEST(ReadInputFile, AFifoWithoutAWriterReadsAsEmpty) {
  const std::string path = ::testing::TempDir() + "/input-fifo";
  ::unlink(path.c_str());
  ASSERT_EQ(::mkfifo(path.c_str(), 0600), 0);
  EXPECT_EQ(read_input_file(path, 100, "test file"), "");
  ::unlink(path.c_str());
}

}  // namespace
}  // namespace rpb
