// Map files: the canonical maps, round trips, and every kind of bad map named by line and column.
#include "rpb/worlds/map_file.h"

#include <gtest/gtest.h>

#include <fstream>

namespace rpb {
namespace {

int count(const Layout& l, ItemKind kind) {
  int n = 0;
  for (const Item& item : l.items) n += item.kind == kind;
  return n;
}

int solid_count(const Layout& l) {
  int n = 0;
  for (auto s : l.solid) n += s;
  return n;
}

TEST(CanonicalMaps, SearchAndRescueHasTheDesignedObjects) {
  const Layout l = canonical_layout("sar");
  EXPECT_EQ(l.rows, 9);
  EXPECT_EQ(l.cols, 9);
  EXPECT_EQ(count(l, ItemKind::kVictim), 4);
  EXPECT_GE(count(l, ItemKind::kFire), 6);
  EXPECT_GE(solid_count(l), 8);
  int moving = 0;
  for (const Item& item : l.items) moving += item.moves();
  EXPECT_GE(moving, 1);
}

TEST(CanonicalMaps, DeepSeaTreasureHasThePublishedDepthsAndValues) {
  const int depth[] = {1, 2, 3, 4, 4, 4, 7, 7, 9, 10};
  const double value[] = {1, 2, 3, 5, 8, 16, 24, 50, 74, 124};
  const double convex[] = {0.7, 8.2, 11.5, 14.0, 15.1, 16.1, 19.6, 20.3, 22.4, 23.7};
  const Layout l = canonical_layout("dst");
  const Layout c = canonical_layout("dst-convex");
  ASSERT_EQ(l.rows, 11);
  ASSERT_EQ(l.cols, 10);
  EXPECT_EQ(l.start, l.cell(0, 0));
  ASSERT_EQ(l.items.size(), 10u);
  for (int col = 0; col < 10; ++col) {
    const Item& t = l.items[static_cast<std::size_t>(col)];
    EXPECT_EQ(t.cell, l.cell(depth[col], col));
    EXPECT_EQ(t.value, value[col]);
    EXPECT_EQ(c.items[static_cast<std::size_t>(col)].value, convex[col]);
    for (int r = 0; r < l.rows; ++r) EXPECT_EQ(l.is_solid(l.cell(r, col)), r > depth[col]) << r << "," << col;
  }
  EXPECT_EQ(c.solid, l.solid);
}

TEST(CanonicalMaps, ResourceGatheringHasThePublishedPositions) {
  const Layout l = canonical_layout("rg");
  EXPECT_EQ(l.start, l.cell(4, 2));
  ASSERT_EQ(l.items.size(), 4u);
  EXPECT_EQ(l.items[0].kind, ItemKind::kGold);
  EXPECT_EQ(l.items[0].cell, l.cell(0, 2));
  EXPECT_EQ(l.items[1].kind, ItemKind::kEnemy);
  EXPECT_EQ(l.items[1].cell, l.cell(0, 3));
  EXPECT_EQ(l.items[2].kind, ItemKind::kEnemy);
  EXPECT_EQ(l.items[2].cell, l.cell(1, 2));
  EXPECT_TRUE(l.items[2].moves());
  EXPECT_EQ(l.items[3].kind, ItemKind::kGem);
  EXPECT_EQ(l.items[3].cell, l.cell(1, 4));
}

TEST(MapFile, FormattedLayoutParsesBackEqual) {
  for (const char* world : {"sar", "dst", "dst-convex", "rg"}) {
    const Layout l = canonical_layout(world);
    EXPECT_EQ(parse_map(format_map(l), "round-trip"), l) << world;
  }
}

std::string error_of(const std::string& text) {
  try {
    parse_map(text, "m.map");
  } catch (const MapError& e) {
    return e.what();
  }
  return "no error";
}

TEST(MapFile, BadMapsAreRejectedWithLineAndColumn) {
  EXPECT_EQ(error_of("world sar\nmap\nS.V\n.x.\nend\n"),
            "m.map:4:2: unknown character 'x' for world 'sar' (expected one of .#SFV)");
  EXPECT_EQ(error_of("world sar\nmap\nS.V\n..\nend\n"), "m.map:4:1: row has 2 cells; the first row has 3");
  EXPECT_EQ(error_of("world sar\nmap\nS.V\n..S\nend\n"),
            "m.map:4:3: duplicate start (the first is at line 3, column 1)");
  EXPECT_EQ(error_of("world sar\nmap\nS#V\n##.\nend\n"),
            "m.map:3:3: victim cannot be reached from the start");
  EXPECT_EQ(error_of("world dst\nmap\nS.\n.T\nend\n"),
            "m.map:4:2: treasure needs a finite value (an 'at ROW COL value=V' line)");
  EXPECT_EQ(error_of("world rg\nmap\nH.\n.T\nend\n"),
            "m.map:4:2: unknown character 'T' for world 'rg' (expected one of .#HGDE)");
  EXPECT_EQ(error_of("world moon\nmap\n"), "m.map:1:1: unknown world 'moon'");
  EXPECT_EQ(error_of("world sar\nmap\nS.V\n...\n"), "m.map:5:1: the grid has no 'end' line");
  EXPECT_EQ(error_of("world sar\nmap\nS.V\nend\n"),
            "m.map:3:1: grid is 1x3; each side must be 2 to 64 cells");
  EXPECT_EQ(error_of("world sar\nmap\n...\n..V\nend\n"), "m.map:3:1: no start cell ('S')");
  EXPECT_EQ(error_of("world sar\nmap\nSFV\n...\nend\nat 0 1 path=0,1;1,2\n"),
            "m.map:3:2: path cells must be side by side, one step apart");
  EXPECT_EQ(error_of("world sar\nmap\nSFV\n...\nend\nat 0 0 value=3\n"),
            "m.map:6:1: no object at row 0, column 0");
  EXPECT_EQ(error_of("world sar\nmap\nSFV\n...\nend\nat 0 1 speed=3\n"),
            "m.map:6:1: unknown option 'speed' (expected value, path or period)");
  EXPECT_EQ(error_of("world sar\nmap\nSFV\n...\nend\nat 0 1 path=0,1;9,9\n"),
            "m.map:6:1: cell 9,9 is outside the 2x3 grid");
  EXPECT_EQ(error_of("world sar\nmap\nSFV\n...\nend\nat 0 1 period=0\n"),
            "m.map:6:1: period '0' must be a whole number of actions, 1 to 1000000");
  EXPECT_EQ(error_of("world dst\nmap\nS.\n.T\nend\nat 1 1 value=abc\n"),
            "m.map:6:1: value 'abc' is not a finite number");
  EXPECT_EQ(error_of("map\n"), "m.map:1:1: 'world NAME' must come before 'map'");
  EXPECT_EQ(error_of("world sar\nmap\nS.V\n\n...\nend\n"), "m.map:4:1: blank line inside the grid");
}

TEST(MapFile, LinesOfVerticalTabsOrFormFeedsAreBlank) {
  // Every blank a word splitter knows is a blank to the trimmer too: such lines are empty.
  const Layout l = parse_map("\v\nworld sar\f\n\t\v\f\r\nmap\nS.V\n...\nend\n\f\n\v\n", "m.map");
  EXPECT_EQ(l.rows, 2);
  EXPECT_EQ(error_of("world sar\nmap\nS.V\n.\v.\nend\n"),
            "m.map:4:2: unknown character '\\x0b' for world 'sar' (expected one of .#SFV)");
}

TEST(MapFile, ErrorsQuoteShortEscapedExcerpts) {
  EXPECT_EQ(error_of("world mo\x01on\n"), "m.map:1:1: unknown world 'mo\\x01on'");
  const std::string huge(2'000'000, 'x');
  const std::string e = error_of(huge + "\n");
  EXPECT_EQ(e, "m.map:1:1: unexpected '" + std::string(40, 'x') + "...' (expected 'world' or 'map')");
  EXPECT_EQ(error_of("world sar\nmap\nS.V\n...\nend\nat 0 2 pa\x1bth=1\n"),
            "m.map:6:1: unknown option 'pa\\x1bth' (expected value, path or period)");
}

TEST(MapFile, SizesBeyondTheLimitsAreRejectedWhereTheyBegin) {
  std::string tall = "world dst\nmap\nS.\n.T\n";
  for (int r = 0; r < 63; ++r) tall += "..\n";
  EXPECT_EQ(error_of(tall + "end\n"), "m.map:67:1: the grid has more than 64 rows");
  EXPECT_EQ(error_of("world dst\nmap\nS" + std::string(64, '.') + "\n"),
            "m.map:3:1: a row has more than 64 cells");
  EXPECT_EQ(error_of("world dst\nmap\nS.\n.T\nend\nat 1 1 value=-2e8\n"),
            "m.map:4:2: treasure value -200000000 is beyond the limit of 1e+08 either way");
  std::string path = "0,1";
  for (int k = 0; k < 4096; ++k) path += k % 2 ? ";0,1" : ";0,2";
  EXPECT_EQ(error_of("world sar\nmap\nSF.\n..V\nend\nat 0 1 path=" + path + "\n"),
            "m.map:6:1: a path has at most 4096 cells");
}

TEST(MapFile, ValueAndOptionsRoundTrip) {
  const Layout l = parse_map("world dst\nmap\nS.\n.T\nend\nat 1 1 value=0.1\n", "m.map");
  EXPECT_EQ(l.items[0].value, 0.1);
  EXPECT_EQ(parse_map(format_map(l), "again"), l);
  const Layout s = parse_map("world sar\nmap\nSF.\n..V\nend\nat 0 1 path=0,1;0,2;1,2 period=7\n", "m.map");
  EXPECT_EQ(parse_map(format_map(s), "again"), s);
}

TEST(MapFile, DirectoriesDevicesAndFifosAreRefusedOrBounded) {
  const auto error_reading = [](const std::string& path) -> std::string {
    try {
      read_map_file(path);
    } catch (const MapError& e) {
      return e.what();
    }
    return "no error";
  };
  const std::string dir = ::testing::TempDir();
  EXPECT_EQ(error_reading(dir), dir + ": is a directory, not a map file");
  EXPECT_EQ(error_reading("/dev/zero"), "/dev/zero: the map file is larger than the 1048576-byte limit");
  EXPECT_EQ(error_reading("/dev/null"), "/dev/null:1:1: missing 'world NAME' line");
}

TEST(MapFile, UnreadableFileIsAMapError) { EXPECT_THROW(read_map_file("/nonexistent/dir/x.map"), MapError); }

TEST(MapFile, FileOnDiskIsReadWithItsPathInErrors) {
  const std::string path = ::testing::TempDir() + "/bad.map";
  std::ofstream(path) << "world sar\nmap\nS.?\n...\nend\n";
  try {
    read_map_file(path);
    FAIL() << "no error";
  } catch (const MapError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(path + ":3:3: unknown character '?'", 0), 0u) << e.what();
  }
}

}  // namespace
}  // namespace rpb
