// Preferences: the paper's table, uniform draws from the simplex, and files with bad weights.
#include "rpb/learning/preferences.h"

#include <gtest/gtest.h>

#include <fstream>

namespace rpb {
namespace {

TEST(Preferences, PaperTableHasNinePreferencesInOrder) {
  const auto prefs = paper_preferences();
  ASSERT_EQ(prefs.size(), 9u);
  EXPECT_EQ(prefs[0], (Vector{{0.66, 0.34}}));
  EXPECT_EQ(prefs[6], (Vector{{0.88, 0.12}}));
  EXPECT_EQ(prefs[8], (Vector{{0.48, 0.52}}));
  for (const auto& w : prefs) EXPECT_EQ(preference_problem(w, 2), "");
}

TEST(Preferences, RandomPreferencesAreUniformOnTheSimplex) {
  const auto prefs = random_preferences(20000, 3, 11);
  Vector mean = Vector::Zero(3);
  int below_third = 0;
  for (const auto& w : prefs) {
    ASSERT_EQ(preference_problem(w, 3), "");
    mean += w;
    below_third += w[0] < 1.0 / 3.0;
  }
  mean /= 20000.0;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(mean[k], 1.0 / 3.0, 0.01);
  // Flat Dirichlet: P(w_0 < 1/3) = 1 - (2/3)^2 = 5/9.
  EXPECT_NEAR(below_third / 20000.0, 5.0 / 9.0, 0.015);
  EXPECT_EQ(random_preferences(3, 2, 5), random_preferences(3, 2, 5));
}

TEST(Preferences, BadWeightsAreNamed) {
  EXPECT_EQ(preference_problem(Vector{{-0.1, 1.1}}, 2), "has a negative weight (-0.1)");
  EXPECT_EQ(preference_problem(Vector{{NAN, 0.5}}, 2), "has a weight that is not a finite number");
  EXPECT_EQ(preference_problem(Vector{{0.5, 0.6}}, 2), "has weights that sum to 1.1, not 1");
  EXPECT_EQ(preference_problem(Vector{{1.0}}, 2), "has 1 weights; the world has 2 objectives");
}

std::string file_error(const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".txt";
  std::ofstream(path) << text;
  try {
    read_preferences(path, 2);
  } catch (const PreferenceError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "no error";
}

TEST(Preferences, FileIsReadLineByLineWithErrorsNamingTheLine) {
  const std::string path = ::testing::TempDir() + "/good.txt";
  std::ofstream(path) << "# schedule\n0.3, 0.7\n\n1 0   # a corner\n";
  EXPECT_EQ(read_preferences(path, 2), (std::vector<Vector>{Vector{{0.3, 0.7}}, Vector{{1.0, 0.0}}}));
  EXPECT_EQ(file_error("0.3,0.7\n0.5,0.6\n"), ":2: preference has weights that sum to 1.1, not 1");
  EXPECT_EQ(file_error("0.3,x\n"), ":1: 'x' is not a number");
  EXPECT_EQ(file_error("nan,0.5\n"), ":1: preference has a weight that is not a finite number");
  EXPECT_EQ(file_error("# nothing\n"), ": no preferences in the file");
  EXPECT_EQ(file_error("0.3 0.7, 0.1\n"), ":1: '0.3 0.7' is not a number");
  EXPECT_EQ(file_error("0.3\x1b[2J,0.7\n"), ":1: '0.3\\x1b[2J' is not a number");
}

TEST(Preferences, AnEmptyWeightBetweenCommasIsAnError) {
  for (const char* line : {"0.5,,0.5\n", "0.5,0.5,\n", ",0.5,0.5\n", "0.5, ,0.5\n"})
    EXPECT_EQ(file_error(line),
              ":1: preference has an empty weight (two separators in a row, or one at an end)")
        << line;
  EXPECT_THROW(parse_preference("0.5,,0.5", 2, "--pref"), PreferenceError);
}

TEST(Preferences, OnePreferenceParsesWithItsLabelInMessages) {
  EXPECT_EQ(parse_preference(" 0.25, 0.75 ", 2, "--pref"), (Vector{{0.25, 0.75}}));
  EXPECT_EQ(parse_preference("0.25 0.75", 2, "--pref"), (Vector{{0.25, 0.75}}));
  const auto error = [](const char* text) {
    try {
      parse_preference(text, 2, "--pref");
    } catch (const PreferenceError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("0.5,0.7"), "--pref: preference has weights that sum to 1.2, not 1");
  EXPECT_EQ(error("0.5,x"), "--pref: 'x' is not a number");
  EXPECT_EQ(error(""), "--pref: no weights");
  EXPECT_EQ(error("0.2,0.2,0.2,0.2,0.2"), "--pref: preference has more than 4 weights");
}

TEST(Preferences, FormattedScheduleReadsBackExactly) {
  std::vector<Vector> schedule = random_preferences(50, 3, 9);
  schedule.push_back(Vector{{1.0, 0.0, 0.0}});
  EXPECT_EQ(parse_preferences(format_preferences(schedule), "s.txt", 3), schedule);
  EXPECT_EQ(parse_preferences(format_preferences(paper_preferences()), "p.txt", 2), paper_preferences());
}

TEST(Preferences, SchedulesAreLimitedInLinesAndBytes) {
  std::string text;
  for (int i = 0; i <= kMaxPreferences; ++i) text += "0.5,0.5\n";
  try {
    parse_preferences(text, "many.txt", 2);
    FAIL() << "no error";
  } catch (const PreferenceError& e) {
    EXPECT_STREQ(e.what(), "many.txt:1001: more than 1000 preferences");
  }
  EXPECT_EQ(parse_preferences(text.substr(0, text.size() - 8), "many.txt", 2).size(), 1000u);
  try {
    read_preferences("/dev/zero", 2);
    FAIL() << "no error";
  } catch (const PreferenceError& e) {
    EXPECT_STREQ(e.what(), "/dev/zero: the preference file is larger than the 1048576-byte limit");
  }
}

TEST(Preferences, SpecsResolve) {
  EXPECT_EQ(resolve_preferences("paper", "dst", 2, 0).size(), 9u);
  EXPECT_EQ(resolve_preferences("world", "dst", 2, 0), paper_preferences());
  EXPECT_EQ(resolve_preferences("world", "rg3", 3, 0).size(), 9u);
  EXPECT_EQ(resolve_preferences("random:4", "dst", 2, 0).size(), 4u);
  EXPECT_EQ(resolve_preferences("random:1000", "dst", 2, 0).size(), 1000u);
  EXPECT_THROW(resolve_preferences("random:0", "dst", 2, 0), PreferenceError);
  EXPECT_THROW(resolve_preferences("random:1001", "dst", 2, 0), PreferenceError);
  EXPECT_THROW(resolve_preferences("random:x", "dst", 2, 0), PreferenceError);
  EXPECT_THROW(resolve_preferences("paper", "rg3", 3, 0), PreferenceError);
}

}  // namespace
}  // namespace rpb
