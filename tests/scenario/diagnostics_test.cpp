#include "scenario/diagnostics.h"

#include <gtest/gtest.h>

namespace packsim {
namespace {

TEST(Diagnostics, RendersFileErrorWithCaretUnderColumn) {
  Diagnostics d;
  d.error(SourceLoc{"scenarios/hsp-spheres.toml", 14, 12, "diameter = -0.005"}, "particles.diameter",
          "must be > 0 m (got -0.005)");
  EXPECT_EQ(d.render(),
            "scenarios/hsp-spheres.toml:14:12: error: particles.diameter must be > 0 m (got -0.005)\n"
            "   diameter = -0.005\n"
            "              ^\n");
}

TEST(Diagnostics, RendersOverrideWithoutLineOrCaret) {
  Diagnostics d;
  d.error(SourceLoc{"--set", 0, 0, "feed.batch=0"}, "feed.batch", "must be >= 1 (got 0)");
  EXPECT_EQ(d.render(), "--set feed.batch=0: error: feed.batch must be >= 1 (got 0)\n");
}

TEST(Diagnostics, RendersFileWithoutLineAsFileOnly) {
  Diagnostics d;
  d.error(SourceLoc{"x.toml", 0, 0, ""}, "stop.time", "must be given");
  d.error_sentence(SourceLoc{}, "", "cannot read scenario file 'y': No such file or directory");
  EXPECT_EQ(d.render(),
            "x.toml: error: stop.time must be given\n"
            "error: cannot read scenario file 'y': No such file or directory\n");
}

TEST(Diagnostics, SentenceIsNotPrefixedByKey) {
  Diagnostics d;
  d.error_sentence(SourceLoc{"a.toml", 3, 1, "bach = 2"}, "feed.bach",
                   "unknown key 'feed.bach'; did you mean 'feed.batch'?");
  ASSERT_EQ(d.errors().size(), 1u);
  EXPECT_EQ(d.errors()[0].key, "feed.bach");
  EXPECT_EQ(d.errors()[0].text(), "unknown key 'feed.bach'; did you mean 'feed.batch'?");
  EXPECT_EQ(d.render(),
            "a.toml:3:1: error: unknown key 'feed.bach'; did you mean 'feed.batch'?\n"
            "   bach = 2\n"
            "   ^\n");
}

TEST(Diagnostics, MessageStartingWithItsKeyIsNotPrefixedTwice) {
  Diagnostics d;
  d.error(SourceLoc{}, "feed.height", "feed.height must be <= 0.1 m (got 0.2)");
  d.error(SourceLoc{}, "feed.height", "feed.heightx is not this key");
  EXPECT_EQ(d.errors()[0].text(), "feed.height must be <= 0.1 m (got 0.2)");
  EXPECT_EQ(d.errors()[1].text(), "feed.height feed.heightx is not this key");
}

TEST(Diagnostics, CaretCopiesTabsAndCountsCodePoints) {
  Diagnostics d;
  // "\tµ = x": tab, a two-byte code point, then " = x"; column 6 is the 'x'.
  d.error(SourceLoc{"a.toml", 1, 6, "\t\xC2\xB5 = x"}, "k", "bad");
  EXPECT_EQ(d.render(), "a.toml:1:6: error: k bad\n   \t\xC2\xB5 = x\n   \t    ^\n");
}

TEST(Diagnostics, KeepsOrderAndAppends) {
  Diagnostics a, b;
  EXPECT_TRUE(a.empty());
  a.error(SourceLoc{}, "one", "first");
  b.error(SourceLoc{}, "two", "second");
  a.append(b);
  ASSERT_EQ(a.errors().size(), 2u);
  EXPECT_EQ(a.errors()[0].key, "one");
  EXPECT_EQ(a.errors()[1].key, "two");
  EXPECT_FALSE(a.empty());
}

TEST(Diagnostics, SortByLocationPutsFileOrderFirstThenNoLineThenOverrides) {
  Diagnostics d;
  d.error(SourceLoc{"--set", 0, 0, "a=1"}, "a", "x");
  d.error(SourceLoc{"f", 9, 1, "l"}, "late", "x");
  d.error(SourceLoc{"f", 0, 0, ""}, "noline", "x");
  d.error(SourceLoc{"f", 2, 7, "l"}, "early-b", "x");
  d.error(SourceLoc{"f", 2, 3, "l"}, "early-a", "x");
  d.error(SourceLoc{"--set", 0, 0, "b=1"}, "b", "x");
  d.sort_by_location();
  std::vector<std::string> keys;
  for (const Diagnostic& e : d.errors()) keys.push_back(e.key);
  EXPECT_EQ(keys, (std::vector<std::string>{"early-a", "early-b", "late", "noline", "a", "b"}));
}

TEST(ClosestMatch, AcceptsSmallEditDistances) {
  const std::vector<std::string> keys{"batch", "interval", "height", "above_bed"};
  EXPECT_EQ(closest_match("bach", keys), "batch");        // one deletion
  EXPECT_EQ(closest_match("intervall", keys), "interval");  // one insertion
  EXPECT_EQ(closest_match("hieght", keys), "height");       // transposition = 2 edits
  EXPECT_EQ(closest_match("abovebed", keys), "above_bed");
}

TEST(ClosestMatch, RejectsDistantWords) {
  const std::vector<std::string> keys{"batch", "interval"};
  EXPECT_EQ(closest_match("zzzzzz", keys), "");
  EXPECT_EQ(closest_match("anything", {}), "");
}

TEST(ClosestMatch, LimitGrowsWithWordLength) {
  // The limit is max(2, length / 3), length of the word typed.
  EXPECT_EQ(closest_match("trajectoryxxxx", {"trajectory"}), "trajectory");  // 4 <= 14/3
  EXPECT_EQ(closest_match("trajectoryxxxxxx", {"trajectory"}), "");          // 6 > 16/3
  // Short words still get a distance of 2.
  EXPECT_EQ(closest_match("ab", {"abcd"}), "abcd");
  EXPECT_EQ(closest_match("ab", {"abcde"}), "");
}

TEST(ClosestMatch, TiesGoToEarlierCandidate) {
  EXPECT_EQ(closest_match("tetra9", {"tetra1", "tetra2", "tetra3"}), "tetra1");
  EXPECT_EQ(closest_match("tetra9", {"tetra3", "tetra1"}), "tetra3");
}

}  // namespace
}  // namespace packsim
