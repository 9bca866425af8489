// core/rule.hpp: a Bound's test and its sentence come from the same numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/rule.hpp"

namespace rollres::core {
namespace {

TEST(Bound, OpenAndClosedEndsAreTestedAsTheSentenceStatesThem) {
  const Bound b = Bound::above_to(0, 90).in("deg");
  EXPECT_FALSE(b.admits(0));
  EXPECT_TRUE(b.admits(1e-300));
  EXPECT_TRUE(b.admits(90));
  EXPECT_FALSE(b.admits(std::nextafter(90.0, 100.0)));
  EXPECT_EQ(b.violation(0), "must be > 0 and <= 90 deg, is 0 deg");
  EXPECT_EQ(b.violation(120), "must be > 0 and <= 90 deg, is 120 deg");

  const Bound c = Bound::closed(-500, 10000).in("m");
  EXPECT_TRUE(c.admits(-500));
  EXPECT_TRUE(c.admits(10000));
  EXPECT_EQ(c.violation(-501), "must be between -500 and 10000 m, is -501 m");

  const Bound h{0, 1e4, true, true, "s"};
  EXPECT_FALSE(h.admits(1e4));
  EXPECT_EQ(h.violation(1e4), "must be > 0 and < 10000 s, is 10000 s");

  EXPECT_EQ(Bound::at_least(0).violation(-2.5), "must be >= 0, is -2.5");
}

TEST(Bound, NonFiniteValuesAreRefusedByEveryBound) {
  for (const Bound& b : {Bound{}, Bound::at_least(0), Bound::closed(-1, 1)}) {
    for (double v : {std::nan(""), std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}) {
      EXPECT_FALSE(b.admits(v));
      EXPECT_EQ(b.violation(v), "must be a finite number");
    }
  }
  EXPECT_TRUE(Bound{}.admits(-1e308));
}

TEST(Bound, CheckRecordsTheViolationAtItsPointerOnlyWhenRefused) {
  Issues out;
  EXPECT_TRUE(check(out, "/a", 0.5, Bound::closed(0, 1)));
  EXPECT_TRUE(out.empty());
  EXPECT_FALSE(check(out, "/b", 2, Bound::closed(0, 1)));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].pointer, "/b");
  EXPECT_EQ(out[0].detail, "must be between 0 and 1, is 2");
}

// The broken side that the API's 422 names (api::Range reads through Bound::breach): the
// lower side first, with the relation the value had to meet; nothing when admitted.
TEST(Bound, BreachNamesTheBrokenSideWithItsRelation) {
  const Bound b{0, 10, true, true};
  ASSERT_TRUE(b.breach(0).has_value());
  EXPECT_EQ(b.breach(0)->limit, 0);
  EXPECT_STREQ(b.breach(0)->relation, ">");
  EXPECT_STREQ(b.breach(10)->relation, "<");
  EXPECT_STREQ(Bound::closed(0, 10).breach(-1)->relation, ">=");
  EXPECT_STREQ(Bound::closed(0, 10).breach(11)->relation, "<=");
  EXPECT_EQ(Bound::closed(0, 10).breach(11)->limit, 10);
  EXPECT_FALSE(Bound::closed(0, 10).breach(10).has_value());
  EXPECT_FALSE(Bound::closed(0, 10).breach(std::nan("")).has_value());
  for (double v : {-1.0, 0.0, 5.0, 10.0, 11.0})
    EXPECT_EQ(b.admits(v), !b.breach(v).has_value()) << v;
}

// A time against a trajectory: the closed span, and the sentence the API's time fields and
// motion's t_start_s give.
TEST(TimeSpan, AdmitsTheClosedSpanAndNamesItAndTheValue) {
  const TimeSpan span{0, 100};
  EXPECT_TRUE(span.admits(0));
  EXPECT_TRUE(span.admits(100));
  EXPECT_FALSE(span.admits(std::nextafter(100.0, 200.0)));
  EXPECT_FALSE(span.admits(-1e-300));
  EXPECT_FALSE(span.admits(std::nan("")));
  EXPECT_EQ(span.violation(120), "must lie within the trajectory, which spans 0 to 100 s; is 120");
  Issues out;
  EXPECT_TRUE(check(out, "/t", 50, span));
  EXPECT_FALSE(check(out, "/t", 100.5, span));
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].pointer, "/t");
  EXPECT_EQ(out[0].detail, "must lie within the trajectory, which spans 0 to 100 s; is 100.5");
}

}  // namespace
}  // namespace rollres::core
