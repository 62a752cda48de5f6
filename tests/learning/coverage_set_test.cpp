// Coverage-set files: exact round trips, and clear errors for truncated, corrupted,
// wrong-version and foreign files.
#include "rpb/learning/coverage_set.h"

#include <gtest/gtest.h>

#include <fstream>

#include "rpb/learning/sql.h"

namespace rpb {
namespace {

CoverageSet sample_set() {
  auto world = make_world({.name = "dst", .backend = Backend::kGrid});
  CoverageSet set{.world = "dst", .world_version = 1, .algorithm = "rpb"};
  Rng rng(4);
  for (double wt : {0.2, 0.9}) {
    const Vector w{{wt, 1 - wt}};
    QTable table = initial_table(world->spec(), w);
    int start = world->reset(7);
    for (int e = 0; e < 30; ++e) {
      learn_episode(*world, start, table, w, SqlConfig{}, rng);
      start = world->reset();
    }
    set.policies.push_back({.table = table, .w = w, .beta = wt * 3});
  }
  return set;
}

std::string error_of(const std::string& bytes) {
  try {
    decode_coverage_set(bytes, "cs.rpbcs");
  } catch (const CoverageFileError& e) {
    return e.what();
  }
  return "no error";
}

TEST(CoverageSetFile, RandomlyInitialisedTablesRoundTripRowByRow) {
  // Every row of a random table differs from the stored initial values: all rows are kept.
  auto world = make_world({.name = "sar", .backend = Backend::kGrid, .state = StateEncoding::kPaper});
  CoverageSet set{.world = "sar", .world_version = 1, .algorithm = "sql", .state = StateEncoding::kPaper};
  Rng rng(9);
  const Vector w{{0.5, 0.5}};
  QTable table = initial_table(world->spec(), w, {.kind = InitKind::kRandom, .low = 0, .high = 1}, rng);
  int start = world->reset(2);
  for (int e = 0; e < 5; ++e) {
    learn_episode(*world, start, table, w, SqlConfig{}, rng);
    start = world->reset();
  }
  set.policies.push_back({.table = table, .w = w});
  const CoverageSet back = decode_coverage_set(encode_coverage_set(set), "random.rpbcs");
  EXPECT_EQ(back, set);
  EXPECT_EQ(back.state, StateEncoding::kPaper);
}

TEST(CoverageSetFile, RoundTripGivesAnEqualSet) {
  const CoverageSet set = sample_set();
  EXPECT_EQ(decode_coverage_set(encode_coverage_set(set), "mem"), set);
  const CoverageSet empty{.world = "rg", .world_version = 1, .algorithm = "sql"};
  EXPECT_EQ(decode_coverage_set(encode_coverage_set(empty), "mem"), empty);
}

TEST(CoverageSetFile, TruncatedFileIsRejected) {
  const std::string bytes = encode_coverage_set(sample_set());
  for (std::size_t keep : {std::size_t{4}, std::size_t{20}, bytes.size() / 2, bytes.size() - 1})
    EXPECT_NE(error_of(bytes.substr(0, keep)).find("cs.rpbcs: "), std::string::npos) << keep;
  EXPECT_EQ(error_of(bytes.substr(0, bytes.size() / 2)),
            "cs.rpbcs: checksum mismatch: the file is truncated or corrupted");
}

TEST(CoverageSetFile, CorruptedByteIsRejected) {
  std::string bytes = encode_coverage_set(sample_set());
  bytes[bytes.size() / 3] ^= 0x10;
  EXPECT_EQ(error_of(bytes), "cs.rpbcs: checksum mismatch: the file is truncated or corrupted");
}

TEST(CoverageSetFile, WrongVersionIsRejected) {
  std::string bytes = encode_coverage_set(sample_set());
  bytes[8] = 9;
  EXPECT_EQ(error_of(bytes), "cs.rpbcs: coverage-set format version 9; this build reads versions 1 to 2");
}

TEST(CoverageSetFile, ForeignFileIsRejected) {
  EXPECT_EQ(error_of("world sar\nmap\n"), "cs.rpbcs: not a coverage-set file");
  EXPECT_THROW(read_coverage_set("/nonexistent.rpbcs"), CoverageFileError);
}

// A file with the given header and body and a valid checksum (FNV-1a, 64 bits).
std::string forge(const std::string& header, const std::string& body) {
  std::string out("RPBCS\r\n\x1a", 8);
  const auto put32 = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  put32(1);
  put32(static_cast<std::uint32_t>(header.size()));
  out += header + body;
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : out) h = (h ^ c) * 0x100000001b3ULL;
  out.append(reinterpret_cast<const char*>(&h), 8);
  return out;
}

std::string header(int states, int policies, const std::string& extra = "") {
  std::string list;
  for (int p = 0; p < policies; ++p)
    list += std::string(p ? "," : "") + R"({"w":[0.5,0.5],"beta":0,"value":[],"threshold":[]})";
  return R"({"world":"dst","world_version":1,"algorithm":"rpb","states":)" + std::to_string(states) +
         R"(,"actions":4,"objectives":2)" + extra + R"(,"policies":[)" + list + "]}";
}

// The body of a policy with no visited state: its initial values and a zero count.
std::string empty_policy(double init = 1.0) {
  std::string b;
  for (double v : {init, 1.0, 1.0}) b.append(reinterpret_cast<const char*>(&v), 8);
  return b + std::string(4, '\0');
}

TEST(CoverageSetFile, DeclaredSizesAreCheckedBeforeAllocating) {
  EXPECT_EQ(error_of(forge(header(1 << 24, 1), empty_policy())),
            "cs.rpbcs: bad header: 'states' must be 0 to 1048576");
  EXPECT_EQ(error_of(forge(header(100, 1000), empty_policy())),
            "cs.rpbcs: the header declares 1000 policies; the file holds bytes for at most 1");
  std::string bodies;
  for (int p = 0; p < 40; ++p) bodies += empty_policy();
  EXPECT_EQ(error_of(forge(header(1 << 20, 40), bodies)),
            "cs.rpbcs: 40 policies of 1048576 states would take 4068474880 bytes; the limit is 1073741824");
  // Within the limits the same shape loads.
  EXPECT_EQ(decode_coverage_set(forge(header(1000, 40), bodies), "ok").policies.size(), 40u);
}

TEST(CoverageSetFile, ValuesMustBeFiniteAndFieldsOfTheirKind) {
  EXPECT_EQ(error_of(forge(header(10, 1), empty_policy(NAN))),
            "cs.rpbcs: a table holds a value that is not a finite number");
  std::string h = header(10, 1);
  h.replace(h.find("\"world_version\":1"), 17, "\"world_version\":1.5");
  EXPECT_EQ(error_of(forge(h, empty_policy())),
            "cs.rpbcs: bad header: 'world_version' must be a whole number");
  EXPECT_EQ(error_of(forge("{\"world\":", "")), "cs.rpbcs: bad header: not valid JSON (at byte 10)");
  std::string visited = empty_policy();
  visited.replace(24, 4, std::string("\x02\0\0\0", 4));  // two visited states, none listed
  EXPECT_EQ(error_of(forge(header(10, 1), visited)), "cs.rpbcs: truncated coverage-set file");
}

TEST(CoverageSetFile, EndlessOrForeignInputIsRefusedAtItsFirstBytes) {
  try {
    read_coverage_set("/dev/zero");
    FAIL() << "no error";
  } catch (const CoverageFileError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: not a coverage-set file");
  }
}

TEST(CoverageSet, NearestPolicyByDistance) {
  const CoverageSet set = sample_set();
  EXPECT_EQ(set.nearest(Vector{{0.3, 0.7}}, Distance::kEuclidean), 0);
  EXPECT_EQ(set.nearest(Vector{{0.7, 0.3}}, Distance::kEuclidean), 1);
  EXPECT_EQ(CoverageSet{}.nearest(Vector{{0.7, 0.3}}, Distance::kEuclidean), -1);
}

}  // namespace
}  // namespace rpb
